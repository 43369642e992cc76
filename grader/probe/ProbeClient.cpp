#include "probe/ProbeClient.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "probe/ProbeProtocol.h"
#include "sandbox/Sandbox.h"

namespace {

// At most this much of the submission's output goes into a failure message.
constexpr size_t kTailLines = 15;
constexpr size_t kTailBytes = 2000;

std::string lastLines(const std::string &output)
{
    size_t start = output.size() > kTailBytes ? output.size() - kTailBytes : 0;
    size_t end = output.size();
    while (end > start && output[end - 1] == '\n')
        end--;
    size_t lines = 0;
    for (size_t i = end; i > start; i--) {
        if (output[i - 1] == '\n' && ++lines == kTailLines) {
            start = i;
            break;
        }
    }
    return output.substr(start, end - start);
}

// "TriangleMesh::hit on 12 triangles and 5 rays"
std::string whatWasAsked(const ProbeRequest &request)
{
    const auto plural = [](size_t n, const char *word) { return std::to_string(n) + " " + word + (n == 1 ? "" : "s"); };
    std::string text = std::string("your ") + probeFunctionName(request.m_Kind) + " on ";
    if (request.m_Kind == ProbeQueryKind::SmoothNormals)
        return text + plural(request.m_Vertices.size(), "vertex") + " and " +
               plural(request.m_Indices.size() / 3, "triangle");
    return text + plural(request.m_Triangles.size(), "triangle") + " and " + plural(request.m_Queries.size(), "ray");
}

SandboxLimits sandboxLimits(const ProbeLimits &limits)
{
    SandboxLimits sandbox;
    sandbox.m_CpuSeconds = limits.m_CpuSeconds;
    sandbox.m_WallSeconds = limits.m_WallSeconds;
    sandbox.m_MemoryBytes = limits.m_MemoryBytes;
    sandbox.m_MaxOutputBytes = limits.m_MaxOutputBytes;
    sandbox.m_MaxProcesses = processLimitFor(sandbox.m_MaxProcesses);
#if defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer reserves terabytes of address space at start-up, which
    // RLIMIT_AS refuses; the probes of a sanitizer build run without a memory limit.
    sandbox.m_MemoryBytes = 0;
#endif
    return sandbox;
}

ProbeFailure::Kind failureKind(SandboxResult::Status status)
{
    using Status = SandboxResult::Status;
    switch (status) {
    case Status::TimedOut:
    case Status::CpuLimit:
        return ProbeFailure::Kind::TimedOut;
    case Status::MemoryLimit:
        return ProbeFailure::Kind::MemoryLimit;
    case Status::AnswerLimit:
        return ProbeFailure::Kind::BadAnswer;
    default:
        return ProbeFailure::Kind::Crashed;
    }
}

[[noreturn]] void fail(ProbeFailure::Kind kind, const std::string &what, const std::string &output)
{
    std::string message = what;
    const std::string tail = lastLines(output);
    if (!tail.empty())
        message += "\nThe last lines it printed:\n" + tail;
    throw ProbeFailure(kind, message, tail);
}

// The probe did not end with an answer: say how it ended.
[[noreturn]] void failRun(const SandboxResult &result, const std::string &asked)
{
    if (result.m_Status == SandboxResult::Status::Exited)
        fail(ProbeFailure::Kind::Crashed,
             "While running " + asked + ", the program exited without answering (exit status " +
                 std::to_string(result.m_ExitCode) + "). Does the code call exit()?",
             result.m_Output);
    const std::string how = result.describe();
    fail(failureKind(result.m_Status),
         "While running " + asked + ", the program " + (how.rfind("killed after", 0) == 0 ? "was " : "") + how + ".",
         result.m_Output);
}

[[noreturn]] void failNotBuilt(const ProbeRequest &request, const std::string &probePath)
{
    std::string message = "The submission's code was not built, so " + std::string(probeFunctionName(request.m_Kind)) +
                          " could not be tested.";
    if (!probePath.empty())
        message += " (no program " + probePath + ")";
    throw ProbeFailure(ProbeFailure::Kind::NotBuilt, message);
}

double environmentNumber(const char *name, double fallback)
{
    const char *text = std::getenv(name);
    if (!text || !*text)
        return fallback;
    char *end = nullptr;
    const double value = std::strtod(text, &end);
    return end && *end == '\0' && value >= 0 ? value : fallback;
}

const char *statusWord(SandboxResult::Status status)
{
    using Status = SandboxResult::Status;
    switch (status) {
    case Status::Exited:
        return "exited";
    case Status::Signaled:
        return "crashed";
    case Status::TimedOut:
        return "wall-limit";
    case Status::CpuLimit:
        return "cpu-limit";
    case Status::MemoryLimit:
        return "memory-limit";
    case Status::AnswerLimit:
        return "answer-limit";
    case Status::FileLimit:
        return "file-limit";
    case Status::StartFailed:
        return "not-started";
    }
    return "?";
}

// One line per call to RAYLAB_PROBE_LOG, when it is set: "<function> <wall> <how it
// ended> <bytes printed>", where it ended "answered" or as the process did
// (statusWord), and the bytes are what the call printed on stdout and stderr.
void logCall(const ProbeRequest &request, double wall, const char *ended, size_t printed)
{
    const char *path = std::getenv("RAYLAB_PROBE_LOG");
    if (!path || !*path)
        return;
    char line[256];
    const int n =
        std::snprintf(line, sizeof line, "%s %.6f %s %zu\n", probeFunctionName(request.m_Kind), wall, ended, printed);
    const int fd = open(path, O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0600);
    if (fd < 0)
        return;
    if (n > 0 && write(fd, line, size_t(std::min(n, int(sizeof line) - 1))) < 0) {
        // The log is only for timing; nothing to do.
    }
    close(fd);
}

void validate(const ProbeRequest &request)
{
    for (const TriangleSpec &t : request.m_Triangles) {
        if (t.m_Material < HitAnswer::kNullMaterial)
            throw std::invalid_argument("ProbeClient: material ids are >= 0, or -1 for none");
    }
    if (request.m_Indices.size() % 3 != 0)
        throw std::invalid_argument("ProbeClient: smoothNormals needs 3 indices per triangle");
    for (unsigned int index : request.m_Indices) {
        if (index >= request.m_Vertices.size())
            throw std::invalid_argument("ProbeClient: vertex index " + std::to_string(index) + " out of range");
    }
}

} // namespace

double monotonicSeconds()
{
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    return double(now.tv_sec) + double(now.tv_nsec) * 1e-9;
}

ProbeLimits ProbeLimits::fromEnvironment()
{
    ProbeLimits limits;
    limits.m_CpuSeconds = environmentNumber("RAYLAB_PROBE_CPU_SECONDS", limits.m_CpuSeconds);
    limits.m_WallSeconds = environmentNumber("RAYLAB_PROBE_WALL_SECONDS", limits.m_WallSeconds);
    limits.m_Deadline = environmentNumber("RAYLAB_PROBE_DEADLINE", 0);
    return limits;
}

ProbeClient::ProbeClient(std::string probePath)
    : m_ProbePath(std::move(probePath)), m_Limits(ProbeLimits::fromEnvironment())
{
    if (m_ProbePath.empty()) {
        const char *fromEnvironment = std::getenv("RAYLAB_PROBE");
        m_ProbePath = fromEnvironment ? fromEnvironment : "";
    }
}

std::string ProbeClient::sandboxDescription()
{
    const ProbeLimits defaults;
    return ::sandboxDescription(sandboxLimits(defaults));
}

ProbeClient::~ProbeClient() = default;

SandboxSession &ProbeClient::session() const
{
    if (!m_Session || m_Session->ended()) {
        SandboxSpec spec;
        spec.m_Argv = {m_ProbePath};
        spec.m_Limits = sandboxLimits(m_Limits);
        // The process lives as long as its calls: each call has its wall-clock limit, and
        // the whole ends with the test's time.
        spec.m_Limits.m_WallSeconds =
            m_Limits.m_Deadline > 0 ? std::max(0.05, m_Limits.m_Deadline - monotonicSeconds()) : 0;
        m_Session = std::make_unique<SandboxSession>(spec);
    }
    return *m_Session;
}

ProbeAnswer ProbeClient::ask(const ProbeRequest &request) const
{
    validate(request);
    m_LastOutput.clear();
    m_LastOutputBytes = 0;
    m_LastWall = 0;
    struct stat st
    {};
    if (m_ProbePath.empty() || stat(m_ProbePath.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
        failNotBuilt(request, m_ProbePath);

    const std::string asked = whatWasAsked(request);
    double wall = m_Limits.m_WallSeconds;
    if (m_Limits.m_Deadline > 0) {
        const double left = m_Limits.m_Deadline - monotonicSeconds();
        if (left < 0.05)
            throw ProbeFailure(ProbeFailure::Kind::TimedOut,
                               "Not run: " + asked + " (the test's time was used up by the calls before it).");
        wall = std::min(wall, left);
    }
    SandboxSession &probe = session();
    // What the program printed during this call: its output from here on.
    const size_t printedBefore = probe.output().size();
    const size_t bytesBefore = probe.outputBytes();
    const auto printedSince = [&](const std::string &output) {
        return output.substr(std::min(printedBefore, output.size()));
    };
    const double started = monotonicSeconds();
    std::string bytes;
    const SandboxSession::Exchange how = probe.exchange(
        frameProbeRequest(request), [&](const std::string &begin) { return request.answerLength(begin); }, wall, bytes);
    m_LastWall = monotonicSeconds() - started;
    if (how == SandboxSession::Exchange::Answered) {
        m_LastOutput = printedSince(probe.output());
        m_LastOutputBytes = probe.outputBytes() - bytesBefore;
        logCall(request, m_LastWall, "answered", m_LastOutputBytes);
    } else {
        // The process is over: its result says how, and the next call starts another.
        SandboxResult result = probe.result();
        m_Session.reset();
        result.m_Output = printedSince(result.m_Output);
        m_LastOutput = result.m_Output;
        m_LastOutputBytes = result.m_OutputBytes - bytesBefore;
        if (how == SandboxSession::Exchange::TimedOut || result.m_Status == SandboxResult::Status::TimedOut) {
            // This call's limit (or the test's time, whichever came first).
            result.m_Status = SandboxResult::Status::TimedOut;
            result.m_Limits.m_WallSeconds = wall;
        }
        logCall(request, m_LastWall, statusWord(result.m_Status), m_LastOutputBytes);
        if (!result.exitedCleanly() || bytes.empty())
            failRun(result, asked);
    }
    try {
        return decodeProbeAnswer(bytes, request);
    } catch (const ProbeProtocolError &error) {
        m_Session.reset(); // what else it sends cannot be trusted either
        fail(ProbeFailure::Kind::BadAnswer,
             "While running " + asked + ", the program sent back something that is not an answer (" + error.what() +
                 "). Does the code write to file descriptor 3, or overwrite memory it does not own?",
             m_LastOutput);
    }
}

std::vector<HitAnswer> ProbeClient::meshHit(const std::vector<TriangleSpec> &triangles,
                                            const std::vector<RayQuery> &queries) const
{
    ProbeRequest request;
    request.m_Kind = ProbeQueryKind::MeshHit;
    request.m_Triangles = triangles;
    request.m_Queries = queries;
    return ask(request).m_Hits;
}

std::vector<bool> ProbeClient::meshShadowHit(const std::vector<TriangleSpec> &triangles,
                                             const std::vector<RayQuery> &queries) const
{
    ProbeRequest request;
    request.m_Kind = ProbeQueryKind::MeshShadowHit;
    request.m_Triangles = triangles;
    request.m_Queries = queries;
    return ask(request).m_Blocked;
}

std::vector<HitAnswer> ProbeClient::triangleHit(const TriangleSpec &triangle,
                                                const std::vector<RayQuery> &queries) const
{
    ProbeRequest request;
    request.m_Kind = ProbeQueryKind::TriangleHit;
    request.m_Triangles = {triangle};
    request.m_Queries = queries;
    return ask(request).m_Hits;
}

std::vector<vec3> ProbeClient::smoothNormals(const std::vector<vec3> &vertices,
                                             const std::vector<unsigned int> &indices) const
{
    ProbeRequest request;
    request.m_Kind = ProbeQueryKind::SmoothNormals;
    request.m_Vertices = vertices;
    request.m_Indices = indices;
    return ask(request).m_Normals;
}
