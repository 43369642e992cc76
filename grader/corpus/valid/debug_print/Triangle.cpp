// 課題 3: Triangle::hit で法線ベクトルとテクスチャ座標を補間する (フォンシェーディング)
// Assignment 3: interpolate normals and texture coordinates in Triangle::hit (Phong shading)
#include "geometry/Triangle.h"

#include "geometry/TriangleIntersection.h"

#include <cstdio>

bool Triangle::hit(const Ray &r, Real tmin, Real tmax, HitRecord &record) const
{
    // レイと三角形の交差判定 (「三角形とレイの交差判定」で作ったもの)
    // The ray-triangle test itself (from the chapter on ray-triangle intersection).
    TriangleIntersection isect;
    if (!intersectTriangle(r, m_Vertices[0], m_Vertices[1], m_Vertices[2], tmin, tmax, isect))
        return false;

    // 重心座標 (alpha, beta, gamma): 交点 p = alpha*v0 + beta*v1 + gamma*v2
    // Barycentric coordinates of the hit point p = alpha*v0 + beta*v1 + gamma*v2.
    const Real alpha = isect.m_Alpha;
    const Real beta = isect.m_Beta;
    const Real gamma = isect.m_Gamma;

    record.m_ParamT = isect.m_ParamT;
    record.m_HitPos = r.at(isect.m_ParamT);
    record.m_pMaterial = m_pMaterial;

    // BEGIN ASSIGNMENT Triangle::hit
    std::printf("Triangle::hit alpha=%f beta=%f gamma=%f\n", double(alpha), double(beta), double(gamma));
    // 式 (6): 重心座標で補間した法線を正規化する。
    // Eq. (6): the normal interpolated with the barycentric weights, normalised.
    const vec3 n = alpha * m_Normals[0] + beta * m_Normals[1] + gamma * m_Normals[2];
    const Real length = glm::length(n);
    // 補間結果の長さが 0 になるのは頂点法線が打ち消し合うときだけ: 面法線を使う。
    // A zero-length result only happens when the vertex normals cancel: use the face normal.
    record.m_Normal = length > 0 ? n / length : faceNormal();
    record.m_Texcoord = alpha * m_Texcoords[0] + beta * m_Texcoords[1] + gamma * m_Texcoords[2];
    // END ASSIGNMENT Triangle::hit

    return true;
}
