#include "results/EmbeddedPng.h"

#include <algorithm>

#include "render/Image.h"

std::string base64(const std::vector<unsigned char> &bytes)
{
    static const char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string text;
    text.reserve((bytes.size() + 2) / 3 * 4);
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const size_t n = std::min<size_t>(3, bytes.size() - i);
        unsigned bits = unsigned(bytes[i]) << 16;
        if (n > 1)
            bits |= unsigned(bytes[i + 1]) << 8;
        if (n > 2)
            bits |= bytes[i + 2];
        for (size_t k = 0; k < 4; k++)
            text += k <= n ? kDigits[(bits >> (18 - 6 * k)) & 0x3F] : '=';
    }
    return text;
}

RgbImage shrunk(const RgbImage &image, int factor)
{
    if (factor <= 1)
        return image;
    RgbImage out;
    out.m_Width = (image.m_Width + factor - 1) / factor;
    out.m_Height = (image.m_Height + factor - 1) / factor;
    out.m_Rgb.resize(size_t(out.m_Width) * out.m_Height * 3);
    for (int y = 0; y < out.m_Height; y++)
        for (int x = 0; x < out.m_Width; x++) {
            unsigned sum[3] = {0, 0, 0};
            unsigned count = 0;
            for (int sy = y * factor; sy < std::min(image.m_Height, (y + 1) * factor); sy++)
                for (int sx = x * factor; sx < std::min(image.m_Width, (x + 1) * factor); sx++, count++)
                    for (int c = 0; c < 3; c++)
                        sum[c] += image.m_Rgb[(size_t(sy) * image.m_Width + sx) * 3 + c];
            for (int c = 0; c < 3; c++)
                out.m_Rgb[(size_t(y) * out.m_Width + x) * 3 + c] =
                    static_cast<unsigned char>((sum[c] + count / 2) / count);
        }
    return out;
}

std::string pngDataUrl(const RgbImage &image, int factor)
{
    const RgbImage small = shrunk(image, factor);
    const std::vector<unsigned char> png = encodePng(small.m_Rgb.data(), small.m_Width, small.m_Height);
    return png.empty() ? "" : "data:image/png;base64," + base64(png);
}
