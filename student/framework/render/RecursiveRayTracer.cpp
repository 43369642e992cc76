#include "render/RecursiveRayTracer.h"

#include <limits>

#include "material/DebugMaterials.h"

vec3 RecursiveRayTracer::traceRec(const Ray &r, int depth) const
{
    if (depth > m_Scene.m_MaxDepth)
        return vec3(0);

    // Nearest hit over all objects: each object is asked only for hits nearer than
    // the nearest one found so far.
    const Real tmin = depth == 0 ? 0 : kEpsilon;
    Real nearestT = std::numeric_limits<Real>::infinity();
    HitRecord record;
    bool hitAnything = false;
    for (const auto &object : m_Scene.m_Objects) {
        HitRecord candidate;
        if (object->hit(r, tmin, nearestT, candidate)) {
            nearestT = candidate.m_ParamT;
            record = candidate;
            hitAnything = true;
        }
    }
    if (!hitAnything)
        return m_Scene.m_Background;

    static const PseudoNormalColorMaterial fallback;
    const Material *material = record.m_pMaterial ? record.m_pMaterial : &fallback;
    return material->shade(r, record, *this, depth);
}

bool RecursiveRayTracer::inShadow(const vec3 &p, const vec3 &lightPos) const
{
    // Direction p -> light unnormalised: the light sits at t = 1.
    const Ray shadowRay(p, lightPos - p);
    const Real tmax = 1 - kEpsilon;
    for (const auto &object : m_Scene.m_Objects) {
        if (object->shadowHit(shadowRay, kEpsilon, tmax))
            return true;
    }
    return false;
}
