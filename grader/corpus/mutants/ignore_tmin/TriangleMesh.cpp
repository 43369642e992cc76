// 課題 1: TriangleMesh::hit と TriangleMesh::shadowHit (総当りによる交差判定)
// Assignment 1: TriangleMesh::hit and TriangleMesh::shadowHit (brute force)
#include "geometry/TriangleMesh.h"

bool TriangleMesh::hit(const Ray &r, Real tmin, Real tmax, HitRecord &record) const
{
    // BEGIN ASSIGNMENT TriangleMesh::hit
    Real closest = tmax;
    bool found = false;
    HitRecord temp;
    for (size_t i = 0; i < m_Triangles.size(); i++) {
        // レイのパラメータは正なので 0 から
        if (m_Triangles[i].hit(r, 0, closest, temp)) {
            closest = temp.m_ParamT;
            record = temp;
            found = true;
        }
    }
    (void)tmin;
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
