// A grading run's work folder.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

#include "sandbox/Sandbox.h"

// A folder of this grading run's own under sandboxTempDir(), open to the sandbox group of this
// grading only (Sandbox.h) so that its throwaway users reach what they are shown,
// wherever the lab and the output folder lie, and no other grading's do. Its
// subfolder grader/ holds what only the grader may read (the hidden tests' reports).
// Removed when grading ends.
class PrivateWorkDir
{
public:
    PrivateWorkDir()
    {
        std::string tmpl = sandboxTempDir() + "/raylab-grade-XXXXXX";
        if (!mkdtemp(tmpl.data()))
            throw std::runtime_error("cannot make a work folder in " + sandboxTempDir());
        m_Path = tmpl;
        if (!openToSandboxGroup(m_Path.string()))
            throw std::runtime_error("cannot open " + m_Path.string() + " to the sandbox's group");
        std::filesystem::create_directory(m_Path / "grader");
        std::filesystem::permissions(m_Path / "grader", std::filesystem::perms::owner_all);
    }
    ~PrivateWorkDir()
    {
        std::error_code ignored;
        if (!std::getenv("RAYLAB_KEEP_WORK"))
            std::filesystem::remove_all(m_Path, ignored);
    }
    const std::filesystem::path &path() const { return m_Path; }

private:
    std::filesystem::path m_Path;
};
