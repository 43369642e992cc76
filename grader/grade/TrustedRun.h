// Running one of the grader's own programs (never the submission's code) with a time
// limit, capturing its output.
#pragma once

#include <string>
#include <vector>

struct TrustedResult
{
    int m_ExitCode = -1; // -1 when it did not exit by itself
    int m_Signal = 0;
    bool m_TimedOut = false;
    std::string m_Output; // stdout and stderr, the first 256 KiB

    // "exited with status 1", "killed by signal 9", "stopped after 120 s"
    std::string describe() const;
};

// Runs argv with the grader's environment plus extraEnv ("NAME=value"), in a process
// group of its own that is killed when the time is up or when it ends.
TrustedResult runTrusted(const std::vector<std::string> &argv, const std::vector<std::string> &extraEnv,
                         double timeoutSeconds);
