#include "material/DebugMaterials.h"

vec3 PseudoNormalColorMaterial::shade(const Ray &, const HitRecord &rec, const RecursiveRayTracer &, int) const
{
    return Real(0.5) * rec.m_Normal + vec3(0.5);
}

vec3 PseudoTexcoordColorMaterial::shade(const Ray &, const HitRecord &rec, const RecursiveRayTracer &, int) const
{
    const vec2 uv = glm::clamp(rec.m_Texcoord, vec2(0), vec2(1));
    return vec3(uv.x, uv.y, 0);
}
