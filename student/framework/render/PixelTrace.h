// The pixel trace (raytracer --pixel X,Y): follows the centre ray of one pixel through
// the renderer's own code (RecursiveRayTracer with a RayObserver), records every ray and
// every object's answer, and checks each triangle mesh's answer against the framework's
// exact one: every triangle tested with intersectTriangle (geometry/TriangleIntersection.h).
// Where they disagree it says so, as findings (docs/pixel-trace.md).
#pragma once

#include <string>
#include <vector>

#include "core/Language.h"
#include "geometry/Triangle.h"
#include "geometry/TriangleIntersection.h"
#include "render/Renderer.h"
#include "scene/Scene.h"

// What a finding is about; its name (findingName) is stable: tools and reports read it.
enum class FindingKind {
    MissedHit,               // hit() found nothing, a triangle is hit in (tmin, tmax)
    NotNearest,              // hit() answered a triangle's t, a nearer one is hit
    HitOutsideInterval,      // hit() answered a t outside (tmin, tmax)
    RecordNotOfNearest,      // the record is not the nearest hit's (no triangle at its t, or position != r.at(t))
    FalseBlocker,            // shadowHit() said blocked, no triangle in (tmin, tmax)
    SelfShadow,              // a false blocker where the ray starts on the mesh: shadow acne
    MissedBlocker,           // shadowHit() said not blocked, a triangle is in (tmin, tmax)
    NormalNotUnit,           // the record's normal is not of length 1
    NormalNotFinite,         // the record's normal has a NaN or an infinity
    TexcoordNotFinite,       // the record's texcoord has a NaN or an infinity
    NormalOpposesFace,       // the normal is on the other side of the face from all three vertex normals
    VertexNormalNotUnit,     // a vertex normal of the hit triangle is not of length 1
    VertexNormalZero,        // a vertex normal of the hit triangle is (0, 0, 0)
    TexcoordOutsideTriangle, // the texcoord is not inside the three vertex texcoords' triangle
};

// Every kind, in the order above.
extern const FindingKind kAllFindingKinds[14];

// "missed_hit", "not_nearest", ...: the kind as JSON and the docs name it.
const char *findingName(FindingKind kind);

// One triangle hit by a ray in the framework's exact answer.
struct TriangleHit
{
    std::size_t m_Triangle = 0; // index in the mesh's triangles
    TriangleIntersection m_Isect;
};

// One object's answer to one ray.
struct ObjectAnswer
{
    std::size_t m_Object = 0; // index in the scene's objects
    const char *m_Type = "";  // "triangle_mesh", "accelerated_mesh", "triangle", "sphere", "object"
    Real m_TMin = 0, m_TMax = 0;
    bool m_Hit = false; // hit() or shadowHit() answered true
    HitRecord m_Record; // hit() only, valid when m_Hit
    // A mesh: its triangles, every one hit with m_TMin < t < m_TMax (by index; the exact
    // answer), and for a shadow ray the ones it starts on (|t| < kEpsilon) and the ones past m_TMax.
    const std::vector<Triangle> *m_pTriangles = nullptr;
    std::vector<TriangleHit> m_Exact, m_StartsOn, m_Beyond;
};

enum class RayKind { Camera, Bounce, Shadow };

struct TracedRay
{
    RayKind m_Kind = RayKind::Camera;
    int m_Parent = -1; // the ray whose hit this one starts from; -1 for the camera ray
    int m_Depth = 0;   // recursion depth; a shadow ray has its parent's
    Ray m_Ray;
    Real m_TMin = 0, m_TMax = 0; // the interval asked for (a traceRec ray: tmax = infinity)
    std::vector<ObjectAnswer> m_Answers;
    vec3 m_Colour{0};       // not a shadow ray: the colour it sees
    bool m_Blocked = false; // a shadow ray: whether the light is blocked
};

struct Finding
{
    FindingKind m_Kind = FindingKind::MissedHit;
    const Text *m_pText = nullptr; // the message, naming the TODO to look at
    MessageValues m_Values;        // numbers, the same in every language
    int m_Ray = 0;
    int m_Depth = 0;
};

struct PixelTrace
{
    PixelCoord m_Pixel;
    std::vector<TracedRay> m_Rays; // in the order the tracer follows them; 0 is the camera ray
    std::vector<Finding> m_Findings;
    vec3 m_Colour{0}; // what the camera ray sees (the pixel with 1 sample)
};

// Traces the centre ray of pixel (x, y), which must be inside the scene's image.
PixelTrace tracePixel(const Scene &scene, int x, int y);

// The finding's message in lang.
std::string findingMessage(const Finding &finding, Lang lang);

// The trace for people, in lang; and as one JSON object (docs/pixel-trace.schema.json).
std::string pixelTraceText(const PixelTrace &trace, Lang lang);
std::string pixelTraceJson(const PixelTrace &trace, Lang lang);
