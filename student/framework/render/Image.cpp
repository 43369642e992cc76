#include "render/Image.h"

#include <cmath>
#include <stdexcept>
#include <stb_image_write.h>

#include "core/AtomicWrite.h"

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

} // namespace

std::vector<unsigned char> encodePng(const unsigned char *rgb, int width, int height)
{
    std::vector<unsigned char> png;
    if (!stbi_write_png_to_func(appendBytes, &png, width, height, 3, rgb, width * 3))
        png.clear();
    return png;
}

void writePng(const std::string &path, const Image &img)
{
    // Encoded in memory, so that the file is opened by our own (wide-aware) code:
    // stb_image_write's own fopen would take a UTF-8 name as ANSI on Windows.
    const std::vector<unsigned char> rgb = img.toRgb8();
    const std::vector<unsigned char> png = encodePng(rgb.data(), img.m_Width, img.m_Height);
    if (png.empty())
        throw std::runtime_error("cannot write " + path + ": the image cannot be encoded as PNG");
    std::string error;
    if (!writeFileAtomically(
            path,
            [&png](const std::string &tmp, std::string &reason) {
                return writeBytesToFile(tmp, png.data(), png.size(), reason);
            },
            error))
        throw std::runtime_error(error);
}
