// 課題 1: TriangleMesh::hit と TriangleMesh::shadowHit (総当りによる交差判定)
// Assignment 1: TriangleMesh::hit and TriangleMesh::shadowHit (brute force)
#include "geometry/TriangleMesh.h"

bool TriangleMesh::hit(const Ray &r, Real tmin, Real tmax, HitRecord &record) const
{
    // BEGIN ASSIGNMENT TriangleMesh::hit
    // 一番手前の三角形の番号だけ覚えておき、最後にもう一度その三角形で record を埋める
    int nearest = -1;
    Real closest = tmax;
    for (size_t i = 0; i < m_Triangles.size(); i++) {
        HitRecord temp;
        if (m_Triangles[i].hit(r, tmin, closest, temp)) {
            closest = temp.m_ParamT;
            nearest = (int)i;
        }
    }
    if (nearest < 0)
        return false;
    return m_Triangles[nearest].hit(r, tmin, tmax, record);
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
