#include "geometry/Sphere.h"

#include <cmath>
#include <initializer_list>

bool Sphere::nearestRoot(const Ray &r, Real tmin, Real tmax, Real &t) const
{
    // |oc + t d|^2 = R^2  ->  a t^2 + 2 h t + c = 0
    const vec3 oc = r.m_Origin - m_Center;
    const Real a = glm::dot(r.m_Direction, r.m_Direction);
    const Real h = glm::dot(oc, r.m_Direction);
    const Real c = glm::dot(oc, oc) - m_Radius * m_Radius;
    const Real disc = h * h - a * c;
    if (disc < 0 || a == 0)
        return false;
    const Real sq = std::sqrt(disc);
    for (Real root : {(-h - sq) / a, (-h + sq) / a}) {
        if (root > tmin && root < tmax) {
            t = root;
            return true;
        }
    }
    return false;
}

bool Sphere::hit(const Ray &r, Real tmin, Real tmax, HitRecord &record) const
{
    Real t;
    if (!nearestRoot(r, tmin, tmax, t))
        return false;
    record.m_ParamT = t;
    record.m_HitPos = r.at(t);
    record.m_Normal = (record.m_HitPos - m_Center) / m_Radius;
    // Longitude/latitude texture coordinates, u around the y axis, v from bottom to top.
    const vec3 n = record.m_Normal;
    const Real pi = 3.14159265358979323846;
    record.m_Texcoord =
        vec2(0.5 + std::atan2(n.x, n.z) / (2 * pi), 0.5 + std::asin(glm::clamp(n.y, Real(-1), Real(1))) / pi);
    record.m_pMaterial = m_pMaterial;
    return true;
}

bool Sphere::shadowHit(const Ray &r, Real tmin, Real tmax) const
{
    Real t;
    return nearestRoot(r, tmin, tmax, t);
}
