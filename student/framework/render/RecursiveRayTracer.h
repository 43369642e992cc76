// Follows rays through a scene and returns the colour each one sees.
#pragma once

#include "render/RayObserver.h"
#include "scene/Scene.h"

class RecursiveRayTracer
{
public:
    // observer, where given, is told every ray and every object's answer (the pixel trace).
    explicit RecursiveRayTracer(const Scene &scene, RayObserver *observer = nullptr)
        : m_Scene(scene), m_pObserver(observer)
    {}

    // The colour seen along r, which is at recursion depth depth (0 for camera rays).
    // Finds the nearest hit over all objects and lets its material shade it.
    vec3 traceRec(const Ray &r, int depth) const;

    // Is the segment from p to lightPos blocked by any object? (shadowHit)
    bool inShadow(const vec3 &p, const vec3 &lightPos) const;

    const Scene &scene() const { return m_Scene; }

    // Secondary rays start this far along their direction, so that a surface does
    // not shadow or reflect itself because of rounding.
    static constexpr Real kEpsilon = 1e-6;

private:
    // The colour seen along r, whose nearest hits start past tmin.
    vec3 shadeNearest(const Ray &r, Real tmin, int depth) const;

    const Scene &m_Scene;
    RayObserver *m_pObserver;
};
