// Embree 3, the reference: the same mesh in an Embree scene, one ray at a time on one
// thread. Without Embree installed (RAYLAB_HAVE_EMBREE undefined) available() is false
// and nothing else may be called.
#pragma once

#include <cstddef>
#include <memory>

#include "RaySets.h"

struct EmbreeHit
{
    unsigned m_Triangle = 0;
    float m_ParamT = 0;
    float m_U = 0, m_V = 0; // barycentric weights of vertices 1 and 2
};

class EmbreeMesh
{
public:
    static bool available();

    // Builds Embree's BVH over mesh (vertices rounded to float; triangle i stays i).
    explicit EmbreeMesh(const MeshData &mesh);
    ~EmbreeMesh();
    EmbreeMesh(const EmbreeMesh &) = delete;
    EmbreeMesh &operator=(const EmbreeMesh &) = delete;

    bool nearestHit(const BenchRay &ray, EmbreeHit &hit) const;
    bool occluded(const BenchRay &ray) const;

    double buildMs() const { return m_BuildMs; }
    size_t memoryBytes() const { return m_Bytes; } // what Embree allocated for the BVH

private:
    struct Impl;
    std::unique_ptr<Impl> m_Impl;
    double m_BuildMs = 0;
    size_t m_Bytes = 0;
};
