// The limits of every job the grader runs for a submission, in one table of named
// profiles (kProfiles in Limits.cpp), and the time budget of a whole grading run.
//
// Each time limit follows the work: it is a multiple of the reference solution's own
// time for the same job on the same machine (ReferenceTimes, measured once per machine
// and cached, see Calibration.h), with a floor. Where no measurement exists (a deployed
// grader has no solution), the profile's typical time on the lab's machine stands in,
// and the report says so.
#pragma once

#include <chrono>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "sandbox/Sandbox.h"

// What the reference solution took for one job.
struct ReferenceTime
{
    double m_Wall = 0;
    double m_Cpu = 0;
};

// A job's name is "<profile>/<what>": "build.compile/TriangleMesh.cpp",
// "build.link/probe", "probe.start", "probe.query", "test/hidden_mesh_hit/<name>",
// "render.preview/mesh_test", "render/mesh_test".
struct ReferenceTimes
{
    std::map<std::string, ReferenceTime> m_Jobs;
    std::string m_Source;    // where they come from, for the report ("" when none)
    int m_RenderThreads = 0; // the threads each reference render used
};

struct LimitProfile
{
    const char *m_Name;   // "render"
    const char *m_Job;    // one job of this profile, in words
    double m_Factor;      // limit = factor x the reference's time ...
    double m_MinWall;     // ... but at least this (seconds of wall-clock time)
    double m_MinCpu;      // ... and this (seconds of CPU time; 0: no CPU limit)
    double m_TypicalWall; // the reference's time on the lab's machine, for where none was measured
    double m_TypicalCpu;
    size_t m_MemoryBytes; // address space of each process
};

const std::vector<LimitProfile> &limitProfiles();

// The profile of a job name (its part before the first '/'); throws for an unknown one.
const LimitProfile &profileOf(const std::string &job);

// What one job may use.
struct JobLimit
{
    std::string m_Job;
    double m_Wall = 0;
    double m_Cpu = 0;      // 0: none
    double m_Expected = 0; // what a correct submission should need (reserved for it under a deadline)
    std::string m_Basis;   // "20 x 0.31 s (measured)", "20 x 0.5 s (typical)", "the floor of 2 s"
    bool m_Measured = false;
};

class Limits
{
public:
    Limits(ReferenceTimes references, int renderThreads);

    JobLimit forJob(const std::string &job) const;
    const ReferenceTimes &references() const { return m_References; }

private:
    ReferenceTimes m_References;
    int m_RenderThreads;
};

// SandboxLimits with the time limits of a job (CPU, wall) and its profile's memory.
SandboxLimits sandboxLimitsFor(const JobLimit &limit, SandboxLimits base = SandboxLimits());

// "12.0 s wall, 6.0 s CPU"
std::string describeTimes(double wall, double cpu);

// The jobs of a grading run in the order they run, each with its limit and how much of
// the time budget (--deadline) it may use. Without a deadline every job gets its
// profile's limit. With one, a job starts only when the time left covers what it
// should need (its m_Expected), and it may use what is left beyond what the jobs after
// it should need: a job that hangs can only eat the slack, never the others' time.
//
// The jobs run in lanes: the build first, then the tests ("probe.*", "test/...") and
// the renders ("render*") side by side, each lane in its own order. What a job must
// leave is what the later jobs of its lane need, and for a build job, what the longer
// of the two lanes after it needs. start() may be called from both lanes at once.
class Schedule
{
public:
    using Clock = std::chrono::steady_clock;
    enum Lane { kBuild, kTests, kRenders, kLanes };
    static Lane laneOf(const std::string &job);

    // deadlineSeconds: counted from `start`; 0 means none. reserveSeconds: kept for
    // writing the results at the end.
    Schedule(const Limits &limits, std::vector<std::string> jobsInOrder, double deadlineSeconds,
             Clock::time_point start, double reserveSeconds = 2);

    struct Slot
    {
        bool m_Run = false;           // false: not run, the time budget was used up
        JobLimit m_Limit;             // with m_Wall cut to the budget where needed
        bool m_CutByDeadline = false; // m_Wall is shorter than the profile's limit because of the budget
    };

    // The job's slot; jobs planned before it that were not started are skipped (their
    // reserve is freed). A job not in the plan gets its limit and no reserve.
    Slot start(const std::string &job);

    // Every job that started (run or not), with the limit it really had, in the order
    // they started (call it once both lanes are done).
    const std::vector<Slot> &slots() const { return m_Slots; }

    bool hasDeadline() const { return m_Deadline > 0; }
    double deadline() const { return m_Deadline; }
    double elapsed() const;

private:
    const Limits &m_Limits;
    std::vector<std::string> m_Plan;
    std::vector<double> m_ReserveAfter; // what the jobs after plan[i] should need together
    size_t m_Next[kLanes] = {0, 0, 0};  // where each lane's next job is looked for in m_Plan
    mutable std::mutex m_Mutex;
    double m_Deadline;
    Clock::time_point m_Start;
    double m_Reserve;
    std::vector<Slot> m_Slots;
};
