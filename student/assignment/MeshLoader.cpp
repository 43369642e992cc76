// 課題 2: MeshLoader::computeSmoothNormals (スムースシェーディングのための頂点法線)
// Assignment 2: MeshLoader::computeSmoothNormals (vertex normals for smooth shading)
#include "geometry/MeshLoader.h"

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
        // TODO: fill here
        // 三角形 tri の頂点インデックスは tris[3*tri], tris[3*tri+1], tris[3*tri+2]。
        //     (the vertex indices of triangle tri)
        // 面の法線ベクトル (v1 - v0) x (v2 - v0) を faceNormals[tri] に入れよう。
        //     正規化しない: 長さが面積の 2 倍なので、足すと面積の重み付き平均になる (式 5)。
        //     (store the face normal in faceNormals[tri]; do NOT normalise it: its length
        //      is twice the area, so summing these gives the area-weighted average, eq. 5)
        // 3 つの頂点それぞれに vertexFace[頂点].push_back(tri) で三角形を登録しよう。
        //     (register the triangle with each of its three vertices)
        (void)verts;
        (void)tris;
        // END ASSIGNMENT face-normals
    }

    // computing vertex normals by averaging face normals
    for (int v = 0; v < nVerts; v++) {
        // BEGIN ASSIGNMENT vertex-normals
        // TODO: fill here
        // vertexFace[v] に入っている三角形の faceNormals を足し合わせ、正規化して normals[v] に入れよう。
        //     (sum faceNormals of the triangles in vertexFace[v], normalise, store in normals[v])
        // 和の長さが 0 のとき (どの三角形にも使われない頂点など) は normals[v] = vec3(0) にしよう。
        //     (if the sum has length 0, e.g. a vertex no triangle uses, set normals[v] = vec3(0))
        (void)normals;
        // END ASSIGNMENT vertex-normals
    }

    delete[] faceNormals;
    delete[] vertexFace;
}
