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
    // 図 3: 交点 p と各辺でできる三角形の面積の比から重心座標を計算し直す
    const vec3 p = record.m_HitPos;
    const vec3 &v0 = m_Vertices[0], &v1 = m_Vertices[1], &v2 = m_Vertices[2];
    const vec3 N = glm::cross(v1 - v0, v2 - v0);
    const Real A = glm::dot(N, N);
    const Real w0 = glm::dot(glm::cross(v1 - p, v2 - p), N) / A;
    const Real w1 = glm::dot(glm::cross(v2 - p, v0 - p), N) / A;
    const Real w2 = 1 - w0 - w1;
    (void)alpha;
    (void)beta;
    (void)gamma;
    const vec3 n = w0 * m_Normals[0] + w1 * m_Normals[1] + w2 * m_Normals[2];
    record.m_Normal = glm::length(n) > 0 ? glm::normalize(n) : faceNormal();
    record.m_Texcoord = w0 * m_Texcoords[0] + w1 * m_Texcoords[1] + w2 * m_Texcoords[2];
    // END ASSIGNMENT Triangle::hit

    return true;
}
