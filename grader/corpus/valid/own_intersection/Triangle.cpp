// 課題 3: Triangle::hit で法線ベクトルとテクスチャ座標を補間する (フォンシェーディング)
// Assignment 3: interpolate normals and texture coordinates in Triangle::hit (Phong shading)
#include "geometry/Triangle.h"

#include "geometry/TriangleIntersection.h"

#include <cmath>

bool Triangle::hit(const Ray &r, Real tmin, Real tmax, HitRecord &record) const
{
    // 自分で書いた交差判定: 平面との交点を求めてから、内外判定をする。
    const vec3 &v0 = m_Vertices[0];
    const vec3 &v1 = m_Vertices[1];
    const vec3 &v2 = m_Vertices[2];

    // 平面の法線 (長さは面積の 2 倍)。面積 0 の三角形には当たらない。
    vec3 n = glm::cross(v1 - v0, v2 - v0);
    const Real largest = glm::max(glm::abs(n.x), glm::max(glm::abs(n.y), glm::abs(n.z)));
    if (largest == 0)
        return false;
    // とても小さい/大きい三角形でも下の積が桁あふれしないよう、n を 2 の累乗倍して
    // 成分を 1 程度にそろえる (2 の累乗倍なら丸め誤差が出ない)
    int exponent = 0;
    std::frexp(largest, &exponent);
    n *= std::ldexp(Real(1), -exponent);

    // 平面 dot(n, x - v0) = 0 とレイの交点。レイが平面に平行なら当たらない。
    const Real denom = glm::dot(n, r.m_Direction);
    if (denom == 0)
        return false;
    const Real t = glm::dot(n, v0 - r.m_Origin) / denom;
    if (!(t > tmin && t < tmax))
        return false;
    const vec3 p = r.at(t);

    // 内外判定: p と各辺でできる三角形の (符号付き) 面積。図 3 の A0, A1, A2。
    // A0 は v0 の向かい側 (p, v1, v2)、A1 は (p, v2, v0)、A2 は (p, v0, v1)。
    const Real a0 = glm::dot(glm::cross(v1 - p, v2 - p), n);
    const Real a1 = glm::dot(glm::cross(v2 - p, v0 - p), n);
    const Real a2 = glm::dot(glm::cross(v0 - p, v1 - p), n);
    if (a0 < 0 || a1 < 0 || a2 < 0)
        return false;

    // 重心座標は面積の比 (三角形全体の面積で割る)
    const Real area = glm::dot(glm::cross(v1 - v0, v2 - v0), n);
    const Real alpha = a0 / area;
    const Real beta = a1 / area;
    const Real gamma = a2 / area;

    record.m_ParamT = t;
    record.m_HitPos = p;
    record.m_pMaterial = m_pMaterial;

    // BEGIN ASSIGNMENT Triangle::hit
    vec3 normal = alpha * m_Normals[0] + beta * m_Normals[1] + gamma * m_Normals[2];
    const Real len = glm::length(normal);
    if (len > 0)
        record.m_Normal = normal / len;
    else
        record.m_Normal = faceNormal();
    record.m_Texcoord = alpha * m_Texcoords[0] + beta * m_Texcoords[1] + gamma * m_Texcoords[2];
    // END ASSIGNMENT Triangle::hit

    return true;
}
