// The purely geometric ray-triangle test, kept apart from what a hit means for
// shading (normals, texture coordinates), which Triangle::hit adds on top.
#pragma once

#include "core/Ray.h"

struct TriangleIntersection
{
    Real m_ParamT = 0; // ray parameter of the hit point
    // Barycentric coordinates of the hit point p = alpha*v0 + beta*v1 + gamma*v2,
    // alpha + beta + gamma = 1, each in [0, 1].
    Real m_Alpha = 0; // weight of v0
    Real m_Beta = 0;  // weight of v1
    Real m_Gamma = 0; // weight of v2
};

// Does r hit the triangle (v0, v1, v2) at some tmin < t < tmax? Both faces count.
// Rays parallel to the triangle's plane and zero-area triangles never hit.
// On a hit, fills out and returns true; otherwise returns false and leaves out alone.
bool intersectTriangle(const Ray &r, const vec3 &v0, const vec3 &v1, const vec3 &v2,
                       Real tmin, Real tmax, TriangleIntersection &out);
