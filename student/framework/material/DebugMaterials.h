// Materials that show geometry as colour, for checking intersection code.
#pragma once

#include "material/Material.h"

// Shows the unit normal n as the colour 0.5 * n + 0.5: +x reddish, +y greenish, +z bluish.
class PseudoNormalColorMaterial : public Material
{
public:
    vec3 shade(const Ray &r, const HitRecord &rec, const RecursiveRayTracer &tracer, int depth) const override;
};

// Shows the texture coordinate (u, v) as the colour (u, v, 0), each clamped to [0, 1].
class PseudoTexcoordColorMaterial : public Material
{
public:
    vec3 shade(const Ray &r, const HitRecord &rec, const RecursiveRayTracer &tracer, int depth) const override;
};
