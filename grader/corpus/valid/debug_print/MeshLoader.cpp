// 課題 2: MeshLoader::computeSmoothNormals (スムースシェーディングのための頂点法線)
// Assignment 2: MeshLoader::computeSmoothNormals (vertex normals for smooth shading)
#include "geometry/MeshLoader.h"

#include <iostream>
#include <vector>

using std::vector;

void MeshLoader::computeSmoothNormals(int nVerts, const vec3 *verts, vec3 *normals, int nTris,
                                      const unsigned int *tris) const
{
    vec3 *faceNormals = new vec3[nTris]; // 各三角形の面法線ベクトルを格納
    // 各頂点について、その頂点を含む三角形のインデックスを格納
    vector<int> *vertexFace = new vector<int>[nVerts];

    // computing face normals and areas
    for (int tri = 0; tri < nTris; tri++) {
        // BEGIN ASSIGNMENT face-normals
        const unsigned int i0 = tris[3 * tri], i1 = tris[3 * tri + 1], i2 = tris[3 * tri + 2];
        // 正規化しない外積: 長さが面積の 2 倍なので、和が面積の重み付き平均になる (式 5)。
        // The unnormalised cross product: its length is twice the area, so the sum
        // below is the area-weighted average of eq. (5). Zero-area triangles add 0.
        faceNormals[tri] = glm::cross(verts[i1] - verts[i0], verts[i2] - verts[i0]);
        vertexFace[i0].push_back(tri);
        vertexFace[i1].push_back(tri);
        vertexFace[i2].push_back(tri);
        // END ASSIGNMENT face-normals
    }

    // computing vertex normals by averaging face normals
    for (int v = 0; v < nVerts; v++) {
        // BEGIN ASSIGNMENT vertex-normals
        std::cout << "vertex " << v << ": " << vertexFace[v].size() << " triangles" << std::endl;
        vec3 sum(0);
        for (int tri : vertexFace[v])
            sum += faceNormals[tri];
        const Real length = glm::length(sum);
        // どの三角形にも使われない頂点 (または面法線が打ち消し合う頂点) は 0 ベクトル。
        // A vertex that no triangle uses (or whose face normals cancel) gets the zero vector.
        normals[v] = length > 0 ? sum / length : vec3(0);
        // END ASSIGNMENT vertex-normals
    }

    delete[] faceNormals;
    delete[] vertexFace;
}
