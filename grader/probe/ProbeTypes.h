// What the grader and a submission's probe exchange, as values: the triangles and rays
// a hidden test asks about and what the submission's code answered. ProbeClient.h (the
// hidden tests' side) and ProbeProtocol.h (the bytes on the wire) both speak in them.
#pragma once

#include "core/Ray.h"

// One triangle as the probe builds it (a Triangle with these members set).
struct TriangleSpec
{
    vec3 m_Vertices[3]{vec3(0), vec3(0), vec3(0)};
    vec3 m_Normals[3]{vec3(0), vec3(0), vec3(0)};
    vec2 m_Texcoords[3]{vec2(0), vec2(0), vec2(0)};
    int m_Material = 0; // the probe gives each distinct id >= 0 its own Material object;
                        // HitAnswer::kNullMaterial (-1): m_pMaterial = nullptr

    // A flat triangle (face normal at every vertex, texcoords (0,0),(1,0),(0,1)).
    static TriangleSpec flat(const vec3 &v0, const vec3 &v1, const vec3 &v2, int material = 0);
};

struct RayQuery
{
    Ray m_Ray;
    Real m_Tmin = 0;
    Real m_Tmax = 1e30;
};

// What a hit function returned, with the record's material pointer mapped back to
// the id of the TriangleSpec it came from.
struct HitAnswer
{
    static constexpr int kNullMaterial = -1;    // record.m_pMaterial was nullptr
    static constexpr int kForeignMaterial = -2; // a pointer the probe never handed out
    static constexpr int kUnsetMaterial = -3;   // still the probe's placeholder from before the call

    // Before each call the probe fills every field of the HitRecord it passes with this
    // value (and m_pMaterial with a placeholder): a field that still holds it afterwards
    // was not written by the submission.
    static constexpr Real kUnsetValue = -7777.0;

    bool m_Hit = false;
    Real m_ParamT = 0;
    vec3 m_HitPos{0};
    vec3 m_Normal{0};
    vec2 m_Texcoord{0};
    int m_Material = kNullMaterial;
};
