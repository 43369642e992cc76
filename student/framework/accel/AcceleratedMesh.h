// What the framework's acceleration structures (BvhMesh, GridMesh) have in common: a
// triangle mesh that finds the nearest triangle along a ray without testing every
// one, and then lets that triangle's own Triangle::hit fill in the hit record, so
// that normals and texture coordinates are interpolated as the Triangle does it.
#pragma once

#include <cstddef>
#include <vector>

#include "geometry/Triangle.h"

// Where a ray first hits the mesh: which triangle (an index into triangles()) and at
// what ray parameter.
struct MeshHit
{
    std::size_t m_Triangle = 0;
    Real m_ParamT = 0;
};

class AcceleratedMesh : public GeometricObject
{
public:
    explicit AcceleratedMesh(std::vector<Triangle> triangles) : m_Triangles(std::move(triangles)) {}

    // Nearest hit with tmin < t < tmax: nearestHit, then that Triangle's hit().
    bool hit(const Ray &r, Real tmin, Real tmax, HitRecord &record) const final;

    // The nearest triangle with tmin < t < tmax, without shading. On a tie (a ray
    // through a shared edge or vertex) the lowest triangle index, as brute force.
    virtual bool nearestHit(const Ray &r, Real tmin, Real tmax, MeshHit &hit) const = 0;

    // True as soon as any triangle blocks the ray with tmin < t < tmax.
    bool shadowHit(const Ray &r, Real tmin, Real tmax) const override = 0;

    // The triangles as given, in their order.
    const std::vector<Triangle> &triangles() const { return m_Triangles; }

protected:
    std::vector<Triangle> m_Triangles;
};
