// 課題 1: TriangleMesh::hit と TriangleMesh::shadowHit (総当りによる交差判定)
// Assignment 1: TriangleMesh::hit and TriangleMesh::shadowHit (brute force)
#include "geometry/TriangleMesh.h"

bool TriangleMesh::hit(const Ray &r, Real tmin, Real tmax, HitRecord &record) const
{
    // BEGIN ASSIGNMENT TriangleMesh::hit
    // 交点でのレイのパラメータを記録する変数
    Real closest = tmax;
    bool found = false;
    HitRecord temp;
    for (const Triangle &triangle : m_Triangles) {
        // レイが交差 && すでに記録したパラメータより小さい
        if (triangle.hit(r, tmin, tmax, temp) && temp.m_ParamT < closest) {
            closest = temp.m_ParamT;
            record = temp;
            found = true;
        }
    }
    return found;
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
