#include "accel/TriangleBounds.h"

#include <algorithm>
#include <cmath>

namespace {

// Triangles whose angle at v0 has a smaller sine are thin.
constexpr Real kThinSine = 1e-3;

bool finite(const vec3 &v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

} // namespace

Real boundsMargin(const std::vector<Triangle> &triangles)
{
    Real largest = 0;
    for (const Triangle &t : triangles)
        for (const vec3 &v : t.m_Vertices)
            if (finite(v))
                largest = std::max({largest, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    return std::ldexp(largest, -20);
}

TriangleBounds triangleBounds(const Triangle &t, Real margin)
{
    const vec3 *v = t.m_Vertices;
    const vec3 lo = glm::min(v[0], glm::min(v[1], v[2]));
    const vec3 hi = glm::max(v[0], glm::max(v[1], v[2]));
    TriangleBounds b;
    if (!finite(lo) || !finite(hi))
        return b;
    const vec3 e1 = v[1] - v[0], e2 = v[2] - v[0];
    if (e1 == vec3(0) || e2 == vec3(0))
        return b;
    // The sine of the angle at v0 (the corner intersectTriangle works from): the
    // test's error in position grows like 1 / sine.
    if (glm::length(glm::cross(e1, e2)) < kThinSine * glm::length(e1) * glm::length(e2)) {
        b.m_Kind = TriangleKind::Thin;
        return b;
    }
    b.m_Kind = TriangleKind::Boxed;
    b.m_Lo = lo - vec3(margin);
    b.m_Hi = hi + vec3(margin);
    return b;
}
