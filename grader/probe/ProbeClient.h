// The hidden tests' view of a submission: each call starts the submission's probe
// program in its own sandboxed process, sends it the queries, and reads back what the
// submission's code answered. Expected values never leave the grader's process.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/Ray.h"

// One triangle as the probe builds it (a Triangle with these members set).
struct TriangleSpec
{
    vec3 m_Vertices[3]{vec3(0), vec3(0), vec3(0)};
    vec3 m_Normals[3]{vec3(0), vec3(0), vec3(0)};
    vec2 m_Texcoords[3]{vec2(0), vec2(0), vec2(0)};
    int m_Material = 0; // the probe gives each distinct id >= 0 its own Material object;
                        // HitAnswer::kNullMaterial (-1): m_pMaterial = nullptr

    // A flat triangle (face normal at every vertex, texcoords (0,0),(1,0),(0,1)).
    static TriangleSpec flat(const vec3 &v0, const vec3 &v1, const vec3 &v2, int material = 0);
};

struct RayQuery
{
    Ray m_Ray;
    Real m_Tmin = 0;
    Real m_Tmax = 1e30;
};

// What a hit function returned, with the record's material pointer mapped back to
// the id of the TriangleSpec it came from.
struct HitAnswer
{
    static constexpr int kNullMaterial = -1;    // record.m_pMaterial was nullptr
    static constexpr int kForeignMaterial = -2; // a pointer the probe never handed out
    static constexpr int kUnsetMaterial = -3;   // still the probe's placeholder from before the call

    // Before each call the probe fills every field of the HitRecord it passes with this
    // value (and m_pMaterial with a placeholder): a field that still holds it afterwards
    // was not written by the submission.
    static constexpr Real kUnsetValue = -7777.0;

    bool m_Hit = false;
    Real m_ParamT = 0;
    vec3 m_HitPos{0};
    vec3 m_Normal{0};
    vec2 m_Texcoord{0};
    int m_Material = kNullMaterial;
};

// The submission's process did not answer: it crashed, ran out of time or memory,
// printed too much, or sent something that is not an answer.
class ProbeFailure : public std::runtime_error
{
public:
    enum class Kind { NotBuilt, Crashed, TimedOut, MemoryLimit, OutputLimit, BadAnswer };
    ProbeFailure(Kind kind, const std::string &message, std::string outputTail = "")
        : std::runtime_error(message), m_Kind(kind), m_OutputTail(std::move(outputTail)) {}
    Kind kind() const { return m_Kind; }
    // The last lines the submission printed before it failed (also at the end of what()).
    const std::string &outputTail() const { return m_OutputTail; }

private:
    Kind m_Kind;
    std::string m_OutputTail;
};

// The limits each probe run gets.
struct ProbeLimits
{
    double m_CpuSeconds = 10;
    double m_WallSeconds = 20;
    size_t m_MemoryBytes = size_t(1) << 30;
    size_t m_MaxOutputBytes = size_t(64) << 10;
    // No call runs past this point of the monotonic clock (CLOCK_MONOTONIC, seconds); 0: none.
    double m_Deadline = 0;

    // The defaults, with what the grader passes to a hidden test in the environment:
    // RAYLAB_PROBE_CPU_SECONDS, RAYLAB_PROBE_WALL_SECONDS (each call's limits) and
    // RAYLAB_PROBE_DEADLINE (the end of the test's own time).
    static ProbeLimits fromEnvironment();
};

// Seconds on the monotonic clock that RAYLAB_PROBE_DEADLINE counts in.
double monotonicSeconds();

struct ProbeRequest; // ProbeProtocol.h
struct ProbeAnswer;

class ProbeClient
{
public:
    // probePath: the submission's probe executable. Empty: taken from the
    // environment variable RAYLAB_PROBE (how the grader passes it to hidden tests).
    // The limits are ProbeLimits::fromEnvironment(). When RAYLAB_PROBE_LOG names a
    // file, every call appends a line to it: the function, its wall-clock and CPU
    // seconds, and how it ended (the grader reads it to time the reference).
    explicit ProbeClient(std::string probePath = "");

    // TriangleMesh{triangles}.hit(q.m_Ray, q.m_Tmin, q.m_Tmax, record) for each query.
    std::vector<HitAnswer> meshHit(const std::vector<TriangleSpec> &triangles,
                                   const std::vector<RayQuery> &queries) const;

    // TriangleMesh{triangles}.shadowHit(q.m_Ray, q.m_Tmin, q.m_Tmax) for each query.
    std::vector<bool> meshShadowHit(const std::vector<TriangleSpec> &triangles,
                                    const std::vector<RayQuery> &queries) const;

    // Triangle{triangle}.hit(q.m_Ray, q.m_Tmin, q.m_Tmax, record) for each query.
    std::vector<HitAnswer> triangleHit(const TriangleSpec &triangle,
                                       const std::vector<RayQuery> &queries) const;

    // MeshLoader().computeSmoothNormals over these vertices and 0-based triangle
    // indices; normals are zero-filled before the call, as the framework does.
    std::vector<vec3> smoothNormals(const std::vector<vec3> &vertices,
                                    const std::vector<unsigned int> &indices) const;

    // What the submission printed on stdout/stderr during the last call (capped).
    const std::string &lastOutput() const { return m_LastOutput; }
    // The wall-clock and CPU seconds of the last call's process.
    double lastWallSeconds() const { return m_LastWall; }
    double lastCpuSeconds() const { return m_LastCpu; }

    void setLimits(const ProbeLimits &limits) { m_Limits = limits; }
    const ProbeLimits &limits() const { return m_Limits; }
    const std::string &probePath() const { return m_ProbePath; }

    // One line saying how the probe is isolated on this machine (for the report).
    static std::string sandboxDescription();

private:
    // Runs the probe on one request; throws ProbeFailure.
    ProbeAnswer ask(const ProbeRequest &request) const;

    std::string m_ProbePath;
    ProbeLimits m_Limits;
    mutable std::string m_LastOutput;
    mutable double m_LastWall = 0;
    mutable double m_LastCpu = 0;
};
