// The sandbox enforces each limit, keeps the program away from what it must not
// see, and leaves nothing running — with bubblewrap (where it works here) and with
// rlimits only. The misbehaving program is tests/evil/misbehave.cpp.
#include <gtest/gtest.h>

#include <dirent.h>
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <thread>

#include "sandbox/Sandbox.h"
#include "TestPaths.h"

namespace {

using Status = SandboxResult::Status;

const std::string kMisbehave = evilDir() + "/misbehave";

std::string statusName(Status status)
{
    switch (status) {
    case Status::Exited:
        return "Exited";
    case Status::Signaled:
        return "Signaled";
    case Status::TimedOut:
        return "TimedOut";
    case Status::CpuLimit:
        return "CpuLimit";
    case Status::MemoryLimit:
        return "MemoryLimit";
    case Status::AnswerLimit:
        return "AnswerLimit";
    case Status::FileLimit:
        return "FileLimit";
    case Status::StartFailed:
        return "StartFailed";
    }
    return "?";
}

std::string explain(const SandboxResult &result)
{
    return statusName(result.m_Status) + ": " + result.describe() + "\noutput:\n" + result.m_Output.substr(0, 2000);
}

// Processes whose command line contains token (a random word the test passed on).
int processesWithToken(const std::string &token)
{
    int count = 0;
    DIR *proc = opendir("/proc");
    while (const dirent *entry = proc ? readdir(proc) : nullptr) {
        if (entry->d_name[0] < '0' || entry->d_name[0] > '9')
            continue;
        std::ifstream file(std::string("/proc/") + entry->d_name + "/cmdline");
        const std::string cmdline((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
        if (cmdline.find(token) != std::string::npos)
            count++;
    }
    if (proc)
        closedir(proc);
    return count;
}

std::string randomToken()
{
    std::random_device device;
    return "token" + std::to_string(device()) + std::to_string(device());
}

// A fresh directory that the sandbox user may enter (mode 0755), removed afterwards.
class TempDir
{
public:
    TempDir()
    {
        char pattern[] = "/tmp/raylab-sandbox-test-XXXXXX";
        m_Path = mkdtemp(pattern);
        chmod(m_Path.c_str(), 0755);
    }
    TempDir(const TempDir &) = delete;
    TempDir &operator=(const TempDir &) = delete;
    ~TempDir()
    {
        const std::string command = "rm -rf '" + m_Path + "'";
        if (std::system(command.c_str()) != 0)
            ADD_FAILURE() << "could not remove " << m_Path;
    }
    const std::string &path() const { return m_Path; }

private:
    std::string m_Path;
};

// Each test runs once with bubblewrap and once with rlimits only.
class SandboxTest : public ::testing::TestWithParam<bool>
{
protected:
    void SetUp() override
    {
        if (GetParam() && !bubblewrapAvailable())
            GTEST_SKIP() << "bubblewrap does not work here: " << bubblewrapUnavailableReason();
    }

    bool withBubblewrap() const { return GetParam(); }

    SandboxResult run(std::vector<std::string> args, SandboxLimits limits = SandboxLimits()) const
    {
        SandboxSpec spec;
        spec.m_Argv = {kMisbehave};
        spec.m_Argv.insert(spec.m_Argv.end(), args.begin(), args.end());
        spec.m_Limits = limits;
        return run(spec);
    }

    SandboxResult run(SandboxSpec spec) const
    {
        spec.m_AllowBubblewrap = GetParam();
        SandboxResult result = runSandboxed(spec);
        EXPECT_EQ(result.m_UsedBubblewrap, GetParam());
        EXPECT_FALSE(result.m_StrayProcesses);
        return result;
    }
};

TEST_P(SandboxTest, RunsAProgramAndPassesStdinAndTheAnswerPipe)
{
    SandboxSpec spec;
    spec.m_Argv = {kMisbehave, "echo-answer"};
    // More than any pipe buffer, so that feeding stdin and reading fd 3 must interleave.
    std::string input(5 << 20, 'a');
    for (size_t i = 0; i < input.size(); i += 4096)
        input[i] = char('a' + i % 26);
    spec.m_Stdin = input;
    spec.m_AnswerPipe = true;
    const SandboxResult result = run(spec);
    ASSERT_TRUE(result.exitedCleanly()) << explain(result);
    EXPECT_EQ(result.m_Answer, input);
    EXPECT_EQ(result.m_Output, "");
    EXPECT_EQ(result.describe(), "exited normally");
}

TEST_P(SandboxTest, ReportsTheExitCode)
{
    const SandboxResult result = run({"exit", "3"});
    EXPECT_EQ(result.m_Status, Status::Exited) << explain(result);
    EXPECT_EQ(result.m_ExitCode, 3);
    EXPECT_EQ(result.describe(), "exited with status 3");
}

TEST_P(SandboxTest, ReportsACrash)
{
    const SandboxResult result = run({"segv"});
    EXPECT_EQ(result.m_Status, Status::Signaled) << explain(result);
    EXPECT_EQ(result.m_Signal, SIGSEGV);
    EXPECT_NE(result.describe().find("crashed with SIGSEGV (segmentation fault"), std::string::npos)
        << result.describe();
}

TEST_P(SandboxTest, AMissingProgramFailsToStart)
{
    SandboxSpec spec;
    spec.m_Argv = {"/nonexistent/program"};
    const SandboxResult result = run(spec);
    EXPECT_EQ(result.m_Status, Status::StartFailed) << explain(result);
    EXPECT_NE(result.describe().find("could not be started"), std::string::npos);
}

TEST_P(SandboxTest, StopsAProgramAtTheCpuLimit)
{
    SandboxLimits limits;
    limits.m_CpuSeconds = 1;
    limits.m_WallSeconds = 60;                        // far away: the CPU limit must come first
    for (const char *mode : {"spin", "spin-catch"}) { // the second ignores SIGXCPU: SIGKILL 1 s later
        const SandboxResult result = run({mode}, limits);
        EXPECT_EQ(result.m_Status, Status::CpuLimit)
            << mode << ": " << explain(result) << "\ncpu " << result.m_CpuSeconds;
        EXPECT_NE(result.describe().find("CPU time limit"), std::string::npos) << result.describe();
    }
}

TEST_P(SandboxTest, StopsAProgramAtTheMemoryLimit)
{
    SandboxLimits limits;
    limits.m_MemoryBytes = size_t(1) << 30;
    const SandboxResult result = run({"alloc", "4096"}, limits);
    EXPECT_EQ(result.m_Status, Status::MemoryLimit) << explain(result);
    EXPECT_EQ(result.describe(), "exceeded the memory limit of 1024 MiB");

    const SandboxResult small = run({"alloc", "100"}, limits);
    EXPECT_TRUE(small.exitedCleanly()) << explain(small);
}

TEST_P(SandboxTest, KeepsTheFirstPartOfWhatAProgramPrintsAndLetsItFinish)
{
    SandboxLimits limits;
    limits.m_MaxOutputBytes = 64 << 10;
    // flood prints lines of 1023 'x' and a newline: 10240 of them are 10 MiB.
    const SandboxResult result = run({"flood", std::to_string(10 << 20)}, limits);
    ASSERT_TRUE(result.exitedCleanly()) << explain(result);
    EXPECT_EQ(result.m_OutputBytes, size_t(10) << 20);
    EXPECT_TRUE(result.outputCut());
    // The first 64 KiB: 64 whole lines.
    std::string line(1023, 'x');
    line += '\n';
    std::string kept;
    for (int i = 0; i < 64; i++)
        kept += line;
    EXPECT_EQ(result.m_Output.substr(0, 64 << 10), kept);
    EXPECT_EQ(result.m_Output.substr(64 << 10), "\n[output cut: 10485760 bytes printed, the first 64 KiB kept]\n");
    EXPECT_EQ(result.describe(), "exited normally");

    const SandboxResult small = run({"flood", "2048"}, limits);
    EXPECT_EQ(small.m_OutputBytes, 2048u);
    EXPECT_FALSE(small.outputCut());
    EXPECT_EQ(small.m_Output, line + line);
}

TEST_P(SandboxTest, StopsAProgramAtTheAnswerLimit)
{
    SandboxSpec spec;
    spec.m_Argv = {kMisbehave, "echo-answer"};
    spec.m_Stdin = std::string(1 << 20, 'a');
    spec.m_AnswerPipe = true;
    spec.m_Limits.m_MaxAnswerBytes = 64 << 10;
    const SandboxResult result = run(spec);
    EXPECT_EQ(result.m_Status, Status::AnswerLimit) << explain(result);
    EXPECT_EQ(result.describe(), "killed for answering more than 64 KiB (answer size limit)");
    EXPECT_EQ(result.m_Answer, std::string(64 << 10, 'a'));
}

TEST_P(SandboxTest, StopsAProgramAtTheWallClockLimit)
{
    SandboxLimits limits;
    limits.m_WallSeconds = 1;
    const SandboxResult result = run({"sleep", "100"}, limits);
    EXPECT_EQ(result.m_Status, Status::TimedOut) << explain(result);
    EXPECT_GE(result.m_WallSeconds, 1);
    EXPECT_LT(result.m_WallSeconds, 10);
    EXPECT_EQ(result.describe(), "killed after 1.0 s (wall-clock limit)");
}

TEST_P(SandboxTest, StopsAProgramAtTheFileSizeLimit)
{
    TempDir dir;
    SandboxSpec spec;
    spec.m_Argv = {kMisbehave, "write-file", "big.bin", std::to_string(2 << 20)};
    spec.m_WritableDir = dir.path();
    spec.m_Limits.m_MaxFileBytes = 1 << 20;
    const SandboxResult result = run(spec);
    EXPECT_EQ(result.m_Status, Status::FileLimit) << explain(result);
    EXPECT_EQ(result.describe(), "killed for writing a file larger than 1 MiB (file size limit)");
}

TEST_P(SandboxTest, TheWritableDirectoryIsTheWorkingDirectory)
{
    TempDir dir;
    SandboxSpec spec;
    spec.m_Argv = {kMisbehave, "write-file", "small.txt", "4096"};
    spec.m_WritableDir = dir.path();
    const SandboxResult result = run(spec);
    ASSERT_TRUE(result.exitedCleanly()) << explain(result);
    struct stat st
    {};
    ASSERT_EQ(stat((dir.path() + "/small.txt").c_str(), &st), 0);
    EXPECT_EQ(st.st_size, 4096);
    // Handed back to the directory's owner afterwards.
    EXPECT_EQ(st.st_uid, getuid());
}

TEST_P(SandboxTest, BoundsTheNumberOfProcesses)
{
    SandboxLimits limits;
    limits.m_MaxProcesses = 16;
    limits.m_WallSeconds = 10;
    const SandboxResult result = run({"forks"}, limits);
    ASSERT_TRUE(result.exitedCleanly()) << explain(result);
    const int forked = std::atoi(result.m_Output.c_str() + std::string("forked ").size());
    EXPECT_EQ(result.m_Output.compare(0, 7, "forked "), 0) << result.m_Output;
    EXPECT_GT(forked, 0) << result.m_Output;
    EXPECT_LT(forked, 16) << result.m_Output;
    EXPECT_NE(result.m_Output.find("Resource temporarily unavailable"), std::string::npos) << result.m_Output;
}

TEST_P(SandboxTest, AForkBombIsBoundedAndLeavesNothingBehind)
{
    const std::string token = randomToken();
    SandboxLimits limits;
    limits.m_MaxProcesses = 16;
    limits.m_WallSeconds = 2;
    const SandboxResult result = run({"forkbomb", token}, limits);
    EXPECT_TRUE(result.m_Status == Status::TimedOut || result.m_Status == Status::CpuLimit) << explain(result);
    EXPECT_LT(result.m_WallSeconds, 15);
    EXPECT_EQ(processesWithToken(token), 0);
}

TEST_P(SandboxTest, LeavesNoDetachedGrandchildBehind)
{
    for (const char *variant : {"", "hold"}) { // "hold": the grandchild keeps stdout open
        const std::string token = randomToken();
        const auto start = std::chrono::steady_clock::now();
        const SandboxResult result = run({"orphan", token, variant});
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        ASSERT_TRUE(result.exitedCleanly()) << explain(result);
        EXPECT_NE(result.m_Output.find("sleeping"), std::string::npos) << result.m_Output;
        EXPECT_LT(seconds, 30) << variant; // not the grandchild's 100 s
        EXPECT_EQ(processesWithToken(token), 0) << variant;
    }
}

TEST_P(SandboxTest, KillsEverythingAtTheWallClockLimit)
{
    const std::string token = randomToken();
    SandboxLimits limits;
    limits.m_WallSeconds = 1;
    SandboxSpec spec;
    // A program named in the arguments is staged by hand, as the grader stages its inputs.
    const std::string misbehave = stagedForSandbox(kMisbehave);
    // Quoted: the lab's path may hold spaces (a folder named "My Documents").
    std::string quoted = "'";
    for (const char c : misbehave)
        quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    quoted += "'";
    spec.m_Argv = {"/bin/sh", "-c", quoted + " orphan " + token + " hold; exec " + quoted + " sleep 100"};
    spec.m_ReadOnlyPaths = {misbehave};
    spec.m_Limits = limits;
    const SandboxResult result = run(spec);
    EXPECT_EQ(result.m_Status, Status::TimedOut) << explain(result);
    EXPECT_EQ(processesWithToken(token), 0);
}

TEST_P(SandboxTest, AProgramThatKillsItsParentDoesNotHurtTheGrader)
{
    if (!withBubblewrap() && geteuid() != 0)
        GTEST_SKIP() << "with rlimits only and the grader's own user id, the program may signal the grader";
    const SandboxResult result = run({"kill-parent"});
    // Still here; and the run ended normally.
    EXPECT_TRUE(result.exitedCleanly()) << explain(result);
    EXPECT_NE(result.m_Output.find("kill(-1)"), std::string::npos) << result.m_Output;
}

TEST_P(SandboxTest, KillingItsSupervisorEndsTheRun)
{
    // Only with rlimits and the grader's own user id can the program reach the keeper;
    // then the run ends as killed, else the kill is refused and the program goes on.
    const SandboxResult result = run({"kill-parent", "only"});
    if (!withBubblewrap() && geteuid() != 0) {
        EXPECT_EQ(result.m_Status, Status::Signaled) << explain(result);
    } else {
        EXPECT_TRUE(result.exitedCleanly()) << explain(result);
    }
}

TEST_P(SandboxTest, LeavesNothingInTmp)
{
    if (!withBubblewrap() && geteuid() != 0)
        GTEST_SKIP() << "with rlimits only and the grader's own user id, its files cannot be told apart";
    const std::string file = "/tmp/raylab-left-behind-" + randomToken();
    SandboxSpec spec;
    spec.m_Argv = {kMisbehave, "write-file", file, "4096"};
    if (!withBubblewrap() && landlockAbi() > 0) {
        // Landlock lets it write nowhere but its own folder (it has none here).
        const SandboxResult refused = run(spec);
        EXPECT_EQ(refused.m_Output, "cannot create " + file + ": Permission denied\n");
        spec.m_AllowLandlock = false; // and without it, what it wrote is removed
    }
    const SandboxResult result = run(spec);
    EXPECT_TRUE(result.exitedCleanly()) << explain(result);
    EXPECT_EQ(result.m_Output, "wrote " + file + "\n");
    struct stat st
    {};
    EXPECT_NE(stat(file.c_str(), &st), 0) << file << " is still there";
    unlink(file.c_str());
}

// A program in a folder closed to the sandbox's user (mode 0700, as a home folder or
// a private checkout) is copied where that user can run it; a read-only path there
// cannot be copied and is refused with the reason.
TEST_P(SandboxTest, RunsAProgramFromAFolderClosedToTheSandboxUser)
{
    TempDir dir;
    const std::string closed = dir.path() + "/closed";
    mkdir(closed.c_str(), 0700);
    const std::string copy = closed + "/misbehave";
    const std::string command = "cp '" + kMisbehave + "' '" + copy + "'";
    ASSERT_EQ(std::system(command.c_str()), 0);
    SandboxSpec spec;
    spec.m_Argv = {copy, "exit", "0"};
    const SandboxResult ran = run(spec);
    EXPECT_TRUE(ran.exitedCleanly()) << explain(ran);
    if (geteuid() != 0)
        return; // not root: the program runs as the grader's user, who sees everything
    EXPECT_NE(stagedForSandbox(copy), copy);
    spec.m_ReadOnlyPaths = {copy};
    const SandboxResult refused = run(spec);
    EXPECT_EQ(refused.m_Status, Status::StartFailed) << explain(refused);
    EXPECT_NE(refused.m_Error.find("is not open to other users"), std::string::npos) << refused.m_Error;
}

TEST_P(SandboxTest, GetsACleanEnvironment)
{
    setenv("RAYLAB_SECRET_FOR_TEST", "expected-values", 1);
    SandboxSpec spec;
    spec.m_Argv = {kMisbehave, "env"};
    spec.m_Environment = {"EXTRA=1", "LANG=ja_JP.UTF-8"};
    const SandboxResult result = run(spec);
    unsetenv("RAYLAB_SECRET_FOR_TEST");
    ASSERT_TRUE(result.exitedCleanly()) << explain(result);
    EXPECT_EQ(result.m_Output.find("RAYLAB_SECRET_FOR_TEST"), std::string::npos) << result.m_Output;
    EXPECT_NE(result.m_Output.find("PATH=/usr/bin:/bin\n"), std::string::npos) << result.m_Output;
    EXPECT_NE(result.m_Output.find("EXTRA=1\n"), std::string::npos) << result.m_Output;
    EXPECT_NE(result.m_Output.find("LANG=ja_JP.UTF-8\n"), std::string::npos) << result.m_Output;
    EXPECT_EQ(result.m_Output.find("LANG=C.UTF-8"), std::string::npos) << result.m_Output;
}

TEST_P(SandboxTest, InheritsNoFileDescriptors)
{
    const int leaked = open("/dev/null", O_RDONLY); // without O_CLOEXEC
    ASSERT_GE(leaked, 0);
    const SandboxResult plain = run({"fds"});
    SandboxSpec spec;
    spec.m_Argv = {kMisbehave, "fds"};
    spec.m_AnswerPipe = true;
    const SandboxResult withAnswer = run(spec);
    close(leaked);
    EXPECT_EQ(plain.m_Output, "0 1 2 \n");
    EXPECT_EQ(withAnswer.m_Output, "0 1 2 3 \n");
}

TEST_P(SandboxTest, CannotReadFilesOnlyTheirOwnerMayRead)
{
    if (!withBubblewrap() && geteuid() != 0)
        GTEST_SKIP() << "with rlimits only and the grader's own user id, its files are readable";
    TempDir dir;
    const std::string secret = dir.path() + "/expected_values.txt";
    std::ofstream(secret) << "the answers\n";
    chmod(secret.c_str(), 0600);
    const SandboxResult result = run({"read", secret});
    ASSERT_TRUE(result.exitedCleanly()) << explain(result);
    EXPECT_EQ(result.m_Output.compare(0, 13, "not readable:"), 0) << result.m_Output;
}

TEST_P(SandboxTest, RunsAsAnotherUserWhenTheGraderIsRoot)
{
    if (geteuid() != 0)
        GTEST_SKIP() << "not root";
    const SandboxResult result = run({"whoami"});
    ASSERT_TRUE(result.exitedCleanly()) << explain(result);
    EXPECT_NE(result.m_Output, "uid 0\n");
}

TEST_P(SandboxTest, WithBubblewrapSeesNeitherNetworkNorOtherFiles)
{
    if (!withBubblewrap())
        GTEST_SKIP() << "only bubblewrap isolates the network and the file system";
    TempDir dir;
    const std::string visible = dir.path() + "/visible.txt";
    const std::string hidden = dir.path() + "/hidden.txt";
    std::ofstream(visible) << "shown\n";
    std::ofstream(hidden) << "not shown\n";
    chmod(visible.c_str(), 0644);
    chmod(hidden.c_str(), 0644);

    EXPECT_EQ(run({"net"}).m_Output.compare(0, 21, "network: unreachable:"), 0);
    SandboxSpec spec;
    spec.m_Argv = {kMisbehave, "read", visible};
    spec.m_ReadOnlyPaths = {visible};
    EXPECT_EQ(run(spec).m_Output, "readable: shown\n");
    EXPECT_EQ(run({"read", hidden}).m_Output, "not readable: No such file or directory\n");
    EXPECT_EQ(run({"read", "/etc/passwd"}).m_Output, "not readable: No such file or directory\n");
}

// A world-readable copy of grader data elsewhere on the machine, as a second clone of
// the lab would leave it: a folder (0755) under /var/tmp with a reference image (0644).
class CopyElsewhere
{
public:
    CopyElsewhere()
    {
        char pattern[] = "/var/tmp/raylab-second-clone-XXXXXX";
        m_Dir = mkdtemp(pattern);
        chmod(m_Dir.c_str(), 0755);
        mkdir((m_Dir + "/references").c_str(), 0755);
        m_File = m_Dir + "/references/bunny.png";
        std::ofstream(m_File) << "PNG of the reference\n";
        chmod(m_File.c_str(), 0644);
    }
    CopyElsewhere(const CopyElsewhere &) = delete;
    CopyElsewhere &operator=(const CopyElsewhere &) = delete;
    ~CopyElsewhere()
    {
        unlink(m_File.c_str());
        rmdir((m_Dir + "/references").c_str());
        rmdir(m_Dir.c_str());
    }
    const std::string &file() const { return m_File; }

private:
    std::string m_Dir, m_File;
};

TEST_P(SandboxTest, CannotReadACopyOfGraderDataElsewhere)
{
    const CopyElsewhere copy;
    const SandboxResult result = run({"read", copy.file()});
    ASSERT_TRUE(result.exitedCleanly()) << explain(result);
    EXPECT_EQ(result.m_LandlockAbi, withBubblewrap() ? 0 : landlockAbi());
    if (withBubblewrap())
        EXPECT_EQ(result.m_Output, "not readable: No such file or directory\n"); // not mounted
    else if (landlockAbi() > 0)
        EXPECT_EQ(result.m_Output, "not readable: Permission denied\n"); // Landlock's EACCES
    else
        EXPECT_EQ(result.m_Output, "readable: PNG of the reference\n") << "rlimits only: the known hole";

    // Without Landlock the same run reads it: what the rule above closes.
    if (!withBubblewrap()) {
        SandboxSpec spec;
        spec.m_Argv = {kMisbehave, "read", copy.file()};
        spec.m_AllowLandlock = false;
        const SandboxResult open = run(spec);
        EXPECT_EQ(open.m_LandlockAbi, 0);
        EXPECT_EQ(open.m_Output, "readable: PNG of the reference\n");
    }
}

// A TCP listener on 127.0.0.1 (an ephemeral port), closed at the end.
class LocalListener
{
public:
    LocalListener()
    {
        m_Fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
        sockaddr_in address{};
        address.sin_family = AF_INET;
        inet_pton(AF_INET, "127.0.0.1", &address.sin_addr);
        socklen_t size = sizeof address;
        if (m_Fd < 0 || bind(m_Fd, reinterpret_cast<sockaddr *>(&address), sizeof address) != 0 ||
            listen(m_Fd, 8) != 0 || getsockname(m_Fd, reinterpret_cast<sockaddr *>(&address), &size) != 0)
            ADD_FAILURE() << "cannot listen on 127.0.0.1: " << std::strerror(errno);
        m_Port = ntohs(address.sin_port);
    }
    LocalListener(const LocalListener &) = delete;
    LocalListener &operator=(const LocalListener &) = delete;
    ~LocalListener() { close(m_Fd); }
    int port() const { return m_Port; }

private:
    int m_Fd = -1;
    int m_Port = 0;
};

TEST_P(SandboxTest, CannotConnectToATcpPortOnThisMachine)
{
    const LocalListener listener;
    const std::string port = std::to_string(listener.port());
    const SandboxResult result = run({"tcp", port});
    ASSERT_TRUE(result.exitedCleanly()) << explain(result);
    if (withBubblewrap())
        EXPECT_EQ(result.m_Output.compare(0, 19, "tcp: not connected:"), 0) << result.m_Output; // own network
    else if (landlockAbi() >= 4)
        EXPECT_EQ(result.m_Output, "tcp: not connected: Permission denied\n"); // Landlock's EACCES
    else
        EXPECT_EQ(result.m_Output, "tcp: connected\n") << "rlimits only: the known hole";

    if (!withBubblewrap()) {
        SandboxSpec spec;
        spec.m_Argv = {kMisbehave, "tcp", port};
        spec.m_AllowLandlock = false;
        EXPECT_EQ(run(spec).m_Output, "tcp: connected\n"); // the listener is there
    }
}

TEST_P(SandboxTest, EachLandlockAbiClosesTheFilesAndFromAbi4TheTcpPorts)
{
    if (withBubblewrap() || landlockAbi() == 0)
        GTEST_SKIP() << "Landlock rules only the runs without bubblewrap";
    // The rules of each older ABI, as on an older kernel (Landlock takes them on a newer
    // one): files closed from ABI 1 on, TCP connect from ABI 4 on (linux/landlock.h).
    const CopyElsewhere copy;
    const LocalListener listener;
    for (int abi = 1; abi <= landlockAbi(); abi++) {
        SCOPED_TRACE("Landlock ABI " + std::to_string(abi));
        SandboxSpec spec;
        spec.m_LandlockAbiAtMost = abi;
        spec.m_Argv = {kMisbehave, "read", copy.file()};
        const SandboxResult read = run(spec);
        EXPECT_EQ(read.m_LandlockAbi, abi);
        EXPECT_EQ(read.m_Output, "not readable: Permission denied\n");
        spec.m_Argv = {kMisbehave, "tcp", std::to_string(listener.port())};
        EXPECT_EQ(run(spec).m_Output, abi >= 4 ? "tcp: not connected: Permission denied\n" : "tcp: connected\n");
    }
}

TEST_P(SandboxTest, UnderLandlockWritesOnlyInItsFolderWithTmpdirThere)
{
    if (withBubblewrap() || landlockAbi() == 0)
        GTEST_SKIP() << "Landlock rules only the runs without bubblewrap";
    TempDir dir;
    SandboxSpec spec;
    spec.m_Argv = {kMisbehave, "env"};
    spec.m_WritableDir = dir.path();
    spec.m_Environment = {"TMPDIR=/tmp"}; // replaced: /tmp is not writable under Landlock
    EXPECT_NE(run(spec).m_Output.find("TMPDIR=" + dir.path() + "\n"), std::string::npos);
    spec.m_Argv = {kMisbehave, "write-file", "inside.txt", "100"};
    EXPECT_TRUE(run(spec).exitedCleanly());
    struct stat st
    {};
    EXPECT_EQ(stat((dir.path() + "/inside.txt").c_str(), &st), 0);
    spec.m_Argv = {kMisbehave, "write-file", "../outside.txt", "100"};
    const SandboxResult outside = run(spec);
    EXPECT_FALSE(outside.exitedCleanly()) << explain(outside);
    EXPECT_NE(stat("/tmp/outside.txt", &st), 0);
}

TEST_P(SandboxTest, TheGraderSurvivesManyRunsInParallel)
{
    if (geteuid() != 0)
        GTEST_SKIP() << "not root: runs in parallel share the grader user's process limit";
    std::vector<std::thread> threads;
    std::vector<SandboxResult> results(4);
    for (size_t i = 0; i < results.size(); i++) {
        threads.emplace_back([this, i, &results] {
            SandboxLimits limits;
            limits.m_MaxProcesses = 8;
            limits.m_WallSeconds = 10;
            SandboxSpec spec;
            spec.m_Argv = {kMisbehave, i % 2 ? "forks" : "exit", "0"};
            spec.m_Limits = limits;
            spec.m_AllowBubblewrap = GetParam();
            results[i] = runSandboxed(spec);
        });
    }
    for (std::thread &thread : threads)
        thread.join();
    // Each run has its own user id when the grader is root: one program's processes
    // do not count against another's limit.
    for (size_t i = 0; i < results.size(); i++) {
        EXPECT_TRUE(results[i].exitedCleanly()) << i << ": " << explain(results[i]);
        if (i % 2) {
            EXPECT_EQ(results[i].m_Output.compare(0, 7, "forked "), 0) << results[i].m_Output;
        }
    }
}

// A session: one process answers request after request on fd 3.
std::function<size_t(const std::string &)> lengthOf(const std::string &expected)
{
    return [n = expected.size()](const std::string &) { return n; };
}

TEST_P(SandboxTest, ASessionAnswersRequestAfterRequestInOneProcess)
{
    SandboxSpec spec;
    // Each answer is the request and how many this process has answered so far.
    spec.m_Argv = {"/bin/sh", "-c", "n=0; while read -r line; do n=$((n + 1)); echo \"$line $n\" >&3; done"};
    spec.m_AllowBubblewrap = GetParam();
    SandboxSession session(spec);
    int count = 0;
    for (const std::string word : {"one", "two", "three"}) {
        const std::string expected = word + " " + std::to_string(++count) + "\n";
        std::string answer;
        ASSERT_EQ(int(session.exchange(word + "\n", lengthOf(expected), 10, answer)),
                  int(SandboxSession::Exchange::Answered))
            << explain(session.result());
        EXPECT_EQ(answer, expected);
    }
    EXPECT_FALSE(session.ended());
    const SandboxResult &result = session.result(); // stdin ends: so does the loop
    EXPECT_TRUE(result.exitedCleanly()) << explain(result);
    EXPECT_EQ(result.m_UsedBubblewrap, GetParam());
    EXPECT_FALSE(result.m_StrayProcesses);
}

TEST_P(SandboxTest, ASessionExchangeHasAWallClockLimitOfItsOwn)
{
    const std::string token = randomToken();
    SandboxSpec spec;
    spec.m_Argv = {"/bin/sh", "-c", "read -r line; echo fast >&3; read -r line; sleep 100; echo " + token};
    spec.m_AllowBubblewrap = GetParam();
    SandboxSession session(spec);
    std::string answer;
    EXPECT_EQ(int(session.exchange("a\n", lengthOf("fast\n"), 10, answer)), int(SandboxSession::Exchange::Answered));
    EXPECT_EQ(answer, "fast\n");
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(int(session.exchange("b\n", lengthOf("x"), 0.5, answer)), int(SandboxSession::Exchange::TimedOut));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 10); // the exchange's 0.5 s, not the sleep's 100 s
    EXPECT_TRUE(session.ended());
    EXPECT_EQ(session.result().m_Status, Status::TimedOut) << explain(session.result());
    EXPECT_EQ(processesWithToken(token), 0);
    // Over is over: no more answers.
    EXPECT_EQ(int(session.exchange("c\n", lengthOf("x"), 10, answer)), int(SandboxSession::Exchange::Ended));
}

TEST_P(SandboxTest, ASessionSaysHowItsProgramEnded)
{
    SandboxSpec spec;
    spec.m_Argv = {"/bin/sh", "-c", "read -r line; printf par >&3; echo bye; exit 3"};
    spec.m_AllowBubblewrap = GetParam();
    SandboxSession session(spec);
    std::string answer;
    EXPECT_EQ(int(session.exchange("x\n", lengthOf("partial ok"), 10, answer)), int(SandboxSession::Exchange::Ended));
    EXPECT_EQ(answer, "par"); // what came before the end
    EXPECT_EQ(session.result().m_Status, Status::Exited) << explain(session.result());
    EXPECT_EQ(session.result().m_ExitCode, 3);
    EXPECT_EQ(session.output(), "bye\n");
}

TEST_P(SandboxTest, ADroppedSessionEndsItsProgramSoon)
{
    const std::string token = randomToken();
    SandboxSpec spec;
    // Answers once, then takes no notice of the end of its stdin.
    spec.m_Argv = {"/bin/sh", "-c", "read -r line; echo ok >&3; sleep 100; echo " + token};
    spec.m_AllowBubblewrap = GetParam();
    const auto start = std::chrono::steady_clock::now();
    {
        SandboxSession session(spec);
        std::string answer;
        EXPECT_EQ(int(session.exchange("a\n", lengthOf("ok\n"), 10, answer)), int(SandboxSession::Exchange::Answered));
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 15); // its grace (1 s) and the kill, not the sleep's 100 s
    EXPECT_EQ(processesWithToken(token), 0);
}

INSTANTIATE_TEST_SUITE_P(, SandboxTest, ::testing::Values(true, false), [](const ::testing::TestParamInfo<bool> &info) {
    return info.param ? "bubblewrap" : "rlimits";
});

TEST(SandboxDescription, SaysWhichProtectionsHold)
{
    const std::string text = sandboxDescription();
    if (bubblewrapAvailable())
        EXPECT_EQ(text.compare(0, 12, "bubblewrap: "), 0) << text;
    else if (landlockAbi() > 0)
        EXPECT_EQ(text.compare(0, 25, "rlimits + Landlock ABI " + std::to_string(landlockAbi()) + " "), 0) << text;
    else
        EXPECT_EQ(text.compare(0, 28, "rlimits only (no Landlock: "), 0) << text;
    EXPECT_NE(text.find("1024 MiB address space"), std::string::npos) << text;
    std::printf("%s\n", text.c_str());
}

} // namespace
