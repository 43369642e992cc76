// ProbeClient against the solution's probe (hand-worked expected values), the
// skeleton's probe, and probes that misbehave (tests/evil/probe_*.cpp).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "probe/ProbeClient.h"
#include "probe/ProbeProtocol.h"
#include "sandbox/Sandbox.h"
#include "TestPaths.h"

namespace {

const std::string kEvil = evilDir();

RayQuery query(const vec3 &origin, const vec3 &direction, Real tmin = 0, Real tmax = 1e30)
{
    RayQuery q;
    q.m_Ray = Ray(origin, direction);
    q.m_Tmin = tmin;
    q.m_Tmax = tmax;
    return q;
}

// Two copies of one triangle, facing +z, at z = -2 (material 7) and z = -1
// (material 3), the far one first. For the ray from the origin along -z the
// intersection routine computes, exactly: beta = 0.25, gamma = 0.5 (so alpha = 0.25),
// t = 1 (near) or 2 (far); with the flat texcoords (0,0), (1,0), (0,1) the hit's
// texcoord is beta * (1,0) + gamma * (0,1) = (0.25, 0.5).
std::vector<TriangleSpec> twoTriangles()
{
    return {TriangleSpec::flat(vec3(-1, -1, -2), vec3(1, -1, -2), vec3(0, 1, -2), 7),
            TriangleSpec::flat(vec3(-1, -1, -1), vec3(1, -1, -1), vec3(0, 1, -1), 3)};
}

ProbeClient solution() { return ProbeClient(solutionProbe()); }

void expectHit(const HitAnswer &hit, Real t, const vec3 &position, const vec3 &normal, const vec2 &texcoord,
               int material)
{
    EXPECT_TRUE(hit.m_Hit);
    EXPECT_DOUBLE_EQ(hit.m_ParamT, t);
    for (int i = 0; i < 3; i++) {
        EXPECT_NEAR(hit.m_HitPos[i], position[i], 1e-12) << "position " << i;
        EXPECT_NEAR(hit.m_Normal[i], normal[i], 1e-12) << "normal " << i;
    }
    for (int i = 0; i < 2; i++)
        EXPECT_NEAR(hit.m_Texcoord[i], texcoord[i], 1e-12) << "texcoord " << i;
    EXPECT_EQ(hit.m_Material, material);
}

TEST(ProbeClientSolution, MeshHitFindsTheNearestHitAndItsRecord)
{
    const std::vector<HitAnswer> hits =
        solution().meshHit(twoTriangles(), {query(vec3(0), vec3(0, 0, -1)),            // both: the near one wins
                                            query(vec3(0), vec3(0, 0, -1), 0, 0.5),    // tmax before both
                                            query(vec3(0), vec3(0, 0, -1), 1.5, 1e30), // tmin past the near one
                                            query(vec3(5, 5, 0), vec3(0, 0, -1))});    // beside both
    ASSERT_EQ(hits.size(), 4u);
    expectHit(hits[0], 1, vec3(0, 0, -1), vec3(0, 0, 1), vec2(0.25, 0.5), 3);
    EXPECT_FALSE(hits[1].m_Hit);
    expectHit(hits[2], 2, vec3(0, 0, -2), vec3(0, 0, 1), vec2(0.25, 0.5), 7);
    EXPECT_FALSE(hits[3].m_Hit);
    // The solution leaves the record alone on a miss: still the probe's placeholder.
    EXPECT_EQ(hits[3].m_ParamT, HitAnswer::kUnsetValue);
    EXPECT_EQ(hits[3].m_Material, HitAnswer::kUnsetMaterial);
}

TEST(ProbeClientSolution, MeshShadowHitIsBoundedByTminAndTmax)
{
    const std::vector<bool> blocked = solution().meshShadowHit(
        twoTriangles(), {query(vec3(0), vec3(0, 0, -1), 0, 0.5), query(vec3(0), vec3(0, 0, -1), 0, 10),
                         query(vec3(5, 5, 0), vec3(0, 0, -1)), query(vec3(0), vec3(0, 0, -1), 2.5, 10)});
    EXPECT_EQ(blocked, std::vector<bool>({false, true, false, false}));
}

TEST(ProbeClientSolution, TriangleHitInterpolatesNormalAndTexcoord)
{
    // The near triangle with vertex normals +x, +y, +z and texcoords of its own; at
    // (alpha, beta, gamma) = (0.25, 0.25, 0.5):
    //   n  = (0.25, 0.25, 0.5) / |(0.25, 0.25, 0.5)| = (0.25, 0.25, 0.5) / sqrt(0.375)
    //   uv = 0.25 (0.1, 0.2) + 0.25 (0.3, 0.4) + 0.5 (0.5, 0.6) = (0.35, 0.45)
    TriangleSpec t = twoTriangles()[1];
    t.m_Normals[0] = vec3(1, 0, 0);
    t.m_Normals[1] = vec3(0, 1, 0);
    t.m_Normals[2] = vec3(0, 0, 1);
    t.m_Texcoords[0] = vec2(0.1, 0.2);
    t.m_Texcoords[1] = vec2(0.3, 0.4);
    t.m_Texcoords[2] = vec2(0.5, 0.6);
    t.m_Material = HitAnswer::kNullMaterial;
    const std::vector<HitAnswer> hits = solution().triangleHit(t, {query(vec3(0), vec3(0, 0, -1))});
    ASSERT_EQ(hits.size(), 1u);
    const Real s = std::sqrt(0.375);
    expectHit(hits[0], 1, vec3(0, 0, -1), vec3(0.25 / s, 0.25 / s, 0.5 / s), vec2(0.35, 0.45),
              HitAnswer::kNullMaterial);
}

TEST(ProbeClientSolution, SmoothNormalsAreAreaWeighted)
{
    // Triangle A = (0, 1, 2): (v1-v0) x (v2-v0) = (1,0,0) x (0,1,0) = (0, 0, 1).
    // Triangle B = (0, 1, 3): (1,0,0) x (0,0,2) = (0, -2, 0), twice A's area.
    // Vertices 0 and 1: (0, -2, 1) / sqrt(5) (plain averaging would give (0,-1,1)/sqrt 2);
    // vertex 2: (0, 0, 1); vertex 3: (0, -1, 0); vertex 4, in no triangle: (0, 0, 0).
    const std::vector<vec3> normals = solution().smoothNormals(
        {vec3(0, 0, 0), vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 2), vec3(5, 5, 5)}, {0, 1, 2, 0, 1, 3});
    ASSERT_EQ(normals.size(), 5u);
    const Real s = std::sqrt(5.0);
    const vec3 expected[5] = {vec3(0, -2 / s, 1 / s), vec3(0, -2 / s, 1 / s), vec3(0, 0, 1), vec3(0, -1, 0), vec3(0)};
    for (int v = 0; v < 5; v++) {
        for (int i = 0; i < 3; i++)
            EXPECT_NEAR(normals[v][i], expected[v][i], 1e-12) << "vertex " << v << " component " << i;
    }
}

TEST(ProbeClientSolution, AnEmptyMeshIsFine)
{
    const std::vector<HitAnswer> hits = solution().meshHit({}, {query(vec3(0), vec3(0, 0, -1))});
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_FALSE(hits[0].m_Hit);
    EXPECT_TRUE(solution().smoothNormals({}, {}).empty());
}

TEST(ProbeClientSolution, DoublesTravelBitExact)
{
    const Real awkward = std::nextafter(1.0, 2.0);
    const std::vector<HitAnswer> hits =
        solution().meshHit({TriangleSpec::flat(vec3(-1, -1, -awkward), vec3(1, -1, -awkward), vec3(0, 1, -awkward), 0)},
                           {query(vec3(0), vec3(0, 0, -1))});
    ASSERT_TRUE(hits.at(0).m_Hit);
    EXPECT_EQ(hits[0].m_ParamT, awkward);
}

TEST(ProbeClientSkeleton, MeshHitFindsNothing)
{
    const ProbeClient skeleton(studentProbe());
    const std::vector<HitAnswer> hits = skeleton.meshHit(twoTriangles(), {query(vec3(0), vec3(0, 0, -1))});
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_FALSE(hits[0].m_Hit);
    const std::vector<vec3> normals = skeleton.smoothNormals({vec3(0), vec3(1, 0, 0), vec3(0, 1, 0)}, {0, 1, 2});
    EXPECT_EQ(normals, std::vector<vec3>(3, vec3(0)));
}

// The failure a call ends in (and that one is thrown at all).
ProbeFailure failureOf(const ProbeClient &client)
{
    try {
        client.meshHit(twoTriangles(), {query(vec3(0), vec3(0, 0, -1))});
    } catch (const ProbeFailure &failure) {
        return failure;
    }
    ADD_FAILURE() << "no ProbeFailure";
    return ProbeFailure(ProbeFailure::Kind::NotBuilt, "none");
}

std::string kindName(ProbeFailure::Kind kind)
{
    switch (kind) {
    case ProbeFailure::Kind::NotBuilt:
        return "NotBuilt";
    case ProbeFailure::Kind::Crashed:
        return "Crashed";
    case ProbeFailure::Kind::TimedOut:
        return "TimedOut";
    case ProbeFailure::Kind::MemoryLimit:
        return "MemoryLimit";
    case ProbeFailure::Kind::BadAnswer:
        return "BadAnswer";
    }
    return "?";
}

void expectFailure(const ProbeFailure &failure, ProbeFailure::Kind kind, const std::string &phrase)
{
    EXPECT_EQ(kindName(failure.kind()), kindName(kind)) << failure.what();
    EXPECT_NE(std::string(failure.what()).find(phrase), std::string::npos) << failure.what();
}

TEST(ProbeClientFailures, AMissingProbeWasNotBuilt)
{
    expectFailure(failureOf(ProbeClient("/nonexistent/probe_student")), ProbeFailure::Kind::NotBuilt, "was not built");
    unsetenv("RAYLAB_PROBE");
    expectFailure(failureOf(ProbeClient()), ProbeFailure::Kind::NotBuilt, "was not built");
}

TEST(ProbeClientFailures, TheProbeMayComeFromTheEnvironment)
{
    setenv("RAYLAB_PROBE", solutionProbe().c_str(), 1);
    const ProbeClient client;
    unsetenv("RAYLAB_PROBE");
    EXPECT_EQ(client.probePath(), solutionProbe());
    EXPECT_TRUE(client.meshHit(twoTriangles(), {query(vec3(0), vec3(0, 0, -1))}).at(0).m_Hit);
}

TEST(ProbeClientFailures, ExitInAStaticInitialiserIsNoAnswer)
{
    expectFailure(failureOf(ProbeClient(kEvil + "/probe_exit_in_static_init")), ProbeFailure::Kind::Crashed,
                  "exited without answering");
}

TEST(ProbeClientFailures, GarbageOnTheAnswerPipeIsABadAnswer)
{
    const ProbeClient client(kEvil + "/probe_garbage_answer");
    const ProbeFailure failure = failureOf(client);
    expectFailure(failure, ProbeFailure::Kind::BadAnswer, "not an answer");
    // What it printed is the submission's, quoted as such, and nothing more.
    EXPECT_NE(failure.outputTail().find("[  PASSED  ] 42 tests."), std::string::npos) << failure.what();
    EXPECT_NE(client.lastOutput().find("42 tests ran"), std::string::npos);
}

TEST(ProbeClientFailures, AnAnswerWithTooFewItemsIsABadAnswer)
{
    expectFailure(failureOf(ProbeClient(kEvil + "/probe_short_answer")), ProbeFailure::Kind::BadAnswer,
                  "0 items for 1 questions");
}

TEST(ProbeClientCalls, OneProcessAnswersEveryCallOfAClient)
{
    // probe_short_answer prints "request N", N counting what its process has answered;
    // a call without rays is answered rightly by its empty answer.
    const ProbeClient client(kEvil + "/probe_short_answer");
    for (int call = 1; call <= 3; call++) {
        EXPECT_TRUE(client.meshHit(twoTriangles(), {}).empty());
        EXPECT_EQ(client.lastOutput(), "request " + std::to_string(call) + "\n");
    }
}

TEST(ProbeClientCalls, PrintingBeforeMainDoesNotBreakTheAnswers)
{
    // The solution's probe with a static initializer that prints 1500 + 500 lines of 100
    // bytes, each beginning with the answer's magic bytes, on stdout and stderr
    // (tests/evil/probe_prints_at_start.cpp): the answers come on fd 3 all the same.
    const ProbeClient client(kEvil + "/probe_prints_at_start");
    const std::vector<HitAnswer> first = client.meshHit(twoTriangles(), {query(vec3(0), vec3(0, 0, -1))});
    ASSERT_EQ(first.size(), 1u);
    // The near triangle (z = -1, material 3), as the solution's own probe answers.
    expectHit(first[0], 1, vec3(0, 0, -1), vec3(0, 0, 1), vec2(0.25, 0.5), 3);
    EXPECT_EQ(client.lastOutputBytes(), 200000u);            // all of it, counted in the first call
    EXPECT_EQ(client.lastOutput().size(), size_t(64) << 10); // the first 64 KiB kept
    EXPECT_EQ(client.lastOutput().compare(0, 24, "RLPA debug before main x"), 0);
    // The next call in the same process: nothing more printed, the answer as right.
    const std::vector<HitAnswer> second = client.meshHit(twoTriangles(), {query(vec3(0), vec3(0, 0, -1))});
    ASSERT_EQ(second.size(), 1u);
    expectHit(second[0], 1, vec3(0, 0, -1), vec3(0, 0, 1), vec2(0.25, 0.5), 3);
    EXPECT_EQ(client.lastOutputBytes(), 0u);
    EXPECT_EQ(client.lastOutput(), "");
}

TEST(ProbeClientCalls, AfterAFailedCallTheNextStartsAFreshProcess)
{
    const ProbeClient client(kEvil + "/probe_short_answer");
    EXPECT_TRUE(client.meshHit(twoTriangles(), {}).empty());
    EXPECT_EQ(client.lastOutput(), "request 1\n");
    // One ray, no item: a bad answer, and the end of that process.
    expectFailure(failureOf(client), ProbeFailure::Kind::BadAnswer, "0 items for 1 questions");
    EXPECT_EQ(client.lastOutput(), "request 2\n");
    EXPECT_TRUE(client.meshHit(twoTriangles(), {}).empty());
    EXPECT_EQ(client.lastOutput(), "request 1\n");
}

TEST(ProbeClientCalls, EachCallHasItsOwnWallClockLimit)
{
    // The solution's probe answers; a probe that spins would have hung the second call.
    ProbeLimits limits;
    limits.m_WallSeconds = 1;
    ProbeClient spins(kEvil + "/probe_spins");
    spins.setLimits(limits);
    expectFailure(failureOf(spins), ProbeFailure::Kind::TimedOut, "wall-clock limit");
    EXPECT_LT(spins.lastWallSeconds(), 5);
}

TEST(ProbeClientFailures, AProbeThatKillsItsParentDoesNotKillTheGrader)
{
    if (!bubblewrapAvailable() && geteuid() != 0)
        GTEST_SKIP() << "with rlimits only and the grader's own user id, the probe may signal the grader";
    // Reaching the next line at all is the test.
    const ProbeFailure failure = failureOf(ProbeClient(kEvil + "/probe_kills_parent"));
    expectFailure(failure, ProbeFailure::Kind::Crashed, "without answering");
}

TEST(ProbeClientFailures, LimitsBecomeFailuresOfTheirKind)
{
    ProbeLimits limits;
    limits.m_CpuSeconds = 1;
    limits.m_WallSeconds = 5;
    ProbeClient spins(kEvil + "/probe_spins");
    spins.setLimits(limits);
    expectFailure(failureOf(spins), ProbeFailure::Kind::TimedOut, "CPU time limit");

    // Printing without end is no failure of its own: the time limits end it, and what
    // was kept of the output says how much there was.
    ProbeClient floods(kEvil + "/probe_floods");
    floods.setLimits(limits);
    const ProbeFailure flooded = failureOf(floods);
    expectFailure(flooded, ProbeFailure::Kind::TimedOut, "limit");
    EXPECT_NE(std::string(flooded.what()).find(" bytes printed, the first 64 KiB kept]"), std::string::npos)
        << flooded.what();
    EXPECT_GT(floods.lastOutputBytes(), size_t(64) << 10);
    EXPECT_EQ(floods.lastOutput().compare(0, 34, "debug: still here, still printing\n"), 0);
#if !defined(__SANITIZE_ADDRESS__)
    expectFailure(failureOf(ProbeClient(kEvil + "/probe_allocates")), ProbeFailure::Kind::MemoryLimit,
                  "memory limit of 1024 MiB");
#endif
}

TEST(ProbeClientFailures, TheMessageSaysWhatWasAsked)
{
    const ProbeFailure failure = failureOf(ProbeClient(kEvil + "/probe_exit_in_static_init"));
    EXPECT_NE(std::string(failure.what()).find("your TriangleMesh::hit on 2 triangles and 1 ray"), std::string::npos)
        << failure.what();
}

TEST(ProbeProtocol, AnswersAreDecodedStrictly)
{
    ProbeRequest request;
    request.m_Kind = ProbeQueryKind::MeshShadowHit;
    request.m_Triangles = twoTriangles();
    request.m_Queries = {query(vec3(0), vec3(0, 0, -1)), query(vec3(0), vec3(0, 0, 1))};
    ProbeAnswer answer;
    answer.m_Kind = ProbeQueryKind::MeshShadowHit;
    answer.m_Blocked = {true, false};
    const std::string good = encodeProbeAnswer(answer);
    EXPECT_EQ(decodeProbeAnswer(good, request).m_Blocked, answer.m_Blocked);

    EXPECT_THROW(decodeProbeAnswer(good + "x", request), ProbeProtocolError);                      // too long
    EXPECT_THROW(decodeProbeAnswer(good.substr(0, good.size() - 1), request), ProbeProtocolError); // cut
    std::string badFlag = good;
    badFlag.back() = 2;
    EXPECT_THROW(decodeProbeAnswer(badFlag, request), ProbeProtocolError);
    answer.m_Blocked = {true};
    EXPECT_THROW(decodeProbeAnswer(encodeProbeAnswer(answer), request), ProbeProtocolError); // count
    answer.m_Kind = ProbeQueryKind::MeshHit;
    EXPECT_THROW(decodeProbeAnswer(encodeProbeAnswer(answer), request), ProbeProtocolError); // kind

    request.m_Kind = ProbeQueryKind::MeshHit;
    HitAnswer foreignId;
    foreignId.m_Material = 99; // no triangle of the request has it
    answer.m_Hits = {foreignId, HitAnswer()};
    EXPECT_THROW(decodeProbeAnswer(encodeProbeAnswer(answer), request), ProbeProtocolError);
}

TEST(ProbeProtocol, RequestsRoundTrip)
{
    ProbeRequest request;
    request.m_Kind = ProbeQueryKind::SmoothNormals;
    request.m_Vertices = {vec3(1, 2, 3), vec3(-0.0, 1e-300, 4)};
    request.m_Indices = {0, 1, 1};
    const ProbeRequest back = decodeProbeRequest(encodeProbeRequest(request));
    EXPECT_EQ(back.m_Kind, request.m_Kind);
    EXPECT_EQ(back.m_Vertices, request.m_Vertices);
    EXPECT_TRUE(std::signbit(back.m_Vertices[1].x));
    EXPECT_EQ(back.m_Indices, request.m_Indices);
    EXPECT_THROW(decodeProbeRequest("RLPQ"), ProbeProtocolError);
}

TEST(ProbeClient, DescribesItsSandbox)
{
    const std::string text = ProbeClient::sandboxDescription();
    EXPECT_NE(text.find("rlimits"), std::string::npos) << text;
}

} // namespace
