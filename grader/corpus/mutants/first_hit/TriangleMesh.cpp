// 課題 1: TriangleMesh::hit と TriangleMesh::shadowHit (総当りによる交差判定)
// Assignment 1: TriangleMesh::hit and TriangleMesh::shadowHit (brute force)
#include "geometry/TriangleMesh.h"

bool TriangleMesh::hit(const Ray &r, Real tmin, Real tmax, HitRecord &record) const
{
    // BEGIN ASSIGNMENT TriangleMesh::hit
    // 三角形を順番に調べて、当たったらそれを返す
    for (const Triangle &triangle : m_Triangles) {
        if (triangle.hit(r, tmin, tmax, record))
            return true;
    }
    return false;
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
