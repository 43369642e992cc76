// What the four hidden test files share: running the submission through the probe (a
// ProbeFailure becomes a failed test with a clear message, never an uncaught
// exception), building triangles and rays, and judging answers against the oracle. A
// judgement is a Diagnosis (Diagnosis.h); Messages.h words it in the student's language.
//
// Tolerances. The submission may compute in double or in float, with Moller-Trumbore
// or with a plane-and-inside test: all of these are correct. So
//   - a ray parameter t matches when |t - expected| <= 1e-5 * max(1, |expected|)
//     (float carries about 7 significant digits; 1e-5 leaves a margin of 100);
//   - a hit point matches when it is within 1e-5 * max(1, |origin| + |t * direction|);
//   - a unit vector (normal) matches within 1e-4, a texcoord within 1e-4 (both are
//     of size about 1, and float rounding in a normalisation is about 1e-7);
//   - a ray that passes within 1e-5 (in barycentric terms) of an edge, within the t
//     tolerance of tmin or tmax, or at less than about 1 degree to a triangle's plane,
//     may hit it or not: both answers are accepted there (random tests only; the
//     hand-made scenes keep their rays at least 1e-3 away from every edge).
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "Diagnosis.h"
#include "Feedback.h"
#include "Oracle.h"
#include "probe/ProbeClient.h"

namespace hidden {

constexpr Real kInf = 1e30; // "no upper bound" (what the framework's renderer passes is similar)
constexpr Real kNormalTol = 1e-4;
constexpr Real kTexTol = 1e-4;

// A diagnosis as text in the student's language (Messages.h).
std::string text(const Diagnosis &d);

// ---------------------------------------------------------------------------
// Running the submission. Each returns false (after recording a failed assertion that
// says what happened) when the submission's program did not answer; `what` names the
// test input in the student's language.

bool runMeshHit(const std::vector<TriangleSpec> &mesh, const std::vector<RayQuery> &queries,
                std::vector<HitAnswer> &answers, const std::string &what);
bool runShadowHit(const std::vector<TriangleSpec> &mesh, const std::vector<RayQuery> &queries,
                  std::vector<bool> &answers, const std::string &what);
bool runTriangleHit(const TriangleSpec &triangle, const std::vector<RayQuery> &queries, std::vector<HitAnswer> &answers,
                    const std::string &what);
bool runSmoothNormals(const std::vector<vec3> &verts, const std::vector<unsigned int> &tris, std::vector<vec3> &normals,
                      const std::string &what);

// ---------------------------------------------------------------------------
// Building the input.

// A texcoord that labels triangle `id` (the same at its three vertices).
vec2 tagOf(int id);

// A triangle for the TriangleMesh tests: its unit face normal (0 for no area) at all
// three vertices, the texcoord tagOf(id) at all three vertices, material id. Whatever
// the submission's Triangle::hit does with the weights (assignment 3), a hit on it
// then reports exactly this normal and texcoord, so the mesh tests depend only on
// TriangleMesh.cpp.
TriangleSpec meshTri(const vec3 &v0, const vec3 &v1, const vec3 &v2, int id);

RayQuery query(const vec3 &origin, const vec3 &direction, Real tmin = 0, Real tmax = kInf);

// A large meshTri in the plane z = z0 + a (x - cx) + b (y - cy) whose footprint seen
// along z, the triangle (cx-3s, cy-3s), (cx+6s, cy-3s), (cx-3s, cy+6s), contains the
// square |x - cx| <= s, |y - cy| <= s with a margin of at least s. Counter-clockwise
// seen from above (normal up) unless `down`.
TriangleSpec slab(Real cx, Real cy, Real s, Real z0, Real a, Real b, bool down, int id);

// The horizontal meshTri (-1,-1,z), (3,-1,z), (-1,3,z) (facing up unless `down`). Its
// edges (4,0,0) and (0,4,0) make every step of Moller-Trumbore and of a plane test
// exact, in double and in float, for rays from (0.25, 0.25, 0) along z with
// power-of-two lengths and z a small integer: t comes out exactly, so tests that put
// tmin or tmax exactly on a hit are exact too.
TriangleSpec horizontalTri(Real z, int id, bool down = false);

// The ids of a mesh in list order, for the messages ("3, 1, 2").
std::string idList(const std::vector<TriangleSpec> &mesh, size_t max = 12);

// ---------------------------------------------------------------------------
// Judging TriangleMesh::hit.

// What a correct TriangleMesh::hit may return for one query: false (when m_MissOk),
// or the complete record of one of the triangles with these ids.
struct Acceptable
{
    bool m_MissOk = false;
    std::vector<int> m_Ids;
};

Acceptable hitOf(std::vector<int> ids); // one of these triangles (a tie when several)
Acceptable noHit();
// Decided by the oracle (nearest clear hit; near-ties and near-edge cases accepted
// both ways).
Acceptable oracleAcceptable(const std::vector<TriangleSpec> &mesh, const RayQuery &q);

// Correct when the answer is acceptable; otherwise what was expected, what came back,
// and the mistake it looks like.
Diagnosis judgeMeshHit(const std::vector<TriangleSpec> &mesh, const RayQuery &q, const HitAnswer &got,
                       const Acceptable &want);

// Runs every query of one mesh, judges each answer, and records one failure per mesh
// that quotes the first few wrong answers (at most `maxReported`) and how many were
// wrong. `what` describes the mesh. Returns the number of wrong answers (or -1 when
// the probe failed).
int checkMeshHits(const std::vector<TriangleSpec> &mesh, const std::vector<RayQuery> &queries,
                  const std::vector<Acceptable> &wants, const std::string &what, int maxReported = 3);

// ---------------------------------------------------------------------------
// Judging TriangleMesh::shadowHit.

// The oracle's answer: 1 blocked, 0 not blocked, -1 either is right (near an edge).
int oracleBlocked(const std::vector<TriangleSpec> &mesh, const RayQuery &q);

// Correct when got is right for want (1 must be blocked, 0 must not, -1 either);
// otherwise why not. why: the test's own words for the expected answer ("" for none).
Diagnosis judgeShadowHit(const std::vector<TriangleSpec> &mesh, const RayQuery &q, int want, bool got,
                         const std::string &why);

// Runs the queries and records one failure quoting the first wrong answers.
// wants[i]: 1 must be blocked, 0 must not, -1 either. why[i] (optional) says why in
// the student's language.
int checkShadowHits(const std::vector<TriangleSpec> &mesh, const std::vector<RayQuery> &queries,
                    const std::vector<int> &wants, const std::vector<std::string> &why, const std::string &what,
                    int maxReported = 3);

// ---------------------------------------------------------------------------
// Judging computeSmoothNormals.

// What the oracle knows about the vertex normals of a mesh.
struct NormalFacts
{
    std::vector<vec3> m_Expected;     // area-weighted and normalised ((0,0,0) where the sum is 0)
    std::vector<Real> m_LengthOfSum;  // |sum of the face normals| per vertex
    std::vector<Real> m_SumOfLengths; // sum of their lengths (to tell where they cancel)
    std::vector<vec3> m_Plain;        // the plain average of the unit face normals (a mistake)
};
NormalFacts normalFacts(const std::vector<vec3> &verts, const std::vector<unsigned int> &tris);

// Whether got is right for vertex v, whose normal should be expected (within kNormalTol;
// where the faces cancel, any finite normal of length 0 or 1).
bool normalAccepted(const NormalFacts &facts, size_t v, const vec3 &got, const vec3 &expected);

// Correct when normalAccepted; otherwise what was expected, what came back, and the
// mistake it looks like.
Diagnosis judgeVertexNormal(const std::vector<vec3> &verts, const std::vector<unsigned int> &tris,
                            const NormalFacts &facts, size_t v, const vec3 &got, const vec3 &expected);

// Compares got with expected vertex by vertex (expected: hand-worked, or from the
// oracle when empty) and records one failure quoting the first wrong vertices with a
// hint. The oracle also checks a hand-worked expectation (a mistake there is the
// grader's, and says so).
int checkNormals(const std::vector<vec3> &verts, const std::vector<unsigned int> &tris, const std::vector<vec3> &got,
                 const std::vector<vec3> &expected, const std::string &what, int maxReported = 3);

// ---------------------------------------------------------------------------
// Judging Triangle::hit's interpolation.

// Correct when the answer is right for this triangle and query (expected values from
// the oracle's barycentric coordinates), otherwise what is wrong and why.
Diagnosis judgeTriangleHit(const TriangleSpec &tri, const RayQuery &q, const HitAnswer &got);

int checkTriangleHits(const TriangleSpec &tri, const std::vector<RayQuery> &queries, const std::string &what,
                      int maxReported = 3);

// A ray that meets the triangle at t = 1 at the point with barycentric coordinates
// (alpha, beta, gamma): it starts at that point + offset and has direction -offset.
RayQuery rayToBary(const TriangleSpec &tri, Real alpha, Real beta, Real gamma, const vec3 &offset);

} // namespace hidden
