// Traversing the BVH (the build is in BvhBuild.cpp).
#include "accel/Bvh.h"

#include <cfloat>
#include <cmath>
#include <limits>

#include "accel/Bits.h"
#include "geometry/TriangleIntersection.h"

#if defined(__SSE2__) || defined(_M_X64)
#include <emmintrin.h>
#define RAYLAB_BOX_SSE2 1 // two doubles per instruction; every x86-64 processor has it
#endif

namespace {

constexpr std::uint32_t kNoTriangle = std::numeric_limits<std::uint32_t>::max();
// Each node visited pushes at most all but one of its children, and each level of
// the tree is visited once on the way down.
constexpr int kStackSize = (BvhNode::kWidth - 1) * BvhMesh::kMaxDepth + 1;

// The ray as the box test wants it: origin, inverse direction, and for each axis
// whether the ray meets the high face first (a negative direction component).
struct BoxRay
{
    vec3 m_Origin;
    vec3 m_InvDir;
    bool m_Negative[3];
#ifdef RAYLAB_BOX_SSE2
    __m128d m_O[3], m_Inv[3]; // the same, in both lanes
#endif

    explicit BoxRay(const Ray &r) : m_Origin(r.m_Origin)
    {
        for (int a = 0; a < 3; a++) {
            const Real d = r.m_Direction[a];
            Real inv = 1 / d;
            // A zero (or denormal) component: the huge finite stand-in keeps
            // (bound - origin) * inv from ever being 0 * infinity = NaN.
            if (!std::isfinite(inv))
                inv = std::copysign(DBL_MAX, d);
            m_InvDir[a] = inv;
            m_Negative[a] = std::signbit(d);
#ifdef RAYLAB_BOX_SSE2
            m_O[a] = _mm_set1_pd(m_Origin[a]);
            m_Inv[a] = _mm_set1_pd(inv);
#endif
        }
    }

    // Where the ray enters each of the node's child boxes (entry[c]), and as
    // a bit mask the children it enters within [tmin, tmax]. In double precision:
    //     t = (bound - origin) * inverse direction
    // for the entry and exit face of each axis; entered if the latest entry is not
    // after the earliest exit.
    int enter(const BvhNode &n, Real tmin, Real tmax, Real entry[4]) const
    {
#ifdef RAYLAB_BOX_SSE2
        // Four children at a time, two per register: lanes 0, 1 in ...01, 2, 3 in ...23.
        int mask = 0;
        for (int g = 0; g < BvhNode::kWidth; g += 4) {
            __m128d near01 = _mm_set1_pd(tmin), near23 = near01;
            __m128d far01 = _mm_set1_pd(tmax), far23 = far01;
            for (int a = 0; a < 3; a++) {
                const __m128 nearFace = _mm_load_ps((m_Negative[a] ? n.m_Hi[a] : n.m_Lo[a]) + g);
                const __m128 farFace = _mm_load_ps((m_Negative[a] ? n.m_Lo[a] : n.m_Hi[a]) + g);
                const __m128d n01 = _mm_cvtps_pd(nearFace), n23 = _mm_cvtps_pd(_mm_movehl_ps(nearFace, nearFace));
                const __m128d f01 = _mm_cvtps_pd(farFace), f23 = _mm_cvtps_pd(_mm_movehl_ps(farFace, farFace));
                near01 = _mm_max_pd(near01, _mm_mul_pd(_mm_sub_pd(n01, m_O[a]), m_Inv[a]));
                near23 = _mm_max_pd(near23, _mm_mul_pd(_mm_sub_pd(n23, m_O[a]), m_Inv[a]));
                far01 = _mm_min_pd(far01, _mm_mul_pd(_mm_sub_pd(f01, m_O[a]), m_Inv[a]));
                far23 = _mm_min_pd(far23, _mm_mul_pd(_mm_sub_pd(f23, m_O[a]), m_Inv[a]));
            }
            _mm_storeu_pd(entry + g, near01);
            _mm_storeu_pd(entry + g + 2, near23);
            mask |= (_mm_movemask_pd(_mm_cmple_pd(near01, far01)) | _mm_movemask_pd(_mm_cmple_pd(near23, far23)) << 2)
                    << g;
        }
        return mask;
#else
        int mask = 0;
        for (int c = 0; c < BvhNode::kWidth; c++) {
            Real tNear = tmin, tFar = tmax;
            for (int a = 0; a < 3; a++) {
                const Real lo = (Real(n.m_Lo[a][c]) - m_Origin[a]) * m_InvDir[a];
                const Real hi = (Real(n.m_Hi[a][c]) - m_Origin[a]) * m_InvDir[a];
                tNear = std::max(tNear, m_Negative[a] ? hi : lo);
                tFar = std::min(tFar, m_Negative[a] ? lo : hi);
            }
            entry[c] = tNear;
            if (tNear <= tFar)
                mask |= 1 << c;
        }
        return mask;
#endif
    }
};

struct StackEntry
{
    std::uint32_t m_Node;
    Real m_Entry; // where the ray enters its box
};

constexpr Real kMiss = std::numeric_limits<Real>::quiet_NaN();

} // namespace

// Triangle k of the leaf order against the ray: t, or NaN on a miss. intersectTriangle's
// own test, on the same subtractions of the same vertices.
inline Real BvhMesh::hitT(std::uint32_t k, const Ray &r, Real tmin, Real tmax) const
{
    const TriangleCorners &tri = m_Corners[k];
    const vec3 &v0 = m_Vertices[tri.m_V[0]];
    TriangleIntersection hit;
    return intersectTriangleEdges(r, v0, m_Vertices[tri.m_V[1]] - v0, m_Vertices[tri.m_V[2]] - v0, tmin, tmax, hit)
               ? hit.m_ParamT
               : kMiss;
}

void BvhMesh::nearestIn(std::uint32_t first, std::uint32_t end, const Ray &r, Real tmin, Real tmax, Real &bestT,
                        std::uint32_t &best) const
{
    for (std::uint32_t k = first; k < end; k++) {
        const Real t = hitT(k, r, tmin, tmax);
        // A tie goes to the lower triangle index, as in brute force.
        if (t < bestT || (t == bestT && best != kNoTriangle && m_TriangleIndex[k] < m_TriangleIndex[best])) {
            bestT = t;
            best = k;
        }
    }
}

bool BvhMesh::blockedIn(std::uint32_t first, std::uint32_t end, const Ray &r, Real tmin, Real tmax) const
{
    for (std::uint32_t k = first; k < end; k++) {
        if (!std::isnan(hitT(k, r, tmin, tmax)))
            return true;
    }
    return false;
}

template <bool kAnyHit>
bool BvhMesh::traverse(const Ray &r, Real tmin, Real tmax, Real &bestT, std::uint32_t &best) const
{
    if (m_Nodes.empty())
        return false;
    const BoxRay ray(r);
    StackEntry stack[kStackSize];
    int top = 0;
    std::uint32_t node = 0;
    for (;;) {
        const BvhNode &n = m_Nodes[node];
        Real entry[BvhNode::kWidth];
        // The children the ray enters before the best hit so far, nearest first.
        int order[BvhNode::kWidth];
        int count = 0;
        for (int mask = ray.enter(n, tmin, bestT, entry); mask != 0; mask &= mask - 1) {
            const int c = lowestSetBit(static_cast<unsigned>(mask));
            int k = count++;
            for (; k > 0 && entry[order[k - 1]] > entry[c]; k--)
                order[k] = order[k - 1];
            order[k] = c;
        }
        // Leaves at once, nearest first; nodes onto the stack, farthest first, so
        // that the nearest comes off next.
        for (int i = 0; i < count; i++) {
            const int c = order[i];
            if (n.isNode(c) || entry[c] > bestT)
                continue;
            const std::uint32_t first = n.m_First[c], end = first + n.m_Count[c];
            if constexpr (kAnyHit) {
                if (blockedIn(first, end, r, tmin, tmax))
                    return true;
            } else {
                nearestIn(first, end, r, tmin, tmax, bestT, best);
            }
        }
        for (int i = count - 1; i >= 0; i--)
            if (n.isNode(order[i]))
                stack[top++] = {n.m_First[order[i]], entry[order[i]]};
        // Next: the nearest postponed node not beyond the best hit ("<=" keeps ties,
        // which go to the lowest triangle index).
        while (top > 0 && stack[top - 1].m_Entry > bestT)
            top--;
        if (top == 0)
            return false;
        node = stack[--top].m_Node;
    }
}

bool BvhMesh::nearestHit(const Ray &r, Real tmin, Real tmax, MeshHit &hit) const
{
    Real bestT = tmax;
    std::uint32_t best = kNoTriangle; // in leaf order
    nearestIn(m_FirstThin, static_cast<std::uint32_t>(m_Corners.size()), r, tmin, tmax, bestT, best);
    traverse<false>(r, tmin, tmax, bestT, best);
    if (best == kNoTriangle)
        return false;
    hit.m_Triangle = m_TriangleIndex[best];
    hit.m_ParamT = bestT;
    return true;
}

bool BvhMesh::shadowHit(const Ray &r, Real tmin, Real tmax) const
{
    if (blockedIn(m_FirstThin, static_cast<std::uint32_t>(m_Corners.size()), r, tmin, tmax))
        return true;
    Real bestT = tmax;
    std::uint32_t unused = kNoTriangle;
    return traverse<true>(r, tmin, tmax, bestT, unused);
}
