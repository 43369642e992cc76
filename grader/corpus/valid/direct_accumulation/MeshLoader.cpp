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
        // faceNormals と vertexFace は使わず、頂点の法線に直接足し込む
        // (normals は 0 で初期化されて渡される)
        const unsigned int i0 = tris[3*tri], i1 = tris[3*tri+1], i2 = tris[3*tri+2];
        const vec3 n = glm::cross(verts[i1] - verts[i0], verts[i2] - verts[i0]);
        normals[i0] += n;
        normals[i1] += n;
        normals[i2] += n;
        // END ASSIGNMENT face-normals
    }

    // computing vertex normals by averaging face normals
    for (int v=0; v<nVerts; v++)
    {
        // BEGIN ASSIGNMENT vertex-normals
        const Real len = glm::length(normals[v]);
        if (len > 0)
            normals[v] /= len;
        else
            normals[v] = vec3(0);
        // END ASSIGNMENT vertex-normals
    }

    delete [] faceNormals;
    delete [] vertexFace;
}
