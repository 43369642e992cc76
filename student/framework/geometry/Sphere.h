// A sphere with a centre and a radius.
#pragma once

#include "geometry/GeometricObject.h"

class Sphere : public GeometricObject
{
public:
    Sphere(const vec3 &center, Real radius, const Material *material)
        : m_Center(center), m_Radius(radius), m_pMaterial(material)
    {}

    bool hit(const Ray &r, Real tmin, Real tmax, HitRecord &record) const override;
    bool shadowHit(const Ray &r, Real tmin, Real tmax) const override;

    vec3 m_Center;
    Real m_Radius;
    const Material *m_pMaterial;

private:
    // The smallest root t of |o + t d - c| = radius with tmin < t < tmax, if any.
    bool nearestRoot(const Ray &r, Real tmin, Real tmax, Real &t) const;
};
