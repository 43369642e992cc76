// What a hit function reports about the intersection it found.
#pragma once

#include "core/Real.h"

class Material;

struct HitRecord
{
    Real m_ParamT = 0;                     // ray parameter t of the hit: hit point = r.at(t)
    vec3 m_HitPos{0};                      // the hit point in world space
    vec3 m_Normal{0, 0, 1};                // unit shading normal at the hit point
    vec2 m_Texcoord{0};                    // texture coordinate (u, v) at the hit point
    const Material *m_pMaterial = nullptr; // material of the object that was hit
};
