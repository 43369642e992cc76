// Hidden tests of TriangleMesh::hit (assignment/TriangleMesh.cpp): the nearest hit
// over every triangle with tmin < t < tmax, and the complete record of that triangle.
//
// Every triangle is made by hidden::meshTri: its face normal at all three vertices and
// one texcoord "tag" (tagOf(id)) at all three vertices, material id = its number. A hit
// on triangle k must therefore report exactly k's normal, tag and material whatever the
// submission's Triangle::hit does with the barycentric weights, so these tests depend
// on TriangleMesh.cpp only; and a record copied from the wrong triangle shows in every
// field. The triangles keep their ids when a mesh is shuffled; messages name both the
// id and the position in m_Triangles.
//
// Expected answers are hand-worked (which triangle is the nearest, by the construction
// of each scene, explained at each test); the t values come from the oracle's
// plane intersection (Oracle.h), which also double-checks every hand-worked answer.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "Support.h"

using namespace hidden;

namespace {

std::vector<TriangleSpec> inOrder(const std::vector<TriangleSpec> &tris, const std::vector<int> &order)
{
    std::vector<TriangleSpec> mesh;
    for (int i : order)
        mesh.push_back(tris[i]);
    return mesh;
}

const vec3 kDown(0, 0, -1);
const vec3 kUp(0, 0, 1);

} // namespace

// 40 large tilted triangles stacked along z (layer i around z = -1 - 0.25 i, slopes at
// most 0.05, so within |x|, |y| <= 1 consecutive layers stay at least 0.05 apart and
// never cross), half of them facing up and half down. Rays from above that stay inside
// |x|, |y| <= 1 must return layer 0, rays from below layer 39, and a tmin between two
// layers' t must skip the nearer ones. The mesh is tried in 8 orders: sorted, reversed
// and 6 shuffles with fixed seeds, so "first found", "last found" and "last in the
// list" are never right by luck.
TEST(hidden_mesh_hit, nearest_of_many_overlapping_any_order)
{
    oracle::Rng rng(20240611);
    const int kLayers = 40;
    std::vector<TriangleSpec> layers;
    for (int i = 0; i < kLayers; i++)
        layers.push_back(
            slab(0, 0, 1, -1 - 0.25 * i, rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), rng.below(2) == 1, i));

    std::vector<RayQuery> queries;
    std::vector<Acceptable> wants;
    for (int k = 0; k < 8; k++) { // from above: layer 0
        queries.push_back(query(vec3(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 2),
                                vec3(rng.uniform(-0.03, 0.03), rng.uniform(-0.03, 0.03), -1)));
        wants.push_back(hitOf({0}));
    }
    for (int k = 0; k < 8; k++) { // from below: layer 39
        queries.push_back(query(vec3(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), -14),
                                vec3(rng.uniform(-0.03, 0.03), rng.uniform(-0.03, 0.03), 1)));
        wants.push_back(hitOf({kLayers - 1}));
    }
    for (int k = 0; k < 10; k++) { // from above, tmin between layer j-1 and layer j: layer j
        const int j = 1 + int(rng.below(kLayers - 1));
        RayQuery q = query(vec3(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 2),
                           vec3(rng.uniform(-0.03, 0.03), rng.uniform(-0.03, 0.03), -1));
        const auto tOf = [&](int layer) {
            const TriangleSpec &s = layers[layer];
            return oracle::planeHit(q.m_Ray, s.m_Vertices[0], s.m_Vertices[1], s.m_Vertices[2]).m_T;
        };
        q.m_Tmin = 0.5 * (tOf(j - 1) + tOf(j));
        if (k % 2 == 1) // and tmax between layer j and layer j+1 (0.5 past the last layer)
            q.m_Tmax = j + 1 < kLayers ? 0.5 * (tOf(j) + tOf(j + 1)) : tOf(j) + 0.5;
        queries.push_back(q);
        wants.push_back(hitOf({j}));
    }
    for (int k = 0; k < 4; k++) { // tmax before layer 0: nothing
        RayQuery q = query(vec3(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 2), kDown);
        q.m_Tmax = rng.uniform(0.5, 2.5); // layer 0 is at t >= 2.9
        queries.push_back(q);
        wants.push_back(noHit());
    }

    std::vector<std::vector<int>> orders;
    std::vector<std::string> orderNames;
    std::vector<int> order(kLayers);
    for (int i = 0; i < kLayers; i++)
        order[i] = i;
    orders.push_back(order);
    orderNames.push_back(say("sorted from top to bottom", "上から下の順"));
    std::reverse(order.begin(), order.end());
    orders.push_back(order);
    orderNames.push_back(say("sorted from bottom to top", "下から上の順"));
    for (int seed = 1; seed <= 6; seed++) {
        oracle::Rng shuffler(1000 + seed);
        oracle::shuffle(order, shuffler);
        orders.push_back(order);
        orderNames.push_back(
            say("shuffled (seed " + std::to_string(seed) + ")", "シャッフル (シード " + std::to_string(seed) + ")"));
    }
    for (size_t o = 0; o < orders.size(); o++) {
        const std::vector<TriangleSpec> mesh = inOrder(layers, orders[o]);
        checkMeshHits(mesh, queries, wants,
                      say("40 overlapping tilted triangles stacked along z (triangle i near z = -1 - 0.25 i, "
                          "some facing up, some down), listed " +
                              orderNames[o] + ": ids " + idList(mesh),
                          "z 方向に重なった 40 枚の傾いた三角形 (三角形 i は z = -1 - 0.25 i 付近、上向きと下向きが"
                          "混在)、並び順は" +
                              orderNames[o] + ": id " + idList(mesh)),
                      2);
    }
}

// Nine triangles through the points (0.25, 0.25, -k), k = 1..9, each tilted its own
// way (so each has its own normal), id k-1 at t = k on the ray from (0.25, 0.25, 0)
// going down. The nearest (id 0, t = 1) is put first, in the middle and last, among
// the others in a fixed mixed order; with tmin = 1.5 the nearest allowed is id 1
// (t = 2), moved around the same way. Every field of the record must be that of the
// nearest: t, hit point, normal, texcoord and material.
TEST(hidden_mesh_hit, record_is_of_the_nearest_when_it_is_first_middle_or_last)
{
    std::vector<TriangleSpec> tris;
    for (int k = 1; k <= 9; k++)
        tris.push_back(slab(0.25, 0.25, 0.5, -k, 0.04 * (k - 5), 0.03 * ((k % 3) - 1), k % 2 == 0, k - 1));
    const std::vector<int> others{5, 2, 8, 3, 7, 1, 6, 4}; // everything but id 0
    for (int target : {0, 1}) {
        for (int pos : {0, 4, 8}) {
            std::vector<int> order;
            for (int id : others)
                if (id != target)
                    order.push_back(id);
            if (target == 1)
                order.push_back(0);
            order.insert(order.begin() + pos, target);
            const std::vector<TriangleSpec> mesh = inOrder(tris, order);
            const Real tmin = target == 0 ? 0 : 1.5;
            // Rays within 0.15 of (0.25, 0.25): there the tilts move each plane by at most
            // 0.03, so the order along the ray stays that of k, 1 apart.
            const std::vector<RayQuery> queries{
                query(vec3(0.25, 0.25, 0), kDown, tmin),
                query(vec3(0.3, 0.2, 0), kDown, tmin),
                query(vec3(0.2, 0.3, 0.2), vec3(0.01, -0.01, -1), tmin),
            };
            const std::vector<Acceptable> wants(queries.size(), hitOf({target}));
            checkMeshHits(mesh, queries, wants,
                          say("9 tilted triangles stacked along the ray, triangle k-1 at t = k (k = 1..9), the "
                              "nearest allowed one (id " +
                                  std::to_string(target) + ") at position " + std::to_string(pos) +
                                  " of m_Triangles; ids in list order: " + idList(mesh),
                              "レイに沿って重なった 9 枚の傾いた三角形 (三角形 k-1 が t = k、k = 1..9)、有効な中で"
                              "一番手前の三角形 (id " +
                                  std::to_string(target) + ") は m_Triangles の " + std::to_string(pos) +
                                  " 番目。並び順の id: " + idList(mesh)));
        }
    }
}

// A mesh of 18 small triangles that do not overlap: in the plane z = -3 the lower-left
// halves of the unit cells (i, j), i, j = 0..2 (ids 3i + j), in z = -5 the upper-right
// halves (ids 9 + 3i + j), with gaps of 0.2 between them. Rays straight down through
// (i + 0.3, j + 0.3) can only hit the upper triangle of that cell, through
// (i + 0.7, j + 0.7) only the lower one, through the gaps nothing; rays pointing away,
// starting past the triangles, or running parallel to them hit nothing.
TEST(hidden_mesh_hit, hits_the_right_one_of_many_and_misses_where_nothing_is)
{
    std::vector<TriangleSpec> tris;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            tris.push_back(
                meshTri(vec3(i + 0.1, j + 0.1, -3), vec3(i + 0.9, j + 0.1, -3), vec3(i + 0.1, j + 0.9, -3), 3 * i + j));
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            tris.push_back(meshTri(vec3(i + 0.9, j + 0.9, -5), vec3(i + 0.1, j + 0.9, -5), vec3(i + 0.9, j + 0.1, -5),
                                   9 + 3 * i + j));
    std::vector<int> order(18);
    for (int i = 0; i < 18; i++)
        order[i] = i;
    oracle::Rng shuffler(77);
    oracle::shuffle(order, shuffler);
    const std::vector<TriangleSpec> mesh = inOrder(tris, order);

    std::vector<RayQuery> queries;
    std::vector<Acceptable> wants;
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            queries.push_back(query(vec3(i + 0.3, j + 0.3, 0), kDown));
            wants.push_back(hitOf({3 * i + j}));
            queries.push_back(query(vec3(i + 0.7, j + 0.7, 0), kDown));
            wants.push_back(hitOf({9 + 3 * i + j}));
            queries.push_back(query(vec3(i + 0.7, j + 0.7, -4), kDown)); // starts between the planes
            wants.push_back(hitOf({9 + 3 * i + j}));
            queries.push_back(query(vec3(i + 0.3, j + 0.3, -4), kDown)); // its triangle is behind it
            wants.push_back(noHit());
            queries.push_back(query(vec3(i + 0.5, j + 0.04, 0), kDown)); // the gap between cells
            wants.push_back(noHit());
            queries.push_back(query(vec3(i + 0.3, j + 0.3, 0), kUp)); // pointing away
            wants.push_back(noHit());
            queries.push_back(query(vec3(i + 0.7, j + 0.7, -6), kDown)); // starts past both planes
            wants.push_back(noHit());
        }
    }
    // Parallel to the planes: in z = -3 (inside the plane of the upper triangles), in
    // z = -4 (between) and in z = -5.
    for (Real z : {-3.0, -4.0, -5.0}) {
        queries.push_back(query(vec3(-1, 0.3, z), vec3(1, 0, 0)));
        wants.push_back(noHit());
        queries.push_back(query(vec3(0.3, -1, z), vec3(0, 1, 0)));
        wants.push_back(noHit());
    }
    // Oblique: from (0.3, 0.3, 0) towards (1.3, 2.3, -3): meets z = -3 at (1.3, 2.3) =
    // cell (1, 2) at local (0.3, 0.3): the upper triangle 5.
    queries.push_back(query(vec3(0.3, 0.3, 0), vec3(1, 2, -3)));
    wants.push_back(hitOf({5}));
    checkMeshHits(mesh, queries, wants,
                  say("18 small triangles side by side in two planes (z = -3: ids 0..8, z = -5: ids 9..17), "
                      "shuffled: ids in list order " +
                          idList(mesh, 18),
                      "2 つの平面に並んだ 18 枚の小さな三角形 (z = -3 に id 0..8、z = -5 に id 9..17)、"
                      "シャッフル済み: 並び順の id " +
                          idList(mesh, 18)));
}

// Ties: two triangles hit at the same t. Either one's record is right, but it must be
// ONE triangle's complete record (t, hit point, normal, texcoord, material together).
//  (a) the same triangle twice with opposite windings (normals +z and -z);
//  (b) a horizontal triangle and one tilted about the line x = 0.25, z = -2: rays with
//      x = 0.25 meet both at t = 2; at x = 0.75 the tilted one is nearer, at x = -0.25
//      the horizontal one;
//  (c) three triangles through (0.25, 0.25, -2) behind a nearer one at t = 1: with
//      tmin = 1.5 any of the three.
TEST(hidden_mesh_hit, ties_at_equal_t_give_one_consistent_record)
{
    const vec3 a(-1, -1, -2), b(3, -1, -2), c(-1, 3, -2);
    const TriangleSpec up = meshTri(a, b, c, 0), down = meshTri(a, c, b, 1);
    for (const std::vector<TriangleSpec> &mesh :
         {std::vector<TriangleSpec>{up, down}, std::vector<TriangleSpec>{down, up}}) {
        const std::vector<RayQuery> queries{query(vec3(0.25, 0.25, 0), kDown), query(vec3(0.5, -0.25, 1), kDown),
                                            query(vec3(0, 0, 0), vec3(0.1, 0.2, -1))};
        checkMeshHits(mesh, queries, std::vector<Acceptable>(queries.size(), hitOf({0, 1})),
                      say("two copies of the triangle (-1,-1,-2), (3,-1,-2), (-1,3,-2), id 0 counter-clockwise "
                          "(normal +z) and id 1 clockwise (normal -z), ids in list order " +
                              idList(mesh),
                          "三角形 (-1,-1,-2), (3,-1,-2), (-1,3,-2) の 2 つのコピー (id 0 は反時計回りで法線 +z、"
                          "id 1 は時計回りで法線 -z)、並び順の id " +
                              idList(mesh)));
    }

    const TriangleSpec flat = slab(0.25, 0.25, 1, -2, 0, 0, false, 2);
    const TriangleSpec tilted = slab(0.25, 0.25, 1, -2, 0.5, 0, false, 3);
    for (const std::vector<TriangleSpec> &mesh :
         {std::vector<TriangleSpec>{flat, tilted}, std::vector<TriangleSpec>{tilted, flat}}) {
        const std::vector<RayQuery> queries{query(vec3(0.25, 0.25, 0), kDown), query(vec3(0.25, 0.75, 0), kDown),
                                            query(vec3(0.75, 0.25, 0), kDown), query(vec3(-0.25, 0.25, 0), kDown)};
        const std::vector<Acceptable> wants{hitOf({2, 3}), hitOf({2, 3}), hitOf({3}), hitOf({2})};
        checkMeshHits(mesh, queries, wants,
                      say("a horizontal triangle (id 2, z = -2) and a tilted one (id 3, z = -2 + 0.5 (x - 0.25)) "
                          "crossing along the line x = 0.25, z = -2; ids in list order " +
                              idList(mesh),
                          "水平な三角形 (id 2、z = -2) と傾いた三角形 (id 3、z = -2 + 0.5 (x - 0.25)) が直線 "
                          "x = 0.25, z = -2 で交わる。並び順の id " +
                              idList(mesh)));
    }

    const TriangleSpec t4 = slab(0.25, 0.25, 1, -2, 0, 0, true, 4);
    const TriangleSpec t5 = slab(0.25, 0.25, 1, -2, 0.5, 0, false, 5);
    const TriangleSpec t6 = slab(0.25, 0.25, 1, -2, 0, -0.5, true, 6);
    const TriangleSpec t7 = slab(0.25, 0.25, 1, -1, 0, 0, false, 7);
    for (const std::vector<TriangleSpec> &mesh :
         {std::vector<TriangleSpec>{t4, t5, t6, t7}, std::vector<TriangleSpec>{t7, t6, t5, t4},
          std::vector<TriangleSpec>{t5, t7, t4, t6}}) {
        const std::vector<RayQuery> queries{query(vec3(0.25, 0.25, 0), kDown, 0),
                                            query(vec3(0.25, 0.25, 0), kDown, 1.5)};
        const std::vector<Acceptable> wants{hitOf({7}), hitOf({4, 5, 6})};
        checkMeshHits(mesh, queries, wants,
                      say("three triangles through (0.25, 0.25, -2) with different tilts (ids 4, 5, 6) behind a "
                          "triangle at z = -1 (id 7); ids in list order " +
                              idList(mesh),
                          "(0.25, 0.25, -2) を通る傾きの違う 3 枚の三角形 (id 4, 5, 6) と、その手前 z = -1 の"
                          "三角形 (id 7)。並び順の id " +
                              idList(mesh)));
    }
}

// tmin and tmax are open bounds: a hit exactly at t == tmin or t == tmax does not
// count. Triangles at z = -1, -2, -3 (ids 1, 2, 3; exact arithmetic, see horizontalTri)
// and the ray from (0.25, 0.25, 0) down: t = 1, 2, 3 exactly (with direction
// (0, 0, -0.5): t = 2, 4, 6; with (0, 0, -2): t = 0.5, 1, 1.5).
TEST(hidden_mesh_hit, tmin_and_tmax_exactly_at_a_hit_are_excluded)
{
    const std::vector<TriangleSpec> mesh{horizontalTri(-3, 3), horizontalTri(-1, 1), horizontalTri(-2, 2, true)};
    const vec3 o(0.25, 0.25, 0);
    struct Case
    {
        vec3 m_Dir;
        Real m_Tmin, m_Tmax;
        Acceptable m_Want;
    };
    const Case cases[] = {
        {kDown, 1, 3, hitOf({2})},    // t = 1 == tmin and t = 3 == tmax excluded
        {kDown, 2, kInf, hitOf({3})}, // t = 2 == tmin excluded
        {kDown, 1, kInf, hitOf({2})}, // t = 1 == tmin excluded
        {kDown, 0, 3, hitOf({1})},    // nearest is inside anyway
        {kDown, 1, 2, noHit()},       // both ends exactly at hits
        {kDown, 2, 3, noHit()},
        {kDown, 0, 1, noHit()},               // t = 1 == tmax
        {kDown, 3, kInf, noHit()},            // t = 3 == tmin
        {vec3(0, 0, -0.5), 2, 6, hitOf({2})}, // t = 2, 4, 6
        {vec3(0, 0, -0.5), 4, kInf, hitOf({3})},
        {vec3(0, 0, -0.5), 2, 4, noHit()},
        {vec3(0, 0, -2), 0.5, 1.5, hitOf({2})}, // t = 0.5, 1, 1.5
        {vec3(0, 0, -2), 0, 0.5, noHit()},
        {vec3(0, 0, -2), 1, 1.5, noHit()},
    };
    std::vector<RayQuery> queries;
    std::vector<Acceptable> wants;
    for (const Case &c : cases) {
        queries.push_back(query(o, c.m_Dir, c.m_Tmin, c.m_Tmax));
        wants.push_back(c.m_Want);
    }
    checkMeshHits(mesh, queries, wants,
                  say("three horizontal triangles at z = -3, -1, -2 (ids 3, 1, 2, in this list order), hit exactly at "
                      "t = 1, 2, 3 by the ray from (0.25, 0.25, 0) going down; tmin and tmax placed exactly on hits "
                      "(only tmin < t < tmax counts)",
                      "z = -3, -1, -2 の 3 枚の水平な三角形 (この並び順で id 3, 1, 2)。(0.25, 0.25, 0) から下向きの"
                      "レイとちょうど t = 1, 2, 3 で交差し、tmin や tmax をちょうど交点の t に置く (tmin < t < tmax "
                      "だけが有効)"),
                  4);
}

// Hits just inside either end of the interval count. The same three triangles, met at
// t0 = 1, 2, 3 (and, with directions of length 100 and 0.01, at t0 = 0.01, 0.02, 0.03
// and 100, 200, 300); tmin or tmax lies 1e-4 t0 before or after a hit. Float rounding
// moves t by about 1e-7 t0, so every correct computation agrees, while a hit that
// shrinks the interval by an epsilon of its own (tmin + 1e-3, "against acne") skips the
// hit just after tmin and returns a farther one.
TEST(hidden_mesh_hit, hits_just_inside_tmin_or_tmax_count)
{
    const std::vector<TriangleSpec> mesh{horizontalTri(-3, 3), horizontalTri(-1, 1), horizontalTri(-2, 2, true)};
    const vec3 o(0.25, 0.25, 0);
    const Real d = 1e-4;
    std::vector<RayQuery> queries;
    std::vector<Acceptable> wants;
    for (const Real length : {1.0, 100.0, 0.01}) {
        const vec3 dir(0, 0, -length);
        const Real t1 = 1 / length, t2 = 2 / length; // the hits on ids 1 and 2
        const auto add = [&](Real tmin, Real tmax, const Acceptable &want) {
            queries.push_back(query(o, dir, tmin, tmax));
            wants.push_back(want);
        };
        add(t1 * (1 - d), kInf, hitOf({1})); // just after tmin
        add(t2 * (1 - d), kInf, hitOf({2}));
        add(0, t1 * (1 + d), hitOf({1}));            // just before tmax
        add(t2 * (1 - d), t2 * (1 + d), hitOf({2})); // both at once
        add(t1 * (1 + d), kInf, hitOf({2}));         // just before tmin: the next one
        add(0, t1 * (1 - d), noHit());               // just after tmax: none
    }
    checkMeshHits(
        mesh, queries, wants,
        say("three horizontal triangles at z = -3, -1, -2 (ids 3, 1, 2, in this list order), the ray from "
            "(0.25, 0.25, 0) going down with directions of length 1, 100 and 0.01; tmin or tmax 1e-4 t "
            "before or after a hit. Do not shrink (tmin, tmax) by an epsilon of your own: the caller's "
            "tmin already keeps a surface from hitting itself",
            "z = -3, -1, -2 の 3 枚の水平な三角形 (この並び順で id 3, 1, 2)。(0.25, 0.25, 0) から下向きで"
            "長さ 1、100、0.01 の方向のレイ。tmin や tmax を交点の 1e-4 t 手前や後ろに置く。(tmin, tmax) を"
            "自分の epsilon で狭めないこと: 面が自分自身に当たらないようにするのは、呼び出し側の tmin の役目です"),
        4);
}

// Back faces count: a triangle is hit from either side (no culling). id 0 at z = -1 faces down, id 1
// at z = -2 faces up, id 2 at z = -3 (tilted) faces up. From above, the nearest (id 0)
// is seen from its back; from below, the nearest (id 2) too.
TEST(hidden_mesh_hit, back_facing_triangles_are_hit)
{
    const TriangleSpec b0 = slab(0.25, 0.25, 1, -1, 0, 0, true, 0);
    const TriangleSpec f1 = slab(0.25, 0.25, 1, -2, 0.1, -0.05, false, 1);
    const TriangleSpec b2 = slab(0.25, 0.25, 1, -3, -0.1, 0.08, false, 2);
    for (const std::vector<TriangleSpec> &mesh :
         {std::vector<TriangleSpec>{b0, f1, b2}, std::vector<TriangleSpec>{b2, f1, b0}}) {
        const std::vector<RayQuery> queries{
            query(vec3(0.25, 0.25, 0), kDown),    query(vec3(0, 0.5, 0), vec3(0.05, -0.05, -1)),
            query(vec3(0.25, 0.25, -5), kUp),     query(vec3(0.5, 0, -5), vec3(-0.05, 0.05, 1)),
            query(vec3(0.25, 0.25, -1.5), kDown), // starts between: id 1 seen from its front
            query(vec3(0.25, 0.25, -2.5), kUp),   // starts between: id 1 seen from its back
        };
        const std::vector<Acceptable> wants{hitOf({0}), hitOf({0}), hitOf({2}), hitOf({2}), hitOf({1}), hitOf({1})};
        checkMeshHits(mesh, queries, wants,
                      say("three stacked triangles: id 0 at z = -1 facing down, id 1 at z = -2 facing up, id 2 at "
                          "z = -3 facing up; ids in list order " +
                              idList(mesh) + " (a triangle is hit from both sides)",
                          "重なった 3 枚の三角形: z = -1 の下向き id 0、z = -2 の上向き id 1、z = -3 の上向き id 2。"
                          "並び順の id " +
                              idList(mesh) + " (三角形は裏からでも交差する)"));
    }
    // Alone: a triangle seen only from behind.
    const std::vector<TriangleSpec> alone{b0};
    checkMeshHits(alone, {query(vec3(0.25, 0.25, 0), kDown), query(vec3(-0.5, 0.9, 3), vec3(0.1, -0.1, -1))},
                  {hitOf({0}), hitOf({0})},
                  say("one triangle at z = -1 facing down (away from the rays, which come from above)",
                      "z = -1 の下向きの三角形 1 枚 (上から来るレイからは裏側)"));
}

// A reflected or shadow ray starts on the surface it leaves, with tmin = 1e-6 so that
// it does not hit that surface again at t = 0 (or at t = +-1e-17 after rounding).
//  (a) exact: the ray starts on id 0 at z = -2; down it must hit id 1 (z = -3), up id 2
//      (z = 0);
//  (b) a tilted triangle S (id 3) and two large parallel copies of it 0.5 in front
//      (id 4) and 0.7 behind (id 5); rays start at points of S (computed in double, so
//      not exactly on its plane) and leave on either side;
//  (c) with nothing else on that side: no hit.
TEST(hidden_mesh_hit, ray_starting_on_a_surface_with_tmin_1e6_skips_that_surface)
{
    const Real eps = 1e-6;
    {
        const std::vector<TriangleSpec> mesh{horizontalTri(-2, 0), horizontalTri(-3, 1), horizontalTri(0, 2, true)};
        const vec3 o(0.25, 0.25, -2);
        checkMeshHits(mesh,
                      {query(o, kDown, eps), query(o, kUp, eps), query(o, vec3(0.1, 0.05, -1), eps),
                       query(o, vec3(-0.2, 0.1, 1), eps)},
                      {hitOf({1}), hitOf({2}), hitOf({1}), hitOf({2})},
                      say("rays starting at (0.25, 0.25, -2) on triangle 0 (z = -2) with tmin = 1e-6; triangle 1 at "
                          "z = -3, triangle 2 at z = 0",
                          "三角形 0 (z = -2) 上の点 (0.25, 0.25, -2) から出る tmin = 1e-6 のレイ。三角形 1 は z = -3、"
                          "三角形 2 は z = 0"));
    }
    const vec3 s0(-0.7, -0.4, 0.1), s1(0.8, -0.5, -0.2), s2(0.1, 0.9, 0.3);
    const vec3 n = oracle::unitFaceNormal(s0, s1, s2);
    const vec3 centre = (s0 + s1 + s2) / 3.0;
    const auto bigCopy = [&](Real offset, int id) {
        const auto grow = [&](const vec3 &v) { return centre + 6.0 * (v - centre) + offset * n; };
        return meshTri(grow(s0), grow(s1), grow(s2), id);
    };
    const TriangleSpec S = meshTri(s0, s1, s2, 3);
    const TriangleSpec front = bigCopy(0.5, 4), back = bigCopy(-0.7, 5);
    // An oblique direction on each side: n tilted by about 40 degrees.
    const vec3 side = oracle::normalized(glm::cross(n, vec3(0.3, 0.2, 0.9)));
    std::vector<RayQuery> queries;
    std::vector<Acceptable> wants, wantsAlone;
    const Real bary[3][3] = {{0.2, 0.3, 0.5}, {0.6, 0.2, 0.2}, {1.0 / 3, 1.0 / 3, 1.0 / 3}};
    for (const auto &w : bary) {
        const vec3 p = w[0] * s0 + w[1] * s1 + w[2] * s2;
        for (const vec3 &d : {n, -n, n + 0.8 * side, -n - 0.8 * side}) {
            queries.push_back(query(p, d, eps));
            wants.push_back(hitOf({glm::dot(d, n) > 0 ? 4 : 5}));
            wantsAlone.push_back(noHit());
        }
    }
    for (const std::vector<TriangleSpec> &mesh :
         {std::vector<TriangleSpec>{S, front, back}, std::vector<TriangleSpec>{front, back, S}}) {
        checkMeshHits(mesh, queries, wants,
                      say("rays with tmin = 1e-6 starting on the tilted triangle 3 " + str(S) +
                              ", with large parallel triangles 0.5 in front of it (id 4) and 0.7 behind it (id 5); ids "
                              "in list order " +
                              idList(mesh),
                          "傾いた三角形 3 " + str(S) +
                              " 上から出る tmin = 1e-6 のレイ。その 0.5 手前 (id 4) と 0.7 "
                              "奥 (id 5) に平行な大きな三角形がある。並び順の id " +
                              idList(mesh)));
    }
    checkMeshHits({S}, queries, wantsAlone,
                  say("rays with tmin = 1e-6 starting on the only triangle (id 3) " + str(S) +
                          ": the ray must not hit its own starting surface",
                      "ただ 1 つの三角形 (id 3) " + str(S) +
                          " 上から出る tmin = 1e-6 のレイ: 出発した面自身に"
                          "交差してはいけない"));
}

// Triangles without area never hit (and must not put NaN into a record):
// id 0 has collinear vertices on the line x = y at z = -1, id 1 two equal vertices
// (z = -1.5), id 2 three equal vertices, all at the point (0.25, 0.25, -0.5) on the
// ray, id 3 three points on the ray itself. id 4 (z = -2) is a real triangle behind
// them: the ray from (0.25, 0.25, 0) down must hit it at t = 2.
TEST(hidden_mesh_hit, degenerate_triangles_are_never_hit_and_give_no_nan)
{
    const TriangleSpec d0 = meshTri(vec3(0, 0, -1), vec3(0.5, 0.5, -1), vec3(1, 1, -1), 0);
    const TriangleSpec d1 = meshTri(vec3(0.25, 0.25, -1.5), vec3(0.25, 0.25, -1.5), vec3(1, 0, -1.5), 1);
    const TriangleSpec d2 = meshTri(vec3(0.25, 0.25, -0.5), vec3(0.25, 0.25, -0.5), vec3(0.25, 0.25, -0.5), 2);
    const TriangleSpec d3 = meshTri(vec3(0.25, 0.25, -0.2), vec3(0.25, 0.25, -0.4), vec3(0.25, 0.25, -0.6), 3);
    const TriangleSpec real = horizontalTri(-2, 4);
    const std::vector<RayQuery> queries{query(vec3(0.25, 0.25, 0), kDown), query(vec3(0.5, 0.5, 0), kDown),
                                        query(vec3(0, 0, 0), vec3(0.25, 0.25, -1)),
                                        query(vec3(1.25, 0.25, -1.5), vec3(-1, 0, 0))};
    checkMeshHits({d0, d1, d2, d3, real}, queries, {hitOf({4}), hitOf({4}), hitOf({4}), noHit()},
                  say("four zero-area triangles (ids 0..3) lying on the rays, then a real triangle (id 4) at z = -2",
                      "レイ上にある面積 0 の三角形 4 つ (id 0..3) と、その後ろ z = -2 の普通の三角形 (id 4)"));
    checkMeshHits({real, d3, d2, d1, d0}, queries, {hitOf({4}), hitOf({4}), hitOf({4}), noHit()},
                  say("a real triangle (id 4) at z = -2 listed first, then four zero-area triangles (ids 3..0) in "
                      "front of it on the rays",
                      "最初に z = -2 の普通の三角形 (id 4)、その後にレイ上でその手前にある面積 0 の三角形 4 つ "
                      "(id 3..0)"));
    checkMeshHits({d0, d1, d2, d3}, queries, {noHit(), noHit(), noHit(), noHit()},
                  say("only four zero-area triangles (ids 0..3) lying on the rays",
                      "レイ上にある面積 0 の三角形 4 つ (id 0..3) だけ"));
}

// Huge triangles (coordinates of 1e6): id 0 in the plane z = -5 covering
// x, y >= -1e6, x + y <= 1e6; id 1 in the plane x = 7 covering y, z >= -1e6,
// y + z <= 1e6; and an ordinary triangle id 2 at z = -2 around the origin.
TEST(hidden_mesh_hit, huge_triangles_of_size_1e6)
{
    const TriangleSpec h = meshTri(vec3(-1e6, -1e6, -5), vec3(2e6, -1e6, -5), vec3(-1e6, 2e6, -5), 0);
    const TriangleSpec v = meshTri(vec3(7, -1e6, -1e6), vec3(7, 2e6, -1e6), vec3(7, -1e6, 2e6), 1);
    const TriangleSpec s = horizontalTri(-2, 2);
    const std::vector<RayQuery> queries{
        query(vec3(0.25, 0.25, 0), kDown),               // id 2 (t = 2) before id 0 (t = 5)
        query(vec3(10, 20, 0), kDown),                   // beside id 2: id 0 at t = 5
        query(vec3(5e5, -3e5, 100), vec3(0.1, 0.2, -1)), // id 0 at t = 105
        query(vec3(-1e5, 3e5, 50), kDown),               // id 0 at t = 55
        query(vec3(0, 0, 0), vec3(1, 0.1, 0.2)),         // id 1 at t = 7 (going up, id 0 behind)
        query(vec3(0, 0, 0), vec3(1, 0.3, -0.4)),        // id 1 at t = 7, before id 0 (t = 12.5)
        query(vec3(0, 0, 0), vec3(0.2, 0.1, -1)),        // id 2 at t = 2, before id 0 (5) and id 1 (35)
        query(vec3(3, 3, 0), vec3(0.2, 0.1, -1)),        // beside id 2: id 0 at t = 5 before id 1 (t = 20)
        query(vec3(1.5e6, 1.5e6, 0), kDown),             // outside id 0: nothing
        query(vec3(0, 2e6, 2e6), vec3(1, 0, 0)),         // outside id 1 (y + z = 4e6): nothing
    };
    const std::vector<Acceptable> wants{hitOf({2}), hitOf({0}), hitOf({0}), hitOf({0}), hitOf({1}),
                                        hitOf({1}), hitOf({2}), hitOf({0}), noHit(),    noHit()};
    for (const std::vector<TriangleSpec> &mesh :
         {std::vector<TriangleSpec>{h, v, s}, std::vector<TriangleSpec>{s, v, h}}) {
        checkMeshHits(mesh, queries, wants,
                      say("two huge triangles (id 0 in the plane z = -5 and id 1 in the plane x = 7, corners at "
                          "+-1e6 and 2e6) and an ordinary one (id 2 at z = -2); ids in list order " +
                              idList(mesh),
                          "2 枚の巨大な三角形 (平面 z = -5 の id 0 と平面 x = 7 の id 1、頂点の座標は +-1e6 や 2e6) と"
                          "普通の三角形 (z = -2 の id 2)。並び順の id " +
                              idList(mesh)));
    }
}

// Tiny triangles (edges of 1e-4): id 0 at z = -1 with corner (0.3, 0.2, -1), id 1 the
// tilted (1e-4,0,0), (0,1e-4,0), (0,0,1e-4) near the origin, and a large one (id 2)
// behind id 0 at z = -2. Rays aimed at a tiny triangle's inside must hit it, rays
// aimed just outside it (by a third of its size or more) must go past it.
TEST(hidden_mesh_hit, tiny_triangles_of_size_1e_minus_4)
{
    const Real e = 1e-4;
    const vec3 c(0.3, 0.2, -1);
    const TriangleSpec t0 = meshTri(c, c + vec3(e, 0, 0), c + vec3(0, e, 0), 0);
    const TriangleSpec t1 = meshTri(vec3(e, 0, 0), vec3(0, e, 0), vec3(0, 0, e), 1);
    const TriangleSpec big = slab(0.3, 0.2, 1, -2, 0, 0, false, 2);
    const vec3 o(0, 0, 0);
    const vec3 centroid0 = c + vec3(e / 3, e / 3, 0);
    const vec3 centroid1(e / 3, e / 3, e / 3);
    const vec3 o1(1, 1, 1);
    const std::vector<RayQuery> queries{
        query(o, centroid0),                                    // id 0 at t = 1
        query(o, c + vec3(0.2 * e, 0.2 * e, 0)),                // inside id 0 near its corner
        query(o, c + vec3(0.45 * e, 0.45 * e, 0)),              // inside id 0 near its long edge
        query(o, c + vec3(0.7 * e, 0.7 * e, 0)),                // beyond the long edge: id 2
        query(o, c + vec3(-0.3 * e, 0.3 * e, 0)),               // left of it: id 2
        query(o, c + vec3(0.3 * e, -0.4 * e, 0)),               // below it: id 2
        query(o1, centroid1 - o1),                              // id 1 at t = 1
        query(o1, centroid1 + vec3(0.4 * e, -0.4 * e, 0) - o1), // past id 1 (outside its edge): id 2
        query(vec3(0, 0, -1), vec3(e / 4, e / 5, 1)),           // from below into id 1
    };
    const std::vector<Acceptable> wants{hitOf({0}), hitOf({0}), hitOf({0}), hitOf({2}), hitOf({2}),
                                        hitOf({2}), hitOf({1}), hitOf({2}), hitOf({1})};
    for (const std::vector<TriangleSpec> &mesh :
         {std::vector<TriangleSpec>{t0, t1, big}, std::vector<TriangleSpec>{big, t1, t0}}) {
        checkMeshHits(mesh, queries, wants,
                      say("two tiny triangles with edges of 1e-4 (id 0 at " + str(c) +
                              ", id 1 near the origin) and "
                              "a large one (id 2) at z = -2; ids in list order " +
                              idList(mesh),
                          "辺の長さ 1e-4 の小さな三角形 2 つ (" + str(c) +
                              " の id 0 と原点付近の id 1) と z = -2 の"
                              "大きな三角形 (id 2)。並び順の id " +
                              idList(mesh)));
    }
}

// A mesh with no triangles hits nothing; with one triangle, the same rays hit it.
TEST(hidden_mesh_hit, empty_mesh_hits_nothing_one_triangle_does)
{
    const std::vector<RayQuery> queries{query(vec3(0.25, 0.25, 0), kDown), query(vec3(0, 0, 0), vec3(0.1, 0.1, -1)),
                                        query(vec3(0.25, 0.25, -5), kUp)};
    checkMeshHits({}, queries, {noHit(), noHit(), noHit()},
                  say("an empty mesh (m_Triangles has no triangles)", "空のメッシュ (m_Triangles に三角形がない)"));
    checkMeshHits({horizontalTri(-2, 0)}, queries, {hitOf({0}), hitOf({0}), hitOf({0})},
                  say("a mesh of one triangle at z = -2", "z = -2 の三角形 1 枚だけのメッシュ"));
}

// t is the ray parameter, whatever the length of the direction: with direction
// (0, 0, -0.01) the triangles at z = -1, -2, -3 are at t = 100, 200, 300, with
// (0, 0, -4) at t = 0.25, 0.5, 0.75; tmin and tmax are in the same units.
TEST(hidden_mesh_hit, direction_not_of_unit_length_t_is_the_ray_parameter)
{
    const std::vector<TriangleSpec> mesh{horizontalTri(-2, 2), horizontalTri(-3, 3), horizontalTri(-1, 1)};
    const vec3 o(0.25, 0.25, 0);
    const std::vector<RayQuery> queries{
        query(o, vec3(0, 0, -0.01)),          // t = 100: id 1
        query(o, vec3(0, 0, -0.01), 150),     // id 2 at t = 200
        query(o, vec3(0, 0, -4)),             // t = 0.25: id 1
        query(o, vec3(0, 0, -4), 0.3, 0.6),   // id 2 at t = 0.5
        query(o, vec3(0, 0, -4), 0.6, 0.7),   // nothing between 0.6 and 0.7
        query(o, vec3(0.3, -0.2, -2.5)),      // oblique, |d| > 1: id 1 at t = 0.4
        query(o, vec3(0.3, -0.2, -2.5), 0.5), // id 2 at t = 0.8
    };
    const std::vector<Acceptable> wants{hitOf({1}), hitOf({2}), hitOf({1}), hitOf({2}),
                                        noHit(),    hitOf({1}), hitOf({2})};
    checkMeshHits(mesh, queries, wants,
                  say("three horizontal triangles at z = -2, -3, -1 (ids 2, 3, 1 in this list order) and rays whose "
                      "direction is not of length 1 (t is the ray parameter: hit point = origin + t * direction)",
                      "z = -2, -3, -1 の 3 枚の水平な三角形 (この並び順で id 2, 3, 1) と、方向ベクトルの長さが 1 "
                      "でないレイ (t はレイのパラメータ: 交点 = 始点 + t * 方向)"));
}

// One query must not influence the next: hits, misses and different tmin/tmax in
// turn on the same mesh (no state kept between calls, e.g. in a static variable).
TEST(hidden_mesh_hit, successive_queries_do_not_influence_each_other)
{
    const std::vector<TriangleSpec> mesh{horizontalTri(-3, 3), horizontalTri(-1, 1), horizontalTri(-2, 2)};
    const vec3 o(0.25, 0.25, 0);
    const std::vector<RayQuery> queries{
        query(o, kDown),
        query(vec3(5, 5, 0), kDown),
        query(o, kDown, 1.5),
        query(o, kDown, 0, 0.5),
        query(o, kDown),
        query(o, kDown, 2.5),
        query(o, kUp),
        query(vec3(0.25, 0.25, -9), kUp),
        query(o, kDown, 0, 1.5),
        query(vec3(5, 5, 0), kDown),
        query(o, kDown, 1.5, 2.5),
        query(o, kDown),
    };
    const std::vector<Acceptable> wants{hitOf({1}), noHit(),    hitOf({2}), noHit(), hitOf({1}), hitOf({3}),
                                        noHit(),    hitOf({3}), hitOf({1}), noHit(), hitOf({2}), hitOf({1})};
    checkMeshHits(mesh, queries, wants,
                  say("three horizontal triangles at z = -3, -1, -2 (ids 3, 1, 2 in this list order) and twelve "
                      "queries in a row that alternate hits and misses",
                      "z = -3, -1, -2 の 3 枚の水平な三角形 (この並び順で id 3, 1, 2) に、交差と非交差が交互に"
                      "なる 12 回の問い合わせを続けて行う"),
                  4);
}

// Random stress: 200 random triangles in the box [-1, 1]^3 and 2,000 random rays
// (from outside and from inside the box, directions of random length, tmin of 0, 1e-6
// or more, tmax unbounded or cutting), each answer compared with the oracle's brute
// force nearest hit. Within the tolerances (near an edge, near tmin/tmax, grazing,
// near-ties) either answer is accepted.
TEST(hidden_mesh_hit, random_soup_of_200_triangles_and_2000_rays_matches_the_oracle)
{
    oracle::Rng rng(987654321);
    std::vector<TriangleSpec> mesh;
    while (mesh.size() < 200) {
        const vec3 c = rng.inBox(1);
        const vec3 e1 = rng.direction() * rng.uniform(0.2, 0.8);
        const vec3 e2 = rng.direction() * rng.uniform(0.2, 0.8);
        const Real area2 = glm::length(glm::cross(e1, e2));
        if (area2 < 0.2 * glm::length(e1) * glm::length(e2)) // no slivers
            continue;
        mesh.push_back(
            meshTri(c - (e1 + e2) / 3.0, c + e1 - (e1 + e2) / 3.0, c + e2 - (e1 + e2) / 3.0, int(mesh.size())));
    }
    std::vector<RayQuery> queries;
    std::vector<Acceptable> wants;
    int definiteHits = 0;
    while (queries.size() < 2000) {
        RayQuery q;
        const vec3 target = rng.inBox(1);
        if (rng.unit() < 0.7) {
            const vec3 origin = rng.direction() * 3.0;
            q = query(origin, (target - origin) * rng.uniform(0.3, 3));
        } else {
            q = query(rng.inBox(1), rng.direction() * rng.uniform(0.3, 3));
        }
        const Real u = rng.unit();
        q.m_Tmin = u < 0.5 ? 0 : u < 0.7 ? 1e-6 : rng.uniform(0, 1.5);
        if (rng.unit() < 0.35)
            q.m_Tmax = q.m_Tmin + rng.uniform(0.05, 2);
        queries.push_back(q);
        wants.push_back(oracleAcceptable(mesh, q));
        if (!wants.back().m_MissOk)
            definiteHits++;
    }
    ASSERT_GT(definiteHits, 800) << "grader self-check: the random scene should produce many hits";
    checkMeshHits(mesh, queries, wants,
                  say("a random soup of 200 triangles in the box [-1, 1]^3 (seed 987654321) and 2,000 random rays",
                      "箱 [-1, 1]^3 の中のランダムな 200 枚の三角形 (シード 987654321) と 2,000 本のランダムなレイ"),
                  4);
}
