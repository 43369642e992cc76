// Hidden tests of TriangleMesh::shadowHit (assignment/TriangleMesh.cpp): true when any
// triangle blocks the ray with tmin < t < tmax (not necessarily the nearest).
//
// The standard shadow ray: from the surface point p = (0.25, 0.25, 0) towards a light
// at L = (0.25, 0.25, -4), direction d = L - p = (0, 0, -4) (not of unit length: t = 1
// is the light), tmin = 1e-6, tmax = 1. It meets the plane z = -c at t = c / 4, exactly
// for the horizontalTri triangles (Support.h). Expected answers are hand-worked (which
// triangles lie between p and the light); the oracle double-checks each.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "Support.h"

using namespace hidden;

namespace {

const Real kEps = 1e-6;
const vec3 kP(0.25, 0.25, 0);
const vec3 kToLight(0, 0, -4);

RayQuery shadowRay(const vec3 &from, const vec3 &light, Real tmin = kEps, Real tmax = 1)
{
    return query(from, light - from, tmin, tmax);
}

// A few shadow rays near the standard one: all cross the planes z = -c (c in 0..4) at
// t = c / 4 within |x|, |y| <= 0.6, i.e. inside every horizontalTri.
std::vector<RayQuery> shadowRays()
{
    return {
        query(kP, kToLight, kEps, 1),
        shadowRay(vec3(0.5, 0, 0), vec3(0.3, 0.4, -4)),
        shadowRay(vec3(-0.2, 0.3, 0), vec3(0.6, -0.1, -4)),
        shadowRay(vec3(0, 0, 0), vec3(-0.4, 0.5, -4)),
    };
}

std::vector<TriangleSpec> with(std::vector<TriangleSpec> mesh, const TriangleSpec &t, size_t pos)
{
    mesh.insert(mesh.begin() + std::min(pos, mesh.size()), t);
    return mesh;
}

} // namespace

// 30 triangles that do not block (10 beside the ray, 10 beyond the light, 10 behind
// the point) and one blocker at t = 0.5 (z = -2) put first, in the middle and last:
// blocked wherever the blocker is; without it, nothing is blocked.
TEST(hidden_mesh_shadowHit, blocker_anywhere_in_a_long_list_is_found)
{
    std::vector<TriangleSpec> others;
    for (int i = 0; i < 10; i++) {
        others.push_back(slab(3 + i, 2.5, 0.4, -2, 0.05, 0, i % 2 == 0, 10 + i)); // beside: x >= 1.8
        others.push_back(horizontalTri(-5 - i, 20 + i, i % 2 == 1));              // beyond: t >= 1.25
        others.push_back(horizontalTri(1 + i, 30 + i, i % 2 == 0));               // behind: t <= -0.25
    }
    const TriangleSpec blocker = horizontalTri(-2, 0);
    const std::vector<RayQuery> queries = shadowRays();
    for (size_t pos : {size_t(0), size_t(15), size_t(30)}) {
        const std::vector<TriangleSpec> mesh = with(others, blocker, pos);
        checkShadowHits(mesh, queries, std::vector<int>(queries.size(), 1), {},
                        say("31 triangles: 30 that do not block (beside the ray, beyond the light, behind the point) "
                            "and the blocker (id 0, at z = -2, t = 0.5) at position " +
                                std::to_string(pos) + " of m_Triangles",
                            "31 枚の三角形: 遮らない 30 枚 (レイの横、光源の向こう、点の後ろ) と、m_Triangles の " +
                                std::to_string(pos) + " 番目にある遮蔽物 (id 0、z = -2、t = 0.5)"));
    }
    // Alternating blocked and unblocked queries on the same mesh.
    std::vector<RayQuery> mixed;
    std::vector<int> wants;
    for (const RayQuery &q : queries) {
        mixed.push_back(q);
        wants.push_back(1);
        RayQuery past = q; // the same ray from beyond the blocker: nothing between
        past.m_Ray.m_Origin = q.m_Ray.m_Origin + 0.6 * q.m_Ray.m_Direction;
        past.m_Tmax = 0.4;
        mixed.push_back(past);
        wants.push_back(0);
    }
    checkShadowHits(with(others, blocker, 15), mixed, wants, {},
                    say("the same 31 triangles, shadow rays in turn from before and from beyond the blocker",
                        "同じ 31 枚の三角形に、遮蔽物の手前からと向こうからのシャドウレイを交互に問い合わせる"));
    checkShadowHits(
        others, queries, std::vector<int>(queries.size(), 0), {},
        say("the 30 triangles that do not block, without the blocker", "遮蔽物を除いた、遮らない 30 枚の三角形だけ"));
}

// shadowHit looks no farther than tmax (the light): triangles beyond it cast no
// shadow. Triangles at z = -5, -6, -8, -40 (t = 1.25, 1.5, 2, 10) and tilted ones
// beyond the light. With tmax = 3 (a light farther away) the ones at t = 1.25, 1.5, 2
// do block; with a unit direction the light is at tmax = 4.
TEST(hidden_mesh_shadowHit, triangles_beyond_the_light_cast_no_shadow)
{
    const std::vector<TriangleSpec> beyond{
        horizontalTri(-5, 1),
        horizontalTri(-6, 2, true),
        horizontalTri(-8, 3),
        horizontalTri(-40, 4, true),
        slab(0.25, 0.25, 1, -4.5, 0.1, 0.2, false, 5),
        slab(0.25, 0.25, 1, -7, -0.2, 0.1, true, 6),
    };
    std::vector<RayQuery> queries;
    std::vector<int> wants;
    for (const RayQuery &q : shadowRays()) {
        queries.push_back(q); // tmax = 1: the light
        wants.push_back(0);
        RayQuery far = q;
        far.m_Tmax = 3;
        queries.push_back(far);
        wants.push_back(1);
    }
    const vec3 unit(0, 0, -1);
    queries.push_back(query(kP, unit, kEps, 4)); // light at distance 4
    wants.push_back(0);
    queries.push_back(query(kP, unit, kEps, 4.4)); // the slab at z = -4.5 + ... is not before 4.4 here
    wants.push_back(0);
    queries.push_back(query(kP, unit, kEps, 5.5)); // z = -5 blocks
    wants.push_back(1);
    checkShadowHits(beyond, queries, wants, {},
                    say("6 triangles, all beyond the light at (0.25, 0.25, -4) (the nearest at z = -4.5); shadow rays "
                        "towards the light (tmax = 1) and towards a light farther away (tmax = 3)",
                        "6 枚の三角形、すべて光源 (0.25, 0.25, -4) より向こうにある (一番近いのは z = -4.5)。光源へ"
                        "向かうシャドウレイ (tmax = 1) と、もっと遠い光源へ向かうシャドウレイ (tmax = 3)"),
                    4);
}

// The interval is open: a triangle exactly at the light (t == tmax) or exactly at tmin
// does not block (exact arithmetic: horizontalTri). z = -4 is at t = 1, z = -1 at
// t = 0.25.
TEST(hidden_mesh_shadowHit, blockers_exactly_at_tmin_or_tmax_do_not_count)
{
    const std::vector<TriangleSpec> mesh{horizontalTri(-4, 4), horizontalTri(-1, 1, true)};
    const std::vector<RayQuery> queries{
        query(kP, kToLight, 0.25, 1),      // t = 0.25 == tmin, t = 1 == tmax
        query(kP, kToLight, kEps, 1),      // t = 0.25 blocks
        query(kP, kToLight, 0.25, 1.5),    // t = 1 blocks
        query(kP, kToLight, kEps, 0.25),   // t = 0.25 == tmax
        query(kP, kToLight, 1, 2),         // t = 1 == tmin
        query(kP, vec3(0, 0, -2), 0.5, 2), // t = 0.5 and 2: both exactly at the bounds
        query(kP, vec3(0, 0, -2), 0.5, 2.5),
    };
    const std::vector<int> wants{0, 1, 1, 0, 0, 0, 1};
    checkShadowHits(mesh, queries, wants, {},
                    say("two horizontal triangles at z = -4 (id 4) and z = -1 (id 1), met exactly at t = 1 and "
                        "t = 0.25 by the ray (0.25, 0.25, 0) + t (0, 0, -4); tmin and tmax placed exactly on them "
                        "(only tmin < t < tmax counts)",
                        "z = -4 (id 4) と z = -1 (id 1) の 2 枚の水平な三角形。レイ (0.25, 0.25, 0) + t (0, 0, -4) "
                        "とちょうど t = 1 と t = 0.25 で交わる。tmin や tmax をちょうどその t に置く "
                        "(tmin < t < tmax だけが有効)"));
}

// Blockers just inside either end of the interval count. A blocker at t0 is met by
// queries whose tmin or tmax lies 1e-4 t0 before or after it: float rounding moves t by
// about 1e-7 t0, so every correct computation (double or float, any intersection test)
// agrees, while a shadowHit that shrinks the interval by an epsilon of its own
// (tmin + 1e-3, tmax - 1e-3, "against shadow acne") misses them. The same queries just
// outside the ends do not block. Blockers at z = -0.04, -2, -400: t0 = 0.01, 0.5, 100
// for the standard shadow ray (direction (0, 0, -4)).
TEST(hidden_mesh_shadowHit, blockers_just_inside_tmin_or_tmax_count)
{
    const Real d = 1e-4;
    for (const Real z : {-0.04, -2.0, -400.0}) {
        const Real t0 = -z / 4;
        const Real before = t0 * (1 - d), after = t0 * (1 + d);
        const std::vector<RayQuery> queries{
            query(kP, kToLight, before, 2 * t0), // just after tmin
            query(kP, kToLight, kEps, after),    // just before tmax
            query(kP, kToLight, before, after),  // both at once
            query(kP, kToLight, after, 2 * t0),  // just before tmin: outside
            query(kP, kToLight, kEps, before),   // just after tmax: outside
        };
        const std::vector<std::string> why{
            say("the blocker is at t = " + num(t0) + ", just after tmin = " + num(before),
                "遮蔽物は t = " + num(t0) + " にあり、tmin = " + num(before) + " のすぐ後です"),
            say("the blocker is at t = " + num(t0) + ", just before tmax = " + num(after),
                "遮蔽物は t = " + num(t0) + " にあり、tmax = " + num(after) + " のすぐ手前です"),
            say("the blocker is at t = " + num(t0) + ", inside (" + num(before) + ", " + num(after) + ")",
                "遮蔽物は t = " + num(t0) + " にあり、(" + num(before) + ", " + num(after) + ") の内側です"),
        };
        checkShadowHits(
            {horizontalTri(z, 0)}, queries, {1, 1, 1, 0, 0}, why,
            say("one blocker at z = " + num(z) + " (t = " + num(t0) + "), with tmin or tmax 1e-4 t = " + num(d * t0) +
                    " before or after it. Do not shrink (tmin, tmax) by an epsilon of your "
                    "own: the caller's tmin already keeps a surface from shadowing itself",
                "z = " + num(z) + " (t = " + num(t0) + ") に遮蔽物 1 枚。tmin や tmax をその 1e-4 t = " + num(d * t0) +
                    " 手前や後ろに置く。(tmin, tmax) を自分の epsilon で狭めないこと: "
                    "面が自分を影にしないようにするのは、呼び出し側の tmin の役目です"),
            5);
    }
}

// Before tmin or behind the point: no shadow. z = -0.2 is at t = 0.05 (before tmin =
// 0.1), z = 1 at t = -0.25 (behind); the blocker at z = -3 (t = 0.75) does block.
TEST(hidden_mesh_shadowHit, triangles_before_tmin_or_behind_the_point_cast_no_shadow)
{
    const std::vector<TriangleSpec> notBlocking{horizontalTri(-0.2, 1), horizontalTri(1, 2, true),
                                                slab(0.25, 0.25, 1, 0.5, 0.1, 0.1, false, 3)};
    std::vector<RayQuery> queries;
    for (RayQuery q : shadowRays()) {
        q.m_Tmin = 0.1;
        queries.push_back(q);
    }
    checkShadowHits(notBlocking, queries, std::vector<int>(queries.size(), 0), {},
                    say("three triangles before tmin = 0.1 (z = -0.2, t = 0.05) or behind the point (z = 1 and "
                        "z = 0.5)",
                        "tmin = 0.1 より手前 (z = -0.2、t = 0.05) や点の後ろ (z = 1 と z = 0.5) にある 3 枚の三角形"));
    checkShadowHits(with(notBlocking, horizontalTri(-3, 0), 1), queries, std::vector<int>(queries.size(), 1), {},
                    say("the same three triangles and a blocker at z = -3 (t = 0.75)",
                        "同じ 3 枚の三角形と z = -3 (t = 0.75) の遮蔽物"));
}

// A shadow ray leaves the surface it starts on (tmin = 1e-6): that surface must not
// shadow its own point. (a) The point lies exactly on triangle 0 (z = 0); (b) on a
// tilted triangle (computed in double, so off its plane by rounding), lights on both
// sides. With a blocker in between, the point is in shadow.
TEST(hidden_mesh_shadowHit, a_surface_does_not_shadow_its_own_point)
{
    const TriangleSpec floor = horizontalTri(0, 0);
    const std::vector<RayQuery> fromFloor{
        query(kP, kToLight, kEps, 1),
        shadowRay(kP, vec3(0.25, 0.25, 4)),
        shadowRay(kP, vec3(1, -0.5, 2)),
        shadowRay(kP, vec3(-0.5, 0.5, -3)),
    };
    checkShadowHits({floor}, fromFloor, {0, 0, 0, 0}, {},
                    say("shadow rays with tmin = 1e-6 from (0.25, 0.25, 0), a point on the only triangle (z = 0)",
                        "ただ 1 つの三角形 (z = 0) 上の点 (0.25, 0.25, 0) から出る tmin = 1e-6 のシャドウレイ"));
    checkShadowHits({floor, horizontalTri(-2, 1), horizontalTri(1, 2, true)}, fromFloor, {1, 1, 1, 1}, {},
                    say("the same shadow rays from the triangle at z = 0, with blockers at z = -2 and z = 1 between "
                        "the point and the lights",
                        "同じく z = 0 の三角形上からのシャドウレイ。点と光源の間 z = -2 と z = 1 に遮蔽物がある"));

    const vec3 s0(-0.7, -0.4, 0.1), s1(0.8, -0.5, -0.2), s2(0.1, 0.9, 0.3);
    const vec3 n = oracle::unitFaceNormal(s0, s1, s2);
    const TriangleSpec S = meshTri(s0, s1, s2, 3);
    std::vector<RayQuery> rays;
    const Real bary[3][3] = {{0.2, 0.3, 0.5}, {0.6, 0.2, 0.2}, {0.25, 0.5, 0.25}};
    for (const auto &w : bary) {
        const vec3 p = w[0] * s0 + w[1] * s1 + w[2] * s2;
        rays.push_back(shadowRay(p, p + 2.0 * n));
        rays.push_back(shadowRay(p, p - 2.0 * n + vec3(0.3, 0.2, 0)));
    }
    checkShadowHits({S}, rays, std::vector<int>(rays.size(), 0), {},
                    say("shadow rays with tmin = 1e-6 from points of the only triangle, the tilted " + str(S) +
                            ", to lights on both of its sides",
                        "ただ 1 つの傾いた三角形 " + str(S) +
                            " 上の点から、その両側にある光源へ向かう tmin = 1e-6 "
                            "のシャドウレイ"));
    const vec3 centre = (s0 + s1 + s2) / 3.0;
    const auto copy = [&](Real offset, int id) {
        const auto grow = [&](const vec3 &v) { return centre + 6.0 * (v - centre) + offset * n; };
        return meshTri(grow(s0), grow(s1), grow(s2), id);
    };
    checkShadowHits({S, copy(1, 4), copy(-1, 5)}, rays, std::vector<int>(rays.size(), 1), {},
                    say("the same shadow rays, with large blockers parallel to the triangle 1 in front of it and 1 "
                        "behind it (the lights are 2 away)",
                        "同じシャドウレイ。三角形と平行な大きな遮蔽物が 1 手前と 1 奥にある (光源は 2 離れている)"));
}

// A triangle blocks from either side: blockers facing the point and facing away.
TEST(hidden_mesh_shadowHit, back_facing_blockers_cast_shadows)
{
    for (bool down : {false, true}) {
        checkShadowHits({horizontalTri(-2, 0, down)}, shadowRays(), {1, 1, 1, 1}, {},
                        down ? say("one blocker at z = -2 facing away from the point (its back is seen)",
                                   "点から見て裏向きの遮蔽物 1 枚 (z = -2)")
                             : say("one blocker at z = -2 facing the point", "点の方を向いた遮蔽物 1 枚 (z = -2)"));
        checkShadowHits({slab(0.25, 0.25, 1, -3, 0.3, -0.2, down, 1)}, shadowRays(), {1, 1, 1, 1}, {},
                        down ? say("one tilted blocker around z = -3 facing away from the point",
                                   "点から見て裏向きの傾いた遮蔽物 1 枚 (z = -3 付近)")
                             : say("one tilted blocker around z = -3 facing the point",
                                   "点の方を向いた傾いた遮蔽物 1 枚 (z = -3 付近)"));
    }
}

// Triangles without area never block: collinear vertices, repeated vertices, a point,
// a segment along the ray; then a real blocker among them does.
TEST(hidden_mesh_shadowHit, degenerate_triangles_cast_no_shadow)
{
    const std::vector<TriangleSpec> degenerate{
        meshTri(vec3(0, 0, -1), vec3(0.5, 0.5, -1), vec3(1, 1, -1), 0),
        meshTri(vec3(0.25, 0.25, -1.5), vec3(0.25, 0.25, -1.5), vec3(1, 0, -1.5), 1),
        meshTri(vec3(0.25, 0.25, -0.5), vec3(0.25, 0.25, -0.5), vec3(0.25, 0.25, -0.5), 2),
        meshTri(vec3(0.25, 0.25, -0.2), vec3(0.25, 0.25, -0.4), vec3(0.25, 0.25, -0.6), 3),
    };
    const std::vector<RayQuery> queries{query(kP, kToLight, kEps, 1), shadowRay(vec3(0.5, 0.5, 0), vec3(0.5, 0.5, -4))};
    checkShadowHits(
        degenerate, queries, {0, 0}, {},
        say("four zero-area triangles lying on the shadow rays", "シャドウレイ上にある面積 0 の三角形 4 つ"));
    checkShadowHits(with(degenerate, horizontalTri(-3, 4), 2), queries, {1, 1}, {},
                    say("the four zero-area triangles and a real blocker at z = -3 (id 4)",
                        "面積 0 の三角形 4 つと z = -3 の本物の遮蔽物 (id 4)"));
}

// Huge (1e6) and tiny (1e-4) blockers.
TEST(hidden_mesh_shadowHit, huge_and_tiny_blockers)
{
    const TriangleSpec huge = meshTri(vec3(-1e6, -1e6, -2), vec3(2e6, -1e6, -2), vec3(-1e6, 2e6, -2), 0);
    const std::vector<RayQuery> far{
        query(kP, kToLight, kEps, 1), shadowRay(vec3(4e5, -2e5, 10), vec3(4e5 + 3, -2e5 - 1, -20)),
        shadowRay(vec3(1e5, 1e5, -1), vec3(1e5, 1e5, -1.5)), // stops before the plane z = -2
    };
    checkShadowHits({huge}, far, {1, 1, 0}, {},
                    say("one huge blocker in the plane z = -2 with corners at +-1e6 and 2e6",
                        "頂点の座標が +-1e6 や 2e6 の、平面 z = -2 にある巨大な遮蔽物 1 枚"));

    const Real e = 1e-4;
    const vec3 c(0.3, 0.2, -1);
    const TriangleSpec tiny = meshTri(c, c + vec3(e, 0, 0), c + vec3(0, e, 0), 1);
    const std::vector<RayQuery> rays{
        shadowRay(vec3(0, 0, 0), (c + vec3(e / 3, e / 3, 0)) * 2.0),      // through its centroid
        shadowRay(vec3(0, 0, 0), (c + vec3(0.2 * e, 0.6 * e, 0)) * 2.0),  // inside, near an edge
        shadowRay(vec3(0, 0, 0), (c + vec3(0.7 * e, 0.7 * e, 0)) * 2.0),  // beside it
        shadowRay(vec3(0, 0, 0), (c + vec3(-0.4 * e, 0.2 * e, 0)) * 2.0), // beside it
        shadowRay(vec3(0, 0, 0), (c + vec3(e / 3, e / 3, 0)) * 0.9),      // the light is before it
    };
    checkShadowHits({tiny}, rays, {1, 1, 0, 0, 0}, {},
                    say("one tiny blocker with edges of 1e-4 at " + str(c) + ", shadow rays from the origin",
                        "辺の長さ 1e-4 の小さな遮蔽物 1 枚 (" + str(c) + ")、原点からのシャドウレイ"));
}

// An empty mesh blocks nothing; a mesh of one triangle between the point and the light
// does.
TEST(hidden_mesh_shadowHit, empty_mesh_casts_no_shadow_one_triangle_does)
{
    checkShadowHits({}, shadowRays(), {0, 0, 0, 0}, {},
                    say("an empty mesh (m_Triangles has no triangles)", "空のメッシュ (m_Triangles に三角形がない)"));
    checkShadowHits({horizontalTri(-1, 0)}, shadowRays(), {1, 1, 1, 1}, {},
                    say("a mesh of one triangle at z = -1, between the points and the lights",
                        "点と光源の間 z = -1 にある三角形 1 枚だけのメッシュ"));
}

// Random stress: 200 random triangles in [-1, 1]^3 and 2,000 random shadow rays (from
// a random point to a random light, tmin = 1e-6, tmax = 1, some with a nearer tmax),
// each compared with the oracle's brute force (any triangle clearly inside the
// interval blocks; rays that only graze an edge or a bound are not judged).
TEST(hidden_mesh_shadowHit, random_soup_of_200_triangles_and_2000_shadow_rays_matches_the_oracle)
{
    oracle::Rng rng(13572468);
    std::vector<TriangleSpec> mesh;
    while (mesh.size() < 200) {
        const vec3 c = rng.inBox(1);
        const vec3 e1 = rng.direction() * rng.uniform(0.15, 0.6);
        const vec3 e2 = rng.direction() * rng.uniform(0.15, 0.6);
        if (glm::length(glm::cross(e1, e2)) < 0.2 * glm::length(e1) * glm::length(e2))
            continue;
        mesh.push_back(meshTri(c, c + e1, c + e2, int(mesh.size())));
    }
    std::vector<RayQuery> queries;
    std::vector<int> wants;
    int blocked = 0, free = 0;
    while (queries.size() < 2000) {
        const vec3 p = rng.inBox(1.2);
        const vec3 light = rng.unit() < 0.5 ? rng.direction() * rng.uniform(1.5, 4) : rng.inBox(1.2);
        RayQuery q = shadowRay(p, light);
        if (rng.unit() < 0.25)
            q.m_Tmax = rng.uniform(0.1, 1);
        const int want = oracleBlocked(mesh, q);
        if (want < 0)
            continue; // grazes an edge or a bound: either answer would be right
        blocked += want;
        free += 1 - want;
        queries.push_back(q);
        wants.push_back(want);
    }
    ASSERT_GT(blocked, 400) << "grader self-check: the random scene should give many blocked rays";
    ASSERT_GT(free, 400) << "grader self-check: the random scene should give many unblocked rays";
    checkShadowHits(mesh, queries, wants, {},
                    say("a random soup of 200 triangles in the box [-1, 1]^3 (seed 13572468) and 2,000 random shadow "
                        "rays (" +
                            std::to_string(blocked) + " blocked, " + std::to_string(free) + " not)",
                        "箱 [-1, 1]^3 の中のランダムな 200 枚の三角形 (シード 13572468) と 2,000 本のランダムな"
                        "シャドウレイ (遮られるもの " +
                            std::to_string(blocked) + " 本、遮られないもの " + std::to_string(free) + " 本)"),
                    4);
}
