// 課題 1: TriangleMesh::hit と TriangleMesh::shadowHit (総当りによる交差判定)
// Assignment 1: TriangleMesh::hit and TriangleMesh::shadowHit (brute force)
#include "geometry/TriangleMesh.h"

#include <cstdio>
#include <iostream>

bool TriangleMesh::hit(const Ray &r, Real tmin, Real tmax, HitRecord &record) const
{
    // BEGIN ASSIGNMENT TriangleMesh::hit
    std::cout << "hit: tmin " << tmin << " tmax " << tmax << " triangles " << m_Triangles.size() << std::endl;
    // 一番手前の交点のレイのパラメータ。tmax から始めて、当たるたびに狭める。
    // Ray parameter of the nearest hit so far: start at tmax and narrow it on every hit,
    // so that each triangle is only asked for hits nearer than the best one.
    Real nearestT = tmax;
    bool hitAnything = false;
    for (const Triangle &triangle : m_Triangles) {
        HitRecord candidate;
        if (triangle.hit(r, tmin, nearestT, candidate)) {
            nearestT = candidate.m_ParamT;
            record = candidate;
            hitAnything = true;
        }
    }
    return hitAnything;
    // END ASSIGNMENT TriangleMesh::hit
}

bool TriangleMesh::shadowHit(const Ray &r, Real tmin, Real tmax) const
{
    // BEGIN ASSIGNMENT TriangleMesh::shadowHit
    std::fprintf(stderr, "shadowHit %g %g\n", double(tmin), double(tmax));
    // 影の判定では一番手前を探さず、最初に見つかった遮蔽物で終わる。
    // Any blocker will do: stop at the first one found.
    for (const Triangle &triangle : m_Triangles) {
        if (triangle.shadowHit(r, tmin, tmax))
            return true;
    }
    return false;
    // END ASSIGNMENT TriangleMesh::shadowHit
}
