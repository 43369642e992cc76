// Anything a ray can hit.
#pragma once

#include "core/HitRecord.h"
#include "core/Ray.h"

class GeometricObject
{
public:
    virtual ~GeometricObject() = default;

    // Nearest hit with tmin < t < tmax. On a hit, fills record and returns true;
    // on a miss returns false and may leave record unchanged.
    virtual bool hit(const Ray &r, Real tmin, Real tmax, HitRecord &record) const = 0;

    // True if anything blocks the ray with tmin < t < tmax (any hit, not the nearest).
    virtual bool shadowHit(const Ray &r, Real tmin, Real tmax) const = 0;
};
