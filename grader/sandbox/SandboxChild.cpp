// The keeper and the target: async-signal-safe code only (see SandboxChild.h).
#include "sandbox/SandboxChild.h"

#include <dirent.h>
#include <fcntl.h>
#include <grp.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>

// Landlock's system calls and structures (linux/landlock.h), written out here: the
// kernel's ABI is stable, and older headers (Ubuntu 22.04's) lack what came later.
#ifndef __NR_landlock_create_ruleset
#define __NR_landlock_create_ruleset 444
#endif
#ifndef __NR_landlock_add_rule
#define __NR_landlock_add_rule 445
#endif
#ifndef __NR_landlock_restrict_self
#define __NR_landlock_restrict_self 446
#endif

namespace sandbox_child {

namespace {

namespace landlock {

constexpr unsigned kCreateRulesetVersion = 1U << 0;
constexpr int kRulePathBeneath = 1;

// handled_access_fs, handled_access_net (ABI 4), scoped (ABI 6): the kernel takes the
// size of what the caller knows.
struct RulesetAttr
{
    uint64_t m_HandledAccessFs;
    uint64_t m_HandledAccessNet;
    uint64_t m_Scoped;
};

struct __attribute__((packed)) PathBeneathAttr
{
    uint64_t m_AllowedAccess;
    int32_t m_ParentFd;
};

long createRuleset(const RulesetAttr *attr, size_t size, unsigned flags)
{
    return syscall(__NR_landlock_create_ruleset, attr, size, flags);
}

} // namespace landlock

void writeFully(int fd, const void *data, size_t size)
{
    const char *bytes = static_cast<const char *>(data);
    while (size > 0) {
        const ssize_t n = write(fd, bytes, size);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return;
        bytes += n;
        size -= static_cast<size_t>(n);
    }
}

[[noreturn]] void failStart(int step, int fd = kStartErrorFd)
{
    const StartError error{step, errno};
    writeFully(fd, &error, sizeof error);
    _exit(127);
}

// Closes every file descriptor but the `count` ones in keep (sorted, ascending).
void closeAllExcept(const int *keep, int count)
{
    unsigned int from = 0;
    for (int i = 0; i <= count; i++) {
        const unsigned int to = i < count ? unsigned(keep[i]) : ~0U; // close [from, to)
        if (to > from && close_range(from, to - 1, 0) != 0) {
            for (unsigned int fd = from; fd < to && fd < 65536; fd++)
                close(int(fd));
        }
        if (i < count)
            from = unsigned(keep[i]) + 1;
    }
}

// Sorts a handful of numbers in place (no library call that might allocate).
void sortSmall(int *values, int count)
{
    for (int i = 1; i < count; i++) {
        for (int j = i; j > 0 && values[j - 1] > values[j]; j--)
            std::swap(values[j - 1], values[j]);
    }
}

// Puts the pipes at 0, 1, 2, (3) and the start-error pipe at 4; closes everything else.
bool arrangeFds(const ChildPlan &plan)
{
    // First lift every source above the targets so that dup2 cannot clobber one.
    const int in = fcntl(plan.m_StdinFd, F_DUPFD_CLOEXEC, 10);
    const int out = fcntl(plan.m_OutputFd, F_DUPFD_CLOEXEC, 10);
    const int answer = plan.m_AnswerFd >= 0 ? fcntl(plan.m_AnswerFd, F_DUPFD_CLOEXEC, 10) : -1;
    const int error = fcntl(plan.m_StartErrorFd, F_DUPFD_CLOEXEC, 10);
    if (in < 0 || out < 0 || error < 0 || (plan.m_AnswerFd >= 0 && answer < 0))
        return false;
    if (dup2(in, 0) < 0 || dup2(out, 1) < 0 || dup2(out, 2) < 0)
        return false;
    if (answer >= 0 && dup2(answer, kAnswerFd) < 0)
        return false;
    if (answer < 0)
        close(kAnswerFd); // no fd 3 at all
    if (dup3(error, kStartErrorFd, O_CLOEXEC) < 0)
        return false;
    const int keep[] = {0, 1, 2, kAnswerFd, kStartErrorFd};
    closeAllExcept(keep, 5);
    return true;
}

// Lowers a limit; never asks for more than the current hard limit (which would fail).
bool setLimit(int resource, rlim_t soft, rlim_t hard)
{
    rlimit limit{};
    if (getrlimit(resource, &limit) != 0)
        return false;
    if (limit.rlim_max != RLIM_INFINITY) {
        soft = std::min(soft, limit.rlim_max);
        hard = std::min(hard, limit.rlim_max);
    }
    limit.rlim_cur = soft;
    limit.rlim_max = hard;
    return setrlimit(resource, &limit) == 0;
}

bool applyLimits(const ChildPlan &plan)
{
    // SIGXCPU at the soft limit, SIGKILL one second later if it is caught.
    const rlim_t cpuHard = plan.m_CpuSoft == RLIM_INFINITY ? RLIM_INFINITY : plan.m_CpuSoft + 1;
    return setLimit(RLIMIT_CPU, plan.m_CpuSoft, cpuHard) &&
           setLimit(RLIMIT_AS, plan.m_AddressSpace, plan.m_AddressSpace) &&
           setLimit(RLIMIT_NPROC, plan.m_Processes, plan.m_Processes) &&
           setLimit(RLIMIT_FSIZE, plan.m_FileSize, plan.m_FileSize) && setLimit(RLIMIT_CORE, 0, 0);
}

void resetSignals()
{
    struct sigaction dfl
    {};
    dfl.sa_handler = SIG_DFL;
    for (int sig = 1; sig < NSIG; sig++) {
        if (sig != SIGKILL && sig != SIGSTOP)
            sigaction(sig, &dfl, nullptr);
    }
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
}

// The target's Landlock ruleset, from the plan: false when it could not be made or
// applied (errno says why).
bool applyLandlock(const ChildPlan &plan)
{
    if (plan.m_LandlockAbi <= 0)
        return true;
    const landlock::RulesetAttr attr{plan.m_LandlockHandledFs, plan.m_LandlockHandledNet, plan.m_LandlockScoped};
    const size_t size = plan.m_LandlockAbi >= 6   ? sizeof attr
                        : plan.m_LandlockAbi >= 4 ? 2 * sizeof(uint64_t)
                                                  : sizeof(uint64_t);
    const int ruleset = int(landlock::createRuleset(&attr, size, 0));
    if (ruleset < 0)
        return false;
    // The rights that apply to a file (the others are for folders).
    constexpr uint64_t kFileRights = ChildPlan::kLandlockFileRights;
    bool ok = true;
    for (const ChildPlan::LandlockRule &rule : plan.m_LandlockRules) {
        const int fd = open(rule.m_Path, O_PATH | O_CLOEXEC);
        if (fd < 0) {
            ok = errno == ENOENT || errno == ENOTDIR; // not on this machine: nothing to allow
            if (!ok)
                break;
            continue;
        }
        struct stat st
        {};
        const bool isDir = fstat(fd, &st) == 0 && S_ISDIR(st.st_mode);
        const landlock::PathBeneathAttr beneath{rule.m_Access & (isDir ? ~uint64_t(0) : kFileRights), fd};
        ok = beneath.m_AllowedAccess == 0 ||
             syscall(__NR_landlock_add_rule, ruleset, landlock::kRulePathBeneath, &beneath, 0) == 0;
        close(fd);
        if (!ok)
            break;
    }
    ok = ok && prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) == 0 && syscall(__NR_landlock_restrict_self, ruleset, 0) == 0;
    const int saved = errno;
    close(ruleset);
    errno = saved;
    return ok;
}

[[noreturn]] void targetMain(const ChildPlan &plan, pid_t keeper)
{
    setsid(); // its own session and process group, away from the grader's terminal
    resetSignals();
    if (!arrangeFds(plan))
        failStart(kStepFds, plan.m_StartErrorFd);
    if (!applyLimits(plan))
        failStart(kStepLimits);
    if (!applyLandlock(plan))
        failStart(kStepLandlock);
    if (plan.m_ChangeUser) {
        const gid_t gid = plan.m_Gid;
        if (setgroups(0, nullptr) != 0 || setresgid(gid, gid, gid) != 0 ||
            setresuid(plan.m_Uid, plan.m_Uid, plan.m_Uid) != 0)
            failStart(kStepUser);
    }
    // After the user change, which clears it: die with the keeper.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != keeper)
        _exit(127);
    prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0);
    if (chdir(plan.m_ChdirPath) != 0)
        failStart(kStepChdir);
    execve(plan.m_ExecPath, plan.m_Argv.data(), plan.m_Envp.data());
    failStart(kStepExec);
}

// Parses "pid (comm) state ppid ..." from /proc/<pid>/stat; -1 when unreadable.
pid_t parentOf(const char *pidText)
{
    char path[64] = "/proc/";
    const size_t length = std::strlen(pidText);
    if (length > 20)
        return -1;
    std::memcpy(path + 6, pidText, length);
    std::memcpy(path + 6 + length, "/stat", 6);
    const int fd = open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return -1;
    char text[512];
    const ssize_t n = read(fd, text, sizeof text - 1);
    close(fd);
    if (n <= 0)
        return -1;
    text[n] = '\0';
    const char *close = std::strrchr(text, ')'); // comm may itself contain ')'
    if (!close || close[1] != ' ' || close[2] == '\0' || close[3] != ' ')
        return -1;
    return static_cast<pid_t>(std::strtol(close + 4, nullptr, 10));
}

// SIGKILL to every process whose parent is this one (orphans land here, the keeper
// being a subreaper). Reads /proc with getdents64 and a buffer on the stack.
void killChildren()
{
    const int dir = open("/proc", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir < 0)
        return;
    const pid_t self = getpid();
    alignas(8) char buffer[8192];
    for (;;) {
        const ssize_t n = getdents64(dir, buffer, sizeof buffer);
        if (n <= 0)
            break;
        for (ssize_t offset = 0; offset < n;) {
            const auto *entry = reinterpret_cast<const dirent64 *>(buffer + offset);
            offset += entry->d_reclen;
            if (entry->d_name[0] >= '0' && entry->d_name[0] <= '9' && parentOf(entry->d_name) == self)
                kill(static_cast<pid_t>(std::strtol(entry->d_name, nullptr, 10)), SIGKILL);
        }
    }
    close(dir);
}

// SIGKILL to every process of the sandbox user: a helper takes on that user id and
// sends kill(-1), which reaches exactly the processes it may signal.
void killAllOfUser(uid_t uid)
{
    const pid_t helper = fork();
    if (helper == 0) {
        if (setresuid(uid, uid, uid) == 0)
            kill(-1, SIGKILL);
        _exit(0);
    }
    if (helper > 0) {
        while (waitpid(helper, nullptr, 0) < 0 && errno == EINTR) {
        }
    }
}

struct KeeperState
{
    const ChildPlan *m_Plan = nullptr;
    pid_t m_Target = -1;
    bool m_TargetReaped = false;
    KeeperReport m_Report;
};

void killEverything(const KeeperState &state)
{
    // The target's process group, while its zombie keeps the id from being reused.
    if (!state.m_TargetReaped)
        kill(-state.m_Target, SIGKILL);
    if (state.m_Plan->m_ChangeUser)
        killAllOfUser(state.m_Plan->m_Uid);
    killChildren();
}

// Reaps whatever has ended; records the target's status. False when no child is left.
bool reapChildren(KeeperState &state)
{
    for (;;) {
        int status = 0;
        rusage usage{};
        const pid_t pid = wait4(-1, &status, WNOHANG, &usage);
        if (pid < 0 && errno == EINTR)
            continue;
        if (pid < 0)
            return errno != ECHILD;
        if (pid == 0)
            return true;
        // The CPU time of every process reaped (each with the children it reaped
        // itself): bwrap's outer process exits without waiting for its pid 1, which
        // then ends up here with the program's time.
        state.m_Report.m_CpuSeconds += double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                                       double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
        if (pid == state.m_Target) {
            state.m_TargetReaped = true;
            state.m_Report.m_HaveStatus = 1;
            state.m_Report.m_WaitStatus = status;
        }
    }
}

// Waits for SIGCHLD or SIGTERM (blocked, so they queue) for at most `nanoseconds`.
int waitForSignal(const sigset_t &signals, long nanoseconds)
{
    const timespec timeout{0, nanoseconds};
    siginfo_t info;
    return sigtimedwait(&signals, &info, &timeout);
}

} // namespace

int landlockAbiOfKernel()
{
    const long abi = landlock::createRuleset(nullptr, 0, landlock::kCreateRulesetVersion);
    return abi > 0 ? int(abi) : 0;
}

int landlockRefusal(uint64_t handledFs)
{
    const pid_t child = fork();
    if (child == 0) {
        const landlock::RulesetAttr attr{handledFs, 0, 0};
        const int ruleset = int(landlock::createRuleset(&attr, sizeof(uint64_t), 0));
        const bool ok = ruleset >= 0 && prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) == 0 &&
                        syscall(__NR_landlock_restrict_self, ruleset, 0) == 0;
        _exit(ok ? 0 : errno > 0 && errno < 255 ? errno : 255);
    }
    if (child < 0)
        return errno;
    int status = 0;
    while (waitpid(child, &status, 0) < 0) {
        if (errno != EINTR)
            return errno;
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : EINTR;
}

const char *startStepName(int step)
{
    switch (step) {
    case kStepFds:
        return "setting up file descriptors";
    case kStepLimits:
        return "setting resource limits";
    case kStepLandlock:
        return "setting up the Landlock ruleset";
    case kStepUser:
        return "switching to the sandbox user";
    case kStepChdir:
        return "changing to the working directory";
    case kStepExec:
        return "executing the program";
    default:
        return "starting";
    }
}

[[noreturn]] void keeperMain(const ChildPlan &plan)
{
    sigset_t signals;
    sigemptyset(&signals);
    sigaddset(&signals, SIGCHLD);
    sigaddset(&signals, SIGTERM);
    sigprocmask(SIG_BLOCK, &signals, nullptr);
    struct sigaction dfl
    {};
    dfl.sa_handler = SIG_DFL;
    sigaction(SIGCHLD, &dfl, nullptr); // SIG_IGN would make the kernel reap for us

    // The caller's death counts as a request to stop.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    bool stopping = getppid() != plan.m_CallerPid;
    prctl(PR_SET_CHILD_SUBREAPER, 1);

    // Nothing of the caller's stays open here: other runs' pipes must see their end of
    // file when their own processes are done.
    int keep[] = {plan.m_StdinFd, plan.m_OutputFd, plan.m_StartErrorFd, plan.m_ReportFd,
                  plan.m_AnswerFd >= 0 ? plan.m_AnswerFd : plan.m_ReportFd};
    sortSmall(keep, 5);
    closeAllExcept(keep, 5);

    KeeperState state;
    state.m_Plan = &plan;
    const pid_t keeper = getpid();
    state.m_Target = fork();
    if (state.m_Target == 0)
        targetMain(plan, keeper);
    const int forkErrno = errno;
    close(plan.m_StdinFd);
    close(plan.m_OutputFd);
    if (plan.m_AnswerFd >= 0)
        close(plan.m_AnswerFd);
    close(plan.m_StartErrorFd);
    writeFully(plan.m_ReportFd, &state.m_Target, sizeof state.m_Target);
    if (state.m_Target < 0) {
        state.m_Report.m_Errno = forkErrno;
        writeFully(plan.m_ReportFd, &state.m_Report, sizeof state.m_Report);
        _exit(0);
    }

    // Until the target ends: kill everything when asked to (or orphaned), again every
    // tick while stopping.
    while (!state.m_TargetReaped) {
        if (stopping)
            killEverything(state);
        if (waitForSignal(signals, 100 * 1000 * 1000) == SIGTERM || getppid() != plan.m_CallerPid)
            stopping = true;
        if (!reapChildren(state))
            break;
    }

    // Then everything it left behind, until no child is left (or we give up).
    bool childrenLeft = true;
    for (int round = 0; round < 500 && childrenLeft; round++) {
        killEverything(state);
        childrenLeft = reapChildren(state);
        if (childrenLeft)
            waitForSignal(signals, 10 * 1000 * 1000);
    }
    state.m_Report.m_Stray = childrenLeft ? 1 : 0;
    writeFully(plan.m_ReportFd, &state.m_Report, sizeof state.m_Report);
    _exit(0);
}

} // namespace sandbox_child
