#include "Build.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "GraderConfig.h"
#include "Submission.h"
#include "sandbox/Sandbox.h"

namespace fs = std::filesystem;

namespace {

std::vector<std::string> split(const std::string &text, char sep)
{
    std::vector<std::string> parts;
    std::stringstream in(text);
    for (std::string part; std::getline(in, part, sep);)
        if (!part.empty())
            parts.push_back(part);
    return parts;
}

// A link-list entry: a library file becomes its staged copy, a flag stays as it is.
std::string stagedLib(const std::string &entry, const std::string &inputsDir)
{
    if (entry.empty() || entry[0] == '-')
        return entry;
    return (fs::path(inputsDir) / "lib" / fs::path(entry).filename()).string();
}

// Runs one compiler command in the sandbox; appends its output to log.
bool runCompiler(const std::string &job, std::vector<std::string> argv, const std::string &srcDir,
                 const std::string &buildDir, const std::string &inputsDir, const JobRunner &run, BuildResult &result)
{
    SandboxSpec spec;
    spec.m_Argv = std::move(argv);
    spec.m_ReadOnlyPaths = {inputsDir, srcDir};
    spec.m_WritableDir = buildDir;
    spec.m_Environment = {"PATH=/usr/bin:/bin", "TMPDIR=/tmp", "LC_ALL=C"};
    spec.m_Limits.m_MaxFileBytes = size_t(256) << 20;
    spec.m_Limits.m_MaxOutputBytes = size_t(32) << 10;
    const SandboxResult r = run(job, spec);
    if (r.m_Error == kBudgetUsedUp) { // not started, or stopped at a limit the deadline cut
        result.m_OutOfTime = true;
        result.m_Log += r.m_Status == SandboxResult::Status::StartFailed
                            ? "[" + job + " was not run: " + kBudgetUsedUp + "]\n"
                            : r.m_Output + "\n[" + job + " was stopped: " + kBudgetUsedUp + "]\n";
        return false;
    }
    result.m_Log += r.m_Output;
    if (r.m_Status != SandboxResult::Status::Exited)
        result.m_Log += "\n[the compiler " + r.describe() + "]\n";
    return r.exitedCleanly();
}

// Where a submission's compiler finds GLM: its own folder when the sandbox shows it
// (under /usr), else the copy staged beside the framework's headers.
fs::path glmIncludeDir(const std::string &inputsDir)
{
    const std::string dir = config::kGlmIncludeDir;
    if (dir.rfind("/usr/", 0) == 0)
        return dir;
    return fs::path(inputsDir) / "glm-include";
}

std::string readFile(const fs::path &p)
{
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

} // namespace

const char *const kBudgetUsedUp = "the time budget was used up";

std::string checkSource(const std::string &fileName, const std::string &text)
{
    std::istringstream in(text);
    int lineNo = 0;
    for (std::string line; std::getline(in, line);) {
        lineNo++;
        const std::string where = fileName + ":" + std::to_string(lineNo) + ": ";
        if (line.find("incbin") != std::string::npos)
            return where + "assembler .incbin is not allowed";
        // A preprocessor line: '#', then the directive's name, then its argument.
        std::istringstream words(line);
        std::string hash;
        if (!(words >> hash) || hash.empty() || hash[0] != '#')
            continue;
        std::string directive = hash.substr(1);
        if (directive.empty())
            words >> directive;
        directive = directive.substr(0, directive.find_first_of("<\""));
        if (directive == "embed" || directive == "include_next")
            return where + "#" + directive + " is not allowed";
        if (directive != "include")
            continue;
        const size_t open = line.find_first_of("<\"", line.find("include") + 7);
        const size_t close = open == std::string::npos ? open : line.find_first_of(">\"", open + 1);
        const std::string path = close == std::string::npos ? "" : line.substr(open + 1, close - open - 1);
        if (!path.empty() && (path[0] == '/' || path.find("..") != std::string::npos))
            return where + "#include \"" + path +
                   "\" is not allowed: include framework "
                   "headers such as \"geometry/TriangleMesh.h\" or standard headers only";
    }
    return "";
}

void stageBuildInputs(const std::string &inputsDir)
{
    const fs::path framework = fs::path(inputsDir) / "framework";
    for (const auto &e : fs::recursive_directory_iterator(config::kFrameworkDir)) {
        if (!e.is_regular_file() || e.path().extension() != ".h")
            continue;
        const fs::path dest = framework / fs::relative(e.path(), config::kFrameworkDir);
        fs::create_directories(dest.parent_path());
        fs::copy_file(e.path(), dest, fs::copy_options::overwrite_existing);
    }
    const fs::path glm = glmIncludeDir(inputsDir);
    if (glm != fs::path(config::kGlmIncludeDir)) {
        fs::create_directories(glm);
        fs::copy(fs::path(config::kGlmIncludeDir) / "glm", glm / "glm",
                 fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    }
    fs::create_directories(fs::path(inputsDir) / "lib");
    for (const char *list : {config::kProbeLibs, config::kRaytracerLibs})
        for (const std::string &entry : split(list, ';'))
            if (entry[0] != '-')
                fs::copy_file(entry, stagedLib(entry, inputsDir), fs::copy_options::overwrite_existing);
}

BuildResult buildSubmission(const std::string &srcDir, const std::string &buildDir, const std::string &inputsDir,
                            const JobRunner &run)
{
    BuildResult result;
    fs::create_directories(buildDir);
    std::vector<std::string> flags = split(config::kCompileFlags, ';');
    flags.push_back("-I" + (fs::path(inputsDir) / "framework").string());
    flags.push_back("-I" + glmIncludeDir(inputsDir).string());
    std::vector<std::string> objects;
    bool ok = true;
    for (const std::string &file : assignmentFiles()) {
        const fs::path src = fs::path(srcDir) / file;
        const std::string refused = checkSource(file, readFile(src));
        if (!refused.empty()) {
            result.m_Log += refused + "\n";
            ok = false;
            continue;
        }
        const std::string obj = (fs::path(buildDir) / (file + ".o")).string();
        std::vector<std::string> argv = {config::kCompiler};
        argv.insert(argv.end(), flags.begin(), flags.end());
        argv.insert(argv.end(), {"-c", src.string(), "-o", obj});
        ok = runCompiler("build.compile/" + file, argv, srcDir, buildDir, inputsDir, run, result) && ok;
        objects.push_back(obj);
    }
    if (!ok)
        return result;

    auto link = [&](const std::string &out, const char *libs) {
        std::vector<std::string> argv = {config::kCompiler, "-o", out};
        argv.insert(argv.end(), objects.begin(), objects.end());
        for (const std::string &lib : split(libs, ';'))
            argv.push_back(stagedLib(lib, inputsDir));
        return runCompiler("build.link/" + fs::path(out).filename().string(), argv, srcDir, buildDir, inputsDir, run,
                           result);
    };
    result.m_ProbePath = (fs::path(buildDir) / "probe").string();
    result.m_RaytracerPath = (fs::path(buildDir) / "raytracer").string();
    result.m_Ok = link(result.m_ProbePath, config::kProbeLibs) && link(result.m_RaytracerPath, config::kRaytracerLibs);
    return result;
}
