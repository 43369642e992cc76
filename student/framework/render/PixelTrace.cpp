#include "render/PixelTrace.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "accel/AcceleratedMesh.h"
#include "geometry/Sphere.h"
#include "geometry/TriangleMesh.h"
#include "render/PixelTraceFindings.h"
#include "render/RecursiveRayTracer.h"

namespace {

constexpr Real kInfinity = std::numeric_limits<Real>::infinity();

const std::vector<Triangle> *meshTriangles(const GeometricObject &object)
{
    if (const auto *mesh = dynamic_cast<const TriangleMesh *>(&object))
        return &mesh->m_Triangles;
    if (const auto *mesh = dynamic_cast<const AcceleratedMesh *>(&object))
        return &mesh->triangles();
    return nullptr;
}

const char *objectType(const GeometricObject &object)
{
    if (dynamic_cast<const TriangleMesh *>(&object))
        return "triangle_mesh";
    if (dynamic_cast<const AcceleratedMesh *>(&object))
        return "accelerated_mesh";
    if (dynamic_cast<const Triangle *>(&object))
        return "triangle";
    if (dynamic_cast<const Sphere *>(&object))
        return "sphere";
    return "object";
}

// The framework's exact answer: every triangle hit with tmin < t < tmax, by index.
std::vector<TriangleHit> exactHits(const std::vector<Triangle> &triangles, const Ray &r, Real tmin, Real tmax)
{
    std::vector<TriangleHit> hits;
    for (std::size_t i = 0; i < triangles.size(); i++) {
        const Triangle &tri = triangles[i];
        TriangleHit h;
        h.m_Triangle = i;
        if (intersectTriangle(r, tri.m_Vertices[0], tri.m_Vertices[1], tri.m_Vertices[2], tmin, tmax, h.m_Isect))
            hits.push_back(h);
    }
    return hits;
}

// Records what the tracer tells it into rays.
class Recorder : public RayObserver
{
public:
    Recorder(const Scene &scene, std::vector<TracedRay> &rays) : m_Scene(scene), m_Rays(rays) {}

    void rayStarted(const Ray &r, Real tmin, int depth) override
    {
        TracedRay ray;
        ray.m_Kind = depth == 0 ? RayKind::Camera : RayKind::Bounce;
        ray.m_Parent = m_Open.empty() ? -1 : m_Open.back();
        ray.m_Depth = depth;
        ray.m_Ray = r;
        ray.m_TMin = tmin;
        ray.m_TMax = kInfinity;
        m_Open.push_back(static_cast<int>(m_Rays.size()));
        m_Rays.push_back(ray);
    }

    void objectHit(const GeometricObject &object, Real tmin, Real tmax, bool hit, const HitRecord &record) override
    {
        ObjectAnswer a = answer(object, tmin, tmax, hit);
        a.m_Record = record;
        if (a.m_pTriangles)
            a.m_Exact = exactHits(*a.m_pTriangles, m_Rays.back().m_Ray, tmin, tmax);
        m_Rays.back().m_Answers.push_back(a);
    }

    void rayFinished(const vec3 &colour) override
    {
        m_Rays[m_Open.back()].m_Colour = colour;
        m_Open.pop_back();
    }

    void shadowRayStarted(const Ray &r, Real tmin, Real tmax) override
    {
        TracedRay ray;
        ray.m_Kind = RayKind::Shadow;
        ray.m_Parent = m_Open.back();
        ray.m_Depth = m_Rays[m_Open.back()].m_Depth;
        ray.m_Ray = r;
        ray.m_TMin = tmin;
        ray.m_TMax = tmax;
        m_Rays.push_back(ray);
    }

    void objectShadowHit(const GeometricObject &object, bool blocked) override
    {
        TracedRay &ray = m_Rays.back();
        ObjectAnswer a = answer(object, ray.m_TMin, ray.m_TMax, blocked);
        if (a.m_pTriangles) {
            const Real onSurface = RecursiveRayTracer::kEpsilon;
            a.m_Exact = exactHits(*a.m_pTriangles, ray.m_Ray, ray.m_TMin, ray.m_TMax);
            a.m_StartsOn = exactHits(*a.m_pTriangles, ray.m_Ray, -onSurface, onSurface);
            a.m_Beyond = exactHits(*a.m_pTriangles, ray.m_Ray, ray.m_TMax, kInfinity);
        }
        ray.m_Blocked = ray.m_Blocked || blocked;
        ray.m_Answers.push_back(a);
    }

private:
    ObjectAnswer answer(const GeometricObject &object, Real tmin, Real tmax, bool hit) const
    {
        ObjectAnswer a;
        for (std::size_t i = 0; i < m_Scene.m_Objects.size(); i++)
            if (m_Scene.m_Objects[i].get() == &object)
                a.m_Object = i;
        a.m_Type = objectType(object);
        a.m_TMin = tmin;
        a.m_TMax = tmax;
        a.m_Hit = hit;
        a.m_pTriangles = meshTriangles(object);
        return a;
    }

    const Scene &m_Scene;
    std::vector<TracedRay> &m_Rays;
    std::vector<int> m_Open; // the traceRec rays started and not finished, innermost last
};

} // namespace

PixelTrace tracePixel(const Scene &scene, int x, int y)
{
    PixelTrace trace;
    trace.m_Pixel = {x, y};
    Recorder recorder(scene, trace.m_Rays);
    const RecursiveRayTracer tracer(scene, &recorder);
    trace.m_Colour = tracer.traceRec(pixelCentreRay(scene, x, y), 0);
    for (std::size_t i = 0; i < trace.m_Rays.size(); i++)
        addFindings(trace.m_Rays[i], static_cast<int>(i), trace.m_Findings);
    return trace;
}
