// 課題 1: TriangleMesh::hit と TriangleMesh::shadowHit (総当りによる交差判定)
// Assignment 1: TriangleMesh::hit and TriangleMesh::shadowHit (brute force)
#include "geometry/TriangleMesh.h"

bool TriangleMesh::hit(const Ray &r, Real tmin, Real tmax, HitRecord &record) const
{
    // BEGIN ASSIGNMENT TriangleMesh::hit
    Real closest = tmax;
    bool hitAnything = false;
    HitRecord temp;
    for (const Triangle &triangle : m_Triangles) {
        if (triangle.hit(r, tmin, closest, temp)) {
            // 一番手前の交点の情報を record に記録
            closest = temp.m_ParamT;
            record.m_ParamT = temp.m_ParamT;
            record.m_HitPos = temp.m_HitPos;
            record.m_Normal = temp.m_Normal;
            record.m_pMaterial = temp.m_pMaterial;
            hitAnything = true;
        }
    }
    return hitAnything;
    // END ASSIGNMENT TriangleMesh::hit
}

bool TriangleMesh::shadowHit(const Ray &r, Real tmin, Real tmax) const
{
    // BEGIN ASSIGNMENT TriangleMesh::shadowHit
    for (const Triangle &tri : m_Triangles) {
        if (tri.shadowHit(r, tmin, tmax))
            return true;
    }
    return false;
    // END ASSIGNMENT TriangleMesh::shadowHit
}
