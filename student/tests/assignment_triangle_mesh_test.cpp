// Public tests of assignment 1: TriangleMesh::hit and TriangleMesh::shadowHit
// (assignment/TriangleMesh.cpp).
//
// Every triangle here is made with the flat constructor Triangle(v0, v1, v2, material),
// so its three m_Normals are its face normal: the normal in a hit record is then the
// face normal whether or not the Triangle::hit TODO (assignment 3) is done yet, and
// these tests only depend on the TriangleMesh TODOs.
//
// The geometry, worked out by hand (shared by most tests):
//
//   The ray starts at O = (0.25, 0.25, 0) and goes straight down the z axis,
//   d = (0, 0, -1), so r.at(t) = (0.25, 0.25, -t): the ray meets the plane z = -t at t.
//
//   Every triangle below covers, seen along z, the triangle (-1,-1), (2,-1), (-1,2) of
//   the xy-plane. (0.25, 0.25) is inside it: x >= -1, y >= -1 and x + y = 0.5 <= 1.
//
//   kNear   (t = 1): (-1,-1,-1), (2,-1,-1), (-1,2,-1) in the plane z = -1.
//           (v1-v0) x (v2-v0) = (3,0,0) x (0,3,0) = (0,0,9): face normal (0,0,1).
//   kMiddle (t = 2): (-1,-1,-2), (-1,2,-2), (2,-1,-2) in the plane z = -2, the same
//           corners in the other (clockwise) order: (0,3,0) x (3,0,0) = (0,0,-9),
//           face normal (0,0,-1).
//   kFar    (t = 3): (-1,-1,-1.75), (2,-1,-4.75), (-1,2,-1.75) in the tilted plane
//           x + z = -2.75. At x = 0.25 that plane has z = -3, so the ray meets it at t = 3.
//           (3,0,-3) x (0,3,0) = (0 - (-3)(3), 0 - 0, 9 - 0) = (9,0,9):
//           face normal (1,0,1)/sqrt(2).
//
//   So the three triangles differ in t, hit point, normal and material, and a record
//   copied from the wrong one is caught by every field.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/TriangleMesh.h"
#include "material/Material.h"

namespace {

const Real kInf = std::numeric_limits<Real>::infinity();
// Loose enough for an answer computed in float (about 1e-7 relative), tight enough
// that every real mistake (a wrong weight, a missing normalisation) is far outside.
const Real kTol = 1e-5;

// A material that only serves as a label: each triangle gets its own, so the
// m_pMaterial of a record tells which triangle it was copied from.
class TagMaterial : public Material
{
public:
    explicit TagMaterial(const char *name) : m_Name(name) {}
    vec3 shade(const Ray &, const HitRecord &, const RecursiveRayTracer &, int) const override { return vec3(0); }
    const char *m_Name;
};

const TagMaterial kNearMaterial("the t=1 triangle's material");
const TagMaterial kMiddleMaterial("the t=2 triangle's material");
const TagMaterial kFarMaterial("the t=3 triangle's material");
const TagMaterial kOtherMaterial("an extra triangle's material");

std::string str(const vec3 &v)
{
    std::ostringstream s;
    s << std::setprecision(9) << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return s.str();
}

std::string materialName(const Material *m)
{
    if (m == nullptr)
        return "nullptr";
    if (const auto *tag = dynamic_cast<const TagMaterial *>(m))
        return tag->m_Name;
    return "an unknown material";
}

std::string str(const Ray &r) { return "origin " + str(r.m_Origin) + ", direction " + str(r.m_Direction); }

bool sameVec(const vec3 &a, const vec3 &b) { return glm::length(a - b) < kTol; }

// The three stacked triangles of the comment at the top of the file.
struct Stacked
{
    Real m_T;
    vec3 m_HitPos;
    vec3 m_Normal;
    const Material *m_Material;
    Triangle m_Triangle;
};

std::vector<Stacked> stackedTriangles()
{
    const Real s = std::sqrt(0.5);
    return {
        {1, vec3(0.25, 0.25, -1), vec3(0, 0, 1), &kNearMaterial,
         Triangle(vec3(-1, -1, -1), vec3(2, -1, -1), vec3(-1, 2, -1), &kNearMaterial)},
        {2, vec3(0.25, 0.25, -2), vec3(0, 0, -1), &kMiddleMaterial,
         Triangle(vec3(-1, -1, -2), vec3(-1, 2, -2), vec3(2, -1, -2), &kMiddleMaterial)},
        {3, vec3(0.25, 0.25, -3), vec3(s, 0, s), &kFarMaterial,
         Triangle(vec3(-1, -1, -1.75), vec3(2, -1, -4.75), vec3(-1, 2, -1.75), &kFarMaterial)},
    };
}

const Ray kDownRay(vec3(0.25, 0.25, 0), vec3(0, 0, -1));

// Checks that record is the hit on `expected` (one of the stacked triangles).
// what describes the situation for the messages.
void expectRecordOf(const Stacked &expected, const HitRecord &rec, const std::string &what)
{
    EXPECT_NEAR(rec.m_ParamT, expected.m_T, kTol)
        << what << ": record.m_ParamT should be " << expected.m_T
        << " (the ray parameter of the nearest triangle it may hit), but it is " << rec.m_ParamT
        << ". The record came from " << materialName(rec.m_pMaterial)
        << ". Keep the hit with the SMALLEST t, and copy a triangle's record into `record` "
           "only when it is nearer than every hit so far (assignment/TriangleMesh.cpp).";
    EXPECT_TRUE(sameVec(rec.m_HitPos, expected.m_HitPos))
        << what << ": record.m_HitPos should be " << str(expected.m_HitPos) << ", but it is " << str(rec.m_HitPos)
        << " (assignment/TriangleMesh.cpp: fill `record` from the nearest hit).";
    EXPECT_TRUE(sameVec(rec.m_Normal, expected.m_Normal))
        << what << ": record.m_Normal should be " << str(expected.m_Normal)
        << " (the face normal of the nearest triangle), but it is " << str(rec.m_Normal)
        << " (assignment/TriangleMesh.cpp: fill `record` from the nearest hit).";
    EXPECT_EQ(rec.m_pMaterial, expected.m_Material)
        << what << ": record.m_pMaterial should be " << materialName(expected.m_Material) << ", but it is "
        << materialName(rec.m_pMaterial) << " (assignment/TriangleMesh.cpp: fill `record` from the nearest hit).";
}

std::string orderText(const std::vector<Stacked> &stacked, const std::vector<int> &order)
{
    std::string s = "triangles listed in m_Triangles as t=";
    for (size_t i = 0; i < order.size(); i++) {
        std::ostringstream t;
        t << stacked[order[i]].m_T;
        s += (i ? ", t=" : "") + t.str();
    }
    return s;
}

const char *kHitTodo = "Is the TODO in assignment/TriangleMesh.cpp (TriangleMesh::hit) filled in?";
const char *kShadowTodo = "Is the TODO in assignment/TriangleMesh.cpp (TriangleMesh::shadowHit) filled in?";

} // namespace

// Three triangles stacked along the ray at t = 1, 2, 3 (see the top of the file), put
// into m_Triangles in all 6 orders. Whatever the order, the record must be that of the
// t = 1 triangle: not the first one tested, not the last one tested, not the farthest.
TEST(assignment_TriangleMesh_hit, nearest_of_three_in_any_order)
{
    const std::vector<Stacked> stacked = stackedTriangles();
    std::vector<int> order{0, 1, 2};
    do {
        TriangleMesh mesh;
        for (int i : order)
            mesh.m_Triangles.push_back(stacked[i].m_Triangle);
        const std::string what = "ray " + str(kDownRay) + " through three stacked triangles (" +
                                 orderText(stacked, order) + "), tmin = 0, tmax = infinity";

        HitRecord rec;
        if (!mesh.hit(kDownRay, 0, kInf, rec)) {
            ADD_FAILURE() << what << ": TriangleMesh::hit returned false, expected true (all three "
                          << "triangles are in front of the ray). " << kHitTodo;
            continue;
        }
        expectRecordOf(stacked[0], rec, what);
    } while (std::next_permutation(order.begin(), order.end()));
}

// A ray aimed at the stacked triangles hits (so the TODO must be done for this test to
// pass); rays that pass beside them or point away from them hit nothing.
TEST(assignment_TriangleMesh_hit, misses_beside_and_away_but_hits_straight_on)
{
    const std::vector<Stacked> stacked = stackedTriangles();
    TriangleMesh mesh;
    for (const Stacked &s : stacked)
        mesh.m_Triangles.push_back(s.m_Triangle);

    {
        HitRecord rec;
        const bool hit = mesh.hit(kDownRay, 0, kInf, rec);
        ASSERT_TRUE(hit) << "TriangleMesh::hit returned false for the ray " << str(kDownRay)
                         << " aimed straight at three triangles (at t = 1, 2, 3), expected true. " << kHitTodo;
        expectRecordOf(stacked[0], rec, "ray " + str(kDownRay) + " aimed at the stacked triangles");
    }

    // Beside: at (x, y) = (3, 3) we have x + y = 6 > 1, outside every triangle's shadow
    // on the xy-plane, so the ray passes all three.
    // Away: the ray from (0.25, 0.25, 0) going up (+z) would reach the triangles only at
    // t = -1, -2, -3, i.e. behind its origin.
    // Past: the ray starting at z = -5 going down has left all three behind it (t = -4, -3, -2).
    const Ray misses[] = {
        Ray(vec3(3, 3, 0), vec3(0, 0, -1)),
        Ray(vec3(0.25, 0.25, 0), vec3(0, 0, 1)),
        Ray(vec3(0.25, 0.25, -5), vec3(0, 0, -1)),
    };
    const char *why[] = {
        "it passes beside the triangles",
        "the triangles are behind its origin (it points away from them)",
        "it starts past all three triangles",
    };
    for (int i = 0; i < 3; i++) {
        HitRecord rec;
        EXPECT_FALSE(mesh.hit(misses[i], 0, kInf, rec))
            << "TriangleMesh::hit returned true (t = " << rec.m_ParamT << ") for the ray " << str(misses[i])
            << ", expected false: " << why[i]
            << ". Only report a hit when some triangle's hit function returned true "
               "(assignment/TriangleMesh.cpp).";
    }
}

// tmin and tmax: only hits with tmin < t < tmax count, and among those the nearest.
// The stacked triangles are at t = 1, 2, 3; the table says which one each interval must
// give (or none).
TEST(assignment_TriangleMesh_hit, only_hits_inside_tmin_tmax_and_nearest_there)
{
    const std::vector<Stacked> stacked = stackedTriangles();
    TriangleMesh mesh;
    // Farthest first, so that "the first hit found" is never the right answer.
    mesh.m_Triangles = {stacked[2].m_Triangle, stacked[0].m_Triangle, stacked[1].m_Triangle};

    struct Case
    {
        Real m_Tmin, m_Tmax;
        int m_Expected; // index into stacked, or -1 for no hit
        const char *m_Why;
    };
    const Case cases[] = {
        {1.5, kInf, 1, "t=1 is before tmin, so t=2 is the nearest allowed"},
        {0, 2.5, 0, "t=1 is the nearest and inside"},
        {1.5, 2.5, 1, "only t=2 is inside"},
        {2.5, kInf, 2, "t=1 and t=2 are before tmin, only t=3 is inside"},
        {0, 0.5, -1, "all three are beyond tmax"},
        {3.5, kInf, -1, "all three are before tmin"},
        {1.2, 1.8, -1, "the interval lies between the triangles at t=1 and t=2"},
    };
    for (const Case &c : cases) {
        std::ostringstream what;
        what << "ray " << str(kDownRay) << ", triangles at t=3, 1, 2, tmin = " << c.m_Tmin << ", tmax = " << c.m_Tmax;
        HitRecord rec;
        const bool hit = mesh.hit(kDownRay, c.m_Tmin, c.m_Tmax, rec);
        if (c.m_Expected < 0) {
            EXPECT_FALSE(hit) << what.str() << ": TriangleMesh::hit returned true with t = " << rec.m_ParamT
                              << ", expected false (" << c.m_Why
                              << "). Hits with t <= tmin or t >= tmax do not count: pass tmin "
                                 "and tmax (or the nearest t so far) on to each triangle's hit "
                                 "(assignment/TriangleMesh.cpp).";
            continue;
        }
        if (!hit) {
            ADD_FAILURE() << what.str()
                          << ": TriangleMesh::hit returned false, expected the hit at t = " << stacked[c.m_Expected].m_T
                          << " (" << c.m_Why << "). " << kHitTodo;
            continue;
        }
        expectRecordOf(stacked[c.m_Expected], rec, what.str() + " (" + c.m_Why + ")");
    }
}

// Rays parallel to a triangle's plane never hit it (intersectTriangle says so); a mesh
// must not turn that into a hit, and must still find another triangle behind it.
TEST(assignment_TriangleMesh_hit, ray_parallel_to_a_triangle_passes_it)
{
    const std::vector<Stacked> stacked = stackedTriangles();
    // edgeOn lies in the plane x = 0.25, which contains the ray (x = 0.25, y = 0.25,
    // z = -t): (v1-v0) = (0,3,0) and (v2-v0) = (0,0,-1) span it together with the
    // direction (0,0,-1), so the ray is parallel to this triangle and, though it runs
    // across it at t = 0.5..1.5 in its plane, the ray-triangle test reports no hit.
    const Triangle edgeOn(vec3(0.25, -1, -0.5), vec3(0.25, 2, -0.5), vec3(0.25, -1, -1.5), &kOtherMaterial);

    TriangleMesh onlyEdgeOn({edgeOn});
    HitRecord rec;
    EXPECT_FALSE(onlyEdgeOn.hit(kDownRay, 0, kInf, rec))
        << "ray " << str(kDownRay) << " lies in the plane x = 0.25 of the only triangle, "
        << "so it is parallel to it and must not hit; TriangleMesh::hit returned true with t = " << rec.m_ParamT
        << " (assignment/TriangleMesh.cpp: report a hit only when a "
        << "triangle's hit returned true).";

    // With the t = 2 triangle behind it, the mesh hits that one.
    TriangleMesh mesh({edgeOn, stacked[1].m_Triangle});
    HitRecord rec2;
    const std::string what =
        "ray " + str(kDownRay) + " past an edge-on triangle (parallel to the ray) onto a triangle at t=2";
    ASSERT_TRUE(mesh.hit(kDownRay, 0, kInf, rec2))
        << what << ": TriangleMesh::hit returned false, expected the hit at t = 2. " << kHitTodo;
    expectRecordOf(stacked[1], rec2, what);

    // A ray running along the x axis in the plane z = -2 of the t = 2 triangle: parallel.
    const Ray inPlane(vec3(-5, 0.25, -2), vec3(1, 0, 0));
    TriangleMesh onlyMiddle({stacked[1].m_Triangle});
    HitRecord rec3;
    EXPECT_FALSE(onlyMiddle.hit(inPlane, 0, kInf, rec3))
        << "ray " << str(inPlane) << " runs inside the plane z = -2 of the only triangle "
        << "(parallel to it), expected no hit; TriangleMesh::hit returned true with t = " << rec3.m_ParamT
        << " (assignment/TriangleMesh.cpp).";
}

// A mesh without triangles hits nothing; the same ray on a one-triangle mesh hits.
TEST(assignment_TriangleMesh_hit, empty_mesh_hits_nothing_one_triangle_does)
{
    const std::vector<Stacked> stacked = stackedTriangles();
    const TriangleMesh empty;
    HitRecord rec;
    EXPECT_FALSE(empty.hit(kDownRay, 0, kInf, rec))
        << "TriangleMesh::hit returned true (t = " << rec.m_ParamT << ") for a mesh with no "
        << "triangles, expected false (assignment/TriangleMesh.cpp: start with \"nothing "
        << "found\" and return whether a hit was found).";

    const TriangleMesh one({stacked[0].m_Triangle});
    HitRecord rec1;
    ASSERT_TRUE(one.hit(kDownRay, 0, kInf, rec1))
        << "TriangleMesh::hit returned false for the ray " << str(kDownRay)
        << " aimed straight at the only triangle (in the plane z = -1), expected a hit at t = 1. " << kHitTodo;
    expectRecordOf(stacked[0], rec1, "ray " + str(kDownRay) + " on a one-triangle mesh");
}

// ---------------------------------------------------------------------------
// shadowHit. A shadow ray from a surface point p = (0.25, 0.25, 0) toward a light at
// L = (0.25, 0.25, -4), with direction d = L - p = (0, 0, -4) (not unit length: t = 1
// is the light), so r.at(t) = (0.25, 0.25, -4t): the plane z = -c is met at t = c/4.
// The interval is tmin = 0.1, tmax = 1 (the light).

namespace {

const Ray kShadowRay(vec3(0.25, 0.25, 0), vec3(0, 0, -4));
const Real kShadowTmin = 0.1;
const Real kShadowTmax = 1;

// A triangle covering (0.25, 0.25) in the plane z = zPlane, i.e. at t = -zPlane / 4.
Triangle planeTriangle(Real zPlane)
{
    return Triangle(vec3(-1, -1, zPlane), vec3(2, -1, zPlane), vec3(-1, 2, zPlane), &kOtherMaterial);
}

const Triangle kBlocker = planeTriangle(-2);      // t = 0.5: between p and the light
const Triangle kBeyondLight = planeTriangle(-5);  // t = 1.25: behind the light
const Triangle kBeforeTmin = planeTriangle(-0.2); // t = 0.05: before tmin = 0.1
const Triangle kBehindPoint = planeTriangle(1);   // t = -0.25: behind p

std::string shadowWhat(const std::string &triangles)
{
    std::ostringstream s;
    s << "shadow ray " << str(kShadowRay) << ", tmin = " << kShadowTmin << ", tmax = " << kShadowTmax
      << " (the light), mesh of " << triangles;
    return s.str();
}

} // namespace

// One triangle between the point and the light blocks it; so do three.
TEST(assignment_TriangleMesh_shadowHit, true_when_a_triangle_lies_between_point_and_light)
{
    const TriangleMesh one({kBlocker});
    EXPECT_TRUE(one.shadowHit(kShadowRay, kShadowTmin, kShadowTmax))
        << shadowWhat("one triangle at t = 0.5") << ": TriangleMesh::shadowHit returned false, "
        << "expected true (the triangle is between the point and the light). " << kShadowTodo;

    const TriangleMesh three({planeTriangle(-1), planeTriangle(-2), planeTriangle(-3)});
    EXPECT_TRUE(three.shadowHit(kShadowRay, kShadowTmin, kShadowTmax))
        << shadowWhat("three triangles at t = 0.25, 0.5, 0.75")
        << ": TriangleMesh::shadowHit returned false, expected true. " << kShadowTodo;
}

// Triangles beyond the light (t >= tmax), before tmin, or behind the point do not cast
// a shadow; a blocker among them still does.
TEST(assignment_TriangleMesh_shadowHit, ignores_triangles_beyond_the_light_or_before_tmin)
{
    struct Case
    {
        std::vector<Triangle> m_Triangles;
        bool m_Expected;
        const char *m_What;
        const char *m_Why;
    };
    const Case cases[] = {
        {{kBeyondLight}, false, "one triangle at t = 1.25", "it is behind the light (t >= tmax)"},
        {{kBeforeTmin}, false, "one triangle at t = 0.05", "it is before tmin"},
        {{kBehindPoint}, false, "one triangle at t = -0.25", "it is behind the shadow ray's origin"},
        {{kBeyondLight, kBeforeTmin, kBehindPoint},
         false,
         "triangles at t = 1.25, 0.05, -0.25",
         "none of them is inside (tmin, tmax)"},
        {{kBeyondLight, kBeforeTmin, kBlocker, kBehindPoint},
         true,
         "triangles at t = 1.25, 0.05, 0.5, -0.25",
         "the one at t = 0.5 is inside (tmin, tmax)"},
    };
    for (const Case &c : cases) {
        const TriangleMesh mesh(c.m_Triangles);
        const bool blocked = mesh.shadowHit(kShadowRay, kShadowTmin, kShadowTmax);
        if (c.m_Expected) {
            EXPECT_TRUE(blocked) << shadowWhat(c.m_What) << ": TriangleMesh::shadowHit returned false, expected true ("
                                 << c.m_Why << "). " << kShadowTodo;
        } else {
            EXPECT_FALSE(blocked) << shadowWhat(c.m_What) << ": TriangleMesh::shadowHit returned true, expected false ("
                                  << c.m_Why << "). Pass tmin and tmax on to each triangle's shadowHit "
                                  << "(assignment/TriangleMesh.cpp).";
        }
    }
}

// The answer must not depend on where the blocker is in m_Triangles, nor on the
// triangles tested after it (a loop that keeps only the last triangle's answer, or
// looks only at the first triangle, fails here).
TEST(assignment_TriangleMesh_shadowHit, blocker_counts_wherever_it_is_in_the_list)
{
    const TriangleMesh blockerFirst({kBlocker, kBeyondLight});
    EXPECT_TRUE(blockerFirst.shadowHit(kShadowRay, kShadowTmin, kShadowTmax))
        << shadowWhat("a blocker at t = 0.5 listed before a triangle beyond the light (t = 1.25)")
        << ": TriangleMesh::shadowHit returned false, expected true: one blocking triangle is "
        << "enough, return true as soon as one is found. " << kShadowTodo;

    const TriangleMesh blockerLast({kBeyondLight, kBlocker});
    EXPECT_TRUE(blockerLast.shadowHit(kShadowRay, kShadowTmin, kShadowTmax))
        << shadowWhat("a triangle beyond the light (t = 1.25) listed before a blocker at t = 0.5")
        << ": TriangleMesh::shadowHit returned false, expected true: test every triangle, "
        << "not only the first. " << kShadowTodo;
}

// An empty mesh casts no shadow; a one-triangle mesh between point and light does.
TEST(assignment_TriangleMesh_shadowHit, empty_mesh_casts_no_shadow_one_triangle_does)
{
    const TriangleMesh empty;
    EXPECT_FALSE(empty.shadowHit(kShadowRay, kShadowTmin, kShadowTmax))
        << shadowWhat("no triangles")
        << ": TriangleMesh::shadowHit returned true, expected false (assignment/TriangleMesh.cpp).";

    const TriangleMesh one({kBlocker});
    EXPECT_TRUE(one.shadowHit(kShadowRay, kShadowTmin, kShadowTmax))
        << shadowWhat("one triangle at t = 0.5") << ": TriangleMesh::shadowHit returned false, expected true. "
        << kShadowTodo;
}
