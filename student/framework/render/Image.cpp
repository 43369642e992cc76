#include "render/Image.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <stb_image_write.h>
#include <system_error>

#include "core/Platform.h"

namespace fs = std::filesystem;

std::vector<unsigned char> Image::toRgb8() const
{
    std::vector<unsigned char> out(m_Pixels.size() * 3);
    for (size_t i = 0; i < m_Pixels.size(); i++) {
        for (int c = 0; c < 3; c++) {
            Real v = m_Pixels[i][c];
            if (!(v > 0)) // also catches NaN
                v = 0;
            if (v > 1)
                v = 1;
            out[3 * i + c] = static_cast<unsigned char>(std::lround(v * 255));
        }
    }
    return out;
}

namespace {

// stb_image_write hands the encoded PNG over in pieces; they are collected here.
void appendBytes(void *context, void *data, int size)
{
    auto *bytes = static_cast<std::vector<unsigned char> *>(context);
    const auto *first = static_cast<const unsigned char *>(data);
    bytes->insert(bytes->end(), first, first + size);
}

// Writes bytes to a new file at path; false (errno set) when it cannot.
bool writeBytes(const fs::path &path, const std::vector<unsigned char> &bytes)
{
    errno = 0;
    std::FILE *f = platform::openFile(path, "wb");
    if (!f)
        return false;
    const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    const int writeError = errno;
    const bool closed = std::fclose(f) == 0;
    if (!written)
        errno = writeError;
    return written && closed;
}

} // namespace

void writePng(const std::string &path, const Image &img)
{
    // Encoded in memory, so that the file is opened by our own (wide-aware) code:
    // stb_image_write's own fopen would take a UTF-8 name as ANSI on Windows.
    const std::vector<unsigned char> rgb = img.toRgb8();
    std::vector<unsigned char> png;
    if (!stbi_write_png_to_func(appendBytes, &png, img.m_Width, img.m_Height, 3, rgb.data(), img.m_Width * 3))
        throw std::runtime_error("cannot write " + path + ": the image cannot be encoded as PNG");

    const fs::path target = platform::pathFromUtf8(path);
    fs::path tmp = target;
    tmp += ".tmp" + std::to_string(platform::processId());
    std::error_code error;
    if (!writeBytes(tmp, png)) {
        const std::string reason = platform::errorText(errno != 0 ? errno : EIO);
        fs::remove(tmp, error);
        throw std::runtime_error("cannot write " + path + ": " + reason);
    }
    // std::filesystem::rename replaces an existing file also on Windows (std::rename
    // does not there).
    fs::rename(tmp, target, error);
    if (error) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw std::runtime_error("cannot write " + path + ": " + platform::errorText(error));
    }
}
