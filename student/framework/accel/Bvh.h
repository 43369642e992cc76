// A bounding volume hierarchy over a triangle mesh: the same answers as testing
// every triangle (TriangleMesh's brute force), in about log(n) steps instead of n.
//
// Build: top-down, each node split where the surface area heuristic (SAH) says,
// with the candidate planes taken from a few bins per axis (BvhBuild.cpp).
// Traversal: the nearer child first, the farther one on a stack, and a node is
// skipped once the nearest hit so far lies in front of it (Bvh.cpp).
//
// Exactness: triangles are tested with the very arithmetic of intersectTriangle,
// node boxes are widened a little so that rounding never loses a triangle, and ties
// (a ray through a shared edge or vertex) go to the lowest triangle index, as they
// do in a front-to-back loop that only accepts strictly nearer hits. So hit() finds
// the same triangle at the same t as brute force.
//
// Thin triangles (zero or almost zero area, like the fans at the poles of a
// latitude-longitude sphere) are the exception to boxes: for them the test's
// rounding error can exceed the triangle itself, so that intersectTriangle reports
// hits anywhere along the ray, outside any box. To give the same answers those few
// are tested on every ray, outside the tree. Triangles with a zero edge can never be
// hit (their determinant is exactly 0) and are left out.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "accel/CacheAligned.h"
#include "geometry/Triangle.h"

// One node, 32 bytes: two nodes (siblings) share a 64-byte cache line.
struct BvhNode
{
    // The box: m_Bounds[0..2] its low corner (x, y, z), m_Bounds[3..5] its high corner.
    // Stored as floats rounded outwards, so the box still holds everything inside it.
    float m_Bounds[6];
    // Interior node (m_Count == 0): its children are nodes m_First and m_First + 1.
    // Leaf (m_Count > 0): triangles m_First .. m_First + m_Count - 1 in leaf order.
    std::uint32_t m_First;
    std::uint32_t m_Count;

    bool isLeaf() const { return m_Count > 0; }
};
static_assert(sizeof(BvhNode) == 32, "BvhNode is meant to be 32 bytes");

// Where a ray first hits the mesh: which triangle (an index into the triangles the
// mesh was built from) and at what ray parameter.
struct BvhHit
{
    std::size_t m_Triangle = 0;
    Real m_ParamT = 0;
};

class BvhMesh : public GeometricObject
{
public:
    // No path from the root to a leaf has more nodes than this (the build sees to it).
    static constexpr int kMaxDepth = 128;

    // Builds the hierarchy. The triangles are kept as they are for shading.
    explicit BvhMesh(std::vector<Triangle> triangles);

    // Nearest hit with tmin < t < tmax, filled in by that triangle's own Triangle::hit
    // (so normals and texture coordinates are interpolated as the Triangle does it).
    bool hit(const Ray &r, Real tmin, Real tmax, HitRecord &record) const override;

    // True as soon as any triangle blocks the ray with tmin < t < tmax.
    bool shadowHit(const Ray &r, Real tmin, Real tmax) const override;

    // The nearest triangle with tmin < t < tmax, without shading.
    bool nearestHit(const Ray &r, Real tmin, Real tmax, BvhHit &hit) const;

    const std::vector<Triangle> &triangles() const { return m_Triangles; }
    const BvhNode &node(std::size_t i) const { return m_Nodes[i]; }
    std::size_t numNodes() const { return m_Nodes.size(); }
    // Triangles in the leaves, and thin ones tested on every ray (see above).
    std::size_t numTreeTriangles() const { return m_FirstThin; }
    std::size_t numThinTriangles() const { return m_TestTriangles.size() - m_FirstThin; }

    // Memory of the acceleration structure itself (nodes, per-triangle test data and
    // the leaf-order-to-triangle map), not counting the Triangle objects.
    std::size_t memoryBytes() const;

private:
    // What the traversal needs of one triangle, in leaf order: exactly the values
    // intersectTriangle computes from the vertices (e1 = v1 - v0, e2 = v2 - v0).
    struct TestTriangle
    {
        vec3 m_V0, m_E1, m_E2;
    };

    friend class BvhBuilder;

    void testTriangles(std::uint32_t first, std::uint32_t end, const Ray &r, Real tmin, Real tmax,
                       Real &bestT, std::uint32_t &best) const;

    std::vector<Triangle> m_Triangles;
    // m_Nodes[0] is the root; m_Nodes[1] is unused so that siblings start at even
    // indices and share a cache line.
    CacheAlignedVector<BvhNode> m_Nodes;
    // Leaf order, then the thin triangles from m_FirstThin on (tested on every ray).
    CacheAlignedVector<TestTriangle> m_TestTriangles;
    std::uint32_t m_FirstThin = 0;
    CacheAlignedVector<std::uint32_t> m_TriangleIndex; // leaf order -> index in m_Triangles
};
