#include "TrustedRun.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

std::string TrustedResult::describe() const
{
    if (m_TimedOut)
        return "stopped at the time limit";
    if (m_Signal)
        return std::string("killed by signal ") + std::to_string(m_Signal) + " (" + strsignal(m_Signal) + ")";
    return "exited with status " + std::to_string(m_ExitCode);
}

TrustedResult runTrusted(const std::vector<std::string> &argv, const std::vector<std::string> &extraEnv,
                         double timeoutSeconds)
{
    TrustedResult result;
    int out[2];
    if (pipe(out) != 0)
        return result;
    const pid_t pid = fork();
    if (pid < 0) {
        close(out[0]);
        close(out[1]);
        return result;
    }
    if (pid == 0) {
        setpgid(0, 0);
        dup2(out[1], STDOUT_FILENO);
        dup2(out[1], STDERR_FILENO);
        close(out[0]);
        close(out[1]);
        for (const std::string &e : extraEnv)
            putenv(const_cast<char *>(e.c_str()));
        std::vector<char *> args;
        for (const std::string &a : argv)
            args.push_back(const_cast<char *>(a.c_str()));
        args.push_back(nullptr);
        execv(args[0], args.data());
        std::fprintf(stderr, "cannot run %s: %s\n", args[0], std::strerror(errno));
        _exit(127);
    }
    setpgid(pid, pid);
    close(out[1]);

    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
    char buf[8192];
    for (;;) {
        const auto left =
            std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
        if (left <= 0) {
            result.m_TimedOut = true;
            break;
        }
        pollfd p{out[0], POLLIN, 0};
        const int n = poll(&p, 1, static_cast<int>(std::min<long long>(left, 1000)));
        if (n < 0 && errno != EINTR)
            break;
        if (n <= 0)
            continue;
        const ssize_t got = read(out[0], buf, sizeof buf);
        if (got <= 0)
            break; // end of output: the program has (nearly) finished
        if (result.m_Output.size() < (256u << 10))
            result.m_Output.append(buf, static_cast<size_t>(got));
    }
    close(out[0]);
    if (result.m_TimedOut)
        kill(-pid, SIGKILL);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    kill(-pid, SIGKILL); // anything it left behind in its group
    if (WIFEXITED(status) && !result.m_TimedOut)
        result.m_ExitCode = WEXITSTATUS(status);
    else if (WIFSIGNALED(status))
        result.m_Signal = WTERMSIG(status);
    return result;
}
