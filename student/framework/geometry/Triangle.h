// One triangle with per-vertex normals and texture coordinates.
#pragma once

#include "geometry/GeometricObject.h"

class Triangle : public GeometricObject
{
public:
    Triangle() = default;

    // A flat triangle: all three m_Normals are the face normal
    // normalize((v1 - v0) x (v2 - v0)), texcoords (0,0), (1,0), (0,1).
    Triangle(const vec3 &v0, const vec3 &v1, const vec3 &v2, const Material *material);

    // Nearest hit with tmin < t < tmax. Fills m_ParamT, m_HitPos, m_Normal
    // (interpolated from m_Normals), m_Texcoord (interpolated from m_Texcoords) and
    // m_pMaterial. Written in assignment file Triangle.cpp.
    bool hit(const Ray &r, Real tmin, Real tmax, HitRecord &record) const override;

    bool shadowHit(const Ray &r, Real tmin, Real tmax) const override;

    // The unit face normal, from the counter-clockwise vertex order (0 if degenerate).
    vec3 faceNormal() const;

    vec3 m_Vertices[3]{vec3(0), vec3(0), vec3(0)};  // counter-clockwise seen from the front
    vec3 m_Normals[3]{vec3(0), vec3(0), vec3(0)};   // vertex normals n0, n1, n2
    vec2 m_Texcoords[3]{vec2(0), vec2(0), vec2(0)}; // vertex texture coordinates
    const Material *m_pMaterial = nullptr;
};
