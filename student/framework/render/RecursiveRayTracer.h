// Follows rays through a scene and returns the colour each one sees.
#pragma once

#include "scene/Scene.h"

class RecursiveRayTracer
{
public:
    explicit RecursiveRayTracer(const Scene &scene) : m_Scene(scene) {}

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
    const Scene &m_Scene;
};
