// The hidden tests' view of a submission: the submission's probe program runs in a
// sandboxed process, started at the first call and kept for the calls after it; each
// call sends it the queries and reads back what the submission's code answered. A call
// that is not answered (a crash, a hang, garbage) ends that process and fails alone:
// the next call starts a fresh one. Expected values never leave the grader's process.
#pragma once

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "probe/ProbeTypes.h"

// The submission's process did not answer: it crashed, ran out of time or memory, or
// sent something that is not an answer (printing, however much, is not a failure: the
// first m_MaxOutputBytes are kept, the rest dropped).
class ProbeFailure : public std::runtime_error
{
public:
    enum class Kind { NotBuilt, Crashed, TimedOut, MemoryLimit, BadAnswer };
    ProbeFailure(Kind kind, const std::string &message, std::string outputTail = "")
        : std::runtime_error(message), m_Kind(kind), m_OutputTail(std::move(outputTail))
    {}
    Kind kind() const { return m_Kind; }
    // The last lines the submission printed before it failed (also at the end of what()).
    const std::string &outputTail() const { return m_OutputTail; }

private:
    Kind m_Kind;
    std::string m_OutputTail;
};

// The limits of the probe's process.
struct ProbeLimits
{
    double m_CpuSeconds = 10;  // CPU time of one process, over all the calls it answers
    double m_WallSeconds = 20; // wall-clock time of each call
    size_t m_MemoryBytes = size_t(1) << 30;
    size_t m_MaxOutputBytes = size_t(64) << 10;
    // No call runs past this point of the monotonic clock (CLOCK_MONOTONIC, seconds); 0: none.
    double m_Deadline = 0;

    // The defaults, with what the grader passes to a hidden test in the environment:
    // RAYLAB_PROBE_CPU_SECONDS, RAYLAB_PROBE_WALL_SECONDS (the limits above) and
    // RAYLAB_PROBE_DEADLINE (the end of the test's own time).
    static ProbeLimits fromEnvironment();
};

// Seconds on the monotonic clock that RAYLAB_PROBE_DEADLINE counts in.
double monotonicSeconds();

struct ProbeRequest; // the encoding of a call, ProbeProtocol.h (used only inside ProbeClient.cpp)
struct ProbeAnswer;
class SandboxSession;

class ProbeClient
{
public:
    // probePath: the submission's probe executable. Empty: taken from the
    // environment variable RAYLAB_PROBE (how the grader passes it to hidden tests).
    // The limits are ProbeLimits::fromEnvironment(). When RAYLAB_PROBE_LOG names a
    // file, every call appends a line to it: the function, its wall-clock and CPU
    // seconds, and how it ended (the grader reads it to time the reference).
    explicit ProbeClient(std::string probePath = "");
    ~ProbeClient(); // ends the probe's process

    // TriangleMesh{triangles}.hit(q.m_Ray, q.m_Tmin, q.m_Tmax, record) for each query.
    std::vector<HitAnswer> meshHit(const std::vector<TriangleSpec> &triangles,
                                   const std::vector<RayQuery> &queries) const;

    // TriangleMesh{triangles}.shadowHit(q.m_Ray, q.m_Tmin, q.m_Tmax) for each query.
    std::vector<bool> meshShadowHit(const std::vector<TriangleSpec> &triangles,
                                    const std::vector<RayQuery> &queries) const;

    // Triangle{triangle}.hit(q.m_Ray, q.m_Tmin, q.m_Tmax, record) for each query.
    std::vector<HitAnswer> triangleHit(const TriangleSpec &triangle, const std::vector<RayQuery> &queries) const;

    // MeshLoader().computeSmoothNormals over these vertices and 0-based triangle
    // indices; normals are zero-filled before the call, as the framework does.
    std::vector<vec3> smoothNormals(const std::vector<vec3> &vertices, const std::vector<unsigned int> &indices) const;

    // What the submission printed on stdout/stderr during the last call (what was kept
    // of it: the process keeps its first m_MaxOutputBytes), and how many bytes in all.
    const std::string &lastOutput() const { return m_LastOutput; }
    size_t lastOutputBytes() const { return m_LastOutputBytes; }
    // The wall-clock seconds of the last call.
    double lastWallSeconds() const { return m_LastWall; }

    void setLimits(const ProbeLimits &limits) { m_Limits = limits; }
    const ProbeLimits &limits() const { return m_Limits; }
    const std::string &probePath() const { return m_ProbePath; }

    // One line saying how the probe is isolated on this machine (for the report).
    static std::string sandboxDescription();

private:
    // Asks the probe one request; throws ProbeFailure.
    ProbeAnswer ask(const ProbeRequest &request) const;
    // The probe's process: the one that answered the last call, else a new one.
    SandboxSession &session() const;

    std::string m_ProbePath;
    ProbeLimits m_Limits;
    mutable std::unique_ptr<SandboxSession> m_Session; // the probe's process, while it answers
    mutable std::string m_LastOutput;
    mutable size_t m_LastOutputBytes = 0;
    mutable double m_LastWall = 0;
};
