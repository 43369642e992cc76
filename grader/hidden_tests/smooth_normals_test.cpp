// Hidden tests of MeshLoader::computeSmoothNormals (assignment/MeshLoader.cpp),
// eqs. (1)-(5) of the handout: the normal of vertex v is
//
//     n_v = sum_j (v1^j - v0^j) x (v2^j - v0^j) / | sum_j (v1^j - v0^j) x (v2^j - v0^j) |
//
// over the triangles j that use v (the area-weighted average of the face normals),
// with the vertices of triangle i being tris[3*i], tris[3*i+1], tris[3*i+2]
// (counter-clockwise seen from outside), and (0,0,0) where the sum is zero (a vertex
// no triangle uses, or only zero-area ones).
//
// Expected normals are hand-worked where the numbers are simple (and then checked
// against the oracle too), analytic for symmetric closed meshes, and otherwise from the
// oracle (Oracle.h), which sums the cross products straight into the vertices. A normal
// matches within 1e-4 (room for float arithmetic).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "Support.h"

using namespace hidden;

namespace {

const Real kPi = 3.14159265358979323846;

struct Mesh
{
    std::vector<vec3> m_Verts;
    std::vector<unsigned int> m_Tris;
};

// Flips every triangle of a convex mesh whose face normal points towards `centre`, so
// that all are counter-clockwise seen from outside.
void orientOutward(Mesh &m, const vec3 &centre)
{
    for (size_t i = 0; i + 2 < m.m_Tris.size(); i += 3) {
        const vec3 &a = m.m_Verts[m.m_Tris[i]], &b = m.m_Verts[m.m_Tris[i + 1]], &c = m.m_Verts[m.m_Tris[i + 2]];
        if (glm::dot(oracle::faceCross(a, b, c), (a + b + c) / 3.0 - centre) < 0)
            std::swap(m.m_Tris[i + 1], m.m_Tris[i + 2]);
    }
}

Mesh icosahedron()
{
    const Real p = (1 + std::sqrt(5.0)) / 2;
    Mesh m;
    m.m_Verts = {{-1, p, 0},  {1, p, 0},  {-1, -p, 0}, {1, -p, 0}, {0, -1, p},  {0, 1, p},
                 {0, -1, -p}, {0, 1, -p}, {p, 0, -1},  {p, 0, 1},  {-p, 0, -1}, {-p, 0, 1}};
    m.m_Tris = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4,  11, 10, 2,  10, 7, 6, 7, 1, 8,
                3, 9,  4, 3, 4, 2, 3, 2, 6, 3, 6, 8,  3, 8,  9,  4, 9, 5, 2, 4,  11, 6,  2,  10, 8,  6, 7, 9, 8, 1};
    orientOutward(m, vec3(0));
    return m;
}

Mesh octahedron()
{
    Mesh m;
    m.m_Verts = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    m.m_Tris = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
    orientOutward(m, vec3(0));
    return m;
}

// Subdivides each triangle into four, moving the new vertices onto the unit sphere.
Mesh subdivideOnSphere(const Mesh &in)
{
    Mesh m;
    m.m_Verts = in.m_Verts;
    for (vec3 &v : m.m_Verts)
        v = oracle::normalized(v);
    std::map<std::pair<unsigned, unsigned>, unsigned> mid;
    const auto midpoint = [&](unsigned a, unsigned b) {
        const std::pair<unsigned, unsigned> key(std::min(a, b), std::max(a, b));
        auto it = mid.find(key);
        if (it != mid.end())
            return it->second;
        m.m_Verts.push_back(oracle::normalized(m.m_Verts[a] + m.m_Verts[b]));
        const unsigned id = unsigned(m.m_Verts.size() - 1);
        mid[key] = id;
        return id;
    };
    for (size_t i = 0; i + 2 < in.m_Tris.size(); i += 3) {
        const unsigned a = in.m_Tris[i], b = in.m_Tris[i + 1], c = in.m_Tris[i + 2];
        const unsigned ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
        for (unsigned t : {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca})
            m.m_Tris.push_back(t);
    }
    return m;
}

// A UV sphere of radius r around centre: `segments` meridians, `rings` parallels, one
// vertex at each pole, the seam welded (every vertex shared by its neighbours).
Mesh uvSphere(const vec3 &centre, Real r, unsigned segments, unsigned rings)
{
    Mesh m;
    m.m_Verts.push_back(centre + vec3(0, 0, r)); // north pole: 0
    for (unsigned i = 1; i < rings; i++) {
        const Real theta = kPi * i / rings;
        for (unsigned j = 0; j < segments; j++) {
            const Real phi = 2 * kPi * j / segments;
            m.m_Verts.push_back(
                centre + r * vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)));
        }
    }
    m.m_Verts.push_back(centre - vec3(0, 0, r)); // south pole
    const unsigned south = unsigned(m.m_Verts.size() - 1);
    const auto at = [&](unsigned ring, unsigned seg) { return 1 + (ring - 1) * segments + seg % segments; };
    for (unsigned j = 0; j < segments; j++) {
        for (unsigned t : {0u, at(1, j), at(1, j + 1)})
            m.m_Tris.push_back(t);
        for (unsigned t : {south, at(rings - 1, j + 1), at(rings - 1, j)})
            m.m_Tris.push_back(t);
    }
    for (unsigned i = 1; i + 1 < rings; i++) {
        for (unsigned j = 0; j < segments; j++) {
            for (unsigned t : {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)})
                m.m_Tris.push_back(t);
        }
    }
    orientOutward(m, centre);
    return m;
}

// An n x n grid of vertices z = f(x, y) over [0, n-1]^2 * scale, two triangles per
// cell (counter-clockwise seen from above), the diagonal direction alternating.
Mesh heightfield(unsigned n, Real scale, oracle::Rng &rng, Real jitter)
{
    Mesh m;
    for (unsigned i = 0; i < n; i++)
        for (unsigned j = 0; j < n; j++)
            m.m_Verts.push_back(scale * vec3(i + rng.uniform(-jitter, jitter), j + rng.uniform(-jitter, jitter),
                                             0.6 * std::sin(0.7 * i) * std::cos(0.5 * j) + rng.uniform(-0.2, 0.2)));
    const auto id = [&](unsigned i, unsigned j) { return i * n + j; };
    for (unsigned i = 0; i + 1 < n; i++) {
        for (unsigned j = 0; j + 1 < n; j++) {
            if ((i + j) % 2 == 0) {
                for (unsigned t : {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j), id(i + 1, j + 1), id(i, j + 1)})
                    m.m_Tris.push_back(t);
            } else {
                for (unsigned t : {id(i, j), id(i + 1, j), id(i, j + 1), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)})
                    m.m_Tris.push_back(t);
            }
        }
    }
    return m;
}

// Runs computeSmoothNormals and checks every vertex; expected empty: the oracle.
void expectNormals(const Mesh &m, const std::vector<vec3> &expected, const std::string &what)
{
    std::vector<vec3> got;
    if (!runSmoothNormals(m.m_Verts, m.m_Tris, got, what))
        return;
    checkNormals(m.m_Verts, m.m_Tris, got, expected, what);
}

// Radial normals of a sphere around centre (the analytic answer).
std::vector<vec3> radial(const Mesh &m, const vec3 &centre)
{
    std::vector<vec3> r;
    for (const vec3 &v : m.m_Verts)
        r.push_back(oracle::normalized(v - centre));
    return r;
}

} // namespace

// Area weighting, worked by hand. Vertex 2 = (0,0,0) is shared by
//   triangle 0 = (2, 0, 1): (2,0,0) x (0,2,0) = (0,0,4)  (area 2)
//   triangle 1 = (2, 3, 4): (-1,0,0) x (0,0,1) = (0,1,0) (area 0.5)
// so its normal is (0,1,4)/sqrt(17) = (0, 0.2425, 0.9701); the plain average of the
// unit normals would be (0,1,1)/sqrt(2). Second mesh: a big triangle (0,0,100) and a
// tiny one (0,0.01,0) at vertex 0: (0, 0.01, 100)/|.|, almost (0,0,1) (the plain
// average would be (0, 0.707, 0.707)).
TEST(hidden_smooth_normals, area_weighted_not_plain_average_hand_worked)
{
    Mesh m;
    m.m_Verts = {{2, 0, 0}, {0, 2, 0}, {0, 0, 0}, {-1, 0, 0}, {0, 0, 1}};
    m.m_Tris = {2, 0, 1, 2, 3, 4};
    const Real s17 = std::sqrt(17.0);
    expectNormals(m, {{0, 0, 1}, {0, 0, 1}, {0, 1 / s17, 4 / s17}, {0, 1, 0}, {0, 1, 0}},
                  say("two triangles of areas 2 and 0.5 meeting at vertex 2 = (0,0,0)",
                      "面積 2 と 0.5 の 2 つの三角形が頂点 2 = (0,0,0) で接する"));

    Mesh big;
    big.m_Verts = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {-0.1, 0, 0}, {0, 0, 0.1}};
    big.m_Tris = {0, 1, 2, 0, 3, 4};
    const Real l = std::sqrt(0.01 * 0.01 + 100.0 * 100.0);
    expectNormals(big, {{0, 0.01 / l, 100 / l}, {0, 0, 1}, {0, 0, 1}, {0, 1, 0}, {0, 1, 0}},
                  say("a big triangle (area 50, normal +z) and a tiny one (area 0.005, normal +y) meeting at vertex 0",
                      "大きな三角形 (面積 50、法線 +z) と小さな三角形 (面積 0.005、法線 +y) が頂点 0 で接する"));
}

// Two triangles sharing an edge (a "roof"), by hand: triangle 0 = (0,1,2) gives
// (1,0,0) x (0,3,0) = (0,0,3); triangle 1 = (1,0,3) gives (-1,0,0) x (-1,-1,1) =
// (0,1,1). The edge's vertices 0 and 1 get (0,1,4)/sqrt(17), vertex 2 (0,0,1),
// vertex 3 (0,1,1)/sqrt(2).
TEST(hidden_smooth_normals, two_triangles_sharing_an_edge_hand_worked)
{
    Mesh m;
    m.m_Verts = {{0, 0, 0}, {1, 0, 0}, {0, 3, 0}, {0, -1, 1}};
    m.m_Tris = {0, 1, 2, 1, 0, 3};
    const Real s17 = std::sqrt(17.0), s2 = std::sqrt(2.0);
    const std::vector<vec3> expected{{0, 1 / s17, 4 / s17}, {0, 1 / s17, 4 / s17}, {0, 0, 1}, {0, 1 / s2, 1 / s2}};
    expectNormals(m, expected,
                  say("two triangles (0,1,2) and (1,0,3) sharing the edge from vertex 0 to vertex 1",
                      "頂点 0 と頂点 1 を結ぶ辺を共有する 2 つの三角形 (0,1,2) と (1,0,3)"));
    // The same with the triangles listed the other way round and their index triples
    // rotated (the same triangles, the same orientation).
    Mesh rotated = m;
    rotated.m_Tris = {0, 3, 1, 2, 0, 1};
    expectNormals(rotated, expected,
                  say("the same two triangles written (0,3,1) and (2,0,1) (same orientation, other starting vertex)",
                      "同じ 2 つの三角形を (0,3,1) と (2,0,1) と書いたもの (向きは同じで、始まりの頂点が違う)"));
}

// Orientation: counter-clockwise vertices give the normal on the side from which they
// are seen counter-clockwise. One triangle (0,0,0), (1,0,0), (0,1,0): +z at all three
// vertices for the order (0,1,2) or (1,2,0), -z for (0,2,1). The handout's box.obj
// (every face counter-clockwise from outside): all normals point outward; by hand, a
// corner on three triangles gets (+-1,+-1,+-1)/sqrt(3), a corner on four e.g.
// (-1,2,2)/3 at (-0.5,0.5,0.5). A regular tetrahedron: radial normals.
TEST(hidden_smooth_normals, counter_clockwise_order_gives_outward_normals)
{
    Mesh one;
    one.m_Verts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    one.m_Tris = {0, 1, 2};
    expectNormals(one, {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}},
                  say("one triangle (0,0,0), (1,0,0), (0,1,0) with indices (0,1,2): counter-clockwise seen from +z",
                      "三角形 (0,0,0), (1,0,0), (0,1,0) 1 つ、インデックス (0,1,2): +z から見て反時計回り"));
    one.m_Tris = {1, 2, 0};
    expectNormals(one, {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}},
                  say("the same triangle with indices (1,2,0): still counter-clockwise seen from +z",
                      "同じ三角形をインデックス (1,2,0) で: やはり +z から見て反時計回り"));
    one.m_Tris = {0, 2, 1};
    expectNormals(one, {{0, 0, -1}, {0, 0, -1}, {0, 0, -1}},
                  say("the same triangle with indices (0,2,1): clockwise seen from +z, so its normal is -z",
                      "同じ三角形をインデックス (0,2,1) で: +z から見て時計回りなので法線は -z"));

    Mesh box;
    box.m_Verts = {{0.5, 0.5, 0.5},  {-0.5, 0.5, 0.5},  {0.5, -0.5, 0.5},  {-0.5, -0.5, 0.5},
                   {0.5, 0.5, -0.5}, {-0.5, 0.5, -0.5}, {0.5, -0.5, -0.5}, {-0.5, -0.5, -0.5}};
    // box.obj's faces, 1-based there: f 1 2 3, f 4 3 2, f 1 3 5, ...
    const unsigned faces[12][3] = {{1, 2, 3}, {4, 3, 2}, {1, 3, 5}, {7, 5, 3}, {1, 5, 2}, {6, 2, 5},
                                   {8, 6, 7}, {5, 7, 6}, {8, 7, 4}, {3, 4, 7}, {8, 4, 6}, {2, 6, 4}};
    for (const auto &f : faces)
        for (unsigned k : f)
            box.m_Tris.push_back(k - 1);
    const Real r3 = 1 / std::sqrt(3.0);
    expectNormals(box,
                  {{r3, r3, r3},
                   {-1.0 / 3, 2.0 / 3, 2.0 / 3},
                   {2.0 / 3, -1.0 / 3, 2.0 / 3},
                   {-2.0 / 3, -2.0 / 3, 1.0 / 3},
                   {2.0 / 3, 2.0 / 3, -1.0 / 3},
                   {-2.0 / 3, 1.0 / 3, -2.0 / 3},
                   {1.0 / 3, -2.0 / 3, -2.0 / 3},
                   {-r3, -r3, -r3}},
                  say("the cube of the handout's box.obj (8 vertices, 12 triangles, counter-clockwise from outside)",
                      "レジュメの box.obj の立方体 (頂点 8 個、三角形 12 個、外から見て反時計回り)"));

    Mesh tet;
    tet.m_Verts = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    tet.m_Tris = {0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2};
    orientOutward(tet, vec3(0));
    expectNormals(tet, {{r3, r3, r3}, {r3, -r3, -r3}, {-r3, r3, -r3}, {-r3, -r3, r3}},
                  say("a regular tetrahedron around the origin (faces counter-clockwise from outside): each vertex "
                      "normal points straight away from the centre",
                      "原点を囲む正四面体 (面は外から見て反時計回り): 各頂点の法線は中心からまっすぐ外向き"));
}

// Every normal of a vertex that a triangle with area uses has length 1, whatever the
// size of the mesh: heightfields at scales 1e-3, 1 and 1e3 (sums of cross products of
// lengths about 1e-6, 1 and 1e6).
TEST(hidden_smooth_normals, normals_are_of_unit_length_at_any_scale)
{
    for (Real scale : {1e-3, 1.0, 1e3}) {
        oracle::Rng rng(4242);
        const Mesh m = heightfield(8, scale, rng, 0.2);
        const std::string what = say("a bumpy 8 x 8 heightfield scaled by " + num(scale),
                                     num(scale) + " 倍に拡大した凸凹の 8 x 8 ハイトフィールド");
        std::vector<vec3> got;
        if (!runSmoothNormals(m.m_Verts, m.m_Tris, got, what))
            continue;
        int bad = 0;
        std::string first;
        for (size_t v = 0; v < got.size(); v++) {
            const Real l = glm::length(got[v]);
            if (std::isfinite(l) && std::fabs(l - 1) <= kNormalTol)
                continue;
            if (bad++ == 0)
                first = say("vertex " + std::to_string(v) + " has the normal " + str(got[v]) + " of length " + num(l),
                            "頂点 " + std::to_string(v) + " の法線が " + str(got[v]) + " で、長さが " + num(l));
        }
        if (bad > 0)
            ADD_FAILURE() << say("MeshLoader::computeSmoothNormals on " + what + ": " + std::to_string(bad) + " of " +
                                     std::to_string(got.size()) + " normals are not of length 1; for example " + first +
                                     ". Normalise each vertex's sum (divide it by its length).",
                                 "MeshLoader::computeSmoothNormals: " + what + "。" + std::to_string(got.size()) +
                                     " 個の法線のうち " + std::to_string(bad) + " 個の長さが 1 ではありません。例: " +
                                     first + "。各頂点の和を正規化 (長さで割る) しましょう。");
        checkNormals(m.m_Verts, m.m_Tris, got, {}, what);
    }
}

// Vertices that no triangle uses (the first, one in the middle and the last) get
// (0,0,0); the others still get theirs. Triangles 0 = (1,2,4), 1 = (2,5,4) and
// 2 = (4,5,6) lie in the plane z = 1 facing +z.
TEST(hidden_smooth_normals, isolated_vertices_get_zero_and_the_others_their_normal)
{
    Mesh m;
    m.m_Verts = {{9, 9, 9}, {0, 0, 1}, {1, 0, 1}, {5, 5, 5}, {0, 1, 1}, {1, 1, 1}, {0.5, 2, 1}, {-3, 2, 7}};
    m.m_Tris = {1, 2, 4, 2, 5, 4, 4, 5, 6};
    expectNormals(m, {{0, 0, 0}, {0, 0, 1}, {0, 0, 1}, {0, 0, 0}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 0}},
                  say("three triangles in the plane z = 1 facing +z, and vertices 0, 3 and 7 that no triangle uses",
                      "平面 z = 1 で +z を向いた 3 つの三角形と、どの三角形にも使われない頂点 0, 3, 7"));
}

// Zero-area triangles add nothing and never produce NaN: a triangle with a repeated
// index (1,1,2), a collinear one (0, 4, 1) (vertex 4 = (0.5,0,0) lies between vertices
// 0 and 1), and vertices 5, 6, 7 on a line used only by zero-area triangles, which
// get (0,0,0). The two real triangles lie in z = 0 facing +z.
TEST(hidden_smooth_normals, degenerate_faces_contribute_nothing_and_give_no_nan)
{
    Mesh m;
    m.m_Verts = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0, 0}, {1, 2, 3}, {2, 4, 6}, {3, 6, 9}};
    m.m_Tris = {1, 1, 2, 0, 1, 2, 0, 4, 1, 5, 6, 7, 0, 2, 3, 6, 6, 6, 5, 7, 5};
    expectNormals(m, {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}},
                  say("a square of two triangles in z = 0 facing +z, plus zero-area triangles (1,1,2), (0,4,1) "
                      "(collinear), (5,6,7) (collinear), (6,6,6) and (5,7,5)",
                      "z = 0 で +z を向いた 2 つの三角形の正方形と、面積 0 の三角形 (1,1,2)、(0,4,1) (一直線)、"
                      "(5,6,7) (一直線)、(6,6,6)、(5,7,5)"));
}

// A vertex shared by 12 triangles (a fan). (a) Symmetric: the apex (0,0,0.5), index 6
// in the middle of the vertex array, over a regular 12-gon: by symmetry its normal is
// (0,0,1). (b) Irregular: rim radii, angles and heights all different, the faces listed
// in a shuffled order and interleaved with another fan's: the apex's normal is the
// area-weighted sum of all 12 (the plain average differs by more than 0.01).
TEST(hidden_smooth_normals, vertex_shared_by_12_triangles_in_a_fan)
{
    Mesh sym;
    for (unsigned k = 0; k < 12; k++) {
        if (k == 6)
            sym.m_Verts.push_back(vec3(0, 0, 0.5));
        sym.m_Verts.push_back(vec3(std::cos(2 * kPi * k / 12), std::sin(2 * kPi * k / 12), 0));
    }
    const auto rim = [](unsigned k) { return k % 12 < 6 ? k % 12 : k % 12 + 1; };
    for (unsigned k = 0; k < 12; k++)
        for (unsigned t : {6u, rim(k), rim(k + 1)})
            sym.m_Tris.push_back(t);
    std::vector<vec3> expected = oracle::smoothNormals(sym.m_Verts, sym.m_Tris);
    expected[6] = vec3(0, 0, 1);
    expectNormals(sym, expected,
                  say("a cone of 12 triangles around the apex (0,0,0.5) (vertex 6) over a regular 12-gon",
                      "正 12 角形の上の頂点 (0,0,0.5) (頂点 6) を囲む 12 個の三角形の円錐"));

    oracle::Rng rng(1212);
    Mesh fans;
    // Fan A around vertex 0, fan B around vertex 13.
    fans.m_Verts.push_back(vec3(0, 0, 0.3));
    for (unsigned k = 0; k < 12; k++) {
        const Real phi = 2 * kPi * (k + rng.uniform(-0.3, 0.3)) / 12, r = rng.uniform(0.4, 2.5);
        fans.m_Verts.push_back(vec3(r * std::cos(phi), r * std::sin(phi), rng.uniform(-0.4, 0.2)));
    }
    fans.m_Verts.push_back(vec3(7, 1, -0.5));
    for (unsigned k = 0; k < 12; k++) {
        const Real phi = 2 * kPi * (k + rng.uniform(-0.3, 0.3)) / 12, r = rng.uniform(0.3, 1.5);
        fans.m_Verts.push_back(vec3(7 + r * std::cos(phi), 1 + r * std::sin(phi), rng.uniform(-1.2, -0.6)));
    }
    std::vector<std::vector<unsigned>> faces;
    for (unsigned k = 0; k < 12; k++) {
        faces.push_back({0, 1 + k, 1 + (k + 1) % 12});
        faces.push_back({14 + (k + 1) % 12, 13, 14 + k}); // rotated: apex in the middle
    }
    oracle::shuffle(faces, rng);
    for (const auto &f : faces)
        fans.m_Tris.insert(fans.m_Tris.end(), f.begin(), f.end());
    const std::vector<vec3> plain = oracle::plainAverageNormals(fans.m_Verts, fans.m_Tris);
    const std::vector<vec3> exact = oracle::smoothNormals(fans.m_Verts, fans.m_Tris);
    ASSERT_GT(glm::length(plain[0] - exact[0]), 0.01) << "grader self-check: the fan should tell the weightings apart";
    ASSERT_GT(glm::length(plain[13] - exact[13]), 0.01)
        << "grader self-check: the fan should tell the weightings apart";
    expectNormals(
        fans, {},
        say("two irregular fans of 12 triangles each, around vertex 0 and vertex 13, their faces listed in "
            "a shuffled order",
            "頂点 0 と頂点 13 を囲む、それぞれ 12 個の三角形からなる不規則な扇形 2 つ (面の並びはシャッフル)"));
}

// Closed, convex, symmetric meshes: every vertex normal points straight away from the
// centre (an icosahedron: 5 equal faces around each vertex; an octahedron: 4). The
// expected values are analytic (v / |v|).
TEST(hidden_smooth_normals, icosahedron_and_octahedron_normals_are_radial)
{
    const Mesh ico = icosahedron();
    expectNormals(ico, radial(ico, vec3(0)),
                  say("an icosahedron around the origin (12 vertices, 20 triangles, counter-clockwise from outside)",
                      "原点を囲む正 20 面体 (頂点 12 個、三角形 20 個、外から見て反時計回り)"));
    Mesh octa = octahedron();
    for (vec3 &v : octa.m_Verts)
        v = 3.0 * v + vec3(1, -2, 0.5);
    expectNormals(octa, radial(octa, vec3(1, -2, 0.5)),
                  say("an octahedron of radius 3 around (1,-2,0.5) (6 vertices, 8 triangles)",
                      "(1,-2,0.5) を中心とする半径 3 の正 8 面体 (頂点 6 個、三角形 8 個)"));
}

// Closed sphere meshes against the analytic normals: a UV sphere (radius 2 around
// (1,-2,0.5), 24 meridians, 11 parallels, welded poles and seam) and an icosphere (two
// subdivisions, 162 vertices). The area-weighted normal of a vertex of such a mesh is
// within a few degrees of (v - centre)/r (the oracle's deviation is checked to stay
// under 3 degrees here), and exactly what the oracle computes; an inward, unnormalised
// or unshared normal is far off.
TEST(hidden_smooth_normals, closed_spheres_match_the_analytic_normals)
{
    const vec3 centre(1, -2, 0.5);
    const Mesh uv = uvSphere(centre, 2, 24, 12);
    const Mesh ico = subdivideOnSphere(subdivideOnSphere(icosahedron()));
    const Real maxDegrees = 3;
    for (const auto &item : {std::make_pair(&uv, centre), std::make_pair(&ico, vec3(0))}) {
        const Mesh &m = *item.first;
        const std::string what =
            &m == &uv ? say("a UV sphere of radius 2 around (1,-2,0.5) (24 meridians, 11 parallels, " +
                                std::to_string(m.m_Verts.size()) + " vertices shared by their triangles)",
                            "(1,-2,0.5) を中心とする半径 2 の UV 球 (経線 24 本、緯線 11 本、頂点 " +
                                std::to_string(m.m_Verts.size()) + " 個を三角形が共有)")
                      : say("an icosphere of radius 1 around the origin (162 vertices, 320 triangles)",
                            "原点を中心とする半径 1 のジオデシック球 (頂点 162 個、三角形 320 個)");
        const std::vector<vec3> analytic = radial(m, item.second);
        const std::vector<vec3> exact = oracle::smoothNormals(m.m_Verts, m.m_Tris);
        for (size_t v = 0; v < exact.size(); v++)
            ASSERT_LT(std::acos(std::min<Real>(1, glm::dot(exact[v], analytic[v]))) * 180 / kPi, maxDegrees)
                << "grader self-check: the sphere mesh is too coarse";
        std::vector<vec3> got;
        if (!runSmoothNormals(m.m_Verts, m.m_Tris, got, what))
            continue;
        int bad = 0;
        std::string first;
        for (size_t v = 0; v < got.size(); v++) {
            const Real c = glm::dot(got[v], analytic[v]);
            const Real l = glm::length(got[v]);
            const bool ok = std::isfinite(l) && std::fabs(l - 1) <= kNormalTol &&
                            std::acos(std::max<Real>(-1, std::min<Real>(1, c / l))) * 180 / kPi < maxDegrees;
            if (ok)
                continue;
            if (bad++ == 0)
                first = say("vertex " + std::to_string(v) + " at " + str(m.m_Verts[v]) + " got " + str(got[v]) +
                                ", but the direction away from the centre is " + str(analytic[v]),
                            "頂点 " + std::to_string(v) + " (" + str(m.m_Verts[v]) + ") の結果は " + str(got[v]) +
                                " ですが、中心から外へ向かう方向は " + str(analytic[v]) + " です");
        }
        if (bad > 0)
            ADD_FAILURE() << say("MeshLoader::computeSmoothNormals on " + what +
                                     ": on a sphere every vertex normal "
                                     "should be a unit vector pointing away from the centre (within " +
                                     num(maxDegrees) + " degrees); " + std::to_string(bad) + " of " +
                                     std::to_string(got.size()) + " are not. For example " + first + ".",
                                 "MeshLoader::computeSmoothNormals: " + what +
                                     "。球では各頂点の法線は中心から外を"
                                     "向く単位ベクトルのはずです (誤差 " +
                                     num(maxDegrees) + " 度以内)。" + std::to_string(got.size()) + " 個のうち " +
                                     std::to_string(bad) + " 個が違います。例: " + first + "。");
        checkNormals(m.m_Verts, m.m_Tris, got, {}, what);
    }
}

// The vertices of triangle i are tris[3*i], tris[3*i+1], tris[3*i+2], in meshes where
// any other reading (tris[i+k], tris[3*i+k+1], 1-based) gives other triangles.
// (a) By hand: triangle 0 = (3,4,5) in the plane z = 0 (+z), triangle 1 = (0,1,2) in
// the plane x = 0 (+x): vertices 3..5 get (0,0,1), vertices 0..2 get (1,0,0).
// (b) An octahedron with its vertex array permuted, its faces shuffled and each index
// triple rotated: still radial. (c) A random soup whose triangles use random vertices.
TEST(hidden_smooth_normals, triangle_i_is_tris_3i_to_3i_plus_2)
{
    Mesh m;
    m.m_Verts = {{0, 0, 0}, {0, 1, 0}, {0, 0, 1}, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}};
    m.m_Tris = {3, 4, 5, 0, 1, 2};
    const std::vector<vec3> byHand{{1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    expectNormals(m, byHand,
                  say("triangle 0 = (3,4,5) in the plane z = 0 and triangle 1 = (0,1,2) in the plane x = 0",
                      "平面 z = 0 の三角形 0 = (3,4,5) と平面 x = 0 の三角形 1 = (0,1,2)"));
    m.m_Tris = {4, 5, 3, 1, 2, 0};
    expectNormals(m, byHand,
                  say("the same two triangles written (4,5,3) and (1,2,0)",
                      "同じ 2 つの三角形を (4,5,3) と (1,2,0) と書いたもの"));

    oracle::Rng rng(31415);
    const Mesh octa = octahedron();
    std::vector<unsigned> perm{0, 1, 2, 3, 4, 5};
    oracle::shuffle(perm, rng); // old vertex i becomes new vertex perm[i]
    Mesh shuffled;
    shuffled.m_Verts.resize(6);
    for (unsigned i = 0; i < 6; i++)
        shuffled.m_Verts[perm[i]] = octa.m_Verts[i];
    std::vector<std::vector<unsigned>> faces;
    for (size_t i = 0; i < octa.m_Tris.size(); i += 3) {
        std::vector<unsigned> f{perm[octa.m_Tris[i]], perm[octa.m_Tris[i + 1]], perm[octa.m_Tris[i + 2]]};
        std::rotate(f.begin(), f.begin() + rng.below(3), f.end());
        faces.push_back(f);
    }
    oracle::shuffle(faces, rng);
    for (const auto &f : faces)
        shuffled.m_Tris.insert(shuffled.m_Tris.end(), f.begin(), f.end());
    expectNormals(shuffled, radial(shuffled, vec3(0)),
                  say("an octahedron around the origin with its vertices renumbered and its faces shuffled",
                      "頂点の番号を付け替え、面の順番をシャッフルした、原点を囲む正 8 面体"));

    Mesh soup;
    for (int i = 0; i < 40; i++)
        soup.m_Verts.push_back(rng.inBox(1));
    while (soup.m_Tris.size() < 3 * 60) {
        const unsigned a = unsigned(rng.below(40)), b = unsigned(rng.below(40)), c = unsigned(rng.below(40));
        if (a == b || b == c || a == c)
            continue;
        for (unsigned t : {a, b, c})
            soup.m_Tris.push_back(t);
    }
    expectNormals(soup, {},
                  say("a random soup of 60 triangles over 40 random vertices (seed 31415)",
                      "ランダムな 40 個の頂点を使うランダムな 60 個の三角形 (シード 31415)"));
}

// Larger meshes against the oracle: a bumpy 30 x 30 heightfield with jittered
// vertices, and a 100 x 100 one (19,602 triangles).
TEST(hidden_smooth_normals, heightfields_match_the_oracle)
{
    oracle::Rng rng(2718);
    expectNormals(heightfield(30, 0.1, rng, 0.2), {},
                  say("a bumpy 30 x 30 heightfield with jittered vertices (seed 2718)",
                      "頂点をずらした凸凹の 30 x 30 ハイトフィールド (シード 2718)"));
    expectNormals(heightfield(100, 0.05, rng, 0.1), {},
                  say("a bumpy 100 x 100 heightfield (19,602 triangles)",
                      "凸凹の 100 x 100 ハイトフィールド (三角形 19,602 個)"));
}
