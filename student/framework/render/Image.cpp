#include "render/Image.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <stb_image_write.h>
#include <unistd.h>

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

void writePng(const std::string &path, const Image &img)
{
    const std::string tmp = path + ".tmp" + std::to_string(::getpid());
    const std::vector<unsigned char> rgb = img.toRgb8();
    if (!stbi_write_png(tmp.c_str(), img.m_Width, img.m_Height, 3, rgb.data(), img.m_Width * 3)) {
        std::remove(tmp.c_str());
        throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        std::remove(tmp.c_str());
        throw std::runtime_error("cannot write " + path + ": " + reason);
    }
}
