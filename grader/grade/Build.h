// Building a submission's files against the pristine framework, inside the sandbox.
#pragma once

#include <functional>
#include <string>

#include "sandbox/Sandbox.h"

struct BuildResult
{
    bool m_Ok = false;           // both programs were built
    std::string m_Log;           // what the compiler said (capped), or why nothing ran
    std::string m_ProbePath;     // the probe program: answers the hidden tests' queries
    std::string m_RaytracerPath; // the raytracer program: renders the grading scenes
    bool m_OutOfTime = false;    // a step was not run or was stopped: the time budget was used up
};

// Runs one sandboxed step of the build, named by its job ("build.compile/TriangleMesh.cpp",
// "build.link/probe"; see Limits.h), with that job's limits. A step it declines comes
// back as StartFailed with m_Error kBudgetUsedUp.
using JobRunner = std::function<SandboxResult(const std::string &job, SandboxSpec spec)>;
extern const char *const kBudgetUsedUp;

// Refuses source text that tries to reach files outside the framework: #include of an
// absolute path or of a path with "..", #embed, and assembler .incbin. Returns "" when
// the text is acceptable, else the reason with its line number.
std::string checkSource(const std::string &fileName, const std::string &text);

// Copies what a build needs (the framework's headers and libraries) into inputsDir,
// so that the sandbox can be shown exactly that, wherever the lab itself lies.
void stageBuildInputs(const std::string &inputsDir);

// Compiles srcDir/<each assignment file> and links the probe and the raytracer into
// buildDir. The compiler sees only srcDir, buildDir and the staged inputsDir.
BuildResult buildSubmission(const std::string &srcDir, const std::string &buildDir, const std::string &inputsDir,
                            const JobRunner &run);
