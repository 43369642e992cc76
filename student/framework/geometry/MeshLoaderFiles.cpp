// The parts of MeshLoader that are not part of the assignment
// (computeSmoothNormals is in assignment/MeshLoader.cpp).
#include "geometry/MeshLoader.h"

#include <algorithm>
#include <cctype>
#include <climits>
#include <stdexcept>

#include "core/InputError.h"
#include "mesh/ObjReader.h"
#include "mesh/PlyReader.h"

namespace {

std::string lowerExtension(const std::string &path)
{
    const size_t slash = path.find_last_of("/\\");
    const size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
        return "";
    std::string ext = path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

} // namespace

MeshData MeshLoader::read(const std::string &path) const
{
    const std::string ext = lowerExtension(path);
    if (ext == "obj")
        return readObj(path);
    if (ext == "ply")
        return readPly(path);
    throw InputError(SourcePos{path},
                     Text{"unsupported mesh format '.{ext}'; expected a .obj or .ply file",
                          "'.{ext}' はメッシュの形式として扱えません。.obj か .ply のファイルを指定してください"},
                     {{"ext", ext}});
}

std::vector<Triangle> MeshLoader::makeTriangles(const MeshData &mesh, ShadingType shading,
                                                const Material *material) const
{
    const size_t nTris = mesh.numTriangles();
    const size_t nVerts = mesh.m_Positions.size();
    // computeSmoothNormals takes int counts (the handout's signature).
    if (nVerts > static_cast<size_t>(INT_MAX) || nTris > static_cast<size_t>(INT_MAX))
        throw std::length_error("mesh too large: " + std::to_string(nTris) + " triangles, " + std::to_string(nVerts) +
                                " vertices (at most 2^31-1 each)");

    // Vertex normals start as zero so that an unfinished computeSmoothNormals leaves
    // defined values behind.
    std::vector<vec3> vertexNormals;
    if (shading == ShadingType::Smooth) {
        vertexNormals.assign(nVerts, vec3(0));
        computeSmoothNormals(static_cast<int>(nVerts), mesh.m_Positions.data(), vertexNormals.data(),
                             static_cast<int>(nTris), mesh.m_Indices.data());
    }

    const bool hasTexcoords = mesh.m_CornerTexcoords.size() == mesh.m_Indices.size();
    std::vector<Triangle> triangles;
    triangles.reserve(nTris);
    for (size_t i = 0; i < nTris; i++) {
        const unsigned int *idx = &mesh.m_Indices[3 * i];
        Triangle tri(mesh.m_Positions[idx[0]], mesh.m_Positions[idx[1]], mesh.m_Positions[idx[2]], material);
        for (int k = 0; k < 3; k++) {
            if (shading == ShadingType::Smooth)
                tri.m_Normals[k] = vertexNormals[idx[k]];
            tri.m_Texcoords[k] = hasTexcoords ? mesh.m_CornerTexcoords[3 * i + k] : vec2(0);
        }
        triangles.push_back(tri);
    }
    return triangles;
}
