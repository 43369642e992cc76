#include "accel/AcceleratedMesh.h"

bool AcceleratedMesh::hit(const Ray &r, Real tmin, Real tmax, HitRecord &record) const
{
    MeshHit nearest;
    if (!nearestHit(r, tmin, tmax, nearest))
        return false;
    // The triangle's own hit() repeats the same test (same t) and adds the shading.
    return m_Triangles[nearest.m_Triangle].hit(r, tmin, tmax, record);
}
