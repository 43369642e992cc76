// Public tests of assignment 2: MeshLoader::computeSmoothNormals
// (student/assignment/MeshLoader.cpp), eqs. (1)-(5) of the handout: the normal of a vertex is
//
//   n0 = sum_j (v1^j - v0) x (v2^j - v0) / | sum_j (v1^j - v0) x (v2^j - v0) |
//
// over the triangles j that use it, i.e. the average of the face normals weighted by
// the triangles' areas. Like MeshLoader::makeTriangles, the tests hand it an array of
// normals filled with zeros.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "TestMessages.h"
#include "geometry/MeshLoader.h"

namespace {

// Loose enough for an answer computed in float (about 1e-7 relative), tight enough
// that every real mistake (a wrong weight, a missing normalisation) is far outside.
const Real kTol = 1e-5;
const Real kPi = 3.14159265358979323846;

// Whether every normal is still (0,0,0), as makeTriangles hands them over: what
// computeSmoothNormals leaves behind while its TODOs are open. A real attempt, even a
// wrong one, writes something into the normals of the vertices that triangles use.
bool allZero(const std::vector<vec3> &normals)
{
    for (const vec3 &n : normals)
        if (n != vec3(0))
            return false;
    return true;
}

// " Are the TODOs ... filled in?" after a wrong normal, when all of normals are untouched.
std::string todo(const std::vector<vec3> &normals)
{
    return todoHint(allZero(normals), kMeshLoaderFile, "computeSmoothNormals", kAreTheTodosFilledIn);
}

// Runs computeSmoothNormals on verts/tris and returns the normals (zero-initialised
// before the call, as makeTriangles does).
std::vector<vec3> smoothNormals(const std::vector<vec3> &verts, const std::vector<unsigned int> &tris)
{
    std::vector<vec3> normals(verts.size(), vec3(0));
    MeshLoader().computeSmoothNormals(static_cast<int>(verts.size()), verts.data(), normals.data(),
                                      static_cast<int>(tris.size() / 3), tris.data());
    return normals;
}

// Hints for a wrong vertex normal, as the next sentence of a message ("" for none).
std::string diagnose(const vec3 &got)
{
    const Real len = glm::length(got);
    if (len == 0)
        return nextSentence(
            say(Text{"It is (0,0,0): nothing was written to normals[v] for a vertex that triangles use.",
                     "(0,0,0) のままです: 三角形が使う頂点なのに normals[v] に何も書き込まれていません。"}));
    if (std::abs(len - 1) > 1e-6)
        return nextSentence(
            say(Text{"It is not unit length: normalise the sum.", "長さが 1 ではありません: 和を正規化しよう。"}));
    return "";
}

void expectNormal(const std::vector<vec3> &normals, int v, const vec3 &expected, const std::string &what)
{
    const vec3 got = normals[v];
    EXPECT_LT(glm::length(got - expected), kTol)
        << say(Text{"{what}: normals[{v}] should be {expected}, but it is {got}.{hint}{todo}",
                    "{what}: normals[{v}] は {expected} のはずが {got} です。{hint}{todo}"},
               {{"what", what},
                {"v", std::to_string(v)},
                {"expected", str(expected)},
                {"got", str(got)},
                {"hint", diagnose(got)},
                {"todo", todo(normals)}});
}

// A vertex normal that must be (0,0,0): its vertex has no face, or only faces of area 0.
constexpr Text kMustStayZero = {
    "{what}: {why}, so normals[{v}] should be (0,0,0), but it is {got} ({file}: when the sum has length 0, store "
    "vec3(0); never divide by a zero length).",
    "{what}: {why}ので、normals[{v}] は (0,0,0) のはずが {got} です ({file}: 和の長さが 0 のときは vec3(0) を"
    "入れよう。長さ 0 で割らないこと)。"};

// --- An icosphere: an icosahedron whose triangles are split into four, `levels` times,
// every new vertex pushed out onto the unit sphere. Its exact normal at a vertex p is
// p itself (p / |p| with |p| = 1).

struct Mesh
{
    std::vector<vec3> m_Verts;
    std::vector<unsigned int> m_Tris;
};

Mesh icosphere(int levels)
{
    // The 12 vertices of the icosahedron: the cyclic permutations of (0, +-1, +-g),
    // g the golden ratio, scaled to unit length.
    const Real g = (1 + std::sqrt(5.0)) / 2;
    Mesh m;
    m.m_Verts = {{-1, g, 0},  {1, g, 0},  {-1, -g, 0}, {1, -g, 0}, {0, -1, g},  {0, 1, g},
                 {0, -1, -g}, {0, 1, -g}, {g, 0, -1},  {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
    for (vec3 &p : m.m_Verts)
        p = glm::normalize(p);
    // Its 20 faces, counter-clockwise seen from outside.
    m.m_Tris = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4,  11, 10, 2,  10, 7, 6, 7, 1, 8,
                3, 9,  4, 3, 4, 2, 3, 2, 6, 3, 6, 8,  3, 8,  9,  4, 9, 5, 2, 4,  11, 6,  2,  10, 8,  6, 7, 9, 8, 1};
    for (int level = 0; level < levels; level++) {
        // One new vertex per edge, shared by the two triangles on either side.
        std::map<std::pair<unsigned int, unsigned int>, unsigned int> midpoints;
        auto midpoint = [&](unsigned int a, unsigned int b) {
            const auto key = std::make_pair(std::min(a, b), std::max(a, b));
            const auto found = midpoints.find(key);
            if (found != midpoints.end())
                return found->second;
            m.m_Verts.push_back(glm::normalize(m.m_Verts[a] + m.m_Verts[b]));
            const auto index = static_cast<unsigned int>(m.m_Verts.size() - 1);
            midpoints[key] = index;
            return index;
        };
        std::vector<unsigned int> split;
        for (size_t i = 0; i < m.m_Tris.size(); i += 3) {
            const unsigned int a = m.m_Tris[i], b = m.m_Tris[i + 1], c = m.m_Tris[i + 2];
            const unsigned int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            // The four children keep the counter-clockwise order of their parent.
            split.insert(split.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
        }
        m.m_Tris = split;
    }
    return m;
}

Real angleDegrees(const vec3 &a, const vec3 &b)
{
    const Real c = glm::dot(a, b) / (glm::length(a) * glm::length(b));
    return std::acos(std::max(Real(-1), std::min(Real(1), c))) * 180 / kPi;
}

} // namespace

// Level-3 icosphere of unit radius: 642 vertices, 1280 triangles. Every computed normal
// must be unit length and within 2 degrees of the exact sphere normal p/|p|.
//
// Why 2 degrees: a vertex normal of eq. (5) is a positive combination of the normals of
// the faces around the vertex, so it lies inside the cone they span; on this mesh every
// face normal is between 4.87 and 5.46 degrees away from the directions of its three
// corners (a face normal points at the centre of the face's circumcircle, and this is
// its angular radius). So 5.46 degrees is a hard upper bound on the error, but the faces
// around a vertex surround it almost evenly and their tilts nearly cancel: the correct
// area-weighted sum is at most 0.68 degrees off on this mesh (0.47 for the plain average
// of unit normals), and the 12 corners of the icosahedron are exact by their 5-fold
// symmetry. 2 degrees leaves a wide margin over 0.68 and is well under 4.87, so a
// vertex that got the normal of a single face (say the last one registered) fails, and
// so does a flipped (inward) normal (180 degrees) or one that is not normalised.
TEST(assignment_MeshLoader_computeSmoothNormals, icosphere_normals_point_radially_outward)
{
    const Mesh sphere = icosphere(3);
    const Text ownSphereWrong = {"the test's own icosphere is wrong", "テスト自身の icosphere が間違っています"};
    ASSERT_EQ(sphere.m_Verts.size(), 642u) << say(ownSphereWrong);
    ASSERT_EQ(sphere.m_Tris.size(), 3u * 1280u) << say(ownSphereWrong);
    for (size_t i = 0; i < sphere.m_Tris.size(); i += 3) {
        const vec3 &a = sphere.m_Verts[sphere.m_Tris[i]], &b = sphere.m_Verts[sphere.m_Tris[i + 1]],
                   &c = sphere.m_Verts[sphere.m_Tris[i + 2]];
        ASSERT_GT(glm::dot(glm::cross(b - a, c - a), a + b + c), 0)
            << say(Text{"the test's own icosphere has a face that is not counter-clockwise seen from outside",
                        "テスト自身の icosphere に、外から見て反時計回りでない面があります"});
    }

    const std::vector<vec3> normals = smoothNormals(sphere.m_Verts, sphere.m_Tris);
    const Real maxDegrees = 2;
    int wrong = 0;
    for (size_t v = 0; v < normals.size(); v++) {
        const vec3 &p = sphere.m_Verts[v];
        const vec3 exact = p / glm::length(p);
        const vec3 &got = normals[v];
        const Real len = glm::length(got);
        const bool unit = std::abs(len - 1) < kTol;
        const Real angle = len > 0 ? angleDegrees(got, exact) : 180;
        if (unit && angle < maxDegrees)
            continue;
        // Report the first few wrong vertices, then only count them.
        if (++wrong > 5)
            continue;
        const MessageValues values = {{"v", std::to_string(v)}, {"p", str(p)},     {"exact", str(exact)},
                                      {"max", num(maxDegrees)}, {"got", str(got)}, {"len", num(len)},
                                      {"angle", num(angle)}};
        const std::string wrongNormal =
            len > 0
                ? say(Text{"icosphere of radius 1 (642 vertices, 1280 counter-clockwise triangles): normals[{v}] at "
                           "vertex {p} should point outward along {exact} (within {max} degrees) with length 1, "
                           "but it is {got}: length {len}, {angle} degrees off.",
                           "半径 1 の icosphere (頂点 642 個、反時計回りの三角形 1280 枚): 頂点 {p} の "
                           "normals[{v}] は外向きに {exact} の方向 ({max} 度以内) を向く長さ 1 のベクトルのはずが、"
                           "{got} です: 長さ {len}、{angle} 度ずれています。"},
                      values)
                : say(Text{"icosphere of radius 1 (642 vertices, 1280 counter-clockwise triangles): normals[{v}] at "
                           "vertex {p} should point outward along {exact} (within {max} degrees) with length 1, "
                           "but it is {got}: length {len}.",
                           "半径 1 の icosphere (頂点 642 個、反時計回りの三角形 1280 枚): 頂点 {p} の "
                           "normals[{v}] は外向きに {exact} の方向 ({max} 度以内) を向く長さ 1 のベクトルのはずが、"
                           "{got} です: 長さ {len}。"},
                      values);
        const std::string inward =
            len > 0 && angle > 90 ? nextSentence(say(Text{"It points inward: use (v1 - v0) x (v2 - v0) in this order.",
                                                          "内向きです: (v1 - v0) x (v2 - v0) をこの順で使おう。"}))
                                  : "";
        ADD_FAILURE() << wrongNormal << inward << diagnose(got) << todo(normals);
    }
    EXPECT_EQ(wrong, 0) << say(
        Text{"{wrong} of {count} icosphere vertex normals are wrong (the first 5 are shown above).",
             "icosphere の頂点法線 {count} 個のうち {wrong} 個が間違っています (最初の 5 個を上に"
             "示しました)。"},
        {{"wrong", std::to_string(wrong)}, {"count", std::to_string(normals.size())}});
}

// Area weighting, worked out by hand. Vertex 0 at the origin is shared by
//   a big triangle   0 = (0,0,0), 1 = (4,0,0), 2 = (0,4,0) in the plane z = 0:
//       (4,0,0) x (0,4,0) = (0,0,16), area 8, unit normal (0,0,1);
//   a small triangle 0 = (0,0,0), 3 = (0,1,0), 4 = (0,0,1) in the plane x = 0:
//       (0,1,0) x (0,0,1) = (1,0,0), area 0.5, unit normal (1,0,0).
// Both are counter-clockwise seen from the quarter-space x > 0, z > 0 (like a floor and
// a wall seen from inside the room), so their normals point into it. The area-weighted normal of vertex 0 (eq. 3 = eq. 5) is
//   normalize(8 (0,0,1) + 0.5 (1,0,0)) = normalize((0,0,16) + (1,0,0)) = (1,0,16)/sqrt(257)
//   = (0.0623783, 0, 0.998053),
// while the plain average of the unit normals would be (1,0,1)/sqrt(2) = (0.707, 0, 0.707).
// Vertices 1 and 2 belong only to the big triangle: (0,0,1); 3 and 4 only to the small
// one: (1,0,0).
TEST(assignment_MeshLoader_computeSmoothNormals, weights_faces_by_area)
{
    const std::vector<vec3> verts = {vec3(0, 0, 0), vec3(4, 0, 0), vec3(0, 4, 0), vec3(0, 1, 0), vec3(0, 0, 1)};
    const std::vector<unsigned int> tris = {0, 1, 2, 0, 3, 4};
    const std::vector<vec3> normals = smoothNormals(verts, tris);

    const vec3 expected = vec3(1, 0, 16) / std::sqrt(257.0);
    const vec3 plainAverage = glm::normalize(vec3(1, 0, 1));
    std::string hint = diagnose(normals[0]);
    if (glm::length(normals[0] - plainAverage) < 1e-6)
        hint = nextSentence(say(Text{"It is the plain average of the unit face normals: do not normalise the face "
                                     "normals before summing, their lengths (twice the areas) are the weights.",
                                     "単位面法線をただ平均したものになっています: 足す前に面法線を正規化しないこと。"
                                     "その長さ (面積の 2 倍) が重みです。"}));
    EXPECT_LT(glm::length(normals[0] - expected), kTol) << say(
        Text{"vertex 0 = (0,0,0) is shared by a triangle of area 8 in the plane z = 0 (normal (0,0,1)) and one of "
             "area 0.5 in the plane x = 0 (normal (1,0,0)): normals[0] should be normalize(8 (0,0,1) + 0.5 (1,0,0)) = "
             "{expected}, but it is {got}.{hint}{todo}",
             "頂点 0 = (0,0,0) は平面 z = 0 にある面積 8 の三角形 (法線 (0,0,1)) と平面 x = 0 にある面積 0.5 の"
             "三角形 (法線 (1,0,0)) が共有しています: normals[0] は normalize(8 (0,0,1) + 0.5 (1,0,0)) = "
             "{expected} のはずが {got} です。{hint}{todo}"},
        {{"expected", str(expected)}, {"got", str(normals[0])}, {"hint", hint}, {"todo", todo(normals)}});

    const Text onlyBig = {"triangles (0,0,0),(4,0,0),(0,4,0) and (0,0,0),(0,1,0),(0,0,1), vertex {p} of the big "
                          "triangle only",
                          "三角形 (0,0,0),(4,0,0),(0,4,0) と (0,0,0),(0,1,0),(0,0,1)、大きい三角形だけが使う頂点 {p}"};
    const Text onlySmall = {
        "triangles (0,0,0),(4,0,0),(0,4,0) and (0,0,0),(0,1,0),(0,0,1), vertex {p} of the small "
        "triangle only",
        "三角形 (0,0,0),(4,0,0),(0,4,0) と (0,0,0),(0,1,0),(0,0,1)、小さい三角形だけが使う頂点 {p}"};
    expectNormal(normals, 1, vec3(0, 0, 1), say(onlyBig, {{"p", "(4,0,0)"}}));
    expectNormal(normals, 2, vec3(0, 0, 1), say(onlyBig, {{"p", "(0,4,0)"}}));
    expectNormal(normals, 3, vec3(1, 0, 0), say(onlySmall, {{"p", "(0,1,0)"}}));
    expectNormal(normals, 4, vec3(1, 0, 0), say(onlySmall, {{"p", "(0,0,1)"}}));
}

// Orientation: a triangle counter-clockwise seen from +z has the normal +z at all three
// vertices: (1,0,0) x (0,1,0) = (0,0,1). The same corners clockwise give -z. The
// triangle is also given with its vertices stored out of order in verts, so the indices
// in tris must be used: verts = [(0,1,0), (0,0,0), (1,0,0)] and tris = {1, 2, 0} is the
// counter-clockwise triangle (0,0,0), (1,0,0), (0,1,0) again.
TEST(assignment_MeshLoader_computeSmoothNormals, counter_clockwise_triangle_faces_plus_z)
{
    {
        const std::vector<vec3> normals = smoothNormals({vec3(0, 0, 0), vec3(1, 0, 0), vec3(0, 1, 0)}, {0, 1, 2});
        for (int v = 0; v < 3; v++)
            expectNormal(normals, v, vec3(0, 0, 1),
                         say(Text{"one triangle (0,0,0), (1,0,0), (0,1,0), counter-clockwise seen from +z (so "
                                  "(v1 - v0) x (v2 - v0) = (0,0,1))",
                                  "三角形 1 枚 (0,0,0), (1,0,0), (0,1,0)、+z から見て反時計回り (なので "
                                  "(v1 - v0) x (v2 - v0) = (0,0,1))"}));
    }
    {
        const std::vector<vec3> normals = smoothNormals({vec3(0, 0, 0), vec3(1, 0, 0), vec3(0, 1, 0)}, {0, 2, 1});
        for (int v = 0; v < 3; v++)
            expectNormal(normals, v, vec3(0, 0, -1),
                         say(Text{"one triangle (0,0,0), (0,1,0), (1,0,0), clockwise seen from +z (so "
                                  "(v1 - v0) x (v2 - v0) = (0,0,-1))",
                                  "三角形 1 枚 (0,0,0), (0,1,0), (1,0,0)、+z から見て時計回り (なので "
                                  "(v1 - v0) x (v2 - v0) = (0,0,-1))"}));
    }
    {
        const std::vector<vec3> normals = smoothNormals({vec3(0, 1, 0), vec3(0, 0, 0), vec3(1, 0, 0)}, {1, 2, 0});
        for (int v = 0; v < 3; v++)
            expectNormal(normals, v, vec3(0, 0, 1),
                         say(Text{"verts = [(0,1,0), (0,0,0), (1,0,0)], tris = {tris}: the triangle (0,0,0), "
                                  "(1,0,0), (0,1,0), counter-clockwise seen from +z (use verts[tris[3*tri+k]], not "
                                  "verts[k])",
                                  "verts = [(0,1,0), (0,0,0), (1,0,0)]、tris = {tris}: 三角形 (0,0,0), (1,0,0), "
                                  "(0,1,0)、+z から見て反時計回り (verts[k] ではなく verts[tris[3*tri+k]] を使おう)"},
                             {{"tris", "{1, 2, 0}"}}));
    }
}

// A vertex that no triangle uses has no faces to average: its normal is (0,0,0).
// verts = [(0,0,0), (1,0,0), (5,5,5), (0,1,0)], the one triangle is {0, 1, 3}
// (counter-clockwise seen from +z): vertices 0, 1, 3 get (0,0,1), vertex 2 gets (0,0,0).
TEST(assignment_MeshLoader_computeSmoothNormals, unused_vertex_gets_zero_used_ones_their_normal)
{
    const std::vector<vec3> verts = {vec3(0, 0, 0), vec3(1, 0, 0), vec3(5, 5, 5), vec3(0, 1, 0)};
    const std::vector<vec3> normals = smoothNormals(verts, {0, 1, 3});
    const std::string what = say(Text{"verts = [(0,0,0), (1,0,0), (5,5,5), (0,1,0)], one triangle {tris}",
                                      "verts = [(0,0,0), (1,0,0), (5,5,5), (0,1,0)]、三角形 1 枚 {tris}"},
                                 {{"tris", "{0, 1, 3}"}});
    expectNormal(normals, 0, vec3(0, 0, 1), what);
    expectNormal(normals, 1, vec3(0, 0, 1), what);
    expectNormal(normals, 3, vec3(0, 0, 1), what);
    EXPECT_EQ(normals[2], vec3(0)) << say(
        kMustStayZero, {{"what", what},
                        {"why", say(Text{"vertex 2 is used by no triangle", "頂点 2 はどの三角形にも使われない"})},
                        {"v", "2"},
                        {"got", str(normals[2])},
                        {"file", kMeshLoaderFile}});
}

// Zero-area triangles add nothing: their cross product is (0,0,0). The mesh:
//   triangle 0: {0, 1, 2} = (0,0,0), (2,0,0), (0,2,0): counter-clockwise, normal (0,0,1);
//   triangle 1: {0, 3, 4} = (0,0,0), (1,1,1), (2,2,2): all on one line, area 0;
//   triangle 2: {1, 1, 5} = (2,0,0), (2,0,0), (0,0,7): a repeated vertex, area 0.
// Vertices 0 and 1 keep (0,0,1) from triangle 0; 2 is only in triangle 0: (0,0,1);
// vertices 3, 4 and 5 are only in zero-area triangles: their sum is (0,0,0), so (0,0,0)
// (and never NaN from dividing by a zero length).
TEST(assignment_MeshLoader_computeSmoothNormals, zero_area_triangles_add_nothing)
{
    const std::vector<vec3> verts = {vec3(0, 0, 0), vec3(2, 0, 0), vec3(0, 2, 0),
                                     vec3(1, 1, 1), vec3(2, 2, 2), vec3(0, 0, 7)};
    const std::vector<vec3> normals = smoothNormals(verts, {0, 1, 2, 0, 3, 4, 1, 1, 5});
    const std::string what = say(Text{"a triangle (0,0,0), (2,0,0), (0,2,0) and two zero-area triangles (0,0,0), "
                                      "(1,1,1), (2,2,2) and (2,0,0), (2,0,0), (0,0,7)",
                                      "三角形 (0,0,0), (2,0,0), (0,2,0) と、面積 0 の三角形 2 枚 (0,0,0), (1,1,1), "
                                      "(2,2,2) および (2,0,0), (2,0,0), (0,0,7)"});
    for (int v = 0; v < 3; v++)
        expectNormal(normals, v, vec3(0, 0, 1), what);
    for (int v = 3; v < 6; v++) {
        const std::string why = say(Text{"vertex {v} belongs only to zero-area triangles, so its sum of face "
                                         "normals is (0,0,0)",
                                         "頂点 {v} は面積 0 の三角形にしか使われず、面法線の和が (0,0,0) になる"},
                                    {{"v", std::to_string(v)}});
        EXPECT_EQ(normals[v], vec3(0)) << say(kMustStayZero, {{"what", what},
                                                              {"why", why},
                                                              {"v", std::to_string(v)},
                                                              {"got", str(normals[v])},
                                                              {"file", kMeshLoaderFile}});
    }
}

// Through MeshLoader::makeTriangles with smooth shading: every triangle's m_Normals[k]
// is the vertex normal of its corner k. The mesh of weights_faces_by_area above:
// triangle 0 = {0, 1, 2} gets (1,0,16)/sqrt(257), (0,0,1), (0,0,1);
// triangle 1 = {0, 3, 4} gets (1,0,16)/sqrt(257), (1,0,0), (1,0,0).
// With flat shading (no TODO involved) every corner keeps its triangle's face normal.
TEST(assignment_MeshLoader_computeSmoothNormals, makeTriangles_smooth_gives_triangles_vertex_normals)
{
    MeshData mesh;
    mesh.m_Positions = {vec3(0, 0, 0), vec3(4, 0, 0), vec3(0, 4, 0), vec3(0, 1, 0), vec3(0, 0, 1)};
    mesh.m_Indices = {0, 1, 2, 0, 3, 4};

    const vec3 shared = vec3(1, 0, 16) / std::sqrt(257.0);
    const vec3 expected[2][3] = {{shared, vec3(0, 0, 1), vec3(0, 0, 1)}, {shared, vec3(1, 0, 0), vec3(1, 0, 0)}};
    const vec3 face[2] = {vec3(0, 0, 1), vec3(1, 0, 0)};

    const std::vector<Triangle> smooth = MeshLoader().makeTriangles(mesh, ShadingType::Smooth, nullptr);
    const Text onePerTriangle = {"makeTriangles should make one Triangle per triangle",
                                 "makeTriangles は三角形 1 つにつき Triangle を 1 つ作るはずです"};
    ASSERT_EQ(smooth.size(), 2u) << say(onePerTriangle);
    const std::vector<Triangle> flat = MeshLoader().makeTriangles(mesh, ShadingType::Flat, nullptr);
    ASSERT_EQ(flat.size(), 2u) << say(onePerTriangle);

    // What computeSmoothNormals handed to makeTriangles, all (0,0,0) while its TODOs are open.
    std::vector<vec3> handedOver;
    for (const Triangle &tri : smooth)
        handedOver.insert(handedOver.end(), tri.m_Normals, tri.m_Normals + 3);

    for (int i = 0; i < 2; i++) {
        for (int k = 0; k < 3; k++) {
            const vec3 got = smooth[i].m_Normals[k];
            EXPECT_LT(glm::length(got - expected[i][k]), kTol) << say(
                Text{"makeTriangles(mesh, ShadingType::Smooth, nullptr) on the triangles (0,0,0),(4,0,0),(0,4,0) and "
                     "(0,0,0),(0,1,0),(0,0,1): triangle {i}.m_Normals[{k}] should be the vertex normal {expected} "
                     "from computeSmoothNormals, but it is {got}.{hint}{todo}",
                     "三角形 (0,0,0),(4,0,0),(0,4,0) と (0,0,0),(0,1,0),(0,0,1) に makeTriangles(mesh, "
                     "ShadingType::Smooth, nullptr): 三角形 {i} の m_Normals[{k}] は computeSmoothNormals の頂点法線 "
                     "{expected} のはずが {got} です。{hint}{todo}"},
                {{"i", std::to_string(i)},
                 {"k", std::to_string(k)},
                 {"expected", str(expected[i][k])},
                 {"got", str(got)},
                 {"hint", diagnose(got)},
                 {"todo", todo(handedOver)}});
            EXPECT_LT(glm::length(flat[i].m_Normals[k] - face[i]), kTol)
                << say(Text{"makeTriangles(mesh, ShadingType::Flat, nullptr): triangle {i}.m_Normals[{k}] should be "
                            "its face normal {expected}, but it is {got}",
                            "makeTriangles(mesh, ShadingType::Flat, nullptr): 三角形 {i} の m_Normals[{k}] は"
                            "その面法線 {expected} のはずが {got} です"},
                       {{"i", std::to_string(i)},
                        {"k", std::to_string(k)},
                        {"expected", str(face[i])},
                        {"got", str(flat[i].m_Normals[k])}});
        }
    }
}
