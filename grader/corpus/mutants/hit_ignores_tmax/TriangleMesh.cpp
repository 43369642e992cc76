// 課題 1: TriangleMesh::hit と TriangleMesh::shadowHit (総当りによる交差判定)
// Assignment 1: TriangleMesh::hit and TriangleMesh::shadowHit (brute force)
#include "geometry/TriangleMesh.h"

bool TriangleMesh::hit(const Ray &r, Real tmin, Real tmax, HitRecord &record) const
{
    // BEGIN ASSIGNMENT TriangleMesh::hit
    // 一番近い交点の t (最初はとても大きな値)
    Real nearest = std::numeric_limits<Real>::infinity();
    bool hit = false;
    for (const Triangle &triangle : m_Triangles) {
        HitRecord rec;
        if (triangle.hit(r, tmin, nearest, rec)) {
            nearest = rec.m_ParamT;
            record = rec;
            hit = true;
        }
    }
    (void)tmax;
    return hit;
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
