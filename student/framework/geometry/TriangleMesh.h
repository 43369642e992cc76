// A triangle mesh: an array of Triangle objects tested one by one (brute force).
#pragma once

#include <vector>

#include "geometry/Triangle.h"

class TriangleMesh : public GeometricObject
{
public:
    TriangleMesh() = default;
    explicit TriangleMesh(std::vector<Triangle> triangles) : m_Triangles(std::move(triangles)) {}

    // Nearest hit over all triangles with tmin < t < tmax.
    // Written in assignment file TriangleMesh.cpp.
    bool hit(const Ray &r, Real tmin, Real tmax, HitRecord &record) const override;

    // True as soon as any triangle blocks the ray with tmin < t < tmax.
    // Written in assignment file TriangleMesh.cpp.
    bool shadowHit(const Ray &r, Real tmin, Real tmax) const override;

    std::vector<Triangle> m_Triangles;
};
