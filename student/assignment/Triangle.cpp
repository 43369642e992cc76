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
    // TODO: 頂点の法線ベクトル m_Normals[0], m_Normals[1], m_Normals[2] を
    //       重心座標 (alpha, beta, gamma) で補間して正規化し、record.m_Normal に入れよう (式 6)。
    //       Interpolate the vertex normals m_Normals[0..2] with the weights
    //       (alpha, beta, gamma), normalise, and store it in record.m_Normal (eq. 6).
    // TODO: テクスチャ座標 m_Texcoords[0..2] も同じ重みで線形補間し、record.m_Texcoord に入れよう。
    //       Interpolate m_Texcoords[0..2] with the same weights into record.m_Texcoord.
    //
    // いまは頂点 0 の値をそのまま使っている (フラットシェーディングならこれでも同じ見た目)。
    // For now the values of vertex 0 are used as they are (looks the same for flat shading).
    (void)alpha;
    (void)beta;
    (void)gamma;
    record.m_Normal = m_Normals[0];
    record.m_Texcoord = m_Texcoords[0];
    // END ASSIGNMENT Triangle::hit

    return true;
}
