#include "accel/Grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "accel/TriangleBounds.h"
#include "geometry/TriangleIntersection.h"

namespace {

constexpr Real kInf = std::numeric_limits<Real>::infinity();
constexpr std::uint32_t kNoTriangle = std::numeric_limits<std::uint32_t>::max();
constexpr Real kCellsPerTriangle = 2;

bool finite(const vec3 &v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Cell number c (not yet rounded to a whole number) clamped into 0 .. resolution - 1;
// NaN gives 0.
int clampCell(Real c, int resolution)
{
    return !(c > 0) ? 0 : c >= resolution - 1 ? resolution - 1 : static_cast<int>(c);
}

} // namespace

GridMesh::GridMesh(std::vector<Triangle> triangles) : AcceleratedMesh(std::move(triangles))
{
    if (m_Triangles.size() >= kNoTriangle)
        throw std::length_error("GridMesh: too many triangles");
    const Real margin = boundsMargin(m_Triangles);
    std::vector<TriangleBounds> bounds(m_Triangles.size());
    std::size_t boxed = 0;
    m_Lo = vec3(kInf);
    m_Hi = vec3(-kInf);
    for (std::size_t i = 0; i < m_Triangles.size(); i++) {
        bounds[i] = triangleBounds(m_Triangles[i], margin);
        if (bounds[i].m_Kind == TriangleKind::Thin)
            m_Thin.push_back(static_cast<std::uint32_t>(i));
        if (bounds[i].m_Kind != TriangleKind::Boxed)
            continue;
        boxed++;
        m_Lo = glm::min(m_Lo, bounds[i].m_Lo);
        m_Hi = glm::max(m_Hi, bounds[i].m_Hi);
    }
    if (boxed == 0)
        return;

    // Cubic cells of side s, kCellsPerTriangle per triangle if the box were a cube;
    // at least one cell across the box, at most kMaxResolution.
    const vec3 extent = m_Hi - m_Lo;
    const Real s = std::max({extent.x, extent.y, extent.z}) / std::cbrt(kCellsPerTriangle * static_cast<Real>(boxed));
    for (int a = 0; a < 3; a++) {
        const Real cells = s > 0 ? std::round(extent[a] / s) : 1;
        m_Resolution[a] = cells >= kMaxResolution ? kMaxResolution : cells >= 1 ? static_cast<int>(cells) : 1;
        m_CellSize[a] = extent[a] / m_Resolution[a];
    }

    // The cells a triangle's box overlaps, along one axis.
    auto cellRange = [this](const TriangleBounds &b, int a, int &first, int &last) {
        auto cellOf = [this, a](Real x) {
            return m_CellSize[a] > 0 ? clampCell(std::floor((x - m_Lo[a]) / m_CellSize[a]), m_Resolution[a]) : 0;
        };
        first = cellOf(b.m_Lo[a]);
        last = cellOf(b.m_Hi[a]);
    };
    // Counting sort of (cell, triangle) pairs: count, then place, each cell's
    // triangles in ascending order.
    const std::size_t numCells = cellIndex(0, 0, m_Resolution[2]);
    m_CellStart.assign(numCells + 1, 0);
    for (int pass = 0; pass < 2; pass++) {
        for (std::size_t i = 0; i < m_Triangles.size(); i++) {
            if (bounds[i].m_Kind != TriangleKind::Boxed)
                continue;
            int lo[3], hi[3];
            for (int a = 0; a < 3; a++)
                cellRange(bounds[i], a, lo[a], hi[a]);
            for (int z = lo[2]; z <= hi[2]; z++)
                for (int y = lo[1]; y <= hi[1]; y++)
                    for (int x = lo[0]; x <= hi[0]; x++) {
                        const std::size_t c = cellIndex(x, y, z);
                        if (pass == 0)
                            m_CellStart[c + 1]++;
                        else
                            m_CellTriangles[m_CellStart[c]++] = static_cast<std::uint32_t>(i);
                    }
        }
        if (pass == 0) {
            for (std::size_t c = 0; c < numCells; c++)
                m_CellStart[c + 1] += m_CellStart[c];
            if (m_CellStart[numCells] >= kNoTriangle)
                throw std::length_error("GridMesh: too many (cell, triangle) pairs");
            m_CellTriangles.resize(m_CellStart[numCells]);
        }
    }
    // Placing moved each start to the next cell's: shift them back.
    for (std::size_t c = numCells; c > 0; c--)
        m_CellStart[c] = m_CellStart[c - 1];
    m_CellStart[0] = 0;
}

std::vector<std::uint32_t> GridMesh::cell(int x, int y, int z) const
{
    const std::size_t c = cellIndex(x, y, z);
    return {m_CellTriangles.begin() + m_CellStart[c], m_CellTriangles.begin() + m_CellStart[c + 1]};
}

template <class Visit>
void GridMesh::walk(const Ray &r, Real tmin, Real tmax, Visit visit) const
{
    if (m_Resolution[0] == 0 || !finite(r.m_Origin) || !finite(r.m_Direction))
        return;
    const vec3 &o = r.m_Origin, &d = r.m_Direction;
    // The part of the ray inside the grid's box: [t0, t1].
    Real t0 = tmin, t1 = tmax;
    for (int a = 0; a < 3; a++) {
        if (d[a] == 0) {
            if (o[a] < m_Lo[a] || o[a] > m_Hi[a])
                return;
            continue;
        }
        Real ta = (m_Lo[a] - o[a]) / d[a], tb = (m_Hi[a] - o[a]) / d[a];
        if (ta > tb)
            std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
    }
    if (!(t0 <= t1))
        return;

    // The first cell: the one holding the point at t0. For each axis, the step to
    // the next cell (+1, -1, or 0 if the ray is parallel to the axis' planes) and
    // the t at which the ray crosses into it.
    int cell[3], step[3];
    Real tNext[3];
    auto crossing = [&](int a) { return (m_Lo[a] + (cell[a] + (step[a] > 0)) * m_CellSize[a] - o[a]) / d[a]; };
    for (int a = 0; a < 3; a++) {
        cell[a] = m_CellSize[a] > 0
                      ? clampCell(std::floor((o[a] + t0 * d[a] - m_Lo[a]) / m_CellSize[a]), m_Resolution[a])
                      : 0;
        step[a] = d[a] > 0 ? 1 : d[a] < 0 ? -1 : 0;
        tNext[a] = step[a] == 0 ? kInf : crossing(a);
    }
    for (;;) {
        const int a = tNext[0] < tNext[1] ? (tNext[0] < tNext[2] ? 0 : 2) : (tNext[1] < tNext[2] ? 1 : 2);
        const std::size_t c = cellIndex(cell[0], cell[1], cell[2]);
        // Done when told so, or when the ray ends (or never leaves) in this cell.
        if (visit(m_CellStart[c], m_CellStart[c + 1], std::min(tNext[a], t1)) || !(tNext[a] <= t1) || step[a] == 0)
            return;
        cell[a] += step[a];
        if (cell[a] < 0 || cell[a] >= m_Resolution[a])
            return;
        tNext[a] = crossing(a);
    }
}

bool GridMesh::nearestHit(const Ray &r, Real tmin, Real tmax, MeshHit &hit) const
{
    Real bestT = tmax;
    std::uint32_t best = kNoTriangle;
    auto test = [&](std::uint32_t i) {
        const vec3 *v = m_Triangles[i].m_Vertices;
        TriangleIntersection x;
        // A tie goes to the lower triangle index, as in brute force.
        if (intersectTriangle(r, v[0], v[1], v[2], tmin, tmax, x) &&
            (x.m_ParamT < bestT || (x.m_ParamT == bestT && best != kNoTriangle && i < best))) {
            bestT = x.m_ParamT;
            best = i;
        }
    };
    for (std::uint32_t i : m_Thin)
        test(i);
    // A hit no later than where the ray leaves the cell ends the walk: any nearer
    // (or equally near) triangle overlaps this cell or one before it, and was tested.
    walk(r, tmin, tmax, [&](std::uint32_t first, std::uint32_t end, Real exitT) {
        for (std::uint32_t k = first; k < end; k++)
            test(m_CellTriangles[k]);
        return best != kNoTriangle && bestT <= exitT;
    });
    if (best == kNoTriangle)
        return false;
    hit.m_Triangle = best;
    hit.m_ParamT = bestT;
    return true;
}

bool GridMesh::shadowHit(const Ray &r, Real tmin, Real tmax) const
{
    auto blocks = [&](std::uint32_t i) {
        const vec3 *v = m_Triangles[i].m_Vertices;
        TriangleIntersection x;
        return intersectTriangle(r, v[0], v[1], v[2], tmin, tmax, x);
    };
    if (std::any_of(m_Thin.begin(), m_Thin.end(), blocks))
        return true;
    bool blocked = false;
    walk(r, tmin, tmax, [&](std::uint32_t first, std::uint32_t end, Real) {
        blocked = std::any_of(m_CellTriangles.begin() + first, m_CellTriangles.begin() + end, blocks);
        return blocked;
    });
    return blocked;
}
