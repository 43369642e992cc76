// Traversing the BVH (the build is in BvhBuild.cpp).
#include "accel/Bvh.h"

#include <cfloat>
#include <cmath>
#include <limits>

namespace {

constexpr Real kInf = std::numeric_limits<Real>::infinity();
constexpr std::uint32_t kNoTriangle = std::numeric_limits<std::uint32_t>::max();
// The stack holds at most one entry per level of the tree.
constexpr int kStackSize = BvhMesh::kMaxDepth;

// The ray as the box test wants it: origin, inverse direction, and for each axis
// which box face (low or high) the ray meets first.
struct BoxRay
{
    vec3 m_Origin;
    vec3 m_InvDir;
    int m_Near[3]; // index into BvhNode::m_Bounds of the entry face: 0..2 or 3..5
    int m_Far[3];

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
            m_Near[a] = std::signbit(d) ? 3 + a : a;
            m_Far[a] = std::signbit(d) ? a : 3 + a;
        }
    }

    // Where the ray enters the node's box within [tmin, tmax], or infinity if it misses.
    Real entry(const BvhNode &n, Real tmin, Real tmax) const
    {
        const Real x0 = (Real(n.m_Bounds[m_Near[0]]) - m_Origin.x) * m_InvDir.x;
        const Real x1 = (Real(n.m_Bounds[m_Far[0]]) - m_Origin.x) * m_InvDir.x;
        const Real y0 = (Real(n.m_Bounds[m_Near[1]]) - m_Origin.y) * m_InvDir.y;
        const Real y1 = (Real(n.m_Bounds[m_Far[1]]) - m_Origin.y) * m_InvDir.y;
        const Real z0 = (Real(n.m_Bounds[m_Near[2]]) - m_Origin.z) * m_InvDir.z;
        const Real z1 = (Real(n.m_Bounds[m_Far[2]]) - m_Origin.z) * m_InvDir.z;
        const Real tNear = std::max(std::max(x0, y0), std::max(z0, tmin));
        const Real tFar = std::min(std::min(x1, y1), std::min(z1, tmax));
        return tNear <= tFar ? tNear : kInf;
    }
};

struct StackEntry
{
    std::uint32_t m_Node;
    Real m_Entry; // where the ray enters its box
};

// The ray-triangle test of intersectTriangle (TriangleIntersection.cpp), step for
// step with the same operations, so that it accepts and rejects exactly the same
// rays and gives bit-identical t. Only the edges are precomputed (the same
// subtractions intersectTriangle does). Returns t, or NaN on a miss.
inline Real intersectTest(const Ray &r, const vec3 &v0, const vec3 &e1, const vec3 &e2,
                        Real tmin, Real tmax)
{
    constexpr Real kMiss = std::numeric_limits<Real>::quiet_NaN();
    const vec3 p = glm::cross(r.m_Direction, e2);
    const Real det = glm::dot(e1, p);
    if (det == 0 || !std::isfinite(det))
        return kMiss;
    const Real invDet = 1 / det;
    const vec3 s = r.m_Origin - v0;
    const Real beta = glm::dot(s, p) * invDet;
    if (beta < 0 || beta > 1)
        return kMiss;
    const vec3 q = glm::cross(s, e1);
    const Real gamma = glm::dot(r.m_Direction, q) * invDet;
    if (gamma < 0 || beta + gamma > 1)
        return kMiss;
    const Real t = glm::dot(e2, q) * invDet;
    return t > tmin && t < tmax ? t : kMiss;
}

} // namespace

// Tests triangles [first, end) in leaf order, keeping the nearest (bestT, best).
void BvhMesh::testTriangles(std::uint32_t first, std::uint32_t end, const Ray &r, Real tmin, Real tmax,
                            Real &bestT, std::uint32_t &best) const
{
    for (std::uint32_t k = first; k < end; k++) {
        const TestTriangle &tri = m_TestTriangles[k];
        const Real t = intersectTest(r, tri.m_V0, tri.m_E1, tri.m_E2, tmin, tmax);
        // A tie goes to the lower triangle index, as in brute force.
        if (t < bestT || (t == bestT && best != kNoTriangle && m_TriangleIndex[k] < m_TriangleIndex[best])) {
            bestT = t;
            best = k;
        }
    }
}

bool BvhMesh::nearestHit(const Ray &r, Real tmin, Real tmax, BvhHit &hit) const
{
    Real bestT = tmax;
    std::uint32_t best = kNoTriangle; // in leaf order
    testTriangles(m_FirstThin, static_cast<std::uint32_t>(m_TestTriangles.size()), r, tmin, tmax, bestT, best);

    const BoxRay ray(r);
    StackEntry stack[kStackSize];
    int top = 0;
    std::uint32_t node = 0;
    const bool enter = !m_Nodes.empty() && ray.entry(m_Nodes[0], tmin, bestT) != kInf;
    while (enter) {
        const BvhNode &n = m_Nodes[node];
        if (n.isLeaf()) {
            testTriangles(n.m_First, n.m_First + n.m_Count, r, tmin, tmax, bestT, best);
        } else {
            // Both children; the nearer one next, the farther one onto the stack.
            // Boxes entered beyond the best hit are skipped ("<=" keeps ties).
            std::uint32_t a = n.m_First, b = n.m_First + 1;
            Real ta = ray.entry(m_Nodes[a], tmin, bestT);
            Real tb = ray.entry(m_Nodes[b], tmin, bestT);
            if (tb < ta) {
                std::swap(a, b);
                std::swap(ta, tb);
            }
            if (ta != kInf) {
                if (tb != kInf)
                    stack[top++] = {b, tb};
                node = a;
                continue;
            }
        }
        // Next: the nearest postponed node not beyond the best hit.
        while (top > 0 && stack[top - 1].m_Entry > bestT)
            top--;
        if (top == 0)
            break;
        node = stack[--top].m_Node;
    }
    if (best == kNoTriangle)
        return false;
    hit.m_Triangle = m_TriangleIndex[best];
    hit.m_ParamT = bestT;
    return true;
}

bool BvhMesh::hit(const Ray &r, Real tmin, Real tmax, HitRecord &record) const
{
    BvhHit nearest;
    if (!nearestHit(r, tmin, tmax, nearest))
        return false;
    // The triangle's own hit() repeats the same test (same t) and adds the shading.
    return m_Triangles[nearest.m_Triangle].hit(r, tmin, tmax, record);
}

bool BvhMesh::shadowHit(const Ray &r, Real tmin, Real tmax) const
{
    auto blocks = [&](std::uint32_t first, std::uint32_t end) {
        for (std::uint32_t k = first; k < end; k++) {
            const TestTriangle &tri = m_TestTriangles[k];
            if (!std::isnan(intersectTest(r, tri.m_V0, tri.m_E1, tri.m_E2, tmin, tmax)))
                return true;
        }
        return false;
    };
    if (blocks(m_FirstThin, static_cast<std::uint32_t>(m_TestTriangles.size())))
        return true;

    const BoxRay ray(r);
    if (m_Nodes.empty() || ray.entry(m_Nodes[0], tmin, tmax) == kInf)
        return false;
    std::uint32_t stack[kStackSize];
    int top = 0;
    std::uint32_t node = 0;
    for (;;) {
        const BvhNode &n = m_Nodes[node];
        if (n.isLeaf()) {
            if (blocks(n.m_First, n.m_First + n.m_Count))
                return true;
        } else {
            // Any blocker will do, but the nearer child is still the likelier one.
            std::uint32_t a = n.m_First, b = n.m_First + 1;
            Real ta = ray.entry(m_Nodes[a], tmin, tmax);
            Real tb = ray.entry(m_Nodes[b], tmin, tmax);
            if (tb < ta) {
                std::swap(a, b);
                std::swap(ta, tb);
            }
            if (ta != kInf) {
                if (tb != kInf)
                    stack[top++] = b;
                node = a;
                continue;
            }
        }
        if (top == 0)
            return false;
        node = stack[--top];
    }
}
