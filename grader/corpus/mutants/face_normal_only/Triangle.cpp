// 課題 3: Triangle::hit で法線ベクトルとテクスチャ座標を補間する (フォンシェーディング)
// Assignment 3: interpolate normals and texture coordinates in Triangle::hit (Phong shading)
#include "geometry/Triangle.h"

#include "geometry/TriangleIntersection.h"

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
    // 法線は三角形の面法線
    record.m_Normal = faceNormal();
    record.m_Texcoord = alpha * m_Texcoords[0] + beta * m_Texcoords[1] + gamma * m_Texcoords[2];
    // END ASSIGNMENT Triangle::hit

    return true;
}
