#include "material/Texture.h"

#include <climits>
#include <cmath>
#include <stb_image.h>

#include "core/InputError.h"
#include "mesh/ReadFile.h"

Texture Texture::load(const std::string &path)
{
    // The bytes are read by readWholeFile (any file name, on every platform), not by
    // stb_image's fopen, which would take a UTF-8 name as ANSI on Windows.
    const std::string bytes = readWholeFile(path, "texture image");
    if (bytes.size() > static_cast<std::size_t>(INT_MAX))
        throw InputError(SourcePos{path}, Text{"cannot read texture image: the file is too large",
                                               "テクスチャ画像を読めません: ファイルが大きすぎます"});
    int w = 0, h = 0, channels = 0;
    unsigned char *data = stbi_load_from_memory(reinterpret_cast<const stbi_uc *>(bytes.data()),
                                                static_cast<int>(bytes.size()), &w, &h, &channels, 3);
    if (!data)
        throw InputError(SourcePos{path},
                         Text{"cannot read texture image: {reason}", "テクスチャ画像を読めません: {reason}"},
                         {{"reason", stbi_failure_reason()}});
    std::vector<vec3> texels(static_cast<size_t>(w) * h);
    for (size_t i = 0; i < texels.size(); i++)
        texels[i] = vec3(data[3 * i], data[3 * i + 1], data[3 * i + 2]) / Real(255);
    stbi_image_free(data);
    return Texture(w, h, std::move(texels));
}

Texture::Texture(int width, int height, std::vector<vec3> texels)
    : m_Width(width), m_Height(height), m_Texels(std::move(texels))
{}

vec3 Texture::texel(int x, int y) const
{
    x %= m_Width;
    y %= m_Height;
    if (x < 0)
        x += m_Width;
    if (y < 0)
        y += m_Height;
    return m_Texels[static_cast<size_t>(y) * m_Width + x];
}

vec3 Texture::sample(const vec2 &uv) const
{
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y))
        return vec3(0);
    // Texel centres sit at half-integer positions; v = 1 is the top row.
    const Real fx = (uv.x - std::floor(uv.x)) * m_Width - Real(0.5);
    const Real fy = (1 - (uv.y - std::floor(uv.y))) * m_Height - Real(0.5);
    const int x0 = static_cast<int>(std::floor(fx));
    const int y0 = static_cast<int>(std::floor(fy));
    const Real tx = fx - x0;
    const Real ty = fy - y0;
    const vec3 top = glm::mix(texel(x0, y0), texel(x0 + 1, y0), tx);
    const vec3 bottom = glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), tx);
    return glm::mix(top, bottom, ty);
}
