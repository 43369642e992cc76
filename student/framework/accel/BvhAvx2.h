// The BVH's AVX2 kernel (BvhAvx2.cpp): four doubles per instruction in the triangle
// test, eight floats in the box test (with FMA), on processors that have AVX2 and FMA. The program is built for every x86-64 processor; only the
// functions behind these calls use AVX2, and only after bvhAvx2Available() said yes.
#pragma once

#include "accel/Bvh.h"

// Whether this processor (and its operating system) runs AVX2 and FMA code; asked once.
bool bvhAvx2Available();

// BvhMesh::nearestHit and shadowHit on the AVX2 kernel (only where available).
bool bvhAvx2NearestHit(const BvhMesh &mesh, const Ray &r, Real tmin, Real tmax, MeshHit &hit);
bool bvhAvx2ShadowHit(const BvhMesh &mesh, const Ray &r, Real tmin, Real tmax);
