#include "Submission.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "sandbox/Sandbox.h"

namespace fs = std::filesystem;

const std::vector<std::string> &assignmentFiles()
{
    static const std::vector<std::string> files = {"TriangleMesh.cpp", "MeshLoader.cpp", "Triangle.cpp"};
    return files;
}

namespace {

constexpr std::uintmax_t kMaxFileBytes = 1 << 20;

bool endsWith(const std::string &s, const std::string &suffix)
{
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Unpacks an archive with the system's tar or unzip, inside the sandbox (rlimits at
// least), so that a zip bomb or odd member names cannot harm the grader.
void unpack(const std::string &archive, const std::string &dir, const std::string &nameForErrors)
{
    fs::create_directories(dir);
    const std::string abs = fs::absolute(archive).string();
    SandboxSpec spec;
    if (endsWith(archive, ".zip"))
        spec.m_Argv = {"unzip", "-qq", "-o", abs, "-d", dir};
    else
        spec.m_Argv = {"tar", "-xf", abs, "-C", dir, "--no-same-owner", "--no-same-permissions"};
    spec.m_ReadOnlyPaths = {abs};
    spec.m_WritableDir = dir;
    spec.m_Limits.m_WallSeconds = 60;
    spec.m_Limits.m_MaxFileBytes = 64 << 20;
    const SandboxResult r = runSandboxed(spec);
    if (!r.exitedCleanly())
        throw std::runtime_error("cannot unpack " + nameForErrors + ": " + r.describe() + "\n" + r.m_Output);
}

// Every regular file named like an assignment file under root, shallowest first.
std::map<std::string, std::vector<fs::path>> findFiles(const fs::path &root, std::vector<std::string> &notes)
{
    std::map<std::string, std::vector<fs::path>> found;
    const auto &names = assignmentFiles();
    for (auto it = fs::recursive_directory_iterator(root, fs::directory_options::none);
         it != fs::recursive_directory_iterator(); ++it) {
        const fs::path &p = it->path();
        const std::string name = p.filename().string();
        if (it->is_symlink()) { // never followed: it could point at the solution
            if (std::find(names.begin(), names.end(), name) != names.end())
                notes.push_back("ignored " + p.lexically_relative(root).string() + ": a symbolic link, not a file");
            continue;
        }
        if (it->is_directory()) {
            if (name == "__MACOSX" || (!name.empty() && name[0] == '.'))
                it.disable_recursion_pending();
            continue;
        }
        if (std::find(names.begin(), names.end(), name) == names.end() || !it->is_regular_file())
            continue;
        if (it->file_size() > kMaxFileBytes) {
            notes.push_back("ignored " + p.lexically_relative(root).string() + ": larger than 1 MiB");
            continue;
        }
        found[name].push_back(p);
    }
    for (auto &entry : found)
        std::stable_sort(entry.second.begin(), entry.second.end(), [](const fs::path &a, const fs::path &b) {
            const auto depth = [](const fs::path &p) { return std::distance(p.begin(), p.end()); };
            return depth(a) != depth(b) ? depth(a) < depth(b) : a < b;
        });
    return found;
}

const std::vector<std::string> kArchiveExtensions = {".tar.gz", ".tgz", ".tar", ".zip"};

} // namespace

bool isArchiveName(const std::string &fileName)
{
    for (const std::string &ext : kArchiveExtensions)
        if (fileName.size() > ext.size() && endsWith(fileName, ext))
            return true;
    return false;
}

std::string submissionName(const std::string &path)
{
    const std::string name = fs::path(path).filename().string();
    for (const std::string &ext : kArchiveExtensions)
        if (name.size() > ext.size() && endsWith(name, ext))
            return name.substr(0, name.size() - ext.size());
    return name;
}

Submission collectSubmission(const std::string &path, const std::string &workDir, const std::string &srcDir,
                             const std::string &skeletonDir)
{
    Submission sub;
    fs::path root = path;
    const std::string name = submissionName(path);
    if (fs::is_regular_file(path)) {
        // A copy in the work folder, which the sandbox's user can reach wherever the
        // archive lies (in a folder closed to other users, say).
        fs::create_directories(workDir);
        const fs::path copy = fs::path(workDir) / fs::path(path).filename();
        fs::copy_file(path, copy, fs::copy_options::overwrite_existing);
        root = fs::path(workDir) / "unpacked";
        unpack(copy.string(), root.string(), path);
    } else if (!fs::is_directory(path)) {
        throw std::runtime_error("submission not found: " + path);
    }
    sub.m_Name = name.empty() ? "submission" : name;

    const auto found = findFiles(root, sub.m_Notes);
    fs::create_directories(srcDir);
    for (const std::string &file : assignmentFiles()) {
        SubmittedFile f;
        f.m_Name = file;
        const fs::path dest = fs::path(srcDir) / file;
        const auto it = found.find(file);
        if (it == found.end()) {
            fs::copy_file(fs::path(skeletonDir) / file, dest, fs::copy_options::overwrite_existing);
            f.m_Note = "not submitted: the skeleton's " + file + " was used";
        } else {
            fs::copy_file(it->second.front(), dest, fs::copy_options::overwrite_existing);
            f.m_Source = it->second.front().lexically_relative(root).string();
            if (it->second.size() > 1)
                f.m_Note = std::to_string(it->second.size()) + " copies found; took " + f.m_Source;
        }
        sub.m_Files.push_back(f);
    }
    return sub;
}
