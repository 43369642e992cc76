// What the tracer can tell someone watching it: every ray it follows and every object's
// answer, in the order they happen. The pixel trace (render/PixelTrace) records them;
// a normal render has no observer and the tracer asks nothing more.
#pragma once

#include "core/HitRecord.h"
#include "core/Ray.h"

class GeometricObject;

class RayObserver
{
public:
    virtual ~RayObserver() = default;

    // A ray that looks for the nearest hit (traceRec), at recursion depth depth.
    virtual void rayStarted(const Ray &r, Real tmin, int depth) = 0;
    // One object's answer to hit(r, tmin, tmax, record); record is valid when hit is true.
    virtual void objectHit(const GeometricObject &object, Real tmin, Real tmax, bool hit, const HitRecord &record) = 0;
    // The colour the last started ray that has not finished yet sees.
    virtual void rayFinished(const vec3 &colour) = 0;

    // A shadow ray towards a light (inShadow), and each object's shadowHit answer.
    virtual void shadowRayStarted(const Ray &r, Real tmin, Real tmax) = 0;
    virtual void objectShadowHit(const GeometricObject &object, bool blocked) = 0;
};
