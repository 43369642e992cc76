// The walk through the BVH and the four-triangle leaf test, written once for every
// kernel (Bvh.h): each kernel's source file includes this header and fills in the
// two steps that differ, as a struct K with
//     struct K::Ray                 the ray as its tests want it, made from a Ray;
//     int K::enter(node, ray, tmin, tmax, entry)
//                                   the children whose boxes the ray enters within
//                                   [tmin, tmax] (a bit mask) and where (entry[c]);
//     int K::hits(block, count, ray, tmin, tmax, t)
//                                   the triangles of the block's first count lanes
//                                   hit at tmin < t < tmax (a bit mask) and their t.
// Everything here has internal linkage, so that each file compiles its own copy for
// the instructions its kernel may use (BvhAvx2.cpp: AVX2).
//
// Include the headers this one includes before it.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "accel/Bits.h"
#include "accel/Bvh.h"

namespace {

// Each node visited pushes at most all but one of its children, and each level of
// the tree is visited once on the way down.
constexpr int kStackSize = (BvhNode::kWidth - 1) * BvhMesh::kMaxDepth + 1;

struct StackEntry
{
    std::uint32_t m_Node;
    Real m_Entry; // where the ray enters its box
};

// The triangles of the leaf at position first of the leaf order (count of them):
// the nearest hit so far is bestT, on triangle best (an index into triangles()). A
// tie goes to the lower triangle index, as in brute force.
template <class K>
void nearestInLeaf(const BvhMesh &mesh, std::uint32_t first, unsigned count, const typename K::Ray &ray, Real tmin,
                   Real tmax, Real &bestT, std::uint32_t &best)
{
    Real t[BvhLeafBlock::kLanes];
    for (int mask = K::hits(mesh.block(first / BvhLeafBlock::kLanes), count, ray, tmin, tmax, t); mask != 0;
         mask &= mask - 1) {
        const int lane = lowestSetBit(static_cast<unsigned>(mask));
        const std::uint32_t triangle = mesh.leafTriangle(first + lane);
        if (t[lane] < bestT || (t[lane] == bestT && triangle < best)) {
            bestT = t[lane];
            best = triangle;
        }
    }
}

template <class K>
bool blockedInLeaf(const BvhMesh &mesh, std::uint32_t first, unsigned count, const typename K::Ray &ray, Real tmin,
                   Real tmax)
{
    Real t[BvhLeafBlock::kLanes];
    return K::hits(mesh.block(first / BvhLeafBlock::kLanes), count, ray, tmin, tmax, t) != 0;
}

// The children of node n the ray enters before bestT, nearest first, in order[];
// returns how many.
template <class K>
int nearestFirst(const BvhNode &n, const typename K::Ray &ray, Real tmin, Real bestT, Real entry[BvhNode::kWidth],
                 int order[BvhNode::kWidth])
{
    int count = 0;
    for (int mask = K::enter(n, ray, tmin, bestT, entry); mask != 0; mask &= mask - 1) {
        const int c = lowestSetBit(static_cast<unsigned>(mask));
        int k = count++;
        for (; k > 0 && entry[order[k - 1]] > entry[c]; k--)
            order[k] = order[k - 1];
        order[k] = c;
    }
    return count;
}

// The nearest hit with tmin < t < tmax in the tree: kept in bestT, best.
template <class K>
void nearestInTree(const BvhMesh &mesh, const typename K::Ray &ray, Real tmin, Real tmax, Real &bestT,
                   std::uint32_t &best)
{
    StackEntry stack[kStackSize];
    int top = 0;
    std::uint32_t node = 0;
    for (;;) {
        const BvhNode &n = mesh.node(node);
        Real entry[BvhNode::kWidth];
        int order[BvhNode::kWidth];
        const int count = nearestFirst<K>(n, ray, tmin, bestT, entry, order);
        // Leaves at once, nearest first; nodes onto the stack, farthest first, so
        // that the nearest comes off next.
        for (int i = 0; i < count; i++) {
            const int c = order[i];
            if (!n.isNode(c) && entry[c] <= bestT)
                nearestInLeaf<K>(mesh, n.m_First[c], n.m_Count[c], ray, tmin, tmax, bestT, best);
        }
        for (int i = count - 1; i >= 0; i--)
            if (n.isNode(order[i]))
                stack[top++] = {n.m_First[order[i]], entry[order[i]]};
        // Next: the nearest postponed node not beyond the best hit ("<=" keeps ties,
        // which go to the lowest triangle index).
        while (top > 0 && stack[top - 1].m_Entry > bestT)
            top--;
        if (top == 0)
            return;
        node = stack[--top].m_Node;
    }
}

// Does any triangle of the tree block the ray? The children in the order the build
// left them (the larger boxes first): no distances, no sorting.
template <class K>
bool blockedInTree(const BvhMesh &mesh, const typename K::Ray &ray, Real tmin, Real tmax)
{
    std::uint32_t stack[kStackSize];
    int top = 0;
    std::uint32_t node = 0;
    for (;;) {
        const BvhNode &n = mesh.node(node);
        Real entry[BvhNode::kWidth];
        const int mask = K::enter(n, ray, tmin, tmax, entry);
        int nodes[BvhNode::kWidth];
        int numNodes = 0;
        for (int m = mask; m != 0; m &= m - 1) {
            const int c = lowestSetBit(static_cast<unsigned>(m));
            if (n.isNode(c))
                nodes[numNodes++] = c;
            else if (blockedInLeaf<K>(mesh, n.m_First[c], n.m_Count[c], ray, tmin, tmax))
                return true;
        }
        // The first child comes off the stack first.
        while (numNodes > 0)
            stack[top++] = n.m_First[nodes[--numNodes]];
        if (top == 0)
            return false;
        node = stack[--top];
    }
}

// The thin triangles' blocks, tested on every ray.
template <class K>
void nearestInThin(const BvhMesh &mesh, const typename K::Ray &ray, Real tmin, Real tmax, Real &bestT,
                   std::uint32_t &best)
{
    const auto end = static_cast<std::uint32_t>(mesh.numBlocks() * BvhLeafBlock::kLanes);
    for (auto k = static_cast<std::uint32_t>(mesh.firstThinBlock() * BvhLeafBlock::kLanes); k < end;
         k += BvhLeafBlock::kLanes)
        nearestInLeaf<K>(mesh, k, BvhLeafBlock::kLanes, ray, tmin, tmax, bestT, best);
}

template <class K>
bool blockedInThin(const BvhMesh &mesh, const typename K::Ray &ray, Real tmin, Real tmax)
{
    const auto end = static_cast<std::uint32_t>(mesh.numBlocks() * BvhLeafBlock::kLanes);
    for (auto k = static_cast<std::uint32_t>(mesh.firstThinBlock() * BvhLeafBlock::kLanes); k < end;
         k += BvhLeafBlock::kLanes)
        if (blockedInLeaf<K>(mesh, k, BvhLeafBlock::kLanes, ray, tmin, tmax))
            return true;
    return false;
}

// BvhMesh::nearestHit and shadowHit on kernel K.
template <class K>
bool nearestHitWith(const BvhMesh &mesh, const Ray &r, Real tmin, Real tmax, MeshHit &hit)
{
    const typename K::Ray ray(r);
    Real bestT = tmax;
    std::uint32_t best = BvhMesh::kNoTriangle;
    nearestInThin<K>(mesh, ray, tmin, tmax, bestT, best);
    if (mesh.numNodes() > 0)
        nearestInTree<K>(mesh, ray, tmin, tmax, bestT, best);
    if (best == BvhMesh::kNoTriangle)
        return false;
    hit.m_Triangle = best;
    hit.m_ParamT = bestT;
    return true;
}

template <class K>
bool shadowHitWith(const BvhMesh &mesh, const Ray &r, Real tmin, Real tmax)
{
    const typename K::Ray ray(r);
    return blockedInThin<K>(mesh, ray, tmin, tmax) || (mesh.numNodes() > 0 && blockedInTree<K>(mesh, ray, tmin, tmax));
}

// ---- the leaf test on P::kLanes lanes at a time ----------------------------------------------

// The ray, each component in every lane of a P::V.
template <class P>
struct PackRay
{
    typename P::V m_O[3], m_D[3];

    explicit PackRay(const Ray &r)
    {
        for (int a = 0; a < 3; a++) {
            m_O[a] = P::set1(r.m_Origin[a]);
            m_D[a] = P::set1(r.m_Direction[a]);
        }
    }
};

// intersectTriangleEdges (geometry/TriangleIntersection.h) on lanes at .. at +
// P::kLanes - 1 of block b, operation for operation (the same products, sums and
// differences in the same order, glm::cross and glm::dot written out), so that every
// lane's t has the bits the scalar test gives. Where the scalar test returns early,
// the lane's mask is cleared instead. Writes t of those lanes to t[at ..]; returns
// the lanes hit as a mask (bit 0: lane at).
template <class P>
int packHits(const BvhLeafBlock &b, int at, const PackRay<P> &ray, typename P::V tmin, typename P::V tmax, Real *t)
{
    using V = typename P::V;
    const V e1[3] = {P::load(b.m_E1[0] + at), P::load(b.m_E1[1] + at), P::load(b.m_E1[2] + at)};
    const V e2[3] = {P::load(b.m_E2[0] + at), P::load(b.m_E2[1] + at), P::load(b.m_E2[2] + at)};
    const V *d = ray.m_D;
    // p = cross(d, e2), det = dot(e1, p)
    const V p[3] = {P::sub(P::mul(d[1], e2[2]), P::mul(e2[1], d[2])), P::sub(P::mul(d[2], e2[0]), P::mul(e2[2], d[0])),
                    P::sub(P::mul(d[0], e2[1]), P::mul(e2[0], d[1]))};
    const V det = P::add(P::add(P::mul(e1[0], p[0]), P::mul(e1[1], p[1])), P::mul(e1[2], p[2]));
    // not (det == 0 || !isfinite(det))
    V ok = P::andv(P::notEqual(det, P::set1(0)), P::finite(det));
    const V invDet = P::div(P::set1(1), det);
    // s = o - v0, beta = dot(s, p) * invDet: not (beta < 0 || beta > 1)
    const V s[3] = {P::sub(ray.m_O[0], P::load(b.m_V0[0] + at)), P::sub(ray.m_O[1], P::load(b.m_V0[1] + at)),
                    P::sub(ray.m_O[2], P::load(b.m_V0[2] + at))};
    const V beta = P::mul(P::add(P::add(P::mul(s[0], p[0]), P::mul(s[1], p[1])), P::mul(s[2], p[2])), invDet);
    ok = P::andv(ok, P::andv(P::notLess(beta, P::set1(0)), P::notGreater(beta, P::set1(1))));
    // q = cross(s, e1), gamma = dot(d, q) * invDet: not (gamma < 0 || beta + gamma > 1)
    const V q[3] = {P::sub(P::mul(s[1], e1[2]), P::mul(e1[1], s[2])), P::sub(P::mul(s[2], e1[0]), P::mul(e1[2], s[0])),
                    P::sub(P::mul(s[0], e1[1]), P::mul(e1[0], s[1]))};
    const V gamma = P::mul(P::add(P::add(P::mul(d[0], q[0]), P::mul(d[1], q[1])), P::mul(d[2], q[2])), invDet);
    ok = P::andv(ok, P::andv(P::notLess(gamma, P::set1(0)), P::notGreater(P::add(beta, gamma), P::set1(1))));
    // t = dot(e2, q) * invDet: tmin < t < tmax
    const V tt = P::mul(P::add(P::add(P::mul(e2[0], q[0]), P::mul(e2[1], q[1])), P::mul(e2[2], q[2])), invDet);
    ok = P::andv(ok, P::andv(P::greater(tt, tmin), P::less(tt, tmax)));
    P::store(t + at, tt);
    return P::mask(ok);
}

// The ray's box test on P::kLanes children at a time, in double precision:
//     t = (bound - origin) * inverse direction
// for the entry and exit face of each axis; entered if the latest entry is not after
// the earliest exit. The float bounds are widened outwards at the build, and the
// subtraction and product are each rounded once, which the widening covers.
template <class P>
struct PackBoxRay
{
    typename P::V m_O[3], m_Inv[3];
    bool m_Negative[3];

    explicit PackBoxRay(const Ray &r)
    {
        for (int a = 0; a < 3; a++) {
            const Real d = r.m_Direction[a];
            Real inv = 1 / d;
            // A zero (or denormal) component: the huge finite stand-in keeps
            // (bound - origin) * inv from ever being 0 * infinity = NaN.
            if (!std::isfinite(inv))
                inv = std::copysign(std::numeric_limits<Real>::max(), d);
            m_Negative[a] = std::signbit(d);
            m_O[a] = P::set1(r.m_Origin[a]);
            m_Inv[a] = P::set1(inv);
        }
    }
};

template <class P>
int packEnter(const BvhNode &n, const PackBoxRay<P> &ray, Real tmin, Real tmax, Real entry[BvhNode::kWidth])
{
    using V = typename P::V;
    int mask = 0;
    for (int g = 0; g < BvhNode::kWidth; g += P::kLanes) {
        V tNear = P::set1(tmin), tFar = P::set1(tmax);
        for (int a = 0; a < 3; a++) {
            const V nearFace = P::loadFloats((ray.m_Negative[a] ? n.m_Hi[a] : n.m_Lo[a]) + g);
            const V farFace = P::loadFloats((ray.m_Negative[a] ? n.m_Lo[a] : n.m_Hi[a]) + g);
            tNear = P::max(tNear, P::mul(P::sub(nearFace, ray.m_O[a]), ray.m_Inv[a]));
            tFar = P::min(tFar, P::mul(P::sub(farFace, ray.m_O[a]), ray.m_Inv[a]));
        }
        P::store(entry + g, tNear);
        mask |= P::mask(P::lessEqual(tNear, tFar)) << g;
    }
    return mask;
}

// A kernel (see the top of this file) made of the pack P's tests: a leaf's lanes
// P::kLanes at a time (only as many passes as the leaf has triangles for).
template <class P>
struct PackKernel
{
    struct Ray
    {
        PackRay<P> m_Tri;
        PackBoxRay<P> m_Box;

        explicit Ray(const ::Ray &r) : m_Tri(r), m_Box(r) {}
    };

    static int enter(const BvhNode &n, const Ray &ray, Real tmin, Real tmax, Real entry[BvhNode::kWidth])
    {
        return packEnter<P>(n, ray.m_Box, tmin, tmax, entry);
    }

    static int hits(const BvhLeafBlock &b, unsigned count, const Ray &ray, Real tmin, Real tmax,
                    Real t[BvhLeafBlock::kLanes])
    {
        const typename P::V lo = P::set1(tmin), hi = P::set1(tmax);
        int mask = packHits<P>(b, 0, ray.m_Tri, lo, hi, t);
        for (int at = P::kLanes; at < static_cast<int>(count); at += P::kLanes)
            mask |= packHits<P>(b, at, ray.m_Tri, lo, hi, t) << at;
        return mask;
    }
};

} // namespace
