// How a run is arranged (three processes of ours, then the program):
//
//   grader (caller) --fork--> keeper --fork--> target --exec--> [bwrap -->] program
//
// - The caller feeds stdin, collects stdout/stderr (keeping the first m_MaxOutputBytes,
//   counting and dropping the rest) and fd 3, and enforces the wall-clock and answer
//   limits by asking the keeper to kill everything (SIGTERM to the keeper).
// - Without bubblewrap, the target also gets a Landlock ruleset where the kernel has
//   one (planLandlock below, applied in SandboxChild.cpp).
// - The keeper stays with the caller's privileges. It is a child subreaper, so every
//   process the program starts ends up as its child once its parent dies, however it
//   detaches (setsid, double fork); after the target ends, it kills and reaps them all
//   before it reports the target's wait status to the caller.
// - The target sets up the limits, the file descriptors and the user id, then execs.
//
// The keeper's and the target's code is in SandboxChild.cpp; this file is the caller's
// side: preparing a run, supervising it, and saying how it ended.
#include "sandbox/Sandbox.h"

#include "sandbox/SandboxChild.h"

#include <dirent.h>
#include <fcntl.h>
#include <ftw.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>

namespace {

using Clock = std::chrono::steady_clock;

// User ids for sandboxed runs when the grader is root: kSandboxUidBase + the caller's
// thread id, unique among runs in progress on this machine. The range
// 0x70000000..0x7fffffff is left unused by the usual allocations (systemd's container
// ranges end below it), and thread ids stay below 2^22.
constexpr uid_t kSandboxUidBase = 0x70000000;
// Group ids likewise: kSandboxGidBase + the grading process's id (see sandboxGroup()).
constexpr gid_t kSandboxGidBase = 0x70000000;

// ---------------------------------------------------------------------------
// Small helpers used by the caller.

class Fd
{
public:
    Fd() = default;
    explicit Fd(int fd) : m_Fd(fd) {}
    Fd(const Fd &) = delete;
    Fd &operator=(const Fd &) = delete;
    Fd(Fd &&other) noexcept : m_Fd(other.release()) {}
    Fd &operator=(Fd &&other) noexcept
    {
        reset(other.release());
        return *this;
    }
    ~Fd() { reset(); }

    int get() const { return m_Fd; }
    bool valid() const { return m_Fd >= 0; }
    int release()
    {
        const int fd = m_Fd;
        m_Fd = -1;
        return fd;
    }
    void reset(int fd = -1)
    {
        if (m_Fd >= 0)
            close(m_Fd);
        m_Fd = fd;
    }

private:
    int m_Fd = -1;
};

struct FdPair
{
    Fd m_Parent; // the caller's end
    Fd m_Child;  // the program's end
};

std::string errnoText(const std::string &what, int err) { return what + ": " + std::strerror(err); }

std::string formatBytes(size_t bytes)
{
    if (bytes >= (size_t(1) << 20) && bytes % (size_t(1) << 20) == 0)
        return std::to_string(bytes >> 20) + " MiB";
    if (bytes >= (size_t(1) << 10) && bytes % (size_t(1) << 10) == 0)
        return std::to_string(bytes >> 10) + " KiB";
    return std::to_string(bytes) + " bytes";
}

std::string formatSeconds(double seconds)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.1f s", seconds);
    return text;
}

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

bool isExecutableFile(const std::string &path)
{
    struct stat st
    {};
    return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(path.c_str(), X_OK) == 0;
}

// The absolute path of the program: names without a slash are looked up in /usr/bin
// and /bin (what the sandbox can see), paths are made absolute and free of symbolic
// links. "" when there is no such executable.
std::string resolveProgram(const std::string &name)
{
    if (name.empty())
        return "";
    if (name.find('/') == std::string::npos) {
        for (const char *dir : {"/usr/bin/", "/bin/", "/usr/sbin/", "/sbin/"}) {
            if (isExecutableFile(dir + name))
                return dir + name;
        }
        return "";
    }
    // Without symbolic links, so that bwrap can mount it where it really is.
    char *real = realpath(name.c_str(), nullptr);
    const std::string path = real ? real : "";
    std::free(real);
    return isExecutableFile(path) ? path : "";
}

std::string findBubblewrap()
{
    for (const char *path : {"/usr/bin/bwrap", "/usr/local/bin/bwrap", "/bin/bwrap"}) {
        if (isExecutableFile(path))
            return path;
    }
    return "";
}

bool runningAsRoot() { return geteuid() == 0; }

// The number of threads (what RLIMIT_NPROC counts) that belong to this real user id.
int countThreadsOfUser(uid_t uid)
{
    DIR *proc = opendir("/proc");
    if (!proc)
        return 0;
    int count = 0;
    while (const dirent *entry = readdir(proc)) {
        if (entry->d_name[0] < '0' || entry->d_name[0] > '9')
            continue;
        std::ifstream status(std::string("/proc/") + entry->d_name + "/status");
        std::string line;
        bool mine = false;
        while (std::getline(status, line)) {
            if (line.compare(0, 4, "Uid:") == 0)
                mine = std::strtoul(line.c_str() + 4, nullptr, 10) == uid;
            else if (mine && line.compare(0, 8, "Threads:") == 0)
                count += std::atoi(line.c_str() + 8);
        }
    }
    closedir(proc);
    return count;
}

// The keeper's and the target's side is in SandboxChild.cpp.
using sandbox_child::ChildPlan;
using sandbox_child::KeeperReport;
using sandbox_child::StartError;

// ---------------------------------------------------------------------------
// The caller's side.

std::string absolutePath(const std::string &path)
{
    if (path.empty() || path[0] == '/')
        return path;
    char cwd[4096];
    return getcwd(cwd, sizeof cwd) ? std::string(cwd) + "/" + path : path;
}

SandboxSpec withAbsolutePaths(const SandboxSpec &spec)
{
    SandboxSpec copy = spec;
    copy.m_Stdin.clear(); // not copied: the caller's is fed to the program
    copy.m_WritableDir = absolutePath(spec.m_WritableDir);
    for (std::string &path : copy.m_ReadOnlyPaths)
        path = absolutePath(path);
    return copy;
}

// When the program runs as the sandbox user, it can only reach what "others" or the
// sandbox group may. A message naming the first read-only path it cannot reach, or ""
// when all are fine (the program itself is staged instead, see stagedForSandbox).
std::string pathHiddenFromSandboxUser(const SandboxSpec &spec)
{
    for (const std::string &path : spec.m_ReadOnlyPaths) {
        const std::string why = sandboxCannotReach(path, false);
        if (!why.empty())
            return why;
    }
    return "";
}

// The copies of programs that stagedForSandbox made, removed when the process ends.
class StagingArea
{
public:
    ~StagingArea()
    {
        for (const auto &entry : m_Copies)
            unlink(entry.second.c_str());
        if (!m_Dir.empty())
            rmdir(m_Dir.c_str());
    }

    std::string copyOf(const std::string &program)
    {
        struct stat st
        {};
        if (stat(program.c_str(), &st) != 0)
            return "";
        const std::string key = program + ":" + std::to_string(st.st_size) + ":" + std::to_string(st.st_mtime);
        std::lock_guard<std::mutex> lock(m_Mutex);
        const auto found = m_Copies.find(key);
        if (found != m_Copies.end())
            return found->second;
        if (m_Dir.empty()) {
            std::string pattern = sandboxTempDir() + "/raylab-stage-XXXXXX";
            if (!mkdtemp(pattern.data()) || !openToSandboxGroup(pattern))
                return "";
            m_Dir = pattern;
        }
        const std::string name = program.substr(program.rfind('/') + 1);
        const std::string copy = m_Dir + "/" + std::to_string(m_Copies.size()) + "-" + name;
        if (!copyFile(program, copy))
            return "";
        m_Copies[key] = copy;
        return copy;
    }

private:
    static bool copyFile(const std::string &from, const std::string &to)
    {
        const int in = open(from.c_str(), O_RDONLY | O_CLOEXEC);
        const int out = open(to.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0755);
        bool ok = in >= 0 && out >= 0;
        char buffer[65536];
        for (ssize_t n; ok && (n = read(in, buffer, sizeof buffer)) != 0;) {
            if (n < 0 && errno == EINTR)
                continue;
            ok = n > 0 && write(out, buffer, size_t(n)) == n;
        }
        if (in >= 0)
            close(in);
        if (out >= 0 && close(out) != 0)
            ok = false;
        ok = ok && chmod(to.c_str(), 0755) == 0;
        if (!ok)
            unlink(to.c_str());
        return ok;
    }

    std::mutex m_Mutex;
    std::string m_Dir;
    std::map<std::string, std::string> m_Copies;
};

int removeOne(const char *path, const struct stat *, int, FTW *)
{
    remove(path); // what cannot be removed stays; nothing else to do
    return 0;
}

// Removes what the sandbox user left in the world-writable directories (with rlimits
// only, a program can write there). Top-level entries only: deeper, the user can only
// write into directories of its own.
void removeFilesOfUser(uid_t uid)
{
    for (const char *dirPath : {"/tmp", "/var/tmp", "/dev/shm"}) {
        DIR *dir = opendir(dirPath);
        while (const dirent *entry = dir ? readdir(dir) : nullptr) {
            const std::string path = std::string(dirPath) + "/" + entry->d_name;
            struct stat st
            {};
            if (std::strcmp(entry->d_name, ".") == 0 || std::strcmp(entry->d_name, "..") == 0 ||
                lstat(path.c_str(), &st) != 0 || st.st_uid != uid)
                continue;
            nftw(path.c_str(), removeOne, 16, FTW_PHYS | FTW_DEPTH | FTW_MOUNT);
        }
        if (dir)
            closedir(dir);
    }
}

// The strings behind a ChildPlan's pointers.
struct PlanStorage
{
    std::string m_ExecPath;
    std::vector<std::string> m_Argv;
    std::vector<std::string> m_Env;
    std::string m_ChdirPath = "/";
    std::vector<std::string> m_LandlockPaths;
};

// ---------------------------------------------------------------------------
// Landlock (with rlimits only): what a run may open.

// Access rights of linux/landlock.h.
constexpr uint64_t kLandlockExecute = 1ULL << 0;
constexpr uint64_t kLandlockWriteFile = 1ULL << 1;
constexpr uint64_t kLandlockReadFile = 1ULL << 2;
constexpr uint64_t kLandlockReadDir = 1ULL << 3;
constexpr uint64_t kLandlockRefer = 1ULL << 13;    // ABI 2
constexpr uint64_t kLandlockTruncate = 1ULL << 14; // ABI 3
constexpr uint64_t kLandlockIoctlDev = 1ULL << 15; // ABI 5
constexpr uint64_t kLandlockBindTcp = 1ULL << 0;   // ABI 4, network
constexpr uint64_t kLandlockConnectTcp = 1ULL << 1;
constexpr uint64_t kLandlockScopeAbstractUnixSocket = 1ULL << 0; // ABI 6, scopes
constexpr uint64_t kLandlockScopeSignal = 1ULL << 1;

// Every file system right the ABI knows: all of them are handled (denied unless a
// rule allows them).
uint64_t landlockFsRights(int abi)
{
    uint64_t rights = (1ULL << 13) - 1; // ABI 1: execute ... make a symbolic link
    if (abi >= 2)
        rights |= kLandlockRefer;
    if (abi >= 3)
        rights |= kLandlockTruncate;
    if (abi >= 5)
        rights |= kLandlockIoctlDev;
    return rights;
}

struct LandlockProbe
{
    int m_Abi = 0;
    std::string m_Reason; // why there is none
};

const LandlockProbe &landlockProbe()
{
    static const LandlockProbe probe = [] {
        LandlockProbe found;
        const char *setting = std::getenv("RAYLAB_LANDLOCK");
        if (setting && std::string(setting) == "off") {
            found.m_Reason = "turned off by RAYLAB_LANDLOCK=off";
            return found;
        }
        found.m_Abi = sandbox_child::landlockAbiOfKernel();
        if (found.m_Abi == 0) {
            found.m_Reason = errno == ENOSYS       ? "kernel too old: Landlock needs Linux 5.13"
                             : errno == EOPNOTSUPP ? "turned off in this kernel (boot option lsm=)"
                                                   : errnoText("not available", errno);
            return found;
        }
        // The kernel has it; a container may still refuse it (seccomp): tried once.
        const int refusal = sandbox_child::landlockRefusal(landlockFsRights(found.m_Abi));
        if (refusal != 0) {
            found.m_Reason = "the kernel has Landlock ABI " + std::to_string(found.m_Abi) +
                             ", but a ruleset was refused: " + std::strerror(refusal);
            found.m_Abi = 0;
        }
        return found;
    }();
    return probe;
}

// What a run may reach: read and run the system's programs and libraries (the
// toolchain: /usr and its merged-usr links), read the dynamic linker's
// configuration, /proc and the CPU list, read and run the spec's read-only paths and
// the program, use /dev/null, and do anything in its writable folder. Nothing else, no TCP (ABI 4), no abstract UNIX
// socket or signal outside the run (ABI 6).
void planLandlock(ChildPlan &plan, PlanStorage &storage, const SandboxSpec &spec, const std::string &program, int abi)
{
    const uint64_t read = kLandlockReadFile | kLandlockReadDir;
    const uint64_t all = landlockFsRights(abi);
    std::vector<std::pair<std::string, uint64_t>> rules;
    for (const char *dir : {"/usr", "/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"})
        rules.emplace_back(dir, read | kLandlockExecute);
    // /proc for the run's own maps and status (AddressSanitizer and glibc's
    // pthread_getattr_np read /proc/self/maps; another process's root and cwd lead to
    // paths that the rules above decide), /sys/devices/system/cpu for the CPU count.
    for (const char *file : {"/etc/ld.so.cache", "/etc/ld.so.conf", "/etc/ld.so.conf.d", "/dev/zero", "/dev/urandom",
                             "/proc", "/sys/devices/system/cpu"})
        rules.emplace_back(file, read);
    rules.emplace_back("/dev/null", kLandlockReadFile | kLandlockWriteFile | (abi >= 3 ? kLandlockTruncate : 0));
    for (const std::string &path : spec.m_ReadOnlyPaths) // as bubblewrap's read-only mounts: run too
        rules.emplace_back(path, read | kLandlockExecute);
    rules.emplace_back(program, kLandlockReadFile | kLandlockExecute);
    if (!spec.m_WritableDir.empty())
        rules.emplace_back(spec.m_WritableDir, all);

    plan.m_LandlockAbi = abi;
    plan.m_LandlockHandledFs = all;
    plan.m_LandlockHandledNet = abi >= 4 ? kLandlockBindTcp | kLandlockConnectTcp : 0;
    plan.m_LandlockScoped = abi >= 6 ? kLandlockScopeAbstractUnixSocket | kLandlockScopeSignal : 0;
    storage.m_LandlockPaths.clear();
    for (const auto &rule : rules)
        storage.m_LandlockPaths.push_back(rule.first);
    for (size_t i = 0; i < rules.size(); i++)
        plan.m_LandlockRules.push_back({storage.m_LandlockPaths[i].c_str(), rules[i].second});
}

// The Landlock ABI a run of this spec gets: 0 with bubblewrap (which shows it only
// what it may see), where the spec does not allow it or the kernel has none.
int landlockAbiFor(const SandboxSpec &spec, bool useBwrap)
{
    if (useBwrap || !spec.m_AllowLandlock)
        return 0;
    const int abi = landlockProbe().m_Abi;
    return spec.m_LandlockAbiAtMost > 0 ? std::min(abi, spec.m_LandlockAbiAtMost) : abi;
}

// bwrap arguments: the host's /usr and its merged-usr links, /proc, /dev, a private
// /tmp, the given paths, and a read-only root.
std::vector<std::string> bubblewrapArgs(const SandboxSpec &spec, const std::string &program)
{
    std::vector<std::string> args = {findBubblewrap(), "--unshare-all", "--die-with-parent",
                                     "--new-session",  "--cap-drop",    "ALL",
                                     "--ro-bind",      "/usr",          "/usr"};
    for (const char *top : {"/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"}) {
        struct stat st
        {};
        if (lstat(top, &st) != 0)
            continue;
        if (S_ISLNK(st.st_mode)) {
            char target[4096];
            const ssize_t n = readlink(top, target, sizeof target - 1);
            if (n > 0)
                args.insert(args.end(), {"--symlink", std::string(target, size_t(n)), top});
        } else if (S_ISDIR(st.st_mode)) {
            args.insert(args.end(), {"--ro-bind", top, top});
        }
    }
    args.insert(args.end(),
                {"--proc", "/proc", "--dev", "/dev", "--size",
                 std::to_string(std::max<size_t>(spec.m_Limits.m_MaxFileBytes, 1 << 20)), "--tmpfs", "/tmp"});
    for (const std::string &path : spec.m_ReadOnlyPaths)
        args.insert(args.end(), {"--ro-bind", path, path});
    if (program.compare(0, 5, "/usr/") != 0)
        args.insert(args.end(), {"--ro-bind", program, program});
    if (!spec.m_WritableDir.empty())
        args.insert(args.end(), {"--bind", spec.m_WritableDir, spec.m_WritableDir, "--chdir", spec.m_WritableDir});
    else
        args.insert(args.end(), {"--chdir", "/"});
    args.insert(args.end(), {"--remount-ro", "/", "--", program});
    args.insert(args.end(), spec.m_Argv.begin() + 1, spec.m_Argv.end());
    return args;
}

// A few defaults, each replaced by an entry of spec.m_Environment with the same name.
// Under Landlock, TMPDIR is the writable folder (where it has one), the only place the
// run may write.
std::vector<std::string> sandboxEnvironment(const SandboxSpec &spec, bool landlock)
{
    const std::vector<std::string> defaults = {
        "PATH=/usr/bin:/bin", "LANG=C.UTF-8", "TMPDIR=/tmp",
        "HOME=" + (spec.m_WritableDir.empty() ? std::string("/tmp") : spec.m_WritableDir)};
    std::vector<std::string> env;
    for (const std::string &entry : defaults) {
        const std::string name = entry.substr(0, entry.find('=') + 1);
        const auto sameName = [&](const std::string &given) { return given.compare(0, name.size(), name) == 0; };
        const bool replaced = std::any_of(spec.m_Environment.begin(), spec.m_Environment.end(), sameName);
        if (!replaced)
            env.push_back(entry);
    }
    env.insert(env.end(), spec.m_Environment.begin(), spec.m_Environment.end());
    if (landlock && !spec.m_WritableDir.empty()) {
        env.erase(std::remove_if(env.begin(), env.end(),
                                 [](const std::string &entry) { return entry.compare(0, 7, "TMPDIR=") == 0; }),
                  env.end());
        env.push_back("TMPDIR=" + spec.m_WritableDir);
    }
    return env;
}

rlim_t toRlimit(double seconds) { return seconds > 0 ? rlim_t(std::ceil(seconds)) : RLIM_INFINITY; }
rlim_t toRlimit(size_t bytes) { return bytes > 0 ? rlim_t(bytes) : RLIM_INFINITY; }

void fillPlan(ChildPlan &plan, PlanStorage &storage, const SandboxSpec &spec, bool useBwrap, const std::string &program)
{
    const int landlockAbi = landlockAbiFor(spec, useBwrap);
    storage.m_Argv = useBwrap ? bubblewrapArgs(spec, program) : spec.m_Argv;
    storage.m_ExecPath = useBwrap ? storage.m_Argv[0] : program;
    storage.m_Env = sandboxEnvironment(spec, landlockAbi > 0);
    if (landlockAbi > 0)
        planLandlock(plan, storage, spec, program, landlockAbi);
    if (!useBwrap && !spec.m_WritableDir.empty())
        storage.m_ChdirPath = spec.m_WritableDir;

    plan.m_ExecPath = storage.m_ExecPath.c_str();
    for (std::string &arg : storage.m_Argv)
        plan.m_Argv.push_back(arg.data());
    plan.m_Argv.push_back(nullptr);
    for (std::string &var : storage.m_Env)
        plan.m_Envp.push_back(var.data());
    plan.m_Envp.push_back(nullptr);
    plan.m_ChdirPath = storage.m_ChdirPath.c_str();

    const SandboxLimits &limits = spec.m_Limits;
    plan.m_CpuSoft = toRlimit(limits.m_CpuSeconds);
    plan.m_AddressSpace = toRlimit(limits.m_MemoryBytes);
    plan.m_FileSize = toRlimit(limits.m_MaxFileBytes);
    plan.m_ChangeUser = runningAsRoot();
    plan.m_Uid = kSandboxUidBase + static_cast<uid_t>(gettid());
    plan.m_Gid = static_cast<gid_t>(sandboxGroup());
    // RLIMIT_NPROC counts all threads of the real user: the sandbox user has none yet;
    // the grader's own user already has some.
    const int existing = plan.m_ChangeUser ? 0 : countThreadsOfUser(getuid());
    plan.m_Processes = limits.m_MaxProcesses > 0 ? rlim_t(existing + limits.m_MaxProcesses) : RLIM_INFINITY;
    plan.m_CallerPid = getpid();
}

// While the program runs as the sandbox user, the writable directory belongs to it;
// afterwards the directory and everything created in it go back to the old owner.
class WritableDirOwner
{
public:
    WritableDirOwner(const std::string &dir, bool changeUser, uid_t uid, gid_t gid) : m_Dir(dir), m_SandboxUid(uid)
    {
        struct stat st
        {};
        if (dir.empty() || !changeUser || stat(dir.c_str(), &st) != 0)
            return;
        m_OldUid = st.st_uid;
        m_OldGid = st.st_gid;
        m_Changed = chown(dir.c_str(), uid, gid) == 0;
    }
    WritableDirOwner(const WritableDirOwner &) = delete;
    WritableDirOwner &operator=(const WritableDirOwner &) = delete;
    ~WritableDirOwner()
    {
        if (!m_Changed)
            return;
        static std::mutex mutex; // nftw's callback has no user argument: s_Uid, s_Gid
        std::lock_guard<std::mutex> lock(mutex);
        s_SandboxUid = m_SandboxUid;
        s_Uid = m_OldUid;
        s_Gid = m_OldGid;
        nftw(m_Dir.c_str(), restore, 32, FTW_PHYS | FTW_MOUNT);
    }

private:
    // Only what the sandbox user owns: a hard link to someone else's file stays theirs.
    static int restore(const char *path, const struct stat *st, int, FTW *)
    {
        if (st->st_uid == s_SandboxUid && lchown(path, s_Uid, s_Gid) != 0) {
            // Nothing more to do: root may still read and delete it.
        }
        return 0;
    }

    static inline uid_t s_SandboxUid = 0;
    static inline uid_t s_Uid = 0;
    static inline gid_t s_Gid = 0;
    std::string m_Dir;
    uid_t m_SandboxUid;
    uid_t m_OldUid = 0;
    gid_t m_OldGid = 0;
    bool m_Changed = false;
};

// One stream from the program, kept up to a cap: what comes after it is read, counted
// and dropped.
struct Channel
{
    Fd m_Fd;
    std::string m_Data;
    size_t m_Cap = 0;
    size_t m_Total = 0;
    bool overflowed() const { return m_Total > m_Cap; }
};

// Reads what is there; false at end of file (the fd is then closed).
bool drain(Channel &channel)
{
    char buffer[65536];
    for (;;) {
        const ssize_t n = read(channel.m_Fd.get(), buffer, sizeof buffer);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK))
            return true;
        if (n <= 0) {
            channel.m_Fd.reset();
            return false;
        }
        const size_t room = channel.m_Total < channel.m_Cap ? channel.m_Cap - channel.m_Total : 0;
        channel.m_Data.append(buffer, std::min(room, size_t(n)));
        channel.m_Total += size_t(n);
    }
}

// The caller's view of one run while it is going on.
struct Run
{
    pid_t m_Keeper = -1;
    Channel m_Output;
    Channel m_Answer;
    Channel m_Report;    // the keeper's pid_t + KeeperReport
    pid_t m_Target = -1; // from the keeper's report, once it has arrived
    Fd m_Stdin;
    std::string m_StdinData; // what was given for stdin; sent up to m_StdinSent
    size_t m_StdinSent = 0;
    bool m_StdinLast = true; // stdin ends once all is sent (a session keeps it open)
    Clock::time_point m_Start;
    bool m_TimedOut = false;
    bool m_Stopping = false;
    bool m_KeeperKilled = false;
    Clock::time_point m_StopTime;
    Clock::time_point m_ReportTime;
};

void requestStop(Run &run)
{
    if (run.m_Stopping)
        return;
    run.m_Stopping = true;
    run.m_StopTime = Clock::now();
    kill(run.m_Keeper, SIGTERM);
}

void feedStdin(Run &run)
{
    const std::string &data = run.m_StdinData;
    while (run.m_Stdin.valid() && run.m_StdinSent < data.size()) {
        const ssize_t n = send(run.m_Stdin.get(), data.data() + run.m_StdinSent, data.size() - run.m_StdinSent,
                               MSG_NOSIGNAL | MSG_DONTWAIT);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK))
            return;
        if (n < 0) { // the program closed its stdin: it does not want the rest
            run.m_Stdin.reset();
            return;
        }
        run.m_StdinSent += size_t(n);
    }
    if (run.m_StdinLast)
        run.m_Stdin.reset(); // all sent: end of file for the program
}

// The keeper has closed its report: normally after its last word, else it was killed
// (possible only when the program runs as the grader's user, without bubblewrap), and
// the target's process group goes the same way.
void keeperGone(Run &run)
{
    run.m_ReportTime = Clock::now();
    const std::string &report = run.m_Report.m_Data;
    if (report.size() >= sizeof(pid_t))
        std::memcpy(&run.m_Target, report.data(), sizeof(pid_t));
    if (report.size() != run.m_Report.m_Cap && run.m_Target > 0)
        kill(-run.m_Target, SIGKILL);
}

// The poll loop: until the keeper has reported and both streams are at end of file
// (true), or until `done` says so (false; a session's answer has come).
bool superviseRun(Run &run, const SandboxLimits &limits, const std::function<bool()> &done = nullptr)
{
    const double wallLimit = limits.m_WallSeconds > 0 ? limits.m_WallSeconds : 1e9;
    for (;;) {
        const bool reported = !run.m_Report.m_Fd.valid();
        if (reported && !run.m_Output.m_Fd.valid() && !run.m_Answer.m_Fd.valid())
            return true;
        // Streams still held open by processes the keeper could not kill: stop waiting.
        if (reported && secondsSince(run.m_ReportTime) > 2)
            return true;
        if (done && done())
            return false;
        if (!run.m_Stopping && secondsSince(run.m_Start) >= wallLimit) {
            run.m_TimedOut = true;
            requestStop(run);
        }
        if (run.m_Stopping && !reported && !run.m_KeeperKilled && secondsSince(run.m_StopTime) > 5) {
            kill(run.m_Keeper, SIGKILL); // the keeper itself no longer answers
            run.m_KeeperKilled = true;
        }

        // The open streams, and stdin while there is more to send (channel nullptr).
        pollfd fds[4];
        Channel *channels[4] = {};
        nfds_t count = 0;
        for (Channel *channel : {&run.m_Output, &run.m_Answer, &run.m_Report}) {
            if (channel->m_Fd.valid()) {
                channels[count] = channel;
                fds[count++] = {channel->m_Fd.get(), POLLIN, 0};
            }
        }
        if (run.m_Stdin.valid() && run.m_StdinSent < run.m_StdinData.size()) {
            channels[count] = nullptr;
            fds[count++] = {run.m_Stdin.get(), POLLOUT, 0};
        }
        if (poll(fds, count, 50) < 0 && errno != EINTR)
            return true;

        for (nfds_t i = 0; i < count; i++) {
            if (fds[i].revents == 0)
                continue;
            if (!channels[i]) {
                feedStdin(run);
                continue;
            }
            if (!drain(*channels[i]) && channels[i] == &run.m_Report)
                keeperGone(run);
        }
        // Printing past the cap only slows the program (the time limits see to that); an
        // answer past it is no answer.
        if (run.m_Answer.overflowed())
            requestStop(run);
    }
}

// The target's status as the program's own: bwrap reports a program killed by signal
// N as exit status 128 + N (a program that exits with such a status looks the same).
void decodeWaitStatus(SandboxResult &result, int status, bool viaBwrap)
{
    if (WIFSIGNALED(status)) {
        result.m_Status = SandboxResult::Status::Signaled;
        result.m_Signal = WTERMSIG(status);
        return;
    }
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (viaBwrap && code > 128 && code < 128 + NSIG) {
        result.m_Status = SandboxResult::Status::Signaled;
        result.m_Signal = code - 128;
        return;
    }
    result.m_Status = SandboxResult::Status::Exited;
    result.m_ExitCode = code;
}

bool mentionsOutOfMemory(const std::string &output)
{
    for (const char *phrase : {"bad_alloc", "Cannot allocate memory", "out of memory", "Out of memory"}) {
        if (output.find(phrase) != std::string::npos)
            return true;
    }
    return false;
}

// Which limit, if any, a signal death stands for.
void classifySignal(SandboxResult &result)
{
    using Status = SandboxResult::Status;
    const int sig = result.m_Signal;
    const SandboxLimits &limits = result.m_Limits;
    if (sig == SIGXCPU ||
        (sig == SIGKILL && limits.m_CpuSeconds > 0 && result.m_CpuSeconds >= std::ceil(limits.m_CpuSeconds) - 0.05))
        result.m_Status = Status::CpuLimit;
    else if (sig == SIGXFSZ)
        result.m_Status = Status::FileLimit;
    else if ((sig == SIGABRT || sig == SIGSEGV || sig == SIGBUS) && limits.m_MemoryBytes > 0 &&
             mentionsOutOfMemory(result.m_Output))
        result.m_Status = Status::MemoryLimit;
}

std::string firstLine(const std::string &text) { return text.substr(0, text.find('\n')); }

void classify(SandboxResult &result, const Run &run, const KeeperReport &report, bool viaBwrap)
{
    using Status = SandboxResult::Status;
    result.m_CpuSeconds = report.m_CpuSeconds;
    result.m_StrayProcesses = report.m_Stray != 0;
    if (report.m_HaveStatus)
        decodeWaitStatus(result, report.m_WaitStatus, viaBwrap);
    if (run.m_Answer.overflowed()) {
        result.m_Status = Status::AnswerLimit;
    } else if (run.m_TimedOut) {
        result.m_Status = Status::TimedOut;
    } else if (!report.m_HaveStatus && run.m_Target > 0) {
        // Only possible when the program runs as the grader's own user, without
        // bubblewrap: it killed the process that supervised it.
        result.m_Status = Status::Signaled;
        result.m_Signal = SIGKILL;
        result.m_Error = "the sandbox's supervising process was killed";
    } else if (!report.m_HaveStatus) {
        result.m_Status = Status::StartFailed;
        result.m_Error =
            report.m_Errno ? errnoText("fork", report.m_Errno) : "the sandbox's supervising process ended early";
    } else if (result.m_Status == Status::Signaled) {
        classifySignal(result);
    } else if (viaBwrap && result.m_ExitCode == 1 && result.m_Output.compare(0, 7, "bwrap: ") == 0) {
        result.m_Status = Status::StartFailed;
        result.m_Error = firstLine(result.m_Output);
    }
}

SandboxResult startFailed(const SandboxLimits &limits, bool useBwrap, const std::string &why)
{
    SandboxResult result;
    result.m_Limits = limits;
    result.m_UsedBubblewrap = useBwrap;
    result.m_Status = SandboxResult::Status::StartFailed;
    result.m_Error = why;
    return result;
}

bool makePipe(FdPair &pair, bool parentReads)
{
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0)
        return false;
    pair.m_Parent.reset(parentReads ? fds[0] : fds[1]);
    pair.m_Child.reset(parentReads ? fds[1] : fds[0]);
    return fcntl(pair.m_Parent.get(), F_SETFL, O_NONBLOCK) == 0;
}

bool makeStdinSocket(FdPair &pair)
{
    int fds[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
        return false;
    pair.m_Parent.reset(fds[0]);
    pair.m_Child.reset(fds[1]);
    return true;
}

// The target's start error, if it wrote one.
std::string readStartError(int fd)
{
    StartError error;
    const ssize_t n = read(fd, &error, sizeof error);
    if (n != ssize_t(sizeof error))
        return "";
    return std::string(sandbox_child::startStepName(error.m_Step)) + ": " + std::strerror(error.m_Errno);
}

void cutNote(SandboxResult &result)
{
    if (result.outputCut())
        result.m_Output += "\n[output cut: " + std::to_string(result.m_OutputBytes) + " bytes printed, the first " +
                           formatBytes(result.m_Limits.m_MaxOutputBytes) + " kept]\n";
}

// The pipes of one run: the caller's ends and the program's.
struct RunPipes
{
    FdPair m_Stdin, m_Output, m_Answer, m_StartError, m_Report;

    bool create(bool withAnswer)
    {
        return makeStdinSocket(m_Stdin) && makePipe(m_Output, true) && (!withAnswer || makePipe(m_Answer, true)) &&
               makePipe(m_StartError, true) && makePipe(m_Report, true);
    }
    void giveToChild(ChildPlan &plan) const
    {
        plan.m_StdinFd = m_Stdin.m_Child.get();
        plan.m_OutputFd = m_Output.m_Child.get();
        plan.m_AnswerFd = m_Answer.m_Child.valid() ? m_Answer.m_Child.get() : -1;
        plan.m_StartErrorFd = m_StartError.m_Child.get();
        plan.m_ReportFd = m_Report.m_Child.get();
    }
    void closeChildEnds()
    {
        for (FdPair *pair : {&m_Stdin, &m_Output, &m_Answer, &m_StartError, &m_Report})
            pair->m_Child.reset();
    }
};

// Forks the keeper; the caller supervises the run.
bool launch(Run &run, RunPipes &pipes, const ChildPlan &plan, const SandboxSpec &spec)
{
    run.m_Start = Clock::now();
    run.m_Keeper = fork();
    if (run.m_Keeper == 0)
        sandbox_child::keeperMain(plan);
    if (run.m_Keeper < 0)
        return false;
    pipes.closeChildEnds();

    run.m_Output.m_Fd = std::move(pipes.m_Output.m_Parent);
    run.m_Output.m_Cap = spec.m_Limits.m_MaxOutputBytes;
    run.m_Answer.m_Fd = std::move(pipes.m_Answer.m_Parent);
    run.m_Answer.m_Cap = spec.m_Limits.m_MaxAnswerBytes;
    run.m_Report.m_Fd = std::move(pipes.m_Report.m_Parent);
    run.m_Report.m_Cap = sizeof(pid_t) + sizeof(KeeperReport);
    run.m_Stdin = std::move(pipes.m_Stdin.m_Parent);
    return true;
}

SandboxResult finish(const Run &run, const SandboxSpec &spec, bool useBwrap, int startErrorFd)
{
    SandboxResult result;
    result.m_Limits = spec.m_Limits;
    result.m_UsedBubblewrap = useBwrap;
    result.m_WallSeconds = secondsSince(run.m_Start);
    result.m_Output = run.m_Output.m_Data;
    result.m_OutputBytes = run.m_Output.m_Total;
    result.m_Answer = run.m_Answer.m_Data;
    result.m_LandlockAbi = landlockAbiFor(spec, useBwrap);
    KeeperReport report;
    if (run.m_Report.m_Data.size() == run.m_Report.m_Cap)
        std::memcpy(&report, run.m_Report.m_Data.data() + sizeof(pid_t), sizeof report);
    classify(result, run, report, useBwrap);
    const std::string error = readStartError(startErrorFd);
    if (!error.empty() && !run.m_TimedOut) {
        result.m_Status = SandboxResult::Status::StartFailed;
        result.m_Error = error;
    }
    cutNote(result);
    return result;
}

// One run from its start to its end: runSandboxed sends all of stdin at once, a
// SandboxSession request after request.
class LiveRun
{
public:
    // How long a session's program may take to end after its stdin has, when the
    // session is dropped without asking for its result.
    static constexpr double kGraceSeconds = 1;

    LiveRun() = default;
    LiveRun(const LiveRun &) = delete;
    LiveRun &operator=(const LiveRun &) = delete;
    ~LiveRun()
    {
        if (m_Started && !m_Ended)
            finish(kGraceSeconds);
    }

    // False when it could not start: result() says why.
    bool start(const SandboxSpec &given, bool useBwrap, bool keepStdinOpen)
    {
        m_UseBwrap = useBwrap;
        const SandboxLimits &limits = given.m_Limits;
        if (given.m_Argv.empty())
            return failed(startFailed(limits, useBwrap, "no program given"));
        const std::string found = resolveProgram(given.m_Argv[0]);
        if (found.empty())
            return failed(startFailed(limits, useBwrap, "no executable program '" + given.m_Argv[0] + "'"));
        const std::string program = stagedForSandbox(found);
        if (program.empty())
            return failed(startFailed(limits, useBwrap,
                                      sandboxCannotReach(found, true) + "; and it could not be copied where "
                                                                        "the sandbox's user can run it"));
        m_Spec = withAbsolutePaths(given);
        const std::string hidden = pathHiddenFromSandboxUser(m_Spec);
        if (!hidden.empty())
            return failed(startFailed(limits, useBwrap, hidden));

        fillPlan(m_Plan, m_Storage, m_Spec, useBwrap, program);
        if (!m_Pipes.create(m_Spec.m_AnswerPipe))
            return failed(startFailed(limits, useBwrap, errnoText("creating pipes", errno)));
        m_Pipes.giveToChild(m_Plan);
        m_Owner.emplace(m_Spec.m_WritableDir, m_Plan.m_ChangeUser, m_Plan.m_Uid, m_Plan.m_Gid);
        if (!launch(m_Run, m_Pipes, m_Plan, m_Spec)) {
            m_Owner.reset();
            return failed(startFailed(limits, useBwrap, errnoText("fork", errno)));
        }
        m_Started = true;
        m_Run.m_StdinLast = !keepStdinOpen;
        send(given.m_Stdin);
        return true;
    }

    void send(const std::string &bytes)
    {
        m_Run.m_StdinData.append(bytes);
        feedStdin(m_Run);
    }

    // Supervises until done() (false) or the end of the run (true).
    bool supervise(const std::function<bool()> &done) { return m_Ended || superviseRun(m_Run, m_Spec.m_Limits, done); }

    // Kills the run, which then counts as timed out.
    void timeOut()
    {
        m_Run.m_TimedOut = true;
        requestStop(m_Run);
    }

    Run &run() { return m_Run; }
    bool ended() const { return m_Ended; }

    // Ends stdin, supervises the run to its end and says how it went. With a grace, the
    // run is killed when it has not ended that many seconds later.
    const SandboxResult &finish(double graceSeconds = 0)
    {
        if (m_Ended)
            return m_Result;
        m_Run.m_StdinLast = true;
        feedStdin(m_Run);
        const Clock::time_point start = Clock::now();
        superviseRun(m_Run, m_Spec.m_Limits, [&] {
            if (graceSeconds > 0 && secondsSince(start) > graceSeconds)
                requestStop(m_Run); // once: it does nothing while the run is stopping
            return false;
        });
        while (waitpid(m_Run.m_Keeper, nullptr, 0) < 0 && errno == EINTR) {
        }
        m_Owner.reset();
        if (m_Plan.m_ChangeUser && !m_UseBwrap)
            removeFilesOfUser(m_Plan.m_Uid);
        m_Result = ::finish(m_Run, m_Spec, m_UseBwrap, m_Pipes.m_StartError.m_Parent.get());
        m_Ended = true;
        return m_Result;
    }

    const SandboxResult &result() const { return m_Result; }

private:
    bool failed(SandboxResult result)
    {
        m_Result = std::move(result);
        m_Ended = true;
        return false;
    }

    SandboxSpec m_Spec;
    bool m_UseBwrap = false;
    ChildPlan m_Plan;
    PlanStorage m_Storage;
    RunPipes m_Pipes;
    Run m_Run;
    std::optional<WritableDirOwner> m_Owner;
    bool m_Started = false;
    bool m_Ended = false;
    SandboxResult m_Result;
};

SandboxResult runWith(const SandboxSpec &given, bool useBwrap)
{
    LiveRun run;
    if (!run.start(given, useBwrap, false))
        return run.result();
    return run.finish();
}

struct BubblewrapProbe
{
    bool m_Works = false;
    std::string m_Reason;
};

const BubblewrapProbe &bubblewrapProbe()
{
    static BubblewrapProbe probe;
    static std::once_flag once;
    std::call_once(once, [] {
        const char *setting = std::getenv("RAYLAB_SANDBOX");
        if (setting && std::string(setting) == "rlimits") {
            probe.m_Reason = "turned off by RAYLAB_SANDBOX=rlimits";
            return;
        }
        if (setting && std::string(setting) == "bubblewrap" && !findBubblewrap().empty()) {
            probe.m_Works = true; // found to work by the process that started this one
            return;
        }
        if (findBubblewrap().empty()) {
            probe.m_Reason = "bwrap is not installed (Debian package bubblewrap)";
            return;
        }
        SandboxSpec spec;
        spec.m_Argv = {"true"};
        spec.m_Limits.m_WallSeconds = 10;
        const SandboxResult result = runWith(spec, true);
        probe.m_Works = result.exitedCleanly();
        if (!probe.m_Works) {
            const std::string line = firstLine(result.m_Output);
            probe.m_Reason = !line.empty() ? line : "running /bin/true in it " + result.describe();
        }
    });
    return probe;
}

// ---------------------------------------------------------------------------
// describe()

struct SignalInfo
{
    int m_Signal;
    const char *m_Name;
    const char *m_Meaning;
    bool m_Crash;
};

const SignalInfo kSignals[] = {
    {SIGSEGV, "SIGSEGV", "segmentation fault: an invalid memory access", true},
    {SIGBUS, "SIGBUS", "bus error: an invalid memory access", true},
    {SIGFPE, "SIGFPE", "arithmetic error, e.g. an integer division by zero", true},
    {SIGILL, "SIGILL", "illegal instruction", true},
    {SIGABRT, "SIGABRT", "abort: a failed assertion, an uncaught exception or a corrupted heap", true},
    {SIGTRAP, "SIGTRAP", "trace trap", true},
    {SIGSYS, "SIGSYS", "bad system call", true},
    {SIGKILL, "SIGKILL", "killed", false},
    {SIGTERM, "SIGTERM", "terminated", false},
    {SIGPIPE, "SIGPIPE", "broken pipe", false},
};

std::string describeSignal(int sig)
{
    for (const SignalInfo &info : kSignals) {
        if (info.m_Signal == sig)
            return std::string(info.m_Crash ? "crashed with " : "was killed by ") + info.m_Name + " (" +
                   info.m_Meaning + ")";
    }
    const char *abbrev = sigabbrev_np(sig);
    const char *text = strsignal(sig);
    return "was killed by " + (abbrev ? "SIG" + std::string(abbrev) : "signal " + std::to_string(sig)) + " (" +
           (text ? text : "unknown signal") + ")";
}

} // namespace

std::string SandboxResult::describe() const
{
    switch (m_Status) {
    case Status::Exited:
        return m_ExitCode == 0 ? "exited normally" : "exited with status " + std::to_string(m_ExitCode);
    case Status::Signaled:
        return describeSignal(m_Signal);
    case Status::TimedOut:
        return "killed after " + formatSeconds(m_Limits.m_WallSeconds) + " (wall-clock limit)";
    case Status::CpuLimit:
        return "killed after using " + formatSeconds(std::ceil(m_Limits.m_CpuSeconds)) +
               " of CPU time (CPU time limit)";
    case Status::MemoryLimit:
        return "exceeded the memory limit of " + formatBytes(m_Limits.m_MemoryBytes);
    case Status::AnswerLimit:
        return "killed for answering more than " + formatBytes(m_Limits.m_MaxAnswerBytes) + " (answer size limit)";
    case Status::FileLimit:
        return "killed for writing a file larger than " + formatBytes(m_Limits.m_MaxFileBytes) + " (file size limit)";
    case Status::StartFailed:
        return "could not be started: " + m_Error;
    }
    return "ended in an unknown way";
}

bool sandboxChangesUser() { return runningAsRoot(); }

int processLimitFor(int own)
{
    constexpr int kSharedUserRoom = 256;
    return runningAsRoot() ? own : own + kSharedUserRoom;
}

unsigned sandboxGroup()
{
    static const gid_t group = [] {
        const char *given = std::getenv("RAYLAB_SANDBOX_GID");
        if (given && *given) {
            char *end = nullptr;
            const unsigned long value = std::strtoul(given, &end, 10);
            if (*end == '\0' && value >= kSandboxGidBase && value < kSandboxGidBase + (1u << 24))
                return static_cast<gid_t>(value);
        }
        return kSandboxGidBase + static_cast<gid_t>(getpid());
    }();
    return group;
}

std::string sandboxGroupEnvironment() { return "RAYLAB_SANDBOX_GID=" + std::to_string(sandboxGroup()); }

bool openToSandboxGroup(const std::string &dir)
{
    if (!runningAsRoot())
        return true;
    return chown(dir.c_str(), 0, static_cast<gid_t>(sandboxGroup())) == 0 && chmod(dir.c_str(), 0750) == 0;
}

std::string sandboxCannotReach(const std::string &path, bool exec)
{
    if (!runningAsRoot())
        return "";
    // What the sandbox's user may do with a file: the group's bits when it is the
    // sandbox group's, else the others' (the user itself owns nothing).
    const auto allowed = [](const struct stat &st, mode_t groupBit, mode_t otherBit) {
        return (st.st_mode & (st.st_gid == static_cast<gid_t>(sandboxGroup()) ? groupBit : otherBit)) != 0;
    };
    struct stat st
    {};
    for (size_t slash = path.find('/', 1); slash != std::string::npos; slash = path.find('/', slash + 1)) {
        const std::string dir = path.substr(0, slash);
        if (stat(dir.c_str(), &st) == 0 && !allowed(st, S_IXGRP, S_IXOTH))
            return "the sandbox's user cannot reach " + path + ": " + dir + " is not open to other users (chmod o+x)";
    }
    if (stat(path.c_str(), &st) == 0 && !S_ISDIR(st.st_mode) &&
        !(exec ? allowed(st, S_IXGRP, S_IXOTH) : allowed(st, S_IRGRP, S_IROTH)))
        return "the sandbox's user may not " + std::string(exec ? "run " : "read ") + path + " (chmod o+" +
               (exec ? "x" : "r") + ")";
    return "";
}

std::string sandboxTempDir()
{
    const char *tmp = std::getenv("TMPDIR");
    std::vector<std::string> candidates = {"/tmp", "/var/tmp", "/dev/shm"};
    if (tmp && *tmp == '/')
        candidates.insert(candidates.begin(), tmp);
    for (const std::string &dir : candidates) {
        struct stat st
        {};
        if (stat(dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode) && sandboxCannotReach(dir + "/x", false).empty())
            return dir;
    }
    return "/tmp";
}

std::string stagedForSandbox(const std::string &program)
{
    if (sandboxCannotReach(program, true).empty())
        return program;
    static StagingArea area;
    return area.copyOf(program);
}

SandboxResult runSandboxed(const SandboxSpec &spec)
{
    return runWith(spec, spec.m_AllowBubblewrap && bubblewrapAvailable());
}

struct SandboxSession::State
{
    LiveRun m_Run;
};

SandboxSession::SandboxSession(const SandboxSpec &spec) : m_State(std::make_unique<State>())
{
    SandboxSpec withAnswer = spec;
    withAnswer.m_AnswerPipe = true;
    withAnswer.m_Stdin.clear();
    m_State->m_Run.start(withAnswer, spec.m_AllowBubblewrap && bubblewrapAvailable(), true);
}

SandboxSession::~SandboxSession() = default;

SandboxSession::Exchange SandboxSession::exchange(const std::string &request,
                                                  const std::function<size_t(const std::string &)> &answerLength,
                                                  double wallSeconds, std::string &answer)
{
    LiveRun &live = m_State->m_Run;
    answer.clear();
    if (live.ended())
        return Exchange::Ended;
    Run &run = live.run();
    live.send(request);
    const Clock::time_point start = Clock::now();
    bool timedOut = false;
    const bool ended = live.supervise([&] {
        if (timedOut)
            return false; // being killed: on to the end
        const size_t length = answerLength(run.m_Answer.m_Data);
        if (length > 0 && run.m_Answer.m_Data.size() >= length)
            return true;
        if (secondsSince(start) >= wallSeconds) {
            timedOut = true;
            live.timeOut();
        }
        return false;
    });
    answer.swap(run.m_Answer.m_Data);
    run.m_Answer.m_Data.clear();
    if (!ended)
        return Exchange::Answered;
    live.finish();
    return timedOut ? Exchange::TimedOut : Exchange::Ended;
}

const std::string &SandboxSession::output() const
{
    LiveRun &live = m_State->m_Run;
    return live.ended() ? live.result().m_Output : live.run().m_Output.m_Data;
}

size_t SandboxSession::outputBytes() const
{
    LiveRun &live = m_State->m_Run;
    return live.ended() ? live.result().m_OutputBytes : live.run().m_Output.m_Total;
}

bool SandboxSession::ended() const { return m_State->m_Run.ended(); }

const SandboxResult &SandboxSession::result() { return m_State->m_Run.finish(); }

bool bubblewrapAvailable() { return bubblewrapProbe().m_Works; }

std::string sandboxEnvironmentSetting()
{
    return std::string("RAYLAB_SANDBOX=") + (bubblewrapAvailable() ? "bubblewrap" : "rlimits");
}

std::string bubblewrapUnavailableReason() { return bubblewrapProbe().m_Reason; }

int landlockAbi() { return landlockProbe().m_Abi; }

std::string landlockUnavailableReason() { return landlockProbe().m_Reason; }

std::string isolationDescription()
{
    std::ostringstream text;
    const int abi = landlockAbi();
    if (bubblewrapAvailable())
        text << "bubblewrap: no network, own PID/IPC/UTS/mount namespaces, only /usr and the program "
                "visible (read-only), private /tmp; ";
    else if (abi > 0)
        text << "rlimits + Landlock ABI " << abi << " (bubblewrap unavailable: " << bubblewrapUnavailableReason()
             << "): reads and runs only /usr and the system's libraries, reads only the files it is given, writes "
                "only its own folder, "
             << (abi >= 4 ? "no TCP connect or bind" : "network open (TCP rules need Landlock ABI 4)")
             << (abi >= 6 ? ", signals no process outside its run" : "") << "; ";
    else
        text << "rlimits only (no Landlock: " << landlockUnavailableReason()
             << "; bubblewrap unavailable: " << bubblewrapUnavailableReason() << "): no network isolation, "
             << (runningAsRoot() ? "files readable by any user are visible; "
                                 : "files readable by the grader's user are visible, and the grader's "
                                   "processes can be signalled; ");
    text << (runningAsRoot() ? "runs as a throwaway unprivileged user id" : "runs as the grader's user");
    return text.str();
}

std::string sandboxDescription(const SandboxLimits &limits)
{
    std::ostringstream text;
    const std::string isolation = isolationDescription();
    text << isolation.substr(0, isolation.rfind("; ") + 2);
    text << "rlimits: " << formatSeconds(limits.m_CpuSeconds) << " CPU, "
         << (limits.m_MemoryBytes ? formatBytes(limits.m_MemoryBytes) : std::string("unlimited")) << " address space, "
         << limits.m_MaxProcesses << " processes, " << formatBytes(limits.m_MaxFileBytes) << " per file; "
         << formatSeconds(limits.m_WallSeconds) << " wall clock, the first " << formatBytes(limits.m_MaxOutputBytes)
         << " of its output kept; "
         << (runningAsRoot() ? "runs as a throwaway unprivileged user id" : "runs as the grader's user");
    return text.str();
}
