// Public tests of assignment 1: TriangleMesh::hit and TriangleMesh::shadowHit
// (student/assignment/TriangleMesh.cpp).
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
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "TestMessages.h"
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
    explicit TagMaterial(Text name) : m_Name(name) {}
    vec3 shade(const Ray &, const HitRecord &, const RecursiveRayTracer &, int) const override { return vec3(0); }
    Text m_Name;
};

const TagMaterial kNearMaterial(Text{"the t=1 triangle's material", "t=1 の三角形のマテリアル"});
const TagMaterial kMiddleMaterial(Text{"the t=2 triangle's material", "t=2 の三角形のマテリアル"});
const TagMaterial kFarMaterial(Text{"the t=3 triangle's material", "t=3 の三角形のマテリアル"});
const TagMaterial kOtherMaterial(Text{"an extra triangle's material", "追加の三角形のマテリアル"});

std::string materialName(const Material *m)
{
    if (m == nullptr)
        return "nullptr";
    if (const auto *tag = dynamic_cast<const TagMaterial *>(m))
        return say(tag->m_Name);
    return say(Text{"a material this test does not know", "このテストの知らないマテリアル"});
}

// The vectors' str of TestMessages.h, beside this one of a ray.
using ::str;

std::string str(const Ray &r)
{
    return say(Text{"origin {origin}, direction {direction}", "(始点 {origin}、方向 {direction})"},
               {{"origin", str(r.m_Origin)}, {"direction", str(r.m_Direction)}});
}

bool sameVec(const vec3 &a, const vec3 &b) { return glm::length(a - b) < kTol; }

// Whether rec is still as HitRecord starts: what a TriangleMesh::hit whose TODO is
// open leaves it (it returns false without touching record). A real attempt that
// returns false after all has mostly written a triangle's hit into it.
bool untouched(const HitRecord &rec)
{
    const HitRecord fresh;
    return rec.m_ParamT == fresh.m_ParamT && rec.m_HitPos == fresh.m_HitPos && rec.m_Normal == fresh.m_Normal &&
           rec.m_Texcoord == fresh.m_Texcoord && rec.m_pMaterial == fresh.m_pMaterial;
}

// " Is the TODO ... (TriangleMesh::hit) filled in?" after a hit that returned false,
// when rec shows that it was not even looked at.
std::string hitTodo(const HitRecord &rec) { return todoHint(untouched(rec), kTriangleMeshFile, "TriangleMesh::hit"); }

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
    EXPECT_NEAR(rec.m_ParamT, expected.m_T, kTol) << say(
        Text{"{what}: record.m_ParamT should be {expected} (the ray parameter of the nearest triangle it may hit), "
             "but it is {got}. The record came from {material}. Keep the hit with the SMALLEST t, and copy a "
             "triangle's record into `record` only when it is nearer than every hit so far ({file}).",
             "{what}: record.m_ParamT は {expected} (当たってよい三角形のうち一番手前のもののレイのパラメータ) "
             "のはずが {got} です。この record は {material} から来ています。t が一番「小さい」交点を残し、"
             "三角形の交点の情報を `record` に写すのは、それまでのどの交点よりも手前のときだけにしよう ({file})。"},
        {{"what", what},
         {"expected", num(expected.m_T)},
         {"got", num(rec.m_ParamT)},
         {"material", materialName(rec.m_pMaterial)},
         {"file", kTriangleMeshFile}});
    EXPECT_TRUE(sameVec(rec.m_HitPos, expected.m_HitPos))
        << say(Text{"{what}: record.m_HitPos should be {expected}, but it is {got} ({file}: fill `record` from the "
                    "nearest hit).",
                    "{what}: record.m_HitPos は {expected} のはずが {got} です ({file}: 一番手前の交点の情報を "
                    "`record` に入れよう)。"},
               {{"what", what},
                {"expected", str(expected.m_HitPos)},
                {"got", str(rec.m_HitPos)},
                {"file", kTriangleMeshFile}});
    EXPECT_TRUE(sameVec(rec.m_Normal, expected.m_Normal))
        << say(Text{"{what}: record.m_Normal should be {expected} (the face normal of the nearest triangle), but it "
                    "is {got} ({file}: fill `record` from the nearest hit).",
                    "{what}: record.m_Normal は {expected} (一番手前の三角形の面法線) のはずが {got} です "
                    "({file}: 一番手前の交点の情報を `record` に入れよう)。"},
               {{"what", what},
                {"expected", str(expected.m_Normal)},
                {"got", str(rec.m_Normal)},
                {"file", kTriangleMeshFile}});
    EXPECT_EQ(rec.m_pMaterial, expected.m_Material)
        << say(Text{"{what}: record.m_pMaterial should be {expected}, but it is {got} ({file}: fill `record` from "
                    "the nearest hit).",
                    "{what}: record.m_pMaterial は {expected} のはずが {got} です ({file}: 一番手前の交点の情報を "
                    "`record` に入れよう)。"},
               {{"what", what},
                {"expected", materialName(expected.m_Material)},
                {"got", materialName(rec.m_pMaterial)},
                {"file", kTriangleMeshFile}});
}

std::string orderText(const std::vector<Stacked> &stacked, const std::vector<int> &order)
{
    std::string list;
    for (size_t i = 0; i < order.size(); i++)
        list += (i ? ", t=" : "t=") + num(stacked[order[i]].m_T);
    return say(Text{"triangles listed in m_Triangles as {list}", "m_Triangles に {list} の順に並べた三角形"},
               {{"list", list}});
}

// TriangleMesh::hit returned false where a hit at t was expected.
constexpr Text kHitReturnedFalse = {"{what}: TriangleMesh::hit returned false, expected the hit at t = {t}.{todo}",
                                    "{what}: TriangleMesh::hit が false を返しました。t = {t} の交点が返るはずです。"
                                    "{todo}"};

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
        const std::string what =
            say(Text{"ray {ray} through three stacked triangles ({order}), tmin = 0, tmax = infinity",
                     "重ねた 3 枚の三角形 ({order}) を通るレイ {ray}、tmin = 0、tmax = 無限大"},
                {{"ray", str(kDownRay)}, {"order", orderText(stacked, order)}});

        HitRecord rec;
        if (!mesh.hit(kDownRay, 0, kInf, rec)) {
            ADD_FAILURE() << say(Text{"{what}: TriangleMesh::hit returned false, expected true (all three "
                                      "triangles are in front of the ray).{todo}",
                                      "{what}: TriangleMesh::hit が false を返しました。3 枚ともレイの前方に"
                                      "あるので true になるはずです。{todo}"},
                                 {{"what", what}, {"todo", hitTodo(rec)}});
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
        ASSERT_TRUE(hit) << say(Text{"TriangleMesh::hit returned false for the ray {ray} aimed straight at three "
                                     "triangles (at t = 1, 2, 3), expected true.{todo}",
                                     "t = 1, 2, 3 にある 3 枚の三角形にまっすぐ向けたレイ {ray} で、"
                                     "TriangleMesh::hit が false を返しました。true になるはずです。{todo}"},
                                {{"ray", str(kDownRay)}, {"todo", hitTodo(rec)}});
        expectRecordOf(stacked[0], rec,
                       say(Text{"ray {ray} aimed at the stacked triangles", "重ねた三角形に向けたレイ {ray}"},
                           {{"ray", str(kDownRay)}}));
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
    const Text why[] = {
        {"it passes beside the triangles", "レイは三角形の横を通り過ぎます"},
        {"the triangles are behind its origin (it points away from them)",
         "三角形はレイの始点より後ろにあります (レイは三角形と反対を向いています)"},
        {"it starts past all three triangles", "レイは 3 枚の三角形をすべて過ぎた所から出ます"},
    };
    for (int i = 0; i < 3; i++) {
        HitRecord rec;
        EXPECT_FALSE(mesh.hit(misses[i], 0, kInf, rec)) << say(
            Text{"TriangleMesh::hit returned true (t = {t}) for the ray {ray}, expected false: {why}. Only "
                 "report a hit when some triangle's hit function returned true ({file}).",
                 "レイ {ray} で TriangleMesh::hit が true (t = {t}) を返しました。false になるはずです: "
                 "{why}。どれかの三角形の hit 関数が true を返したときだけ、当たったと返そう ({file})。"},
            {{"t", num(rec.m_ParamT)}, {"ray", str(misses[i])}, {"why", say(why[i])}, {"file", kTriangleMeshFile}});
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
        Text m_Why;
    };
    const Case cases[] = {
        {1.5,
         kInf,
         1,
         {"t=1 is before tmin, so t=2 is the nearest allowed", "t=1 は tmin より手前なので、範囲内で一番手前は t=2"}},
        {0, 2.5, 0, {"t=1 is the nearest and inside", "t=1 が一番手前で範囲内"}},
        {1.5, 2.5, 1, {"only t=2 is inside", "範囲内は t=2 だけ"}},
        {2.5,
         kInf,
         2,
         {"t=1 and t=2 are before tmin, only t=3 is inside", "t=1 と t=2 は tmin より手前で、範囲内は t=3 だけ"}},
        {0, 0.5, -1, {"all three are beyond tmax", "3 枚とも tmax より先"}},
        {3.5, kInf, -1, {"all three are before tmin", "3 枚とも tmin より手前"}},
        {1.2, 1.8, -1, {"the interval lies between the triangles at t=1 and t=2", "範囲は t=1 と t=2 の三角形の間"}},
    };
    for (const Case &c : cases) {
        const std::string what = say(Text{"ray {ray}, triangles at t=3, 1, 2, tmin = {tmin}, tmax = {tmax}",
                                          "レイ {ray}、t=3, 1, 2 の順の三角形、tmin = {tmin}、tmax = {tmax}"},
                                     {{"ray", str(kDownRay)}, {"tmin", num(c.m_Tmin)}, {"tmax", num(c.m_Tmax)}});
        HitRecord rec;
        const bool hit = mesh.hit(kDownRay, c.m_Tmin, c.m_Tmax, rec);
        if (c.m_Expected < 0) {
            EXPECT_FALSE(hit) << say(
                Text{"{what}: TriangleMesh::hit returned true with t = {t}, expected false ({why}). Hits with "
                     "t <= tmin or t >= tmax do not count: pass tmin and tmax (or the nearest t so far) on to each "
                     "triangle's hit ({file}).",
                     "{what}: TriangleMesh::hit が t = {t} で true を返しました。false になるはずです ({why})。"
                     "t <= tmin や t >= tmax の交点は数えません: tmin と tmax (またはそれまでで一番手前の t) を"
                     "各三角形の hit に渡そう ({file})。"},
                {{"what", what}, {"t", num(rec.m_ParamT)}, {"why", say(c.m_Why)}, {"file", kTriangleMeshFile}});
            continue;
        }
        const std::string whatWhy = what + " (" + say(c.m_Why) + ")";
        if (!hit) {
            ADD_FAILURE() << say(kHitReturnedFalse,
                                 {{"what", whatWhy}, {"t", num(stacked[c.m_Expected].m_T)}, {"todo", hitTodo(rec)}});
            continue;
        }
        expectRecordOf(stacked[c.m_Expected], rec, whatWhy);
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
    EXPECT_FALSE(onlyEdgeOn.hit(kDownRay, 0, kInf, rec)) << say(
        Text{"ray {ray} lies in the plane x = 0.25 of the only triangle, so it is parallel to it and must not hit; "
             "TriangleMesh::hit returned true with t = {t} ({file}: report a hit only when a triangle's hit returned "
             "true).",
             "レイ {ray} はただ 1 枚の三角形の平面 x = 0.25 の中を通る (三角形と平行な) ので当たってはいけませんが、"
             "TriangleMesh::hit が t = {t} で true を返しました ({file}: 三角形の hit が true を返したときだけ、"
             "当たったと返そう)。"},
        {{"ray", str(kDownRay)}, {"t", num(rec.m_ParamT)}, {"file", kTriangleMeshFile}});

    // With the t = 2 triangle behind it, the mesh hits that one.
    TriangleMesh mesh({edgeOn, stacked[1].m_Triangle});
    HitRecord rec2;
    const std::string what = say(Text{"ray {ray} past an edge-on triangle (parallel to the ray) onto a triangle at t=2",
                                      "レイと平行な三角形の脇を通って t=2 の三角形に当たるレイ {ray}"},
                                 {{"ray", str(kDownRay)}});
    ASSERT_TRUE(mesh.hit(kDownRay, 0, kInf, rec2))
        << say(kHitReturnedFalse, {{"what", what}, {"t", "2"}, {"todo", hitTodo(rec2)}});
    expectRecordOf(stacked[1], rec2, what);

    // A ray running along the x axis in the plane z = -2 of the t = 2 triangle: parallel.
    const Ray inPlane(vec3(-5, 0.25, -2), vec3(1, 0, 0));
    TriangleMesh onlyMiddle({stacked[1].m_Triangle});
    HitRecord rec3;
    EXPECT_FALSE(onlyMiddle.hit(inPlane, 0, kInf, rec3))
        << say(Text{"ray {ray} runs inside the plane z = -2 of the only triangle (parallel to it), expected no hit; "
                    "TriangleMesh::hit returned true with t = {t} ({file}).",
                    "レイ {ray} はただ 1 枚の三角形の平面 z = -2 の中を走る (三角形と平行な) ので当たらないはずですが、"
                    "TriangleMesh::hit が t = {t} で true を返しました ({file})。"},
               {{"ray", str(inPlane)}, {"t", num(rec3.m_ParamT)}, {"file", kTriangleMeshFile}});
}

// A mesh without triangles hits nothing; the same ray on a one-triangle mesh hits.
TEST(assignment_TriangleMesh_hit, empty_mesh_hits_nothing_one_triangle_does)
{
    const std::vector<Stacked> stacked = stackedTriangles();
    const TriangleMesh empty;
    HitRecord rec;
    EXPECT_FALSE(empty.hit(kDownRay, 0, kInf, rec))
        << say(Text{"TriangleMesh::hit returned true (t = {t}) for a mesh with no triangles, expected false ({file}: "
                    "start with \"nothing found\" and return whether a hit was found).",
                    "三角形のないメッシュで TriangleMesh::hit が true (t = {t}) を返しました。false になるはずです "
                    "({file}: 「まだ何も見つかっていない」から始めて、交点が見つかったかどうかを返そう)。"},
               {{"t", num(rec.m_ParamT)}, {"file", kTriangleMeshFile}});

    const TriangleMesh one({stacked[0].m_Triangle});
    HitRecord rec1;
    ASSERT_TRUE(one.hit(kDownRay, 0, kInf, rec1))
        << say(Text{"TriangleMesh::hit returned false for the ray {ray} aimed straight at the only triangle (in the "
                    "plane z = -1), expected a hit at t = 1.{todo}",
                    "ただ 1 枚の三角形 (平面 z = -1) にまっすぐ向けたレイ {ray} で、TriangleMesh::hit が false を"
                    "返しました。t = 1 で当たるはずです。{todo}"},
               {{"ray", str(kDownRay)}, {"todo", hitTodo(rec1)}});
    expectRecordOf(stacked[0], rec1,
                   say(Text{"ray {ray} on a one-triangle mesh", "三角形 1 枚のメッシュに向けたレイ {ray}"},
                       {{"ray", str(kDownRay)}}));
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

std::string shadowWhat(const Text &triangles)
{
    return say(Text{"shadow ray {ray}, tmin = {tmin}, tmax = {tmax} (the light), mesh of {triangles}",
                    "シャドウレイ {ray}、tmin = {tmin}、tmax = {tmax} (光源)、{triangles}のメッシュ"},
               {{"ray", str(kShadowRay)},
                {"tmin", num(kShadowTmin)},
                {"tmax", num(kShadowTmax)},
                {"triangles", say(triangles)}});
}

// " Is the TODO ... (TriangleMesh::shadowHit) filled in?" after a shadowHit that
// returned false where it should be true, when it is false even for one triangle right
// between the point and the light: the skeleton's answer to every question. A real
// attempt that misses some blocker still finds that one.
std::string shadowTodo()
{
    const bool alwaysFalse = !TriangleMesh({kBlocker}).shadowHit(kShadowRay, kShadowTmin, kShadowTmax);
    return todoHint(alwaysFalse, kTriangleMeshFile, "TriangleMesh::shadowHit");
}

// TriangleMesh::shadowHit returned false where a triangle blocks the light.
constexpr Text kShadowReturnedFalse = {
    "{what}: TriangleMesh::shadowHit returned false, expected true ({why}).{todo}",
    "{what}: TriangleMesh::shadowHit が false を返しました。true になるはずです ({why})。{todo}"};

constexpr Text kOneBlocker = {"one triangle at t = 0.5", "t = 0.5 の三角形 1 枚"};
constexpr Text kBetweenPointAndLight = {"the triangle is between the point and the light",
                                        "三角形が点と光源の間にあります"};

} // namespace

// One triangle between the point and the light blocks it; so do three.
TEST(assignment_TriangleMesh_shadowHit, true_when_a_triangle_lies_between_point_and_light)
{
    const TriangleMesh one({kBlocker});
    EXPECT_TRUE(one.shadowHit(kShadowRay, kShadowTmin, kShadowTmax))
        << say(kShadowReturnedFalse,
               {{"what", shadowWhat(kOneBlocker)}, {"why", say(kBetweenPointAndLight)}, {"todo", shadowTodo()}});

    const TriangleMesh three({planeTriangle(-1), planeTriangle(-2), planeTriangle(-3)});
    EXPECT_TRUE(three.shadowHit(kShadowRay, kShadowTmin, kShadowTmax))
        << say(kShadowReturnedFalse,
               {{"what", shadowWhat({"three triangles at t = 0.25, 0.5, 0.75", "t = 0.25, 0.5, 0.75 の三角形 3 枚"})},
                {"why", say(Text{"all three are between the point and the light", "3 枚とも点と光源の間にあります"})},
                {"todo", shadowTodo()}});
}

// Triangles beyond the light (t >= tmax), before tmin, or behind the point do not cast
// a shadow; a blocker among them still does.
TEST(assignment_TriangleMesh_shadowHit, ignores_triangles_beyond_the_light_or_before_tmin)
{
    struct Case
    {
        std::vector<Triangle> m_Triangles;
        bool m_Expected;
        Text m_What;
        Text m_Why;
    };
    const Case cases[] = {
        {{kBeyondLight},
         false,
         {"one triangle at t = 1.25", "t = 1.25 の三角形 1 枚"},
         {"it is behind the light (t >= tmax)", "三角形は光源より後ろにあります (t >= tmax)"}},
        {{kBeforeTmin},
         false,
         {"one triangle at t = 0.05", "t = 0.05 の三角形 1 枚"},
         {"it is before tmin", "三角形は tmin より手前にあります"}},
        {{kBehindPoint},
         false,
         {"one triangle at t = -0.25", "t = -0.25 の三角形 1 枚"},
         {"it is behind the shadow ray's origin", "三角形はシャドウレイの始点より後ろにあります"}},
        {{kBeyondLight, kBeforeTmin, kBehindPoint},
         false,
         {"triangles at t = 1.25, 0.05, -0.25", "t = 1.25, 0.05, -0.25 の三角形"},
         {"none of them is inside (tmin, tmax)", "どれも (tmin, tmax) の中にありません"}},
        {{kBeyondLight, kBeforeTmin, kBlocker, kBehindPoint},
         true,
         {"triangles at t = 1.25, 0.05, 0.5, -0.25", "t = 1.25, 0.05, 0.5, -0.25 の三角形"},
         {"the one at t = 0.5 is inside (tmin, tmax)", "t = 0.5 の三角形が (tmin, tmax) の中にあります"}},
    };
    for (const Case &c : cases) {
        const TriangleMesh mesh(c.m_Triangles);
        const bool blocked = mesh.shadowHit(kShadowRay, kShadowTmin, kShadowTmax);
        if (c.m_Expected) {
            EXPECT_TRUE(blocked) << say(
                kShadowReturnedFalse, {{"what", shadowWhat(c.m_What)}, {"why", say(c.m_Why)}, {"todo", shadowTodo()}});
        } else {
            EXPECT_FALSE(blocked) << say(
                Text{"{what}: TriangleMesh::shadowHit returned true, expected false ({why}). Pass tmin and tmax on "
                     "to each triangle's shadowHit ({file}).",
                     "{what}: TriangleMesh::shadowHit が true を返しました。false になるはずです ({why})。"
                     "tmin と tmax を各三角形の shadowHit に渡そう ({file})。"},
                {{"what", shadowWhat(c.m_What)}, {"why", say(c.m_Why)}, {"file", kTriangleMeshFile}});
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
        << say(kShadowReturnedFalse,
               {{"what", shadowWhat({"a blocker at t = 0.5 listed before a triangle beyond the light (t = 1.25)",
                                     "t = 0.5 の遮蔽物、光源より先の三角形 (t = 1.25) の順の三角形"})},
                {"why", say(Text{"one blocking triangle is enough: return true as soon as one is found",
                                 "遮る三角形は 1 枚あれば十分: 見つけたらすぐ true を返そう"})},
                {"todo", shadowTodo()}});

    const TriangleMesh blockerLast({kBeyondLight, kBlocker});
    EXPECT_TRUE(blockerLast.shadowHit(kShadowRay, kShadowTmin, kShadowTmax)) << say(
        kShadowReturnedFalse,
        {{"what", shadowWhat({"a triangle beyond the light (t = 1.25) listed before a blocker at t = 0.5",
                              "光源より先の三角形 (t = 1.25)、t = 0.5 の遮蔽物の順の三角形"})},
         {"why",
          say(Text{"test every triangle, not only the first", "最初の三角形だけでなく、すべての三角形を調べよう"})},
         {"todo", shadowTodo()}});
}

// An empty mesh casts no shadow; a one-triangle mesh between point and light does.
TEST(assignment_TriangleMesh_shadowHit, empty_mesh_casts_no_shadow_one_triangle_does)
{
    const TriangleMesh empty;
    EXPECT_FALSE(empty.shadowHit(kShadowRay, kShadowTmin, kShadowTmax))
        << say(Text{"{what}: TriangleMesh::shadowHit returned true, expected false (no triangle can block the light; "
                    "{file}).",
                    "{what}: TriangleMesh::shadowHit が true を返しました。光を遮る三角形がないので false に"
                    "なるはずです ({file})。"},
               {{"what", shadowWhat({"no triangles", "三角形 0 枚"})}, {"file", kTriangleMeshFile}});

    const TriangleMesh one({kBlocker});
    EXPECT_TRUE(one.shadowHit(kShadowRay, kShadowTmin, kShadowTmax))
        << say(kShadowReturnedFalse,
               {{"what", shadowWhat(kOneBlocker)}, {"why", say(kBetweenPointAndLight)}, {"todo", shadowTodo()}});
}
