// A half-line: m_Origin + t * m_Direction for t >= 0.
#pragma once

#include "core/Real.h"

class Ray
{
public:
    Ray() = default;
    Ray(const vec3 &origin, const vec3 &direction) : m_Origin(origin), m_Direction(direction) {}

    // The point at ray parameter t.
    vec3 at(Real t) const { return m_Origin + t * m_Direction; }

    vec3 m_Origin{0};
    vec3 m_Direction{0, 0, -1}; // need not be unit length
};
