// Where the grader's self-tests find the programs they run in the sandbox: those of
// the build, or copies named by the environment (RAYLAB_TEST_EVIL_DIR,
// RAYLAB_TEST_PROBE_SOLUTION, RAYLAB_TEST_PROBE_STUDENT), as the CTest that runs the
// self-tests from a private folder does (tests/private_folder_test.cmake).
#pragma once

#include <cstdlib>
#include <string>

inline std::string selfTestPath(const char *variable, const char *built)
{
    const char *given = std::getenv(variable);
    return given && *given ? given : built;
}

inline const std::string &evilDir()
{
    static const std::string dir = selfTestPath("RAYLAB_TEST_EVIL_DIR", RAYLAB_EVIL_DIR);
    return dir;
}

inline const std::string &solutionProbe()
{
    static const std::string path = selfTestPath("RAYLAB_TEST_PROBE_SOLUTION", RAYLAB_PROBE_SOLUTION);
    return path;
}

inline const std::string &studentProbe()
{
    static const std::string path = selfTestPath("RAYLAB_TEST_PROBE_STUDENT", RAYLAB_PROBE_STUDENT);
    return path;
}
