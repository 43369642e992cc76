// The sandbox's own processes (see Sandbox.cpp): the keeper, which supervises one run
// and never execs, and the target, which sets up the limits (and the Landlock ruleset,
// where the plan has one) and becomes the program.
// All of their code runs after a fork of a process that may have other threads, so it
// is async-signal-safe: system calls and plain computation, no allocation, no locks;
// everything they need is prepared in a ChildPlan before the fork.
#pragma once

#include <sys/resource.h>
#include <sys/types.h>

#include <cstdint>
#include <vector>

namespace sandbox_child {

// The file descriptor numbers the program sees: 0, 1, 2 and this one for its answer.
constexpr int kAnswerFd = 3;
// Where the target reports a failure to start (closed by a successful exec).
constexpr int kStartErrorFd = 4;

// Everything the keeper and the target need, prepared by the caller before the fork.
struct ChildPlan
{
    // What to exec and how.
    const char *m_ExecPath = nullptr;
    std::vector<char *> m_Argv; // null-terminated
    std::vector<char *> m_Envp; // null-terminated
    const char *m_ChdirPath = "/";

    // Limits (rlimit values).
    rlim_t m_CpuSoft = RLIM_INFINITY;
    rlim_t m_AddressSpace = RLIM_INFINITY;
    rlim_t m_Processes = RLIM_INFINITY;
    rlim_t m_FileSize = RLIM_INFINITY;

    // A Landlock ruleset for the target (m_LandlockAbi 0: none): the rights it handles,
    // and the paths it allows, each with its rights (a path that does not exist is
    // left out; on a file, only the rights that apply to files).
    struct LandlockRule
    {
        const char *m_Path = nullptr;
        uint64_t m_Access = 0;
    };
    // The rights that apply to a file (the others apply to what a folder holds):
    // execute, write, read, truncate (ABI 3), ioctl on a device (ABI 5).
    static constexpr uint64_t kLandlockFileRights =
        (1ULL << 0) | (1ULL << 1) | (1ULL << 2) | (1ULL << 14) | (1ULL << 15);
    int m_LandlockAbi = 0;
    uint64_t m_LandlockHandledFs = 0;
    uint64_t m_LandlockHandledNet = 0; // ABI >= 4: TCP bind and connect, none allowed
    uint64_t m_LandlockScoped = 0;     // ABI >= 6: abstract UNIX sockets and signals
    std::vector<LandlockRule> m_LandlockRules;

    // The user and group the program runs as (only when the grader is root).
    bool m_ChangeUser = false;
    uid_t m_Uid = 0;
    gid_t m_Gid = 0;

    // The target's ends of the pipes.
    int m_StdinFd = -1;
    int m_OutputFd = -1;
    int m_AnswerFd = -1; // -1: no fd 3
    int m_StartErrorFd = -1;
    // The keeper's report to the caller.
    int m_ReportFd = -1;
    pid_t m_CallerPid = 0;
};

// What the keeper writes to m_ReportFd: first the target's pid (pid_t), then this.
struct KeeperReport
{
    int m_WaitStatus = 0;
    int m_HaveStatus = 0; // 0: the target could not be forked (m_Errno) or was lost
    int m_Errno = 0;
    int m_Stray = 0;         // 1: processes were left that could not be killed
    double m_CpuSeconds = 0; // of all processes of the run
};

// What the target writes to kStartErrorFd when it cannot exec.
struct StartError
{
    int m_Step = 0; // one of the StartStep values
    int m_Errno = 0;
};

enum StartStep { kStepFds = 1, kStepLimits, kStepLandlock, kStepUser, kStepChdir, kStepExec };

// The Landlock ABI this kernel offers (landlock_create_ruleset's version query): 0
// when it has none (errno says why: ENOSYS, a kernel before 5.13; EOPNOTSUPP, turned
// off at boot).
int landlockAbiOfKernel();

// 0 when a process may restrict itself with a ruleset that handles these rights (tried
// in a child that then exits), else the errno that stopped it: a container's seccomp
// filter may refuse landlock_restrict_self where the kernel has Landlock.
int landlockRefusal(uint64_t handledFs);

// What a StartStep was doing, in words.
const char *startStepName(int step);

// The keeper: forks the target, waits for it while watching for SIGTERM (stop) from
// the caller, then kills and reaps everything that is left, writes its report to
// plan.m_ReportFd and exits.
[[noreturn]] void keeperMain(const ChildPlan &plan);

} // namespace sandbox_child
