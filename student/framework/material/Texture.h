// An RGB image looked up by texture coordinates.
#pragma once

#include <string>
#include <vector>

#include "core/Real.h"

class Texture
{
public:
    // Loads a PNG or JPEG file (path in UTF-8). Throws InputError when it cannot be read.
    static Texture load(const std::string &path);

    // A texture from linear RGB texels, row 0 at the top (v = 1).
    Texture(int width, int height, std::vector<vec3> texels);

    // Bilinear lookup; u to the right, v upwards; repeats outside [0, 1].
    vec3 sample(const vec2 &uv) const;

    int width() const { return m_Width; }
    int height() const { return m_Height; }

private:
    vec3 texel(int x, int y) const; // wraps x and y
    int m_Width;
    int m_Height;
    std::vector<vec3> m_Texels;
};
