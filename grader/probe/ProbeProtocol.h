// The bytes exchanged between ProbeClient (in the grader) and the probe program (around
// the submission's code). One run of the probe answers requests one after another
// until its stdin ends: each request comes on stdin as a frame (u32 length, then the
// request), each answer on fd 3 as the answer alone, whose length follows from the
// request (ProbeRequest::answerBytes()).
//
// All numbers are little-endian; Real (double) values travel as their IEEE-754 bits,
// so they arrive bit-exact.
//
//   request = "RLPQ" u32 version u32 kind payload
//     meshHit, meshShadowHit, triangleHit:
//       u32 nTriangles, nTriangles x triangle, u32 nQueries, nQueries x query
//         triangle = 9 f64 vertices, 9 f64 normals, 6 f64 texcoords, i32 material
//         query    = 3 f64 origin, 3 f64 direction, f64 tmin, f64 tmax
//       (triangleHit: exactly one triangle)
//     smoothNormals:
//       u32 nVertices, nVertices x 3 f64, u32 nIndices, nIndices x u32
//   answer = "RLPA" u32 version u32 kind u32 count, count x item
//     meshHit, triangleHit: item = u8 hit, f64 t, 3 f64 position, 3 f64 normal,
//                                  2 f64 texcoord, i32 material   (count = nQueries)
//     meshShadowHit:        item = u8 blocked                     (count = nQueries)
//     smoothNormals:        item = 3 f64 normal                   (count = nVertices)
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "probe/ProbeTypes.h"

constexpr uint32_t kProbeProtocolVersion = 2;

enum class ProbeQueryKind : uint32_t {
    MeshHit = 1,
    MeshShadowHit = 2,
    TriangleHit = 3,
    SmoothNormals = 4,
};

// The function a kind of query calls, e.g. "TriangleMesh::hit".
const char *probeFunctionName(ProbeQueryKind kind);

struct ProbeRequest
{
    ProbeQueryKind m_Kind = ProbeQueryKind::MeshHit;
    std::vector<TriangleSpec> m_Triangles; // hit kinds
    std::vector<RayQuery> m_Queries;       // hit kinds
    std::vector<vec3> m_Vertices;          // smoothNormals
    std::vector<unsigned int> m_Indices;   // smoothNormals: 3 per triangle

    // How many items the answer must hold.
    size_t answerCount() const;
    // The length of an answer to this request that begins with these bytes: 0 while its
    // header has not all come; the header's alone when it announces another kind or
    // count (decodeProbeAnswer then says what is wrong); else the header's and its items'.
    size_t answerLength(const std::string &begin) const;
};

struct ProbeAnswer
{
    ProbeQueryKind m_Kind = ProbeQueryKind::MeshHit;
    std::vector<HitAnswer> m_Hits; // meshHit, triangleHit
    std::vector<bool> m_Blocked;   // meshShadowHit
    std::vector<vec3> m_Normals;   // smoothNormals
};

// A request or answer that does not follow the format.
class ProbeProtocolError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

std::string encodeProbeRequest(const ProbeRequest &request);
// u32 length + encodeProbeRequest(request): what goes on the probe's stdin.
std::string frameProbeRequest(const ProbeRequest &request);
// Throws ProbeProtocolError.
ProbeRequest decodeProbeRequest(const std::string &bytes);

std::string encodeProbeAnswer(const ProbeAnswer &answer);
// Strict: the kind, the count and the size must match the request exactly, hit and
// blocked flags must be 0 or 1, and material ids must be ones the request used (or
// HitAnswer's special ids). Throws ProbeProtocolError.
ProbeAnswer decodeProbeAnswer(const std::string &bytes, const ProbeRequest &request);
