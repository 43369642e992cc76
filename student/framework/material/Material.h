// How a surface turns light into the colour seen along a ray.
#pragma once

#include "core/HitRecord.h"
#include "core/Ray.h"

class RecursiveRayTracer;

class Material
{
public:
    virtual ~Material() = default;

    // The colour (linear RGB, nominally 0..1) seen along r at the hit rec.
    // depth is the recursion depth of r (0 for a ray from the camera); tracer lets a
    // material cast shadow rays and follow reflected rays.
    virtual vec3 shade(const Ray &r, const HitRecord &rec, const RecursiveRayTracer &tracer, int depth) const = 0;
};
