// A uniform grid over a triangle mesh, the first of the spatial data structures the
// handout names: the mesh's box is cut into equal cells, each cell lists the
// triangles whose box overlaps it, and a ray walks through the cells it crosses,
// nearest first (a 3D digital differential analyser, "3D-DDA"), testing only
// their triangles. It stops at the first cell in which it has found a hit that
// lies before the ray leaves the cell: nothing in a later cell can be nearer.
//
// The same answers as brute force, as for the BVH (Bvh.h): triangles are tested with
// intersectTriangle itself, ties go to the lowest triangle index, triangle boxes are
// widened (TriangleBounds.h) and thin triangles are tested on every ray.
#pragma once

#include <cstdint>
#include <vector>

#include "accel/AcceleratedMesh.h"

class GridMesh final : public AcceleratedMesh
{
public:
    // At most this many cells along an axis.
    static constexpr int kMaxResolution = 256;

    // Builds the grid: cubic cells of side (longest side of the box) / cbrt(2 n) for
    // n triangles, so about two cells per triangle in a cube-shaped box.
    explicit GridMesh(std::vector<Triangle> triangles);

    bool nearestHit(const Ray &r, Real tmin, Real tmax, MeshHit &hit) const override;
    bool shadowHit(const Ray &r, Real tmin, Real tmax) const override;

    int resolution(int axis) const { return m_Resolution[axis]; }
    const vec3 &lowCorner() const { return m_Lo; }
    const vec3 &cellSize() const { return m_CellSize; }
    // Memory of the grid itself (cell lists, thin triangles), not counting the Triangles.
    std::size_t memoryBytes() const
    {
        return (m_CellStart.size() + m_CellTriangles.size() + m_Thin.size()) * sizeof(std::uint32_t);
    }
    // The triangles listed in cell (x, y, z).
    std::vector<std::uint32_t> cell(int x, int y, int z) const;

private:
    // Walks the cells along r; calls visit(first, end) with each cell's range in
    // m_CellTriangles and the t at which the ray leaves the cell, until it returns true.
    template <class Visit>
    void walk(const Ray &r, Real tmin, Real tmax, Visit visit) const;

    std::size_t cellIndex(int x, int y, int z) const
    {
        return (static_cast<std::size_t>(z) * m_Resolution[1] + y) * m_Resolution[0] + x;
    }

    vec3 m_Lo{0}, m_Hi{0}; // the grid's box
    vec3 m_CellSize{1};
    int m_Resolution[3] = {0, 0, 0}; // cells along x, y, z (0: no cells)
    // Cell c lists m_CellTriangles[m_CellStart[c] .. m_CellStart[c + 1]).
    std::vector<std::uint32_t> m_CellStart;
    std::vector<std::uint32_t> m_CellTriangles;
    std::vector<std::uint32_t> m_Thin; // tested on every ray
};
