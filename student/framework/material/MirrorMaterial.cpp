#include "material/MirrorMaterial.h"

#include "render/RecursiveRayTracer.h"

vec3 MirrorMaterial::shade(const Ray &r, const HitRecord &rec, const RecursiveRayTracer &tracer, int depth) const
{
    const vec3 d = glm::normalize(r.m_Direction);
    const vec3 reflected = d - 2 * glm::dot(d, rec.m_Normal) * rec.m_Normal;
    return m_Reflectance * tracer.traceRec(Ray(rec.m_HitPos, reflected), depth + 1);
}
