// Hidden tests of the interpolation in Triangle::hit (assignment/Triangle.cpp): at the
// hit point with barycentric coordinates (alpha, beta, gamma) (alpha belongs to v0,
// beta to v1, gamma to v2),
//
//     normal   = normalize(alpha * m_Normals[0] + beta * m_Normals[1] + gamma * m_Normals[2])   (eq. 6)
//     texcoord = alpha * m_Texcoords[0] + beta * m_Texcoords[1] + gamma * m_Texcoords[2]
//
// and t, the hit point and the material stay what the framework's intersection gives.
// Expected values come from the oracle's barycentric coordinates (ratios of signed
// areas, Oracle.h); for the hand-worked triangle they are simply alpha = 1 - x - y,
// beta = x, gamma = y at the point (x, y, 0). A normal matches within 1e-4, a texcoord
// within 1e-4.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "Support.h"

using namespace hidden;

namespace {

const int kMaterial = 7;

// The hand-worked triangle: v0 = (0,0,0), v1 = (1,0,0), v2 = (0,1,0) in the plane
// z = 0, so the point (x, y, 0) has alpha = 1 - x - y, beta = x, gamma = y. The three
// vertex normals are the three axes, so the interpolated normal is simply
// (alpha, beta, gamma) / |(alpha, beta, gamma)|: every weight is visible in it.
TriangleSpec axisTriangle()
{
    TriangleSpec t;
    t.m_Vertices[0] = vec3(0, 0, 0);
    t.m_Vertices[1] = vec3(1, 0, 0);
    t.m_Vertices[2] = vec3(0, 1, 0);
    t.m_Normals[0] = vec3(1, 0, 0);
    t.m_Normals[1] = vec3(0, 1, 0);
    t.m_Normals[2] = vec3(0, 0, 1);
    t.m_Texcoords[0] = vec2(0.2, 0.1);
    t.m_Texcoords[1] = vec2(0.9, 0.3);
    t.m_Texcoords[2] = vec2(0.4, 0.8);
    t.m_Material = kMaterial;
    return t;
}

// The same triangle with its vertices (and their normals and texcoords) listed from
// vertex `shift` on: the same surface, other weights for the same point.
TriangleSpec rotated(const TriangleSpec &t, int shift)
{
    TriangleSpec r = t;
    for (int k = 0; k < 3; k++) {
        r.m_Vertices[k] = t.m_Vertices[(k + shift) % 3];
        r.m_Normals[k] = t.m_Normals[(k + shift) % 3];
        r.m_Texcoords[k] = t.m_Texcoords[(k + shift) % 3];
    }
    return r;
}

// A tilted triangle with plausible smooth-shading normals: each vertex normal is the
// face normal tilted by about 25-35 degrees in its own direction.
TriangleSpec tiltedTriangle()
{
    TriangleSpec t;
    t.m_Vertices[0] = vec3(-0.8, -0.3, 0.2);
    t.m_Vertices[1] = vec3(1.1, -0.6, -0.4);
    t.m_Vertices[2] = vec3(0.2, 1.3, 0.5);
    const vec3 f = oracle::unitFaceNormal(t.m_Vertices[0], t.m_Vertices[1], t.m_Vertices[2]);
    const vec3 c = (t.m_Vertices[0] + t.m_Vertices[1] + t.m_Vertices[2]) / 3.0;
    for (int k = 0; k < 3; k++) {
        const vec3 out = t.m_Vertices[k] - c;
        const vec3 along = out - glm::dot(out, f) * f; // in the plane, away from the centre
        t.m_Normals[k] = oracle::normalized(f + (0.4 + 0.1 * k) * oracle::normalized(along));
    }
    t.m_Texcoords[0] = vec2(0.05, 0.95);
    t.m_Texcoords[1] = vec2(0.7, 0.6);
    t.m_Texcoords[2] = vec2(0.35, 0.15);
    t.m_Material = kMaterial;
    return t;
}

std::vector<RayQuery> raysToBary(const TriangleSpec &t, const std::vector<std::vector<Real>> &bary, const vec3 &offset)
{
    std::vector<RayQuery> q;
    for (const auto &w : bary)
        q.push_back(rayToBary(t, w[0], w[1], w[2], offset));
    return q;
}

const std::vector<std::vector<Real>> kInside{{0.6, 0.3, 0.1}, {0.1, 0.6, 0.3}, {0.3, 0.1, 0.6},  {0.5, 0.25, 0.25},
                                             {0.2, 0.2, 0.6}, {0.7, 0.1, 0.2}, {0.15, 0.45, 0.4}};

} // namespace

// Hand-worked: on the axis triangle the point (x, y, 0) must get the normal
// (1 - x - y, x, y) / |.| - e.g. at (0.3, 0.1, 0): (0.6, 0.3, 0.1) / 0.6782 =
// (0.8847, 0.4423, 0.1474). A normal made with the weights in another order is far
// from it.
TEST(hidden_interpolation, weights_belong_to_the_right_vertices_hand_worked)
{
    const TriangleSpec t = axisTriangle();
    checkTriangleHits(t, raysToBary(t, kInside, vec3(0, 0, 1)),
                      say("the triangle (0,0,0), (1,0,0), (0,1,0) with vertex normals (1,0,0), (0,1,0), (0,0,1): at "
                          "(x, y, 0) the normal is (1-x-y, x, y) normalised; rays straight down",
                          "三角形 (0,0,0), (1,0,0), (0,1,0)、頂点法線 (1,0,0), (0,1,0), (0,0,1): 点 (x, y, 0) の法線は "
                          "(1-x-y, x, y) を正規化したもの。真下向きのレイ"));
}

// The same surfaces with the vertex order rotated (v1, v2, v0 and v2, v0, v1, normals
// and texcoords moved with their vertices), and a tilted triangle with realistic
// vertex normals: the weights must follow the vertices, not their positions.
TEST(hidden_interpolation, weights_follow_the_vertices_in_any_order_and_orientation)
{
    for (int shift : {1, 2}) {
        const TriangleSpec t = rotated(axisTriangle(), shift);
        checkTriangleHits(t, raysToBary(t, kInside, vec3(0.1, -0.2, 1)),
                          say("the axis triangle with its vertices listed from vertex " + std::to_string(shift) +
                                  " on (normals and texcoords moved with them)",
                              "軸の三角形の頂点を頂点 " + std::to_string(shift) +
                                  " から並べ直したもの (法線とテクスチャ座標も頂点と一緒に移動)"));
    }
    const TriangleSpec tilted = tiltedTriangle();
    const vec3 n = oracle::unitFaceNormal(tilted.m_Vertices[0], tilted.m_Vertices[1], tilted.m_Vertices[2]);
    checkTriangleHits(tilted, raysToBary(tilted, kInside, 1.5 * n + vec3(0.2, 0.1, -0.1)),
                      say("a tilted triangle with smooth-shading vertex normals",
                          "スムースシェーディング用の頂点法線を持つ傾いた三角形"));
    for (int shift : {1, 2}) {
        const TriangleSpec t = rotated(tilted, shift);
        checkTriangleHits(
            t, raysToBary(t, kInside, -2.0 * n),
            say("the same tilted triangle with its vertices listed from vertex " + std::to_string(shift) +
                    " on, seen from behind",
                "同じ傾いた三角形の頂点を頂点 " + std::to_string(shift) + " から並べ直し、裏から見たもの"));
    }
}

// The interpolated normal is normalised (eq. 6 divides by the length): at the centroid
// of the axis triangle the weighted sum is (1,1,1)/3, of length 0.577; with vertex
// normals only 6-8 degrees apart the sum's length is about 0.99 and still must become 1.
TEST(hidden_interpolation, interpolated_normal_is_normalised)
{
    const TriangleSpec axis = axisTriangle();
    checkTriangleHits(
        axis, raysToBary(axis, {{1.0 / 3, 1.0 / 3, 1.0 / 3}, {0.45, 0.45, 0.1}, {0.1, 0.45, 0.45}}, vec3(0, 0, 2)),
        say("the axis triangle at its centroid and near the middles of two edges (the weighted sum of "
            "the vertex normals there is much shorter than 1)",
            "軸の三角形の重心と 2 つの辺の中点付近 (そこでは頂点法線の加重和の長さが 1 よりずっと短い)"));
    TriangleSpec close = axis;
    close.m_Normals[0] = oracle::normalized(vec3(0.1, 0, 1));
    close.m_Normals[1] = oracle::normalized(vec3(0, 0.12, 1));
    close.m_Normals[2] = oracle::normalized(vec3(-0.1, -0.1, 1));
    checkTriangleHits(close, raysToBary(close, kInside, vec3(0, 0, 1)),
                      say("the triangle (0,0,0), (1,0,0), (0,1,0) with vertex normals close to +z (6-8 degrees apart)",
                          "三角形 (0,0,0), (1,0,0), (0,1,0)、頂点法線は +z に近い (互いに 6〜8 度)"));
}

// Texture coordinates are interpolated with the same weights: with the framework's
// default texcoords (0,0), (1,0), (0,1) the point with weights (alpha, beta, gamma)
// gets (beta, gamma); with arbitrary ones alpha t0 + beta t1 + gamma t2. The vertex
// normals are all equal here, so only the texcoords matter.
TEST(hidden_interpolation, texcoords_are_interpolated_with_the_same_weights)
{
    TriangleSpec t = TriangleSpec::flat(vec3(-1, -1, -2), vec3(2, -1, -2), vec3(-1, 2, -2), kMaterial);
    checkTriangleHits(
        t, raysToBary(t, kInside, vec3(0.3, 0.2, 2)),
        say("a flat triangle in z = -2 with the default texcoords (0,0), (1,0), (0,1): the texcoord at "
            "weights (alpha, beta, gamma) is (beta, gamma)",
            "z = -2 の平らな三角形、テクスチャ座標は既定の (0,0), (1,0), (0,1): 重み (alpha, beta, gamma) "
            "の点のテクスチャ座標は (beta, gamma)"));
    t.m_Texcoords[0] = vec2(0.25, 0.75);
    t.m_Texcoords[1] = vec2(0.6, 0.1);
    t.m_Texcoords[2] = vec2(3, -2); // texcoords may lie outside [0, 1] (repeating textures)
    checkTriangleHits(t, raysToBary(t, kInside, vec3(-0.1, 0.1, 1)),
                      say("the same triangle with the texcoords (0.25,0.75), (0.6,0.1), (3,-2)",
                          "同じ三角形、テクスチャ座標は (0.25,0.75), (0.6,0.1), (3,-2)"));
}

// Close to a vertex (weight 1 - 2e-4 on it) the result is that vertex's normal and
// texcoord (within the tolerance); close to the middle of an edge only that edge's two
// vertices count.
TEST(hidden_interpolation, at_a_vertex_its_own_values_on_an_edge_only_its_two)
{
    const Real e = 1e-4;
    const std::vector<std::vector<Real>> nearVertices{{1 - 2 * e, e, e}, {e, 1 - 2 * e, e}, {e, e, 1 - 2 * e}};
    const std::vector<std::vector<Real>> nearEdges{
        {0.5 - e, 0.5 - e, 2 * e}, {2 * e, 0.5 - e, 0.5 - e}, {0.5 - e, 2 * e, 0.5 - e}, {0.8, 0.2 - 2 * e, 2 * e}};
    for (const TriangleSpec &t : {axisTriangle(), tiltedTriangle()}) {
        const vec3 n = oracle::unitFaceNormal(t.m_Vertices[0], t.m_Vertices[1], t.m_Vertices[2]);
        const std::string which = t.m_Vertices[1] == vec3(1, 0, 0) ? say("the axis triangle", "軸の三角形")
                                                                   : say("the tilted triangle", "傾いた三角形");
        checkTriangleHits(t, raysToBary(t, nearVertices, n + vec3(0.1, 0.2, 0)),
                          say(which + ", rays 1e-4 from each of its three vertices (the result must be that vertex's "
                                      "normal and texcoord)",
                              which + "、3 つの頂点それぞれから 1e-4 の点へのレイ (その頂点の法線とテクスチャ座標に"
                                      "なるはず)"));
        checkTriangleHits(t, raysToBary(t, nearEdges, n),
                          say(which + ", rays just inside its edges (only the two vertices of that edge count)",
                              which + "、辺のすぐ内側へのレイ (その辺の 2 頂点だけが効く)"));
    }
}

// Seen from behind (the ray comes from the side the normals point away from), the
// interpolated normal is the same: it is not flipped towards the ray.
TEST(hidden_interpolation, from_behind_the_same_normal_and_texcoord)
{
    const TriangleSpec t = axisTriangle();
    checkTriangleHits(t, raysToBary(t, kInside, vec3(0, 0, -1)),
                      say("the axis triangle hit from below (from its back)", "軸の三角形を下 (裏側) から"));
    checkTriangleHits(t, raysToBary(t, kInside, vec3(0.4, -0.3, -0.5)),
                      say("the axis triangle hit obliquely from below", "軸の三角形を下から斜めに"));
}

// A flat triangle (all three vertex normals equal to the face normal, as in flat
// shading) keeps exactly that normal everywhere; t, the hit point and the material
// stay those of the framework's intersection, rays outside the triangle or outside
// (tmin, tmax) still miss, and a direction that is not of unit length changes nothing.
TEST(hidden_interpolation, flat_triangles_keep_their_face_normal_t_and_hit_point)
{
    const std::vector<std::vector<Real>> outside{
        {-0.05, 0.5, 0.55}, {0.6, -0.1, 0.5}, {0.5, 0.6, -0.1}, {1.2, -0.1, -0.1}};
    for (bool clockwise : {false, true}) {
        for (const vec3 &shift : {vec3(0), vec3(3, -2, 1)}) {
            const vec3 a = vec3(-0.6, -0.4, 0.3) + shift, b = vec3(0.9, -0.2, -0.5) + shift,
                       c = vec3(0.1, 1.1, 0.2) + shift;
            TriangleSpec t =
                clockwise ? TriangleSpec::flat(a, c, b, kMaterial) : TriangleSpec::flat(a, b, c, kMaterial);
            // One texcoord everywhere: this test is about the normal, t and the hit point.
            t.m_Texcoords[1] = t.m_Texcoords[2] = t.m_Texcoords[0] = vec2(0.3, 0.6);
            const vec3 n = t.m_Normals[0];
            std::vector<RayQuery> queries = raysToBary(t, kInside, 1.3 * n + vec3(0.2, -0.1, 0.3));
            for (const RayQuery &q : raysToBary(t, kInside, -0.7 * n))
                queries.push_back(q);
            for (RayQuery q : raysToBary(t, kInside, 0.5 * n)) {
                q.m_Ray.m_Direction *= 0.01; // t = 100
                queries.push_back(q);
            }
            for (const RayQuery &q : raysToBary(t, outside, n))
                queries.push_back(q);
            for (RayQuery q : raysToBary(t, {{0.3, 0.3, 0.4}, {0.2, 0.5, 0.3}}, n)) {
                q.m_Tmin = 1.5; // the hit at t = 1 is before tmin
                queries.push_back(q);
                q.m_Tmin = 0;
                q.m_Tmax = 0.5; // and beyond tmax
                queries.push_back(q);
            }
            checkTriangleHits(
                t, queries,
                say(std::string(clockwise ? "a clockwise" : "a counter-clockwise") +
                        " flat triangle (its face normal at all three vertices)",
                    std::string(clockwise ? "時計回りの" : "反時計回りの") + "平らな三角形 (3 頂点とも面の法線)"));
        }
    }
}

// Random stress: 12 random triangles with random smooth-shading normals (the face
// normal tilted by up to 40 degrees at each vertex) and random texcoords, each hit at
// 60 random points from random sides, compared with the oracle's interpolation; plus
// rays just outside each triangle, which must miss.
TEST(hidden_interpolation, random_triangles_and_points_match_the_oracle)
{
    oracle::Rng rng(6021023);
    for (int k = 0; k < 12; k++) {
        TriangleSpec t;
        vec3 f;
        do {
            for (vec3 &v : t.m_Vertices)
                v = rng.inBox(2);
            f = oracle::faceCross(t.m_Vertices[0], t.m_Vertices[1], t.m_Vertices[2]);
        } while (glm::length(f) < 0.5);
        f = oracle::normalized(f);
        for (int i = 0; i < 3; i++) {
            vec3 n;
            do
                n = oracle::normalized(f + 0.8 * rng.direction());
            while (glm::dot(n, f) < std::cos(40 * 3.14159265358979 / 180));
            t.m_Normals[i] = n;
            t.m_Texcoords[i] = vec2(rng.uniform(-1, 2), rng.uniform(-1, 2));
        }
        t.m_Material = k;
        std::vector<RayQuery> queries;
        for (int j = 0; j < 60; j++) {
            Real a, b, g;
            do {
                a = rng.unit();
                b = rng.unit();
                g = 1 - a - b;
            } while (std::min(a, std::min(b, g)) < 0.01);
            vec3 offset;
            do
                offset = rng.direction();
            while (std::fabs(glm::dot(offset, f)) < 0.3);
            queries.push_back(rayToBary(t, a, b, g, offset * rng.uniform(0.5, 3)));
        }
        for (int j = 0; j < 6; j++) { // just outside one edge: one weight is -0.02
            const Real u = rng.uniform(0.1, 0.9);
            Real w[3];
            w[j % 3] = -0.02;
            w[(j + 1) % 3] = 1.02 * u;
            w[(j + 2) % 3] = 1.02 * (1 - u);
            queries.push_back(rayToBary(t, w[0], w[1], w[2], f));
        }
        checkTriangleHits(t, queries,
                          say("random triangle " + std::to_string(k) + " (seed 6021023)",
                              "ランダムな三角形 " + std::to_string(k) + " (シード 6021023)"));
    }
}
