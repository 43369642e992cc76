// A triangle mesh as read from a file, before it becomes Triangle objects.
#pragma once

#include <cstddef>
#include <vector>

#include "core/Real.h"

// The most corners one face (polygon) of a mesh file may have. The readers refuse a
// larger face as soon as they see it, before storing it.
constexpr std::size_t kMaxFaceCorners = 65536;

struct MeshData
{
    // Vertex positions.
    std::vector<vec3> m_Positions;

    // Three 0-based indices into m_Positions per triangle, counter-clockwise seen
    // from the front: triangle i is m_Indices[3*i], m_Indices[3*i+1], m_Indices[3*i+2].
    std::vector<unsigned int> m_Indices;

    // Optional per-corner attributes: either empty or exactly m_Indices.size() entries,
    // entry 3*i+k belonging to corner k of triangle i. Per-vertex data from a file is
    // expanded to corners; per-face lists (PLY "texcoord") are stored as they are.
    std::vector<vec3> m_CornerNormals;
    std::vector<vec2> m_CornerTexcoords;

    size_t numTriangles() const { return m_Indices.size() / 3; }
};
