// Reads mesh files (OBJ, PLY) and turns them into Triangle objects.
#pragma once

#include <string>
#include <vector>

#include "geometry/Triangle.h"
#include "mesh/MeshData.h"

enum class ShadingType {
    Flat,   // every triangle uses its face normal
    Smooth, // vertex normals from computeSmoothNormals, interpolated inside triangles
};

class MeshLoader
{
public:
    // Reads an OBJ (.obj) or PLY (.ply) file, chosen by the extension.
    // Throws InputError with file:line:column when the file is malformed.
    MeshData read(const std::string &path) const;

    // One Triangle per triangle of mesh, all with the given material.
    // Flat: m_Normals are the face normal. Smooth: m_Normals are the vertex normals
    // from computeSmoothNormals. m_Texcoords come from the file, or (0,0) without them.
    std::vector<Triangle> makeTriangles(const MeshData &mesh, ShadingType shading, const Material *material) const;

    // Per-vertex normals for smooth (Phong) shading: for every vertex, the normalised
    // sum of the unnormalised face normals (v1-v0)x(v2-v0) of the triangles that use
    // it (the area-weighted average). nVerts vertices verts[0..nVerts-1]; nTris
    // triangles, triangle i being vertices tris[3*i], tris[3*i+1], tris[3*i+2]
    // (counter-clockwise). normals[0..nVerts-1] arrive filled with zeros; write each one.
    // Written in assignment file MeshLoader.cpp.
    void computeSmoothNormals(int nVerts, const vec3 *verts, vec3 *normals, int nTris, const unsigned int *tris) const;
};
