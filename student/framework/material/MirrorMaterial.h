// A perfect mirror: the colour seen along the reflected ray, times a reflectance.
#pragma once

#include "material/Material.h"

class MirrorMaterial : public Material
{
public:
    explicit MirrorMaterial(const vec3 &reflectance) : m_Reflectance(reflectance) {}

    // reflectance * traceRec(reflected ray, depth + 1)
    vec3 shade(const Ray &r, const HitRecord &rec, const RecursiveRayTracer &tracer, int depth) const override;

    vec3 m_Reflectance;
};
