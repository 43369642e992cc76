#include "probe/ProbeTypes.h"

TriangleSpec TriangleSpec::flat(const vec3 &v0, const vec3 &v1, const vec3 &v2, int material)
{
    TriangleSpec t;
    t.m_Vertices[0] = v0;
    t.m_Vertices[1] = v1;
    t.m_Vertices[2] = v2;
    // As the framework's Triangle(v0, v1, v2, material) computes it.
    const vec3 n = glm::cross(v1 - v0, v2 - v0);
    const Real length = glm::length(n);
    const vec3 face = length > 0 ? n / length : vec3(0);
    for (vec3 &normal : t.m_Normals)
        normal = face;
    t.m_Texcoords[0] = vec2(0, 0);
    t.m_Texcoords[1] = vec2(1, 0);
    t.m_Texcoords[2] = vec2(0, 1);
    t.m_Material = material;
    return t;
}
