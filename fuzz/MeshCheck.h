// What every mesh a reader returns must satisfy; a fuzz target stops (a crash that
// libFuzzer reports) on a mesh that does not.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "mesh/MeshData.h"

inline void meshCheckFailed(const char *what)
{
    std::fprintf(stderr, "mesh check failed: %s\n", what);
    std::abort();
}

inline void checkMesh(const MeshData &mesh)
{
    if (mesh.m_Indices.size() % 3 != 0)
        meshCheckFailed("the index count is not a multiple of 3");
    for (unsigned int i : mesh.m_Indices)
        if (i >= mesh.m_Positions.size())
            meshCheckFailed("an index is out of range");
    for (const vec3 &p : mesh.m_Positions)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            meshCheckFailed("a position is not finite");
    if (!mesh.m_CornerNormals.empty() && mesh.m_CornerNormals.size() != mesh.m_Indices.size())
        meshCheckFailed("corner normals and corners differ in number");
    if (!mesh.m_CornerTexcoords.empty() && mesh.m_CornerTexcoords.size() != mesh.m_Indices.size())
        meshCheckFailed("corner texcoords and corners differ in number");
    for (const vec3 &n : mesh.m_CornerNormals)
        if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z))
            meshCheckFailed("a normal is not finite");
    for (const vec2 &t : mesh.m_CornerTexcoords)
        if (!std::isfinite(t.x) || !std::isfinite(t.y))
            meshCheckFailed("a texcoord is not finite");
}
