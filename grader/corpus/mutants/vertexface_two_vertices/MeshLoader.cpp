// 課題 2: MeshLoader::computeSmoothNormals (スムースシェーディングのための頂点法線)
// Assignment 2: MeshLoader::computeSmoothNormals (vertex normals for smooth shading)
#include "geometry/MeshLoader.h"

#include <vector>

using std::vector;

void MeshLoader::computeSmoothNormals(int nVerts, const vec3 *verts,
    vec3 *normals, int nTris, const unsigned int *tris) const
{
    vec3 *faceNormals = new vec3[ nTris ]; // 各三角形の面法線ベクトルを格納
    // 各頂点について、その頂点を含む三角形のインデックスを格納
    vector<int> *vertexFace = new vector<int>[ nVerts ];

    // computing face normals and areas
    for (int tri=0; tri<nTris; tri++)
    {
        // BEGIN ASSIGNMENT face-normals
        const unsigned int *idx = &tris[3*tri];
        faceNormals[tri] = glm::cross(verts[idx[1]] - verts[idx[0]], verts[idx[2]] - verts[idx[0]]);
        // 三角形を頂点に登録
        for (int k = 0; k < 2; k++)
            vertexFace[idx[k]].push_back(tri);
        // END ASSIGNMENT face-normals
    }

    // computing vertex normals by averaging face normals
    for (int v=0; v<nVerts; v++)
    {
        // BEGIN ASSIGNMENT vertex-normals
        vec3 sum(0);
        for (size_t k = 0; k < vertexFace[v].size(); k++)
            sum += faceNormals[vertexFace[v][k]];
        if (glm::length(sum) > 0)
            normals[v] = glm::normalize(sum);
        else
            normals[v] = vec3(0);
        // END ASSIGNMENT vertex-normals
    }

    delete [] faceNormals;
    delete [] vertexFace;
}
