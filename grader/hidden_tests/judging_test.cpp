// The judging functions of Support.h on hand-made wrong answers: each returns the
// diagnosis (kind, expected, got, values, hints) of the mistake it was made to look like.
// Expected values are worked by hand from the scenes below.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "Messages.h"
#include "Support.h"

using namespace hidden;

namespace {

// Two horizontal triangles under a ray going down from (0.25, 0.25, 0): id 1 at z = -1
// (t = 1) and id 2 at z = -2 (t = 2); `nearFirst` lists id 1 first.
std::vector<TriangleSpec> twoFloors(bool nearFirst)
{
    if (nearFirst)
        return {horizontalTri(-1, 1), horizontalTri(-2, 2)};
    return {horizontalTri(-2, 2), horizontalTri(-1, 1)};
}

RayQuery down(Real tmin = 0, Real tmax = kInf) { return query(vec3(0.25, 0.25, 0), vec3(0, 0, -1), tmin, tmax); }

// The complete record of a hit on horizontalTri(z, id) by down().
HitAnswer recordOf(Real z, int id)
{
    HitAnswer a;
    a.m_Hit = true;
    a.m_ParamT = -z;
    a.m_HitPos = vec3(0.25, 0.25, z);
    a.m_Normal = vec3(0, 0, 1);
    a.m_Texcoord = tagOf(id);
    a.m_Material = id;
    return a;
}

template <class T>
T valueOf(const Diagnosis &d, const std::string &name)
{
    const Value *v = d.value(name);
    EXPECT_NE(v, nullptr) << "no value " << name;
    return v ? std::get<T>(*v) : T();
}

void expectTriangle(const Diagnosis &d, const std::string &name, int id, int pos)
{
    const TriangleRef t = valueOf<TriangleRef>(d, name);
    EXPECT_EQ(t.m_Id, id) << name;
    EXPECT_EQ(t.m_Pos, pos) << name;
}

std::string english(const Diagnosis &d) { return messageText(d, Lang::En); }

} // namespace

// ---------------------------------------------------------------------------
// TriangleMesh::hit

TEST(JudgeMeshHit, TheNearestRecordIsCorrect)
{
    EXPECT_TRUE(judgeMeshHit(twoFloors(true), down(), recordOf(-1, 1), hitOf({1})).correct());
    EXPECT_TRUE(judgeMeshHit(twoFloors(true), down(0, 0.5), HitAnswer(), noHit()).correct());
}

TEST(JudgeMeshHit, FalseWhereATriangleIsHit)
{
    const Diagnosis d = judgeMeshHit(twoFloors(true), down(), HitAnswer(), hitOf({1}));
    EXPECT_EQ(d.m_Kind, Kind::MeshMissedHit);
    expectTriangle(d, "triangle", 1, 0);
    EXPECT_EQ(valueOf<Real>(d, "t"), 1);
    EXPECT_TRUE(d.m_Hints.empty()); // t = 1 is far from tmin = 0 and tmax = 1e30
    const MeshExpectation e = std::get<MeshExpectation>(d.m_Expected);
    ASSERT_EQ(e.m_Hits.size(), 1u);
    EXPECT_EQ(e.m_Hits[0].m_Point, vec3(0.25, 0.25, -1));
    EXPECT_NE(english(d).find("TriangleMesh::hit returned false although triangle 1 (m_Triangles[0]) is hit at t = 1"),
              std::string::npos)
        << english(d);
}

TEST(JudgeMeshHit, AnEpsilonOnTminLooksLikeOne)
{
    // tmin = 0.995: the hit at t = 1 lies 0.005 after it, within 1 % of t.
    const Diagnosis d = judgeMeshHit(twoFloors(true), down(0.995), HitAnswer(), hitOf({1}));
    EXPECT_EQ(d.m_Kind, Kind::MeshMissedHit);
    ASSERT_EQ(d.m_Hints.size(), 1u);
    EXPECT_EQ(d.m_Hints[0].m_Kind, Kind::HitJustAfterTmin);
    EXPECT_NEAR(valueOf<Real>(d.m_Hints[0], "gap"), 0.005, 1e-12);
}

TEST(JudgeMeshHit, TheLastHitInTheListLooksLikeOverwriting)
{
    const Diagnosis d = judgeMeshHit(twoFloors(true), down(), recordOf(-2, 2), hitOf({1}));
    EXPECT_EQ(d.m_Kind, Kind::LastHitOverwrites);
    expectTriangle(d, "triangle", 2, 1);
    EXPECT_EQ(valueOf<Real>(d, "t"), 2);
    const TriangleAt nearest = valueOf<TriangleAt>(d, "nearest");
    EXPECT_EQ(nearest.m_Triangle.m_Id, 1);
    EXPECT_EQ(nearest.m_T, 1);
    EXPECT_EQ(std::get<HitAnswer>(d.m_Got).m_Material, 2);
    EXPECT_NE(english(d).find("the LAST triangle in m_Triangles"), std::string::npos) << english(d);
}

TEST(JudgeMeshHit, TheFirstHitInTheListLooksLikeStoppingThere)
{
    // Id 2 (t = 2) is listed first: returning it is stopping at the first hit.
    const Diagnosis d = judgeMeshHit(twoFloors(false), down(), recordOf(-2, 2), hitOf({1}));
    EXPECT_EQ(d.m_Kind, Kind::StopsAtFirstHit);
    expectTriangle(d, "triangle", 2, 0);
}

TEST(JudgeMeshHit, TheNearestTWithAnotherTrianglesFields)
{
    HitAnswer a = recordOf(-2, 2);
    a.m_ParamT = 1;
    const Diagnosis d = judgeMeshHit(twoFloors(true), down(), a, hitOf({1}));
    EXPECT_EQ(d.m_Kind, Kind::OnlyTFromNearest);
    expectTriangle(d, "triangle", 2, 1);
}

TEST(JudgeMeshHit, AFieldOfTheRightRecordFromAnotherTriangle)
{
    HitAnswer a = recordOf(-1, 1);
    a.m_ParamT = 2; // triangle 2's t
    const Diagnosis d = judgeMeshHit(twoFloors(true), down(), a, hitOf({1}));
    EXPECT_EQ(d.m_Kind, Kind::MeshWrongFields);
    ASSERT_EQ(d.m_Parts.size(), 1u);
    EXPECT_EQ(d.m_Parts[0].m_Kind, Kind::WrongT);
    EXPECT_EQ(std::get<Real>(d.m_Parts[0].m_Expected), 1);
    EXPECT_EQ(std::get<Real>(d.m_Parts[0].m_Got), 2);
    ASSERT_EQ(d.m_Hints.size(), 1u);
    EXPECT_EQ(d.m_Hints[0].m_Kind, Kind::MixedRecord);
    expectTriangle(d.m_Hints[0], "other", 2, 1);
    EXPECT_NE(english(d).find("The record is that of triangle 1 (m_Triangles[0]), but t is 2 instead of 1."),
              std::string::npos)
        << english(d);
}

TEST(JudgeMeshHit, AFieldNeverWritten)
{
    HitAnswer a = recordOf(-1, 1);
    a.m_Texcoord = vec2(HitAnswer::kUnsetValue);
    const Diagnosis d = judgeMeshHit(twoFloors(true), down(), a, hitOf({1}));
    EXPECT_EQ(d.m_Kind, Kind::MeshWrongFields);
    ASSERT_EQ(d.m_Parts.size(), 1u);
    EXPECT_EQ(d.m_Parts[0].m_Kind, Kind::FieldUnset);
    EXPECT_EQ(valueOf<std::string>(d.m_Parts[0], "field"), "m_Texcoord");
}

TEST(JudgeMeshHit, AMaterialOfNoTriangle)
{
    HitAnswer a = recordOf(-1, 1);
    a.m_Material = HitAnswer::kForeignMaterial;
    const Diagnosis d = judgeMeshHit(twoFloors(true), down(), a, hitOf({1}));
    EXPECT_EQ(d.m_Kind, Kind::MeshUnknownMaterial);
    EXPECT_EQ(valueOf<Material>(d, "material").m_Id, HitAnswer::kForeignMaterial);
    EXPECT_TRUE(d.m_Hints.empty()); // a triangle is hit: not "must return false"
    const Diagnosis none = judgeMeshHit(twoFloors(true), down(0, 0.5), a, noHit());
    ASSERT_EQ(none.m_Hints.size(), 1u);
    EXPECT_EQ(none.m_Hints[0].m_Kind, Kind::NothingToHit);
}

TEST(JudgeMeshHit, ATriangleBeyondTmax)
{
    // tmax = 0.5: neither triangle counts, and triangle 1's record came back.
    const Diagnosis d = judgeMeshHit(twoFloors(true), down(0, 0.5), recordOf(-1, 1), noHit());
    EXPECT_EQ(d.m_Kind, Kind::MeshNotCounted);
    ASSERT_EQ(d.m_Hints.size(), 1u);
    EXPECT_EQ(d.m_Hints[0].m_Kind, Kind::NotBeforeTmax);
    EXPECT_EQ(valueOf<Real>(d.m_Hints[0], "t"), 1);
    EXPECT_EQ(valueOf<Real>(d.m_Hints[0], "tmax"), 0.5);
    EXPECT_NE(english(d).find("Triangle 1 (m_Triangles[0]) is at t = 1, which is not less than tmax = 0.5"),
              std::string::npos)
        << english(d);
}

// ---------------------------------------------------------------------------
// TriangleMesh::shadowHit

TEST(JudgeShadowHit, AMissedBlockerIsNamed)
{
    // Direction length 2: the blocker at z = -1 is at t = 0.5 < tmax = 1.
    const RayQuery q = query(vec3(0.25, 0.25, 0), vec3(0, 0, -2), 1e-6, 1);
    EXPECT_TRUE(judgeShadowHit({horizontalTri(-1, 1)}, q, 1, true, "").correct());
    const Diagnosis d = judgeShadowHit({horizontalTri(-1, 1)}, q, 1, false, "");
    EXPECT_EQ(d.m_Kind, Kind::ShadowMissedBlocker);
    ASSERT_EQ(d.m_Parts.size(), 1u);
    EXPECT_EQ(d.m_Parts[0].m_Kind, Kind::BlocksAt);
    expectTriangle(d.m_Parts[0], "triangle", 1, 0);
    EXPECT_EQ(valueOf<Real>(d.m_Parts[0], "t"), 0.5);
    const Diagnosis given = judgeShadowHit({horizontalTri(-1, 1)}, q, 1, false, "the test's reason");
    EXPECT_EQ(given.m_Parts[0].m_Kind, Kind::Verbatim);
    EXPECT_NE(english(given).find("Expected true (the test's reason); got false."), std::string::npos);
}

TEST(JudgeShadowHit, ABlockerBeyondTheLightSaysWhyItDoesNotCount)
{
    const RayQuery q = query(vec3(0.25, 0.25, 0), vec3(0, 0, -2), 1e-6, 0.25);
    const Diagnosis d = judgeShadowHit({horizontalTri(-1, 1)}, q, 0, true, "");
    EXPECT_EQ(d.m_Kind, Kind::ShadowFalseBlocker);
    ASSERT_EQ(d.m_Parts.size(), 1u);
    EXPECT_EQ(d.m_Parts[0].m_Kind, Kind::NothingOnTheRay);
    ASSERT_EQ(d.m_Hints.size(), 1u);
    EXPECT_EQ(d.m_Hints[0].m_Kind, Kind::ShadowNotBeforeTmax);
    EXPECT_EQ(valueOf<Real>(d.m_Hints[0], "t"), 0.5);
    EXPECT_EQ(valueOf<Real>(d.m_Hints[0], "tmax"), 0.25);
    EXPECT_TRUE(judgeShadowHit({horizontalTri(-1, 1)}, q, -1, true, "").correct()); // either is right
}

// ---------------------------------------------------------------------------
// MeshLoader::computeSmoothNormals

namespace {

// Triangle 0 = (0,1,2), area 2, face normal +z; triangle 1 = (0,3,4), area 0.5, face normal
// +y (cross((0,0,1), (1,0,0)) = (0,1,0)); vertex 5 is used by none. At vertex 0 the sum is
// (0,0,4) + (0,1,0), normalised (0, 1, 4) / sqrt(17); the plain average is (0,1,1) / sqrt(2).
const std::vector<vec3> kVerts = {vec3(0, 0, 0), vec3(2, 0, 0), vec3(0, 2, 0),
                                  vec3(0, 0, 1), vec3(1, 0, 0), vec3(5, 5, 5)};
const std::vector<unsigned int> kTris = {0, 1, 2, 0, 3, 4};
const vec3 kAtVertex0 = vec3(0, 1, 4) / std::sqrt(Real(17));

Diagnosis judgeVertex0(const vec3 &got)
{
    const NormalFacts facts = normalFacts(kVerts, kTris);
    return judgeVertexNormal(kVerts, kTris, facts, 0, got, facts.m_Expected[0]);
}

Kind hintOf(const Diagnosis &d)
{
    EXPECT_EQ(d.m_Kind, Kind::WrongVertexNormal);
    EXPECT_EQ(d.m_Hints.size(), 1u);
    return d.m_Hints.empty() ? Kind::Correct : d.m_Hints[0].m_Kind;
}

} // namespace

TEST(JudgeVertexNormal, TheAreaWeightedAverageIsCorrect)
{
    EXPECT_TRUE(judgeVertex0(kAtVertex0).correct());
    const NormalFacts facts = normalFacts(kVerts, kTris);
    EXPECT_TRUE(judgeVertexNormal(kVerts, kTris, facts, 5, vec3(0), facts.m_Expected[5]).correct());
}

TEST(JudgeVertexNormal, EachKnownMistake)
{
    EXPECT_EQ(hintOf(judgeVertex0(vec3(0, 1, 1) / std::sqrt(Real(2)))), Kind::UnweightedAverage);
    EXPECT_EQ(hintOf(judgeVertex0(vec3(0, 0, 1))), Kind::NormalOfOneTriangle);
    EXPECT_EQ(hintOf(judgeVertex0(-kAtVertex0)), Kind::NormalReversed);
    EXPECT_EQ(hintOf(judgeVertex0(vec3(0))), Kind::NormalNotWritten);
    EXPECT_EQ(hintOf(judgeVertex0(vec3(std::nan(""), 0, 0))), Kind::NormalNotANumber);
    EXPECT_EQ(hintOf(judgeVertex0(vec3(0, 1, 4))), Kind::SumNotNormalised);
    EXPECT_EQ(hintOf(judgeVertex0(vec3(3, 0, 0))), Kind::NormalWrongLengthAndDirection);
    EXPECT_EQ(hintOf(judgeVertex0(vec3(1, 0, 0))), Kind::CheckTriangleVertices);
    const NormalFacts facts = normalFacts(kVerts, kTris);
    EXPECT_EQ(hintOf(judgeVertexNormal(kVerts, kTris, facts, 5, vec3(0, 0, 1), facts.m_Expected[5])),
              Kind::NormalMustStayZero);
}

TEST(JudgeVertexNormal, SaysWhoUsesTheVertexAndWhatCameBack)
{
    const Diagnosis d = judgeVertex0(vec3(0, 0, 1));
    EXPECT_EQ(valueOf<int>(d.m_Hints[0], "index"), 0);
    const VertexUsers users = valueOf<VertexUsers>(d, "users");
    EXPECT_EQ(users.m_Count, 2u);
    ASSERT_EQ(users.m_First.size(), 2u);
    EXPECT_EQ(users.m_First[1], (std::array<unsigned, 4>{1, 0, 3, 4}));
    EXPECT_EQ(std::get<vec3>(d.m_Got), vec3(0, 0, 1));
    EXPECT_NEAR(glm::length(std::get<vec3>(d.m_Expected) - kAtVertex0), 0, 1e-12);
    EXPECT_NE(english(d).find("vertex 0 (0, 0, 0) (used by 2 triangles: triangle 0 = (0, 1, 2), triangle 1 = (0, 3, "
                              "4)): expected normal (0, 0.242535625, 0.9701425), got (0, 0, 1)."),
              std::string::npos)
        << english(d);
}

// ---------------------------------------------------------------------------
// Triangle::hit's interpolation

namespace {

// The triangle (0,0,0), (1,0,0), (0,1,0) with vertex normals +x, +y, +z and texcoords
// (0,0), (1,0), (0,1), hit at t = 1 where alpha = 0.2, beta = 0.3, gamma = 0.5: the point
// (0.3, 0.5, 0), the normal (0.2, 0.3, 0.5) / sqrt(0.38), the texcoord (0.3, 0.5).
TriangleSpec axisTriangle()
{
    TriangleSpec t = TriangleSpec::flat(vec3(0, 0, 0), vec3(1, 0, 0), vec3(0, 1, 0), 7);
    const vec3 axes[3] = {vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1)};
    std::copy(axes, axes + 3, t.m_Normals);
    return t;
}

const RayQuery kAtWeights = rayToBary(axisTriangle(), 0.2, 0.3, 0.5, vec3(0, 0, 1));

HitAnswer rightAnswer()
{
    HitAnswer a;
    a.m_Hit = true;
    a.m_ParamT = 1;
    a.m_HitPos = vec3(0.3, 0.5, 0);
    a.m_Normal = vec3(0.2, 0.3, 0.5) / std::sqrt(Real(0.38));
    a.m_Texcoord = vec2(0.3, 0.5);
    a.m_Material = 7;
    return a;
}

Diagnosis judgeWith(const vec3 &normal, const vec2 &texcoord)
{
    HitAnswer a = rightAnswer();
    a.m_Normal = normal;
    a.m_Texcoord = texcoord;
    return judgeTriangleHit(axisTriangle(), kAtWeights, a);
}

} // namespace

TEST(JudgeTriangleHit, TheInterpolatedRecordIsCorrect)
{
    EXPECT_TRUE(judgeTriangleHit(axisTriangle(), kAtWeights, rightAnswer()).correct());
}

TEST(JudgeTriangleHit, EachKnownMistakeOfTheNormal)
{
    const HitAnswer right = rightAnswer();
    const Diagnosis vertex0 = judgeWith(vec3(1, 0, 0), right.m_Texcoord);
    EXPECT_EQ(vertex0.m_Kind, Kind::TriangleWrongFields);
    ASSERT_EQ(vertex0.m_Parts.size(), 1u);
    EXPECT_EQ(vertex0.m_Parts[0].m_Kind, Kind::NormalShouldBe);
    ASSERT_EQ(vertex0.m_Hints.size(), 1u);
    EXPECT_EQ(vertex0.m_Hints[0].m_Kind, Kind::NormalNotInterpolated);
    EXPECT_EQ(valueOf<int>(vertex0.m_Hints[0], "index"), 0);

    const Diagnosis unnormalised = judgeWith(vec3(0.2, 0.3, 0.5), right.m_Texcoord);
    ASSERT_EQ(unnormalised.m_Hints.size(), 1u);
    EXPECT_EQ(unnormalised.m_Hints[0].m_Kind, Kind::InterpolatedNotNormalised);
    EXPECT_NEAR(valueOf<Real>(unnormalised.m_Hints[0], "length"), std::sqrt(0.38), 1e-12);

    EXPECT_EQ(judgeWith(-right.m_Normal, right.m_Texcoord).m_Hints.at(0).m_Kind, Kind::InterpolatedReversed);

    // alpha and beta swapped: normalize(0.3 n0 + 0.2 n1 + 0.5 n2).
    const Diagnosis swapped = judgeWith(vec3(0.3, 0.2, 0.5) / std::sqrt(Real(0.38)), right.m_Texcoord);
    ASSERT_EQ(swapped.m_Hints.size(), 1u);
    EXPECT_EQ(swapped.m_Hints[0].m_Kind, Kind::NormalWeightsOrder);
    EXPECT_EQ(valueOf<WeightOrder>(swapped.m_Hints[0], "order").m_Perm, (std::array<int, 3>{1, 0, 2}));
}

TEST(JudgeTriangleHit, EachKnownMistakeOfTheTexcoord)
{
    const Diagnosis vertex0 = judgeWith(rightAnswer().m_Normal, vec2(0, 0));
    ASSERT_EQ(vertex0.m_Parts.size(), 1u);
    EXPECT_EQ(vertex0.m_Parts[0].m_Kind, Kind::TexcoordShouldBe);
    EXPECT_EQ(std::get<vec2>(vertex0.m_Parts[0].m_Expected), vec2(0.3, 0.5));
    EXPECT_EQ(vertex0.m_Hints.at(0).m_Kind, Kind::TexcoordNotInterpolated);
    // alpha and gamma swapped: 0.5 (0,0) + 0.3 (1,0) + 0.2 (0,1).
    EXPECT_EQ(judgeWith(rightAnswer().m_Normal, vec2(0.3, 0.2)).m_Hints.at(0).m_Kind, Kind::TexcoordWeightsOrder);
}

TEST(JudgeTriangleHit, TheFrameworksFieldsAndTheHitItself)
{
    HitAnswer a = rightAnswer();
    a.m_ParamT = 2;
    const Diagnosis t = judgeTriangleHit(axisTriangle(), kAtWeights, a);
    ASSERT_EQ(t.m_Parts.size(), 1u);
    EXPECT_EQ(t.m_Parts[0].m_Kind, Kind::TShouldBe);
    EXPECT_EQ(t.m_Hints.at(0).m_Kind, Kind::KeepFrameworkLines);

    const Diagnosis missed = judgeTriangleHit(axisTriangle(), kAtWeights, HitAnswer());
    EXPECT_EQ(missed.m_Kind, Kind::TriangleMissedHit);
    EXPECT_EQ(valueOf<Real>(missed, "t"), 1);
    EXPECT_EQ(english(missed), "Expected a hit at t = 1 (alpha = 0.2, beta = 0.3, gamma = 0.5); got false.");

    const RayQuery outside = query(vec3(2, 2, 1), vec3(0, 0, -1)); // meets the plane at (2, 2, 0), outside
    const Diagnosis extra = judgeTriangleHit(axisTriangle(), outside, rightAnswer());
    EXPECT_EQ(extra.m_Kind, Kind::TriangleUnexpectedHit);
    EXPECT_EQ(std::get<HitAnswer>(extra.m_Got).m_Material, 7);
}
