// The walk through the BVH and the four-triangle leaf test, written once for every
// kernel (Bvh.h): each kernel's source file includes this header and fills in the
// steps that differ, as a struct K with
//     int K::hits(block, count, ray, tmin, tmax, t)
//                                   the triangles of the block's first count lanes
//                                   hit at tmin < t < tmax (a bit mask) and their t;
//     K::FastBoxes, K::ExactBoxes   two box tests B, each with
//         B::Dist                   the type of its distances along the ray;
//         struct B::Ray             the ray as the test wants it, made from a Ray;
//         bool B::fits(ray, tmin, mesh)
//                                   whether the test may run on this ray and mesh;
//         Dist B::down(t), B::up(t) a Real distance rounded to a Dist, down or up;
//         int B::enter(node, ray, tmin, tmax, entry)
//                                   the children whose boxes the ray may enter within
//                                   [tmin, tmax] (a bit mask) and where (entry[c],
//                                   never after the ray really enters).
//   Each ray takes the fast test where it fits, else the exact one (ExactBoxes::fits
//   is always true).
// Everything here has internal linkage, so that each file compiles its own copy for
// the instructions its kernel may use (BvhAvx2.cpp: AVX2).
//
// Include the headers this one includes before it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "accel/Bits.h"
#include "accel/Bvh.h"
#include "accel/Float4.h"
#include "accel/FloatRounding.h"

namespace {

// Each node visited pushes at most all but one of its children, and each level of
// the tree is visited once on the way down.
constexpr int kStackSize = (BvhNode::kWidth - 1) * BvhMesh::kMaxDepth + 1;

// The triangles of the leaf at position first of the leaf order (count of them):
// the nearest hit so far is bestT, on triangle best (an index into triangles()). A
// tie goes to the lower triangle index, as in brute force.
template <class K>
RAYLAB_ALWAYS_INLINE void nearestInLeaf(const BvhMesh &mesh, std::uint32_t first, unsigned count, const Ray &ray,
                                        Real tmin, Real tmax, Real &bestT, std::uint32_t &best)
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
bool blockedInLeaf(const BvhMesh &mesh, std::uint32_t first, unsigned count, const Ray &ray, Real tmin, Real tmax)
{
    Real t[BvhLeafBlock::kLanes];
    return K::hits(mesh.block(first / BvhLeafBlock::kLanes), count, ray, tmin, tmax, t) != 0;
}

template <class Dist>
struct StackEntry
{
    std::uint32_t m_Ref;
    Dist m_Entry; // where the ray enters its box (or a little before)
};

// Node n's children that the ray enters before limit: the nearest into next, the
// others onto the stack, the nearest of them on top. False if the ray enters none.
// One or two children (the common case) need no sorting.
template <class B>
bool enterNearest(const BvhNode &n, const typename B::Ray &ray, typename B::Dist tmin, typename B::Dist limit,
                  StackEntry<typename B::Dist> *stack, int &top, std::uint32_t &next)
{
    using Dist = typename B::Dist;
    Dist entry[BvhNode::kWidth];
    int mask = B::enter(n, ray, tmin, limit, entry);
    if (mask == 0)
        return false;
    const int c0 = lowestSetBit(static_cast<unsigned>(mask));
    mask &= mask - 1;
    if (mask == 0) {
        next = n.m_Child[c0];
        return true;
    }
    const int c1 = lowestSetBit(static_cast<unsigned>(mask));
    mask &= mask - 1;
    if (mask == 0) {
        const bool firstNearer = entry[c0] <= entry[c1];
        const int nearC = firstNearer ? c0 : c1, farC = firstNearer ? c1 : c0;
        stack[top++] = {n.m_Child[farC], entry[farC]};
        next = n.m_Child[nearC];
        return true;
    }
    // Three or more: all onto the stack, kept sorted farthest first (insertion
    // sort), then the nearest off again.
    const int bottom = top;
    auto push = [&](int c) {
        const StackEntry<Dist> e{n.m_Child[c], entry[c]};
        int k = top++;
        for (; k > bottom && stack[k - 1].m_Entry < e.m_Entry; k--)
            stack[k] = stack[k - 1];
        stack[k] = e;
    };
    push(c0);
    push(c1);
    for (; mask != 0; mask &= mask - 1)
        push(lowestSetBit(static_cast<unsigned>(mask)));
    next = stack[--top].m_Ref;
    return true;
}

// The nearest hit with tmin < t < tmax in the tree: kept in bestT, best. Nodes and
// leaves are visited nearest first; a child is skipped once the nearest hit so far
// lies in front of it ("<=" keeps ties, which go to the lowest triangle index).
template <class K, class B>
void nearestInTree(const BvhMesh &mesh, const Ray &ray, const typename B::Ray &box, Real tmin, Real tmax, Real &bestT,
                   std::uint32_t &best)
{
    using Dist = typename B::Dist;
    StackEntry<Dist> stack[kStackSize];
    int top = 0;
    const Dist boxMin = B::down(tmin);
    Dist limit = B::up(bestT);
    std::uint32_t ref = 0; // the root
    for (;;) {
        if ((ref & BvhNode::kLeaf) == 0) {
            if (enterNearest<B>(mesh.node(ref), box, boxMin, limit, stack, top, ref))
                continue;
        } else {
            const Real before = bestT;
            nearestInLeaf<K>(mesh, BvhNode::leafFirst(ref), BvhNode::leafCount(ref), ray, tmin, tmax, bestT, best);
            if (bestT != before)
                limit = B::up(bestT);
        }
        // Next: the nearest postponed child not beyond the best hit.
        do {
            if (top == 0)
                return;
            --top;
        } while (stack[top].m_Entry > limit);
        ref = stack[top].m_Ref;
    }
}

// Does any triangle of the tree block the ray? The children in the order the build
// left them (the larger boxes first): no distances, no sorting.
template <class K, class B>
bool blockedInTree(const BvhMesh &mesh, const Ray &ray, const typename B::Ray &box, Real tmin, Real tmax)
{
    std::uint32_t stack[kStackSize];
    int top = 0;
    const typename B::Dist boxMin = B::down(tmin), boxMax = B::up(tmax);
    std::uint32_t ref = 0; // the root
    for (;;) {
        if ((ref & BvhNode::kLeaf) == 0) {
            typename B::Dist entry[BvhNode::kWidth];
            const BvhNode &n = mesh.node(ref);
            int mask = B::enter(n, box, boxMin, boxMax, entry);
            if (mask != 0) {
                // The first child next, the others onto the stack, the second on top.
                ref = n.m_Child[lowestSetBit(static_cast<unsigned>(mask))];
                mask &= mask - 1;
                int children[BvhNode::kWidth];
                int count = 0;
                for (; mask != 0; mask &= mask - 1)
                    children[count++] = lowestSetBit(static_cast<unsigned>(mask));
                while (count > 0)
                    stack[top++] = n.m_Child[children[--count]];
                continue;
            }
        } else if (blockedInLeaf<K>(mesh, BvhNode::leafFirst(ref), BvhNode::leafCount(ref), ray, tmin, tmax)) {
            return true;
        }
        if (top == 0)
            return false;
        ref = stack[--top];
    }
}

// The thin triangles' blocks, tested on every ray.
template <class K>
void nearestInThin(const BvhMesh &mesh, const Ray &ray, Real tmin, Real tmax, Real &bestT, std::uint32_t &best)
{
    const auto end = static_cast<std::uint32_t>(mesh.numBlocks() * BvhLeafBlock::kLanes);
    for (auto k = static_cast<std::uint32_t>(mesh.firstThinBlock() * BvhLeafBlock::kLanes); k < end;
         k += BvhLeafBlock::kLanes)
        nearestInLeaf<K>(mesh, k, BvhLeafBlock::kLanes, ray, tmin, tmax, bestT, best);
}

template <class K>
bool blockedInThin(const BvhMesh &mesh, const Ray &ray, Real tmin, Real tmax)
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
    using Fast = typename K::FastBoxes;
    using Exact = typename K::ExactBoxes;
    Real bestT = tmax;
    std::uint32_t best = BvhMesh::kNoTriangle;
    nearestInThin<K>(mesh, r, tmin, tmax, bestT, best);
    if (mesh.numNodes() > 0) {
        if (Fast::fits(r, tmin, mesh))
            nearestInTree<K, Fast>(mesh, r, typename Fast::Ray(r), tmin, tmax, bestT, best);
        else if (!std::is_same<Fast, Exact>::value)
            nearestInTree<K, Exact>(mesh, r, typename Exact::Ray(r), tmin, tmax, bestT, best);
    }
    if (best == BvhMesh::kNoTriangle)
        return false;
    hit.m_Triangle = best;
    hit.m_ParamT = bestT;
    return true;
}

template <class K>
bool shadowHitWith(const BvhMesh &mesh, const Ray &r, Real tmin, Real tmax)
{
    using Fast = typename K::FastBoxes;
    using Exact = typename K::ExactBoxes;
    if (blockedInThin<K>(mesh, r, tmin, tmax))
        return true;
    if (mesh.numNodes() == 0)
        return false;
    if (Fast::fits(r, tmin, mesh))
        return blockedInTree<K, Fast>(mesh, r, typename Fast::Ray(r), tmin, tmax);
    return !std::is_same<Fast, Exact>::value && blockedInTree<K, Exact>(mesh, r, typename Exact::Ray(r), tmin, tmax);
}

// ---- the leaf test on P::kLanes lanes at a time ----------------------------------------------

// intersectTriangleEdges (geometry/TriangleIntersection.h) on lanes at .. at +
// P::kLanes - 1 of block b, operation for operation (the same products, sums and
// differences in the same order, glm::cross and glm::dot written out), so that every
// lane's t has the bits the scalar test gives. Where the scalar test returns early,
// the lane's mask is cleared instead. Writes t of those lanes to t[at ..]; returns
// the lanes hit as a mask (bit 0: lane at).
template <class P>
RAYLAB_ALWAYS_INLINE int packHits(const BvhLeafBlock &b, int at, const Ray &r, typename P::V tmin, typename P::V tmax,
                                  Real *t)
{
    using V = typename P::V;
    const V e1[3] = {P::load(b.m_E1[0] + at), P::load(b.m_E1[1] + at), P::load(b.m_E1[2] + at)};
    const V e2[3] = {P::load(b.m_E2[0] + at), P::load(b.m_E2[1] + at), P::load(b.m_E2[2] + at)};
    // The ray's numbers, each in every lane.
    const V d[3] = {P::set1(r.m_Direction[0]), P::set1(r.m_Direction[1]), P::set1(r.m_Direction[2])};
    const V o[3] = {P::set1(r.m_Origin[0]), P::set1(r.m_Origin[1]), P::set1(r.m_Origin[2])};
    // p = cross(d, e2), det = dot(e1, p)
    const V p[3] = {P::sub(P::mul(d[1], e2[2]), P::mul(e2[1], d[2])), P::sub(P::mul(d[2], e2[0]), P::mul(e2[2], d[0])),
                    P::sub(P::mul(d[0], e2[1]), P::mul(e2[0], d[1]))};
    const V det = P::add(P::add(P::mul(e1[0], p[0]), P::mul(e1[1], p[1])), P::mul(e1[2], p[2]));
    // not (det == 0 || !isfinite(det))
    V ok = P::andv(P::notEqual(det, P::set1(0)), P::finite(det));
    const V invDet = P::div(P::set1(1), det);
    // s = o - v0, beta = dot(s, p) * invDet: not (beta < 0 || beta > 1)
    const V s[3] = {P::sub(o[0], P::load(b.m_V0[0] + at)), P::sub(o[1], P::load(b.m_V0[1] + at)),
                    P::sub(o[2], P::load(b.m_V0[2] + at))};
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

// 1 / d for the exact box tests (DoubleBoxes, and Bvh.cpp's ScalarBoxes): a zero (or
// denormal) component gets a huge finite stand-in, which keeps (bound - origin) * inv
// from ever being 0 * infinity = NaN.
inline Real exactInverse(Real d)
{
    const Real inv = 1 / d;
    return std::isfinite(inv) ? inv : std::copysign(std::numeric_limits<Real>::max(), d);
}

// Where in a node each axis's entry and exit faces are, in bytes: its low faces where
// the ray's direction is positive, else its high ones. The box tests load them from
// there, with no branch per node.
struct FaceOrder
{
    std::size_t m_NearAt[3], m_FarAt[3];

    explicit FaceOrder(const vec3 &d)
    {
        for (int a = 0; a < 3; a++) {
            const std::size_t low = offsetof(BvhNode, m_Lo) + sizeof(BvhNode::m_Lo[0]) * a,
                              high = offsetof(BvhNode, m_Hi) + sizeof(BvhNode::m_Hi[0]) * a;
            m_NearAt[a] = std::signbit(d[a]) ? high : low;
            m_FarAt[a] = std::signbit(d[a]) ? low : high;
        }
    }

    // The faces at byte at of node n, from child g on.
    static const float *faces(const BvhNode &n, std::size_t at, int g)
    {
        return reinterpret_cast<const float *>(reinterpret_cast<const char *>(&n) + at) + g;
    }
};

// The exact box test, P::kLanes children at a time, in double precision:
//     t = (bound - origin) * inverse direction
// for the entry and exit face of each axis; entered if the latest entry is not after
// the earliest exit. The float bounds are widened outwards at the build, and the
// subtraction and product are each rounded once, which the widening covers.
template <class P>
struct DoubleBoxes
{
    using Dist = Real;

    struct Ray
    {
        typename P::V m_O[3], m_Inv[3];
        FaceOrder m_Faces;

        explicit Ray(const ::Ray &r) : m_Faces(r.m_Direction)
        {
            for (int a = 0; a < 3; a++) {
                m_O[a] = P::set1(r.m_Origin[a]);
                m_Inv[a] = P::set1(exactInverse(r.m_Direction[a]));
            }
        }
    };

    static bool fits(const ::Ray &, Real, const BvhMesh &) { return true; }
    static Real down(Real t) { return t; }
    static Real up(Real t) { return t; }

    static int enter(const BvhNode &n, const Ray &ray, Real tmin, Real tmax, Real entry[BvhNode::kWidth])
    {
        using V = typename P::V;
        int mask = 0;
        for (int g = 0; g < BvhNode::kWidth; g += P::kLanes) {
            V tNear = P::set1(tmin), tFar = P::set1(tmax);
            for (int a = 0; a < 3; a++) {
                const V nearFace = P::loadFloats(FaceOrder::faces(n, ray.m_Faces.m_NearAt[a], g));
                const V farFace = P::loadFloats(FaceOrder::faces(n, ray.m_Faces.m_FarAt[a], g));
                tNear = P::max(tNear, P::mul(P::sub(nearFace, ray.m_O[a]), ray.m_Inv[a]));
                tFar = P::min(tFar, P::mul(P::sub(farFace, ray.m_O[a]), ray.m_Inv[a]));
            }
            P::store(entry + g, tNear);
            mask |= P::mask(P::lessEqual(tNear, tFar)) << g;
        }
        return mask;
    }
};

// The fast box test, F::kLanes children at a time, in single precision: the same
// formula on the node's floats as they are, with the ray's origin and direction
// rounded to float, and the inverse direction computed in float. Made conservative,
// so that it enters every box the exact test enters, and never later:
// - the inverse direction is scaled by 1 - 2^-20 for the entry faces and by
//   1 + 2^-20 for the exit faces, which covers the float rounding of the
//   subtraction, the product, the direction and its inverse (each at most 2^-24
//   relative: 2^-20 is 16 of them), with room to spare for the exact test's own
//   rounding (2^-53 each);
// - the origin's own rounding to float, |o - float(o)| * |1 / d| along the ray, is
//   covered by the slack: four times the largest over the axes, taken off the entry
//   and added to the exit (the factor covers the rounding of the slack itself and of
//   those two operations).
// With a fused multiply-subtract (F::kFused: AVX2 with FMA), a face's distance is
//     face * inv - origin * inv
// in one rounding, where origin * inv has the slack already in it, and 2^-21 of
// itself more, which covers its own three roundings: no subtraction before and no
// slack after.
// The relative scaling is right for positive distances only, so the test runs on
// rays with tmin >= 0 (the entry is then at least tmin), and on rays and meshes
// whose numbers stay far from float's limits (fits() below): then no product
// overflows, no inverse underflows, and nothing is NaN. Every other ray takes the
// exact test.
template <class F>
struct FloatBoxes
{
    using Dist = float;
    using V = typename F::V;
    static constexpr Real kRange = 1099511627776.0; // 2^40: |o|, |d|, 1/|d| and the mesh's coordinates

    struct Ray
    {
        // Per axis (the last lane unused), each broadcast to every lane where the test
        // uses it.
        float m_InvNear[4], m_InvFar[4];
        float m_O[4], m_Slack;       // without F::kFused
        float m_ONear[4], m_OFar[4]; // with F::kFused: origin * inverse, slack included
        FaceOrder m_Faces;

        // The three axes at once.
        explicit Ray(const ::Ray &r) : m_Faces(r.m_Direction)
        {
            const vec3 &o = r.m_Origin, &d = r.m_Direction;
            const Float4 of(float(o.x), float(o.y), float(o.z), 0);
            const Float4 inv = Float4(1.0f) / Float4(float(d.x), float(d.y), float(d.z), 1);
            const Float4 invNear = inv * Float4(1.0f - 0x1p-20f), invFar = inv * Float4(1.0f + 0x1p-20f);
            of.store(m_O);
            invNear.store(m_InvNear);
            invFar.store(m_InvFar);
            // The origin's rounding, along the ray.
            float moved[4];
            (abs(inv) *
             Float4(float(std::fabs(o.x - m_O[0])), float(std::fabs(o.y - m_O[1])), float(std::fabs(o.z - m_O[2])), 0))
                .store(moved);
            // (2^-100: room for a product that lands among float's denormals)
            m_Slack = 4 * std::max({moved[0], moved[1], moved[2]}) + 0x1p-100f;
            if constexpr (F::kFused) {
                const Float4 slack(m_Slack), oNear = of * invNear, oFar = of * invFar;
                (oNear + slack + abs(oNear) * Float4(0x1p-21f)).store(m_ONear);
                (oFar - slack - abs(oFar) * Float4(0x1p-21f)).store(m_OFar);
            }
        }
    };

    static bool fits(const ::Ray &r, Real tmin, const BvhMesh &mesh)
    {
        if (!(tmin >= 0) || !mesh.boxesWithin(kRange))
            return false;
        for (int a = 0; a < 3; a++) {
            const Real d = std::fabs(r.m_Direction[a]);
            if (!(d >= 1 / kRange && d <= kRange && std::fabs(r.m_Origin[a]) <= kRange))
                return false;
        }
        return true;
    }
    static float up(Real t) { return floatAtOrAbove(t); }
    static float down(Real t) { return floatAtOrBelow(t); }

    // The distances to the near faces (entry) or far faces (exit) of an axis.
    static V faceDistances(V face, const Ray &ray, int a, bool entry)
    {
        const V inv = F::set1(entry ? ray.m_InvNear[a] : ray.m_InvFar[a]);
        if constexpr (F::kFused)
            return F::mulSub(face, inv, F::set1(entry ? ray.m_ONear[a] : ray.m_OFar[a]));
        else
            return F::mul(F::sub(face, F::set1(ray.m_O[a])), inv);
    }

    static int enter(const BvhNode &n, const Ray &ray, float tmin, float tmax, float entry[BvhNode::kWidth])
    {
        int mask = 0;
        for (int g = 0; g < BvhNode::kWidth; g += F::kLanes) {
            V tNear[3], tFar[3];
            for (int a = 0; a < 3; a++) {
                tNear[a] = faceDistances(F::load(FaceOrder::faces(n, ray.m_Faces.m_NearAt[a], g)), ray, a, true);
                tFar[a] = faceDistances(F::load(FaceOrder::faces(n, ray.m_Faces.m_FarAt[a], g)), ray, a, false);
            }
            // (as a tree, not a chain: the walk waits for this)
            V entered = F::max(F::max(tNear[0], tNear[1]), F::max(tNear[2], F::set1(tmin)));
            V exited = F::min(F::min(tFar[0], tFar[1]), F::min(tFar[2], F::set1(tmax)));
            if constexpr (!F::kFused) {
                entered = F::sub(entered, F::set1(ray.m_Slack));
                exited = F::add(exited, F::set1(ray.m_Slack));
            }
            F::store(entry + g, entered);
            mask |= F::mask(F::lessEqual(entered, exited)) << g;
        }
        return mask;
    }
};

// A kernel (see the top of this file) made of the double pack P's tests, a leaf's
// lanes P::kLanes at a time (only as many passes as the leaf has triangles for), and
// of the float pack F's box test.
template <class P, class F>
struct PackKernel
{
    using FastBoxes = FloatBoxes<F>;
    using ExactBoxes = DoubleBoxes<P>;

    static int hits(const BvhLeafBlock &b, unsigned count, const ::Ray &ray, Real tmin, Real tmax,
                    Real t[BvhLeafBlock::kLanes])
    {
        const typename P::V lo = P::set1(tmin), hi = P::set1(tmax);
        int mask = packHits<P>(b, 0, ray, lo, hi, t);
        for (int at = P::kLanes; at < static_cast<int>(count); at += P::kLanes)
            mask |= packHits<P>(b, at, ray, lo, hi, t) << at;
        return mask;
    }
};

} // namespace
