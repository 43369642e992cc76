// A bounding volume hierarchy over a triangle mesh: the same answers as testing
// every triangle (TriangleMesh's brute force), in about log(n) steps instead of n.
//
// Build: top-down, each node split where the surface area heuristic (SAH) says,
// with the candidate planes taken from a few bins per axis (BvhBuild.cpp).
// The binary tree is then collapsed into one with eight children per node.
// Traversal: the child boxes tested four at a time, the nearest child entered first,
// the others on a stack, and a child skipped once the nearest hit so far lies in
// front of it (Bvh.cpp).
//
// Exactness: triangles are tested with intersectTriangle's own test (intersectTriangleEdges),
// node boxes are widened a little so that rounding never loses a triangle, and ties
// (a ray through a shared edge or vertex) go to the lowest triangle index, as they
// do in a front-to-back loop that only accepts strictly nearer hits. So hit() finds
// the same triangle at the same t as brute force.
//
// Thin triangles (TriangleBounds.h), whose hits the test may report outside any
// box, are tested on every ray, outside the tree; triangles that can never be hit
// are left out.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "accel/AcceleratedMesh.h"
#include "core/CacheAligned.h"

// One node of the tree: up to eight children, each a box and either another node
// or a leaf (a short run of triangles). 256 bytes, four cache lines. The boxes are
// stored axis by axis (all children's low x, then their low y, ...) so that the
// traversal tests them four at a time (Bvh.cpp).
struct alignas(64) BvhNode
{
    static constexpr int kWidth = 8;
    static constexpr std::uint8_t kNode = 0xFF; // m_Count of a child that is a node

    // Child c's box: m_Lo[axis][c] .. m_Hi[axis][c]. Floats rounded outwards, so the
    // box still holds everything inside it. An unused slot has an empty box
    // (low +infinity, high -infinity), which no ray enters.
    float m_Lo[3][kWidth];
    float m_Hi[3][kWidth];
    // Child c is a node (m_Count[c] == kNode) with index m_First[c], or a leaf of
    // triangles m_First[c] .. m_First[c] + m_Count[c] - 1 in leaf order (an unused
    // slot: m_Count[c] == 0).
    std::uint32_t m_First[kWidth];
    std::uint8_t m_Count[kWidth];
    // Fills the node to 256 bytes itself (MSVC warns when alignas has to pad).
    std::uint8_t m_Unused[256 - 2 * 3 * kWidth * sizeof(float) - kWidth * (sizeof(std::uint32_t) + 1)];

    bool isNode(int c) const { return m_Count[c] == kNode; }
};
static_assert(sizeof(BvhNode) % 64 == 0 && BvhNode::kWidth % 4 == 0, "BvhNode: whole cache lines, children in fours");

class BvhMesh final : public AcceleratedMesh
{
public:
    // No path from the root to a leaf has more nodes than this (the build sees to it).
    static constexpr int kMaxDepth = 128;
    // Leaves hold at most this many triangles.
    static constexpr unsigned kMaxLeafSize = 4;

    // Builds the hierarchy. The triangles are kept as they are for shading.
    explicit BvhMesh(std::vector<Triangle> triangles);

    bool nearestHit(const Ray &r, Real tmin, Real tmax, MeshHit &hit) const override;
    bool shadowHit(const Ray &r, Real tmin, Real tmax) const override;

    const BvhNode &node(std::size_t i) const { return m_Nodes[i]; }
    std::size_t numNodes() const { return m_Nodes.size(); }
    // Triangles in the leaves, and thin ones tested on every ray (see above).
    std::size_t numTreeTriangles() const { return m_FirstThin; }
    std::size_t numThinTriangles() const { return m_Corners.size() - m_FirstThin; }
    // Which of triangles() sits at position k of the leaf order.
    std::size_t leafTriangle(std::size_t k) const { return m_TriangleIndex[k]; }

    // Memory of the acceleration structure itself (nodes, per-triangle vertex numbers,
    // the vertices, the leaf-order-to-triangle map), not counting the Triangle objects.
    std::size_t memoryBytes() const;

private:
    // What the traversal needs of one triangle, in leaf order: its corners v0, v1, v2
    // as indices into m_Vertices. Each distinct vertex is stored once, in the order
    // the leaves first use it: a third of the memory of three corners per triangle,
    // so more of the tree stays in the processor's caches.
    struct TriangleCorners
    {
        std::uint32_t m_V[3];
    };

    friend class BvhBuilder;

    // Triangle k of the leaf order against r: its t in (tmin, tmax), or NaN.
    Real hitT(std::uint32_t k, const Ray &r, Real tmin, Real tmax) const;
    // Triangles first .. end-1 of the leaf order: the nearest hit before bestT (kept in
    // bestT, best), and whether any of them blocks the ray.
    void nearestIn(std::uint32_t first, std::uint32_t end, const Ray &r, Real tmin, Real tmax, Real &bestT,
                   std::uint32_t &best) const;
    bool blockedIn(std::uint32_t first, std::uint32_t end, const Ray &r, Real tmin, Real tmax) const;
    // The walk through the tree shared by nearestHit (kAnyHit false: keeps the nearest
    // hit with tmin < t < tmax in bestT, best) and shadowHit (kAnyHit true: returns
    // true at the first blocker).
    template <bool kAnyHit>
    bool traverse(const Ray &r, Real tmin, Real tmax, Real &bestT, std::uint32_t &best) const;

    // m_Nodes[0] is the root (empty when no triangle is in the tree).
    CacheAlignedVector<BvhNode> m_Nodes;
    // Leaf order, then the thin triangles from m_FirstThin on (tested on every ray).
    CacheAlignedVector<TriangleCorners> m_Corners;
    std::uint32_t m_FirstThin = 0;
    CacheAlignedVector<vec3> m_Vertices;
    CacheAlignedVector<std::uint32_t> m_TriangleIndex; // leaf order -> index in m_Triangles
};
