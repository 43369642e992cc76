// The parts of Triangle that are not part of the assignment
// (Triangle::hit is in assignment/Triangle.cpp).
#include "geometry/Triangle.h"

#include "geometry/TriangleIntersection.h"

Triangle::Triangle(const vec3 &v0, const vec3 &v1, const vec3 &v2, const Material *material)
    : m_Vertices{v0, v1, v2}, m_Texcoords{vec2(0, 0), vec2(1, 0), vec2(0, 1)}, m_pMaterial(material)
{
    const vec3 n = faceNormal();
    m_Normals[0] = m_Normals[1] = m_Normals[2] = n;
}

bool Triangle::shadowHit(const Ray &r, Real tmin, Real tmax) const
{
    TriangleIntersection isect;
    return intersectTriangle(r, m_Vertices[0], m_Vertices[1], m_Vertices[2], tmin, tmax, isect);
}

vec3 Triangle::faceNormal() const
{
    const vec3 n = glm::cross(m_Vertices[1] - m_Vertices[0], m_Vertices[2] - m_Vertices[0]);
    const Real len = glm::length(n);
    return len > 0 ? n / len : vec3(0);
}
