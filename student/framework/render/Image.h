// A linear-RGB image in memory, and writing it as PNG.
#pragma once

#include <string>
#include <vector>

#include "core/CacheAligned.h"
#include "core/Real.h"

struct Image
{
    int m_Width = 0;
    int m_Height = 0;
    // Row-major, row 0 at the top. Large images sit in huge pages where the system
    // offers them: a 1000 x 1000 image is 24 MB, and touching it 4 KiB at a time can
    // take longer than rendering a simple scene into it.
    CacheAlignedVector<vec3> m_Pixels;

    Image() = default;
    Image(int width, int height) : m_Width(width), m_Height(height), m_Pixels(size_t(width) * height) {}

    vec3 &at(int x, int y) { return m_Pixels[size_t(y) * m_Width + x]; }
    const vec3 &at(int x, int y) const { return m_Pixels[size_t(y) * m_Width + x]; }

    // 8-bit RGB: each channel clamped to [0, 1], times 255, rounded. NaN becomes 0.
    std::vector<unsigned char> toRgb8() const;
};

// An 8-bit RGB image (rgb: width * height * 3 bytes, row 0 at the top) encoded as PNG
// in memory; empty when it cannot be encoded.
std::vector<unsigned char> encodePng(const unsigned char *rgb, int width, int height);

// Writes img as an 8-bit RGB PNG. The file appears complete or not at all: the data
// goes to a temporary file beside path, renamed over path on success.
// Throws std::runtime_error on failure.
void writePng(const std::string &path, const Image &img);
