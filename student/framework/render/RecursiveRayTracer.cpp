#include "render/RecursiveRayTracer.h"

#include <limits>

#include "material/DebugMaterials.h"

vec3 RecursiveRayTracer::traceRec(const Ray &r, int depth) const
{
    if (depth > m_Scene.m_MaxDepth)
        return vec3(0);
    const Real tmin = depth == 0 ? 0 : kEpsilon;
    if (!m_pObserver)
        return shadeNearest(r, tmin, depth);
    m_pObserver->rayStarted(r, tmin, depth);
    const vec3 colour = shadeNearest(r, tmin, depth);
    m_pObserver->rayFinished(colour);
    return colour;
}

vec3 RecursiveRayTracer::shadeNearest(const Ray &r, Real tmin, int depth) const
{
    // Nearest hit over all objects: each object is asked only for hits nearer than
    // the nearest one found so far.
    Real nearestT = std::numeric_limits<Real>::infinity();
    HitRecord record;
    bool hitAnything = false;
    for (const auto &object : m_Scene.m_Objects) {
        HitRecord candidate;
        const bool hit = object->hit(r, tmin, nearestT, candidate);
        if (m_pObserver)
            m_pObserver->objectHit(*object, tmin, nearestT, hit, candidate);
        if (hit) {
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
    if (m_pObserver)
        m_pObserver->shadowRayStarted(shadowRay, kEpsilon, tmax);
    for (const auto &object : m_Scene.m_Objects) {
        const bool blocked = object->shadowHit(shadowRay, kEpsilon, tmax);
        if (m_pObserver)
            m_pObserver->objectShadowHit(*object, blocked);
        if (blocked)
            return true;
    }
    return false;
}
