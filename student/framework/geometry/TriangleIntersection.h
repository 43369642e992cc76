// The purely geometric ray-triangle test, kept apart from what a hit means for
// shading (normals, texture coordinates), which Triangle::hit adds on top.
#pragma once

#include <cmath>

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

// The test on the triangle's corner v0 and its edges e1 = v1 - v0, e2 = v2 - v0, for
// intersectTriangle below and for the accelerators (accel/), which must find exactly
// the hits it finds: they store the corners their own way and call this with the same
// subtractions, so both run the same operations and agree to the last bit.
//
// Solves  o + t d = v0 + beta e1 + gamma e2  by Cramer's rule (the Moller-Trumbore
// arrangement of the determinants).
inline bool intersectTriangleEdges(const Ray &r, const vec3 &v0, const vec3 &e1, const vec3 &e2, Real tmin, Real tmax,
                                   TriangleIntersection &out)
{
    const vec3 p = glm::cross(r.m_Direction, e2);
    const Real det = glm::dot(e1, p);
    // det == 0: the ray is parallel to the plane, or the triangle has no area.
    if (det == 0 || !std::isfinite(det))
        return false;
    const Real invDet = 1 / det;

    const vec3 s = r.m_Origin - v0;
    const Real beta = glm::dot(s, p) * invDet;
    if (beta < 0 || beta > 1)
        return false;

    const vec3 q = glm::cross(s, e1);
    const Real gamma = glm::dot(r.m_Direction, q) * invDet;
    if (gamma < 0 || beta + gamma > 1)
        return false;

    const Real t = glm::dot(e2, q) * invDet;
    if (!(t > tmin && t < tmax))
        return false;

    out.m_ParamT = t;
    out.m_Alpha = 1 - beta - gamma;
    out.m_Beta = beta;
    out.m_Gamma = gamma;
    return true;
}

// Does r hit the triangle (v0, v1, v2) at some tmin < t < tmax? Both faces count.
// Rays parallel to the triangle's plane and zero-area triangles never hit.
// On a hit, fills out and returns true; otherwise returns false and leaves out alone.
inline bool intersectTriangle(const Ray &r, const vec3 &v0, const vec3 &v1, const vec3 &v2, Real tmin, Real tmax,
                              TriangleIntersection &out)
{
    return intersectTriangleEdges(r, v0, v1 - v0, v2 - v0, tmin, tmax, out);
}
