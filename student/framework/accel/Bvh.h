// A bounding volume hierarchy over a triangle mesh: the same answers as testing
// every triangle (TriangleMesh's brute force), in about log(n) steps instead of n.
//
// Build: top-down, each node split where the surface area heuristic (SAH) says,
// with the candidate planes taken from a few bins per axis, and leaves of up to four
// triangles (BvhBuild.cpp). The binary tree is then collapsed into one with eight
// children per node.
// Traversal (BvhTraverse.h): a node's eight boxes tested in single precision in one
// pass with AVX2 (two with SSE2), made conservative; a leaf's four triangles in one
// pass. For the nearest hit the nearest child entered first, the others on a stack,
// nearest on top, a child skipped once the nearest hit so far lies in front of it;
// for shadow rays the children in the order the build left them, no sorting.
// The tests run as plain C++ on any processor (BvhKernel::Scalar), with SSE2 on every
// x86-64 processor, and with AVX2 where the processor has it (chosen when the program
// runs, so one program runs everywhere).
//
// Exactness: each triangle (and each SIMD lane) runs intersectTriangle's own test
// (intersectTriangleEdges), operation for operation on the same precomputed edges,
// node boxes are widened a little so that rounding never loses a triangle, the
// box test never rejects a box the exact double-precision test would enter, and ties
// (a ray through a shared edge or vertex) go to the lowest triangle index, as they
// do in a front-to-back loop that only accepts strictly nearer hits. So hit() finds
// the same triangle at the same t as brute force, whichever kernel runs.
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
// traversal tests all eight at once (BvhTraverse.h).
struct alignas(64) BvhNode
{
    static constexpr int kWidth = 8;
    // m_Child[c]: a node's index (below kLeaf), a leaf (kLeaf + its first position
    // in the leaf order, a multiple of 4, + its count - 1), or kEmpty.
    static constexpr std::uint32_t kLeaf = 0x80000000u;
    static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;

    // Child c's box: m_Lo[axis][c] .. m_Hi[axis][c]. Floats rounded outwards, so the
    // box still holds everything inside it. An unused slot has an empty box
    // (low +infinity, high -infinity), which no ray enters.
    float m_Lo[3][kWidth];
    float m_Hi[3][kWidth];
    // What child c is, in one word (see kLeaf), read by the traversal as it is.
    std::uint32_t m_Child[kWidth];
    // Fills the node to 256 bytes itself (MSVC warns when alignas has to pad).
    std::uint8_t m_Unused[256 - 2 * 3 * kWidth * sizeof(float) - kWidth * sizeof(std::uint32_t)];

    bool isEmpty(int c) const { return m_Child[c] == kEmpty; }
    bool isNode(int c) const { return m_Child[c] < kLeaf; }
    // A node's index, or a leaf's triangles: positions first(c) .. first(c) +
    // count(c) - 1 of the leaf order, all in leaf block first(c) / 4.
    std::uint32_t first(int c) const { return isNode(c) ? m_Child[c] : leafFirst(m_Child[c]); }
    unsigned count(int c) const { return leafCount(m_Child[c]); }

    static std::uint32_t leafFirst(std::uint32_t child) { return child & ~(kLeaf | 3u); }
    static unsigned leafCount(std::uint32_t child) { return (child & 3u) + 1; }
};
static_assert(sizeof(BvhNode) % 64 == 0 && BvhNode::kWidth % 4 == 0, "BvhNode: whole cache lines, children in fours");

// Up to four triangles of a leaf, ready for the test: each one's corner v0 and edges
// e1 = v1 - v0, e2 = v2 - v0 (the subtractions intersectTriangle makes), stored axis by
// axis (all four v0.x, then all four v0.y, ...) so that one SIMD pass tests all four,
// and which triangle each is, in the same lines of memory (a scattered ray that hits
// waits for no other). An unused lane holds NaN, which no ray hits.
struct alignas(32) BvhLeafBlock
{
    static constexpr int kLanes = 4;

    Real m_V0[3][kLanes];
    Real m_E1[3][kLanes];
    Real m_E2[3][kLanes];
    std::uint32_t m_Triangle[kLanes]; // index in triangles(), or BvhMesh::kNoTriangle
};

// The ways of running the tests: plain C++ (any processor), SSE2 (every x86-64
// processor: two doubles per instruction), AVX2 (four).
enum class BvhKernel {
    Scalar,
    Sse2,
    Avx2,
};

class BvhMesh final : public AcceleratedMesh
{
public:
    // No path from the root to a leaf has more nodes than this (the build sees to it).
    static constexpr int kMaxDepth = 128;
    // Leaves hold at most this many triangles: one block.
    static constexpr unsigned kMaxLeafSize = BvhLeafBlock::kLanes;
    // Marks an unused lane of a block in the leaf-order-to-triangle map.
    static constexpr std::uint32_t kNoTriangle = 0xFFFFFFFFu;

    // Builds the hierarchy. The triangles are kept as they are for shading. The
    // tests run on the fastest kernel this processor has.
    explicit BvhMesh(std::vector<Triangle> triangles);

    bool nearestHit(const Ray &r, Real tmin, Real tmax, MeshHit &hit) const override;
    bool shadowHit(const Ray &r, Real tmin, Real tmax) const override;

    // The kernels this processor can run, Scalar first, the fastest last.
    static std::vector<BvhKernel> availableKernels();
    static const char *kernelName(BvhKernel kernel);
    // Runs the tests on the given kernel from now on (one of availableKernels()):
    // the answers stay the same, only the speed changes.
    void useKernel(BvhKernel kernel);
    BvhKernel kernel() const { return m_Kernel; }

    const BvhNode &node(std::size_t i) const { return m_Nodes[i]; }
    std::size_t numNodes() const { return m_Nodes.size(); }
    const BvhLeafBlock &block(std::size_t b) const { return m_Blocks[b]; }
    // Triangles in the leaves, and thin ones tested on every ray (see above).
    std::size_t numTreeTriangles() const { return m_NumTreeTriangles; }
    std::size_t numThinTriangles() const { return m_NumThinTriangles; }
    // The thin triangles' blocks: m_FirstThinBlock .. the last block.
    std::size_t firstThinBlock() const { return m_FirstThinBlock; }
    std::size_t numBlocks() const { return m_Blocks.size(); }
    // Which of triangles() sits at position k of the leaf order (lane k % 4 of block
    // k / 4); kNoTriangle for an unused lane.
    std::uint32_t leafTriangle(std::size_t k) const
    {
        return m_Blocks[k / BvhLeafBlock::kLanes].m_Triangle[k % BvhLeafBlock::kLanes];
    }

    // Whether every box of the tree lies within -range .. range on every axis (the
    // fast box test asks, BvhTraverse.h).
    bool boxesWithin(Real range) const { return m_BoxReach <= range; }

    // Memory of the acceleration structure itself (nodes, leaf blocks), not counting
    // the Triangle objects.
    std::size_t memoryBytes() const;

private:
    friend class BvhBuilder;

    // m_Nodes[0] is the root (empty when no triangle is in the tree).
    CacheAlignedVector<BvhNode> m_Nodes;
    // The leaves' blocks, then the thin triangles' from m_FirstThinBlock on.
    CacheAlignedVector<BvhLeafBlock> m_Blocks;
    std::uint32_t m_FirstThinBlock = 0;
    std::size_t m_NumTreeTriangles = 0, m_NumThinTriangles = 0;
    Real m_BoxReach = 0; // the largest |coordinate| of the root's boxes
    BvhKernel m_Kernel = BvhKernel::Scalar;
};
