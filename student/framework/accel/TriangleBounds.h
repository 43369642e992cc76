// What an acceleration structure may assume about each triangle of a mesh, so that
// it finds exactly the hits brute force finds (intersectTriangle on every triangle).
//
// A triangle with a vertex that is not finite, or with an edge of length zero, is
// never hit: intersectTriangle's determinant is then not finite, or exactly 0.
// Every hit of any other triangle lies inside the triangle's box widened by
// margin(): far more than the rounding error of the test, except for "thin"
// triangles (zero or almost zero area, like the fans at the poles of a
// latitude-longitude sphere), where that error can exceed the triangle itself and
// hits are reported anywhere along the ray. Those have to be tested on every ray.
#pragma once

#include <vector>

#include "geometry/Triangle.h"

enum class TriangleKind {
    Never, // can never be hit: leave it out
    Thin,  // test it on every ray
    Boxed, // hit only inside its widened box
};

struct TriangleBounds
{
    TriangleKind m_Kind = TriangleKind::Never;
    vec3 m_Lo{0}, m_Hi{0}; // the widened box (Boxed only)
};

// The widening for a mesh: about 8 float steps at its largest finite coordinate.
Real boundsMargin(const std::vector<Triangle> &triangles);

TriangleBounds triangleBounds(const Triangle &t, Real margin);
