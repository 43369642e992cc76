// 課題 1: TriangleMesh::hit と TriangleMesh::shadowHit (総当りによる交差判定)
// Assignment 1: TriangleMesh::hit and TriangleMesh::shadowHit (brute force)
#include "geometry/TriangleMesh.h"

bool TriangleMesh::hit(const Ray &r, Real tmin, Real tmax, HitRecord &record) const
{
    // BEGIN ASSIGNMENT TriangleMesh::hit
    Real closest = tmax;
    bool hitAnything = false;
    for (const Triangle &tri : m_Triangles) {
        // 当たれば record に交点の情報が入る
        if (tri.hit(r, tmin, tmax, record)) {
            if (record.m_ParamT < closest) {
                closest = record.m_ParamT;
                hitAnything = true;
            }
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
