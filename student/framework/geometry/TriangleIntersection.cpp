#include "geometry/TriangleIntersection.h"

#include <cmath>

// Solves  o + t d = v0 + beta (v1 - v0) + gamma (v2 - v0)  by Cramer's rule
// (the Moller-Trumbore arrangement of the determinants).
bool intersectTriangle(const Ray &r, const vec3 &v0, const vec3 &v1, const vec3 &v2,
                       Real tmin, Real tmax, TriangleIntersection &out)
{
    const vec3 e1 = v1 - v0;
    const vec3 e2 = v2 - v0;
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
