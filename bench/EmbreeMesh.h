// Embree 3, the reference: the same mesh in an Embree scene, one ray at a time on one
// thread. Without Embree installed (RAYLAB_HAVE_EMBREE undefined) available() is false
// and nothing else may be called.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "RaySets.h"

struct EmbreeHit
{
    unsigned m_Triangle = 0;
    float m_ParamT = 0;
    float m_U = 0, m_V = 0; // barycentric weights of vertices 1 and 2
};

// How Embree is set up: its default (the fastest instruction set it finds, the
// default build quality), or limited to an instruction set ("avx2", "sse4.2"), or in
// robust mode (no ray lost between neighbouring triangles, like the framework's BVH).
struct EmbreeMode
{
    std::string m_Isa;     // empty: Embree's own choice
    bool m_Robust = false; // RTC_SCENE_FLAG_ROBUST
};

// A ray set converted once to Embree's ray format, so that the timing measures the
// traversal alone.
struct EmbreeRaySet;

class EmbreeMesh
{
public:
    static bool available();
    // What Embree chooses in this mode on this processor, as its own verbose report
    // says: the instruction set of its kernels (the best it was built with and the
    // processor has) and the structure and builder ("avx512; BVH8<triangle4> using
    // avx::BVH8BuilderSAH"). Empty where the report cannot be caught.
    static std::string describe(const EmbreeMode &mode);

    // Builds Embree's BVH over mesh (vertices rounded to float; triangle i stays i).
    explicit EmbreeMesh(const MeshData &mesh, const EmbreeMode &mode = {});
    ~EmbreeMesh();
    EmbreeMesh(const EmbreeMesh &) = delete;
    EmbreeMesh &operator=(const EmbreeMesh &) = delete;

    bool nearestHit(const BenchRay &ray, EmbreeHit &hit) const;
    bool occluded(const BenchRay &ray) const;

    std::shared_ptr<const EmbreeRaySet> convert(const RaySet &set) const;
    // Traces every ray of a converted set (rtcOccluded1 for any-hit sets, else
    // rtcIntersect1); returns how many hit something.
    size_t trace(const EmbreeRaySet &rays) const;

    double buildMs() const { return m_BuildMs; }
    size_t memoryBytes() const { return m_Bytes; } // what Embree allocated for the BVH

private:
    struct Impl;
    std::unique_ptr<Impl> m_Impl;
    double m_BuildMs = 0;
    size_t m_Bytes = 0;
};
