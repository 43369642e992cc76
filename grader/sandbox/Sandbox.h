// Runs an untrusted program with limits, and makes sure nothing it started is left
// running afterwards.
//
// Three levels of protection, chosen at run time:
//  - bubblewrap (bwrap), where this machine allows user namespaces: no network, its
//    own PID/IPC/UTS/mount namespaces, only /usr and the given paths visible, a
//    private /tmp, a read-only root;
//  - otherwise rlimits and, where the kernel offers it (Linux 5.13 on), a Landlock
//    ruleset: read and run only /usr and the system's libraries, read only /proc, the
//    given paths and the program, write only the writable folder (TMPDIR points there);
//    from Landlock ABI 4 no TCP connect or bind, from ABI 6 no signal or abstract
//    UNIX socket outside the run. The file system stays visible (stat, readlink) and
//    UDP open;
//  - rlimits only, where there is no Landlock either (or RAYLAB_LANDLOCK=off).
// In both, the program gets resource limits (setrlimit), a clean environment, no file
// descriptors but stdin/stdout/stderr (and fd 3 for an answer), and, when the grader
// runs as root, a throwaway user id of its own (so that the process limit applies,
// files only root may read stay unreadable, and it cannot signal anyone else) and the
// sandbox group of the process that started it (sandboxGroup()): what a grading stages
// for its runs is open to that group only, not to the runs of other gradings.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

// Limits; 0 means none. CPU time, memory and file size are per process. RLIMIT_NPROC
// counts every thread of a user: as root, each run has a user id of its own, so the
// limit is the run's alone; otherwise it is the grader's user's thread count at the
// start plus m_MaxProcesses, shared by the runs in progress.
struct SandboxLimits
{
    double m_CpuSeconds = 10;                    // CPU time of each process (RLIMIT_CPU)
    double m_WallSeconds = 20;                   // wall-clock time of the whole run
    size_t m_MemoryBytes = size_t(1) << 30;      // address space of each process (RLIMIT_AS); 0: none
    int m_MaxProcesses = 32;                     // processes and threads (RLIMIT_NPROC); see above
    size_t m_MaxFileBytes = size_t(64) << 20;    // size of any file written (RLIMIT_FSIZE)
    size_t m_MaxOutputBytes = size_t(64) << 10;  // stdout + stderr together: kept; the rest is read and dropped
    size_t m_MaxAnswerBytes = size_t(256) << 20; // what arrives on fd 3
};

struct SandboxSpec
{
    std::vector<std::string> m_Argv;          // m_Argv[0]: the program (a path, or a name looked up in /usr/bin, /bin)
    std::vector<std::string> m_ReadOnlyPaths; // host paths visible read-only at the same path inside
                                              // (as root: they must be open to other users or to the
                                              // sandbox group; m_Argv[0] is copied where it can be run
                                              // when it is not, see stagedForSandbox)
    std::string m_WritableDir;                // visible read-write and the working directory; may be empty
    std::string m_Stdin;                      // everything the program reads on stdin
    bool m_AnswerPipe = false;                // fd 3: a pipe for the program's answer, kept apart from its output
    std::vector<std::string> m_Environment;   // "NAME=value" entries added to (or replacing) the clean
                                              // environment's PATH, LANG, TMPDIR and HOME
    bool m_AllowBubblewrap = true;            // false: rlimits only, even where bubblewrap works
    bool m_AllowLandlock = true;              // false: no Landlock ruleset, even where the kernel has one
    int m_LandlockAbiAtMost = 0;              // N > 0: the rules of at most Landlock ABI N (as an older
                                              // kernel's), else of the kernel's own
    SandboxLimits m_Limits;
};

struct SandboxResult
{
    enum class Status {
        Exited,      // ended by itself: m_ExitCode
        Signaled,    // killed by signal m_Signal (a crash)
        TimedOut,    // killed at the wall-clock limit
        CpuLimit,    // killed at the CPU-time limit
        MemoryLimit, // died for want of memory under the memory limit
        AnswerLimit, // killed for answering more than allowed on fd 3 (printing has no such end)
        FileLimit,   // killed for writing a file larger than allowed
        StartFailed, // never ran: m_Error says why
    };

    Status m_Status = Status::StartFailed;
    int m_ExitCode = -1;      // for Exited
    int m_Signal = 0;         // for Signaled (and the signal behind the limits); under bubblewrap, an
                              // exit status 128 + N counts as signal N (bwrap reports signals so)
    std::string m_Output;     // stdout and stderr interleaved, the first m_MaxOutputBytes, with a note where cut
    size_t m_OutputBytes = 0; // everything printed on stdout and stderr, what was dropped included
    std::string m_Answer;     // what the program wrote to fd 3
    double m_WallSeconds = 0;
    double m_CpuSeconds = 0;       // user + system time of all the run's processes together
    std::string m_Error;           // for StartFailed: what went wrong
    bool m_StrayProcesses = false; // some process of the run could not be killed (never seen so far)
    SandboxLimits m_Limits;        // the limits it ran under (for describe())
    bool m_UsedBubblewrap = false;
    int m_LandlockAbi = 0; // the Landlock ABI of its ruleset; 0: none

    bool exitedCleanly() const { return m_Status == Status::Exited && m_ExitCode == 0; }
    // It printed more than was kept.
    bool outputCut() const { return m_OutputBytes > m_Limits.m_MaxOutputBytes; }

    // One readable line, e.g. "killed after 20.0 s (wall-clock limit)",
    // "crashed with SIGSEGV (segmentation fault: an invalid memory access)",
    // "exceeded the memory limit of 1024 MiB".
    std::string describe() const;
};

// Runs spec.m_Argv in the sandbox and waits until it and everything it started are gone.
// Never throws for anything the program does; StartFailed when it could not be started.
SandboxResult runSandboxed(const SandboxSpec &spec);

// A run that answers one request after another without starting again (the probe
// answering all the calls of a hidden test): the program reads its requests on stdin,
// which stays open between them, and writes each answer on fd 3 (m_AnswerPipe is
// implied, m_Stdin unused). The spec's limits hold for the whole run: CPU time, memory
// and output over all its requests, and, when not 0, a wall-clock limit on its whole
// life. Each exchange has a wall-clock limit of its own. Once an exchange has not been
// answered the run is over, and result() says how it ended.
class SandboxSession
{
public:
    explicit SandboxSession(const SandboxSpec &spec);
    ~SandboxSession(); // closes stdin and waits for the end, as result() does, 1 s at most
    SandboxSession(const SandboxSession &) = delete;
    SandboxSession &operator=(const SandboxSession &) = delete;

    enum class Exchange {
        Answered, // the whole answer arrived on fd 3
        Ended,    // the program ended first (what it did send is in answer)
        TimedOut, // nothing complete within wallSeconds: the run was killed
    };
    // Sends request, then waits for the answer, whose length answerLength tells from what
    // has arrived so far (0: not known yet); what arrived on fd 3 is moved into answer.
    Exchange exchange(const std::string &request, const std::function<size_t(const std::string &)> &answerLength,
                      double wallSeconds, std::string &answer);

    // What the program printed so far (stdout and stderr, the first m_MaxOutputBytes),
    // and how many bytes in all (what was dropped included).
    const std::string &output() const;
    size_t outputBytes() const;
    bool ended() const;
    // Closes stdin, waits until the program and everything it started are gone (killing
    // them at the limits), and says how the run went; the same on every later call.
    const SandboxResult &result();

private:
    struct State;
    std::unique_ptr<State> m_State;
};

// Whether bubblewrap works here (probed once by running /bin/true in it). The
// environment variable RAYLAB_SANDBOX=rlimits turns it off; RAYLAB_SANDBOX=bubblewrap says
// that it works without trying again (a grader passes what it found to the processes it
// starts: sandboxEnvironmentSetting()).
bool bubblewrapAvailable();

// "RAYLAB_SANDBOX=bubblewrap" or "RAYLAB_SANDBOX=rlimits": what bubblewrapAvailable()
// found, for the environment of a process whose runs must be isolated the same way.
std::string sandboxEnvironmentSetting();

// Why bubblewrap is not available ("" when it is).
std::string bubblewrapUnavailableReason();

// The Landlock ABI that runs without bubblewrap get (probed once): 0 where the kernel
// has none or the environment variable RAYLAB_LANDLOCK=off turns it off.
int landlockAbi();

// Why there is no Landlock ("" when there is).
std::string landlockUnavailableReason();

// One line saying which protections hold on this machine under these limits.
std::string sandboxDescription(const SandboxLimits &limits = SandboxLimits());

// The same without the limits (a grader describes its limits job by job).
std::string isolationDescription();

// SandboxLimits::m_MaxProcesses for a run that needs `own` processes and threads: that,
// and where the runs share the grader's user id (it is not root), room for what else that
// user starts meanwhile (a parallel build, a browser), which counts against the same
// limit.
int processLimitFor(int own);

// Whether the programs run here get a throwaway user id (the grader is root).
bool sandboxChangesUser();

// The group id sandboxed runs get when the grader is root: RAYLAB_SANDBOX_GID when the
// environment sets it (a grader passes its own to the processes it starts, such as the
// hidden tests), else one of this process's own.
unsigned sandboxGroup();

// "RAYLAB_SANDBOX_GID=<sandboxGroup()>", for the environment of a process whose runs
// must see what this one staged.
std::string sandboxGroupEnvironment();

// As root: makes dir (a folder of the caller's) root-owned with group sandboxGroup()
// and mode 0750, so that this process's runs may enter it and no one else's may.
// Does nothing otherwise. False when it could not.
bool openToSandboxGroup(const std::string &dir);

// "" when the sandbox's user may reach path (every folder above it open to it: to the
// sandbox group or to other users) and read it (or run it: exec); else why not.
// Always "" when the grader is not root (the program runs as the grader's user).
std::string sandboxCannotReach(const std::string &path, bool exec);

// A folder for what is staged for sandboxed runs: $TMPDIR when the sandbox's user can
// reach what lies in it, else the first of /tmp, /var/tmp, /dev/shm that it can.
std::string sandboxTempDir();

// program itself when the sandbox's user can run it; else a copy of it in a folder of
// this process's own under sandboxTempDir(), open to the sandbox group, made once
// per program and removed when the process ends. "" when no copy could be made.
// runSandboxed stages m_Argv[0] this way, so that a program lying in a private folder
// (mode 0700, a home folder) runs all the same.
std::string stagedForSandbox(const std::string &program);
