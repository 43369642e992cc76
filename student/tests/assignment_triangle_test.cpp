// Public tests of assignment 3: interpolation of normals and texture coordinates in
// Triangle::hit (student/assignment/Triangle.cpp), eq. (6) of the handout:
//
//   n_p = (alpha n0 + beta n1 + gamma n2) / |alpha n0 + beta n1 + gamma n2|
//   uv_p = alpha uv0 + beta uv1 + gamma uv2
//
// where p = alpha v0 + beta v1 + gamma v2 is the hit point.
//
// The triangle used by most tests, worked out by hand:
//
//   v0 = (1,0,0), v1 = (3,0,0), v2 = (1,2,0), in the plane z = 0.
//   (v1-v0) x (v2-v0) = (2,0,0) x (0,2,0) = (0,0,4): face normal (0,0,1).
//   Vertex normals n0 = (1,0,0), n1 = (0,1,0), n2 = (0,0,1): all different and unit, so
//   the interpolated normal before normalising is simply (alpha, beta, gamma), and any
//   mix-up of the weights shows.
//   Vertex texcoords uv0 = (0.1,0.9), uv1 = (0.7,0.2), uv2 = (0.4,0.4).
//
//   To hit the point with barycentrics (a, b, c) we aim a ray straight down at
//   p = a v0 + b v1 + c v2 = (a + 3b + c, 2c, 0) from 3 units above it, with the
//   direction (0,0,-1.5) (not unit length): r.at(t) = p + (0,0,3) + t (0,0,-1.5) reaches
//   z = 0 at t = 2.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "TestMessages.h"
#include "geometry/Triangle.h"
#include "material/Material.h"

namespace {

// Loose enough for an answer computed in float (about 1e-7 relative), tight enough
// that every real mistake (a wrong weight, a missing normalisation) is far outside.
const Real kTol = 1e-5;

class TagMaterial : public Material
{
public:
    vec3 shade(const Ray &, const HitRecord &, const RecursiveRayTracer &, int) const override { return vec3(0); }
};

const TagMaterial kMaterial;

std::string weightsText(const vec3 &w)
{
    std::ostringstream s;
    s << "(alpha, beta, gamma) = (" << w.x << ", " << w.y << ", " << w.z << ")";
    return s.str();
}

const vec3 kV0(1, 0, 0), kV1(3, 0, 0), kV2(1, 2, 0);
const vec3 kN0(1, 0, 0), kN1(0, 1, 0), kN2(0, 0, 1);
const vec2 kUv0(0.1, 0.9), kUv1(0.7, 0.2), kUv2(0.4, 0.4);

Triangle smoothTriangle()
{
    Triangle tri(kV0, kV1, kV2, &kMaterial);
    tri.m_Normals[0] = kN0;
    tri.m_Normals[1] = kN1;
    tri.m_Normals[2] = kN2;
    tri.m_Texcoords[0] = kUv0;
    tri.m_Texcoords[1] = kUv1;
    tri.m_Texcoords[2] = kUv2;
    return tri;
}

// Triangle::hit returned false where the ray must hit: the part before the TODO decides that.
constexpr Text kTriangleMissed = {
    "{what}: Triangle::hit returned false, expected a hit at t = {t} (the part of Triangle::hit before the TODO "
    "decides this: leave it as it is).",
    "{what}: Triangle::hit が false を返しました。t = {t} で当たるはずです (当たるかどうかは Triangle::hit の "
    "TODO より前の部分が決めます: そこは変えないこと)。"};
constexpr Text kParamT = {"{what}: record.m_ParamT should be {t}", "{what}: record.m_ParamT は {t} のはずです"};
constexpr Text kHitPos = {"{what}: record.m_HitPos should be {expected}, got {got}",
                          "{what}: record.m_HitPos は {expected} のはずが {got} です"};

// "ray from O along d" for the messages.
std::string rayText(const Ray &r, const Text &onto)
{
    return say(Text{"ray from {origin} along {direction} onto {onto}",
                    "{origin} から {direction} 方向へ、{onto} に向けたレイ"},
               {{"origin", str(r.m_Origin)}, {"direction", str(r.m_Direction)}, {"onto", say(onto)}});
}

// The ray that hits the smooth triangle at barycentrics w, at t = 2 (see the top).
Ray rayAt(const vec3 &w)
{
    const vec3 p = w.x * kV0 + w.y * kV1 + w.z * kV2;
    return Ray(p + vec3(0, 0, 3), vec3(0, 0, -1.5));
}

// Says what a wrong normal looks like, to help find the mistake (as the next sentence
// of a message, "" for nothing to say).
std::string diagnoseNormal(const vec3 &got, const vec3 &w, const vec3 n[3])
{
    auto is = [&](const vec3 &v) { return glm::length(got - v) < 1e-6; };
    if (is(n[0]))
        return nextSentence(say(Text{"It equals m_Normals[0]: the vertex-0 value is still used as it is.",
                                     "m_Normals[0] と同じです: 頂点 0 の値がそのまま使われています。"}));
    const vec3 sum = w.x * n[0] + w.y * n[1] + w.z * n[2];
    if (is(sum))
        return nextSentence(say(Text{"It equals alpha n0 + beta n1 + gamma n2 before normalising: normalise it "
                                     "(glm::normalize).",
                                     "正規化する前の alpha n0 + beta n1 + gamma n2 と同じです: 正規化しよう "
                                     "(glm::normalize)。"}));
    const vec3 swapped[] = {
        w.x * n[0] + w.z * n[1] + w.y * n[2], w.y * n[0] + w.x * n[1] + w.z * n[2],
        w.z * n[0] + w.y * n[1] + w.x * n[2], w.y * n[0] + w.z * n[1] + w.x * n[2],
        w.z * n[0] + w.x * n[1] + w.y * n[2],
    };
    for (const vec3 &s : swapped) {
        if (glm::length(s) > 0 && is(glm::normalize(s)))
            return nextSentence(say(Text{"It is the interpolation with the weights in the wrong order: alpha goes "
                                         "with m_Normals[0] (v0), beta with m_Normals[1] (v1), gamma with "
                                         "m_Normals[2] (v2).",
                                         "重みと頂点の組が違う補間になっています: alpha は m_Normals[0] (v0)、beta は "
                                         "m_Normals[1] (v1)、gamma は m_Normals[2] (v2) に掛けよう。"}));
    }
    return "";
}

// Checks the whole record of a hit on the smooth triangle at barycentrics w.
void expectSmoothHit(const vec3 &w)
{
    const Triangle tri = smoothTriangle();
    const Ray r = rayAt(w);
    const vec3 p = w.x * kV0 + w.y * kV1 + w.z * kV2;
    const std::string what = rayText(r, {"the triangle v0 = (1,0,0), v1 = (3,0,0), v2 = (1,2,0)",
                                         "三角形 v0 = (1,0,0), v1 = (3,0,0), v2 = (1,2,0)"}) +
                             say(Text{" at {p}, {weights}, vertex normals n0 = (1,0,0), n1 = (0,1,0), n2 = (0,0,1)",
                                      " (当たる点 {p}、{weights}、頂点法線 n0 = (1,0,0), n1 = (0,1,0), n2 = (0,0,1))"},
                                 {{"p", str(p)}, {"weights", weightsText(w)}});
    HitRecord rec;
    ASSERT_TRUE(tri.hit(r, 0, 100, rec)) << say(kTriangleMissed, {{"what", what}, {"t", "2"}});

    EXPECT_NEAR(rec.m_ParamT, 2, kTol) << say(kParamT, {{"what", what}, {"t", "2"}});
    EXPECT_LT(glm::length(rec.m_HitPos - p), kTol)
        << say(kHitPos, {{"what", what}, {"expected", str(p)}, {"got", str(rec.m_HitPos)}});
    EXPECT_EQ(rec.m_pMaterial, &kMaterial) << say(Text{"{what}: record.m_pMaterial should be the triangle's",
                                                       "{what}: record.m_pMaterial は三角形のマテリアルのはずです"},
                                                  {{"what", what}});

    // n0, n1, n2 are the unit axes, so alpha n0 + beta n1 + gamma n2 = (alpha, beta, gamma).
    const vec3 expected = glm::normalize(w);
    const vec3 n[3] = {kN0, kN1, kN2};
    // The skeleton copies m_Normals[0] as it is.
    const bool untouched = rec.m_Normal == n[0];
    EXPECT_LT(glm::length(rec.m_Normal - expected), kTol)
        << say(Text{"{what}: record.m_Normal should be normalize(alpha n0 + beta n1 + gamma n2) = normalize{w} = "
                    "{expected}, but it is {got}.{hint}{todo}",
                    "{what}: record.m_Normal は normalize(alpha n0 + beta n1 + gamma n2) = normalize{w} = "
                    "{expected} のはずが {got} です。{hint}{todo}"},
               {{"what", what},
                {"w", str(w)},
                {"expected", str(expected)},
                {"got", str(rec.m_Normal)},
                {"hint", diagnoseNormal(rec.m_Normal, w, n)},
                {"todo", todoHint(untouched, kTriangleFile,
                                  say(Text{"Triangle::hit, the normal, eq. 6", "Triangle::hit の法線、式 6"}))}});
    EXPECT_NEAR(glm::length(rec.m_Normal), 1, kTol) << say(
        Text{"{what}: record.m_Normal = {got} has length {len}, expected a unit vector: normalise the "
             "interpolated normal ({file}).",
             "{what}: record.m_Normal = {got} の長さが {len} です。単位ベクトルのはずです: 補間した法線を"
             "正規化しよう ({file})。"},
        {{"what", what}, {"got", str(rec.m_Normal)}, {"len", num(glm::length(rec.m_Normal))}, {"file", kTriangleFile}});
}

} // namespace

// The handout's eq. (6) at p = 0.2 v0 + 0.3 v1 + 0.5 v2 = (0.2 + 0.9 + 0.5, 1.0, 0)
// = (1.6, 1, 0): the normal is (0.2, 0.3, 0.5) / sqrt(0.04 + 0.09 + 0.25)
// = (0.2, 0.3, 0.5) / sqrt(0.38) = (0.324443, 0.486664, 0.811107), of length 1
// (while (0.2, 0.3, 0.5) itself has length 0.616). t = 2 and the hit point is (1.6, 1, 0).
TEST(assignment_Triangle_hit, interpolates_vertex_normals_with_barycentric_weights)
{
    expectSmoothHit(vec3(0.2, 0.3, 0.5));
}

// Each weight belongs to its own vertex: near v0 the normal leans toward n0 = x, near
// v1 toward n1 = y, near v2 toward n2 = z. Every pair of weights differs at each point,
// so swapping beta and gamma (or any two weights) gives a different normal, e.g. at
// (0.1, 0.7, 0.2) the right answer is normalize(0.1, 0.7, 0.2) = (0.136, 0.953, 0.272),
// swapped beta/gamma gives normalize(0.1, 0.2, 0.7) = (0.136, 0.272, 0.953).
TEST(assignment_Triangle_hit, weights_belong_to_the_right_vertices)
{
    expectSmoothHit(vec3(0.7, 0.2, 0.1)); // p = (0.7 + 0.6 + 0.1, 0.2, 0) = (1.4, 0.2, 0)
    expectSmoothHit(vec3(0.1, 0.7, 0.2)); // p = (0.1 + 2.1 + 0.2, 0.4, 0) = (2.4, 0.4, 0)
    expectSmoothHit(vec3(0.2, 0.1, 0.7)); // p = (0.2 + 0.3 + 0.7, 1.4, 0) = (1.2, 1.4, 0)
}

// Texture coordinates are interpolated linearly with the same weights (and not
// normalised: they are coordinates, not directions).
//   at (0.2, 0.3, 0.5): 0.2 (0.1,0.9) + 0.3 (0.7,0.2) + 0.5 (0.4,0.4)
//                     = (0.02 + 0.21 + 0.20, 0.18 + 0.06 + 0.20) = (0.43, 0.44)
//   (beta and gamma swapped would give (0.02 + 0.35 + 0.12, 0.18 + 0.10 + 0.12) = (0.49, 0.40))
//   at (0.6, 0.1, 0.3): 0.6 (0.1,0.9) + 0.1 (0.7,0.2) + 0.3 (0.4,0.4)
//                     = (0.06 + 0.07 + 0.12, 0.54 + 0.02 + 0.12) = (0.25, 0.68)
TEST(assignment_Triangle_hit, interpolates_texcoords_linearly_with_the_same_weights)
{
    struct Case
    {
        vec3 m_Weights;
        vec2 m_Expected;
    };
    const Case cases[] = {
        {vec3(0.2, 0.3, 0.5), vec2(0.43, 0.44)},
        {vec3(0.6, 0.1, 0.3), vec2(0.25, 0.68)},
    };
    const Triangle tri = smoothTriangle();
    for (const Case &c : cases) {
        const Ray r = rayAt(c.m_Weights);
        const std::string ray =
            rayText(r, {"the triangle with texcoords uv0 = (0.1,0.9), uv1 = (0.7,0.2), uv2 = (0.4,0.4)",
                        "テクスチャ座標が uv0 = (0.1,0.9), uv1 = (0.7,0.2), uv2 = (0.4,0.4) の三角形"});
        const std::string what =
            say(Text{"{ray}, {weights}", "{ray}、{weights}"}, {{"ray", ray}, {"weights", weightsText(c.m_Weights)}});
        HitRecord rec;
        if (!tri.hit(r, 0, 100, rec)) {
            ADD_FAILURE() << say(kTriangleMissed, {{"what", what}, {"t", "2"}});
            continue;
        }
        std::string hint;
        // The skeleton copies m_Texcoords[0] as it is.
        const bool untouched = rec.m_Texcoord == kUv0;
        if (glm::length(rec.m_Texcoord - kUv0) < 1e-6)
            hint = say(Text{"It equals m_Texcoords[0]: the vertex-0 value is still used as it is.",
                            "m_Texcoords[0] と同じです: 頂点 0 の値がそのまま使われています。"});
        else if (glm::length(rec.m_Texcoord - glm::normalize(c.m_Expected)) < 1e-6)
            hint = say(Text{"It is the right value normalised: texture coordinates are not directions, do not "
                            "normalise them.",
                            "正しい値を正規化したものになっています: テクスチャ座標は向きではないので、"
                            "正規化しないこと。"});
        EXPECT_LT(glm::length(rec.m_Texcoord - c.m_Expected), kTol) << say(
            Text{"{what}: record.m_Texcoord should be alpha uv0 + beta uv1 + gamma uv2 = {expected}, but it "
                 "is {got}.{hint}{todo}",
                 "{what}: record.m_Texcoord は alpha uv0 + beta uv1 + gamma uv2 = {expected} のはずが "
                 "{got} です。{hint}{todo}"},
            {{"what", what},
             {"expected", str(c.m_Expected)},
             {"got", str(rec.m_Texcoord)},
             {"hint", nextSentence(hint)},
             {"todo", todoHint(untouched, kTriangleFile,
                               say(Text{"Triangle::hit, texture coordinates", "Triangle::hit のテクスチャ座標"}))}});
    }
}

// A flat triangle (made by the flat constructor: all three m_Normals are the face normal)
// keeps its face normal anywhere: (a n + b n + c n) / |...| = n since a + b + c = 1.
// Here the tilted triangle v0 = (1,0,0), v1 = (0,1,0), v2 = (0,0,1):
// (v1-v0) x (v2-v0) = (-1,1,0) x (-1,0,1) = (1*1 - 0*0, 0*(-1) - (-1)*1, (-1)*0 - 1*(-1))
// = (1,1,1), face normal (1,1,1)/sqrt(3). It is hit at p = 0.2 v0 + 0.3 v1 + 0.5 v2
// = (0.2, 0.3, 0.5) by the ray from p + (1,1,1) along (-1,-1,-1), at t = 1.
// In the same test a smooth triangle must interpolate (eq. 6), so that a Triangle::hit
// that just copies one vertex normal does not pass.
TEST(assignment_Triangle_hit, flat_triangle_keeps_face_normal_smooth_one_interpolates)
{
    const Triangle flat(vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1), &kMaterial);
    const vec3 faceNormal = vec3(1, 1, 1) / std::sqrt(3.0);
    const vec3 p(0.2, 0.3, 0.5);
    const Ray r(p + vec3(1, 1, 1), vec3(-1, -1, -1));
    HitRecord rec;
    ASSERT_TRUE(flat.hit(r, 0, 100, rec))
        << say(kTriangleMissed, {{"what", rayText(r, {"the flat triangle (1,0,0), (0,1,0), (0,0,1)",
                                                      "フラットな三角形 (1,0,0), (0,1,0), (0,0,1)"})},
                                 {"t", "1"}});
    const std::string flatWhat = say(Text{"flat triangle", "フラットな三角形"});
    EXPECT_NEAR(rec.m_ParamT, 1, kTol) << say(kParamT, {{"what", flatWhat}, {"t", "1"}});
    EXPECT_LT(glm::length(rec.m_HitPos - p), kTol)
        << say(kHitPos, {{"what", flatWhat}, {"expected", str(p)}, {"got", str(rec.m_HitPos)}});
    EXPECT_LT(glm::length(rec.m_Normal - faceNormal), kTol) << say(
        Text{"the flat triangle (1,0,0), (0,1,0), (0,0,1) has all three m_Normals equal to its face normal {face}; "
             "hit at {p} (alpha, beta, gamma) = (0.2, 0.3, 0.5), record.m_Normal should be that face normal, but it "
             "is {got} ({file}: normalise alpha n0 + beta n1 + gamma n2).",
             "フラットな三角形 (1,0,0), (0,1,0), (0,0,1) の 3 つの m_Normals はどれも面法線 {face} です。"
             "{p} ((alpha, beta, gamma) = (0.2, 0.3, 0.5)) で当たったときの record.m_Normal はその面法線のはずが "
             "{got} です ({file}: alpha n0 + beta n1 + gamma n2 を正規化しよう)。"},
        {{"face", str(faceNormal)}, {"p", str(p)}, {"got", str(rec.m_Normal)}, {"file", kTriangleFile}});

    expectSmoothHit(vec3(0.25, 0.25, 0.5)); // normalize(0.25, 0.25, 0.5) = (0.408, 0.408, 0.816)
}
