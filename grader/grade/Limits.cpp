#include "Limits.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace {

constexpr size_t kGiB = size_t(1) << 30;

// The table. Typical times: the reference solution on the lab's machine (2 cores, an
// ordinary load), rounded up; they are used only where nothing was measured.
const std::vector<LimitProfile> kProfiles = {
    // name             job                                                          factor wall cpu  typical wall, cpu  memory
    {"build.compile", "compiling one of the three files", 20, 20, 20, 3.0, 3.0, 3 * kGiB},
    {"build.link", "linking the probe or the raytracer", 20, 10, 10, 1.0, 1.0, 3 * kGiB},
    {"probe.start", "the probe answering an empty question (start-up, static initialisers)", 20, 2, 1, 0.05, 0.02,
     1 * kGiB},
    // A call has a wall-clock limit only: the probe's process answers all the calls of a
    // test, and its CPU time is bounded by the test's limit. A call is no process start,
    // only the submission's work: its floor is lower.
    {"probe.query", "one call of the probe from a hidden test (the reference's longest)", 20, 1, 0, 0.1, 0, 1 * kGiB},
    {"test", "one hidden test with all its calls of the probe", 20, 3, 0, 0.6, 0.3, 0},
    {"render.preview", "a scene rendered at 1/16 of its width and height", 20, 2, 1, 0.1, 0.1, 2 * kGiB},
    {"render", "a scene rendered at its grading size (rubric.json)", 20, 2, 1, 1.0, 0.5, 2 * kGiB},
};

std::string seconds(double s)
{
    char text[32];
    std::snprintf(text, sizeof text, s < 0.1 ? "%.3f s" : s < 10 ? "%.2f s" : "%.1f s", s);
    return text;
}

std::string factor(double f)
{
    char text[32];
    std::snprintf(text, sizeof text, "%g", f);
    return text;
}

} // namespace

const std::vector<LimitProfile> &limitProfiles() { return kProfiles; }

const LimitProfile &profileOf(const std::string &job)
{
    const std::string name = job.substr(0, job.find('/'));
    for (const LimitProfile &p : kProfiles)
        if (name == p.m_Name)
            return p;
    throw std::invalid_argument("no limit profile for the job " + job);
}

Limits::Limits(ReferenceTimes references, int renderThreads)
    : m_References(std::move(references)), m_RenderThreads(renderThreads)
{}

JobLimit Limits::forJob(const std::string &job) const
{
    const LimitProfile &p = profileOf(job);
    JobLimit l;
    l.m_Job = job;
    ReferenceTime ref{p.m_TypicalWall, p.m_TypicalCpu};
    const auto found = m_References.m_Jobs.find(job);
    l.m_Measured = found != m_References.m_Jobs.end();
    if (l.m_Measured)
        ref = found->second;
    // A render with fewer threads than the reference's takes longer on the clock.
    const bool render = p.m_Name == std::string("render") || p.m_Name == std::string("render.preview");
    if (render && l.m_Measured && m_References.m_RenderThreads > m_RenderThreads && m_RenderThreads > 0)
        ref.m_Wall *= double(m_References.m_RenderThreads) / m_RenderThreads;
    l.m_Wall = std::max(p.m_MinWall, p.m_Factor * ref.m_Wall);
    l.m_Cpu = p.m_MinCpu > 0 ? std::max(p.m_MinCpu, p.m_Factor * ref.m_Cpu) : 0;
    l.m_Expected = std::min(l.m_Wall, 2 * ref.m_Wall + 0.25);
    if (p.m_Factor * ref.m_Wall <= p.m_MinWall)
        l.m_Basis = "the floor of " + seconds(p.m_MinWall) + " (" + factor(p.m_Factor) + " x " + seconds(ref.m_Wall) +
                    (l.m_Measured ? " measured" : " typical") + " is less)";
    else
        l.m_Basis = factor(p.m_Factor) + " x the reference's " + seconds(ref.m_Wall) +
                    (l.m_Measured ? " (measured)" : " (typical, not measured here)");
    return l;
}

SandboxLimits sandboxLimitsFor(const JobLimit &limit, SandboxLimits base)
{
    const LimitProfile &p = profileOf(limit.m_Job);
    base.m_WallSeconds = limit.m_Wall;
    base.m_CpuSeconds = limit.m_Cpu;
    base.m_MaxProcesses = processLimitFor(base.m_MaxProcesses);
    base.m_MemoryBytes = p.m_MemoryBytes;
#if defined(__SANITIZE_ADDRESS__)
    // A sanitizer build compiles the submission with AddressSanitizer too, whose run-time
    // reserves terabytes of address space, which RLIMIT_AS refuses: its programs run
    // without a memory limit (the compiler keeps its own).
    if (std::string(p.m_Name).rfind("build", 0) != 0)
        base.m_MemoryBytes = 0;
#endif
    return base;
}

std::string describeTimes(double wall, double cpu)
{
    return seconds(wall) + " wall" + (cpu > 0 ? ", " + seconds(cpu) + " CPU" : std::string());
}

// ---------------------------------------------------------------------------

Schedule::Lane Schedule::laneOf(const std::string &job)
{
    if (job.rfind("build", 0) == 0)
        return kBuild;
    return job.rfind("render", 0) == 0 ? kRenders : kTests;
}

Schedule::Schedule(const Limits &limits, std::vector<std::string> jobsInOrder, double deadlineSeconds,
                   Clock::time_point start, double reserveSeconds)
    : m_Limits(limits), m_Plan(std::move(jobsInOrder)), m_Deadline(deadlineSeconds), m_Start(start),
      m_Reserve(reserveSeconds)
{
    m_ReserveAfter.assign(m_Plan.size(), 0);
    double after[kLanes] = {0, 0, 0};
    for (size_t i = m_Plan.size(); i-- > 0;) {
        const Lane lane = laneOf(m_Plan[i]);
        m_ReserveAfter[i] = after[lane] + (lane == kBuild ? std::max(after[kTests], after[kRenders]) : 0);
        after[lane] += m_Limits.forJob(m_Plan[i]).m_Expected;
    }
}

double Schedule::elapsed() const { return std::chrono::duration<double>(Clock::now() - m_Start).count(); }

Schedule::Slot Schedule::start(const std::string &job)
{
    Slot slot;
    slot.m_Limit = m_Limits.forJob(job);
    std::lock_guard<std::mutex> lock(m_Mutex);
    double reserveAfter = 0;
    size_t &next = m_Next[laneOf(job)];
    const auto it = std::find(m_Plan.begin() + long(std::min(next, m_Plan.size())), m_Plan.end(), job);
    if (it != m_Plan.end()) {
        const size_t index = size_t(it - m_Plan.begin());
        reserveAfter = m_ReserveAfter[index];
        next = index + 1;
    }
    slot.m_Run = true;
    if (hasDeadline()) {
        const double left = m_Deadline - m_Reserve - elapsed();
        // At least what the job should need; beyond that, what the later jobs can spare.
        const double mine = std::max(slot.m_Limit.m_Expected, left - reserveAfter);
        const double wall = std::min(left, mine);
        if (left < slot.m_Limit.m_Expected || wall <= 0) {
            slot.m_Run = false;
        } else if (wall < slot.m_Limit.m_Wall) {
            slot.m_Limit.m_Wall = wall;
            slot.m_CutByDeadline = true;
        }
    }
    m_Slots.push_back(slot);
    return slot;
}
