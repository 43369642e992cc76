// 課題 1: TriangleMesh::hit と TriangleMesh::shadowHit (総当りによる交差判定)
// Assignment 1: TriangleMesh::hit and TriangleMesh::shadowHit (brute force)
#include "geometry/TriangleMesh.h"

bool TriangleMesh::hit(const Ray &r, Real tmin, Real tmax, HitRecord &record) const
{
    // BEGIN ASSIGNMENT TriangleMesh::hit
    Real closest = tmax;
    bool hitAnything = false;
    for (const Triangle &tri : m_Triangles) {
        HitRecord temp;
        if (tri.hit(r, tmin, closest, temp)) {
            closest = temp.m_ParamT;
            record = temp;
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
        // 遮らない三角形があれば光は届く
        if (!tri.shadowHit(r, tmin, tmax))
            return false;
    }
    return true;
    // END ASSIGNMENT TriangleMesh::shadowHit
}
