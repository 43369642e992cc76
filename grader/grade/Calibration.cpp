#include "Calibration.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "core/AtomicWrite.h"
#include "GraderConfig.h"
#include "Rubric.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string readAll(const fs::path &p)
{
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// FNV-1a, 64 bits: the same on every run and build.
void mix(uint64_t &hash, const std::string &bytes)
{
    for (unsigned char c : bytes) {
        hash ^= c;
        hash *= 0x100000001b3ull;
    }
    hash ^= 0xff;
    hash *= 0x100000001b3ull;
}

std::string hex(uint64_t v)
{
    char text[20];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
    return text;
}

// The CPU model, the cores and the memory: what makes a machine's times its own.
std::string machineKey()
{
    std::ifstream cpuinfo("/proc/cpuinfo");
    std::string model = "unknown CPU";
    for (std::string line; std::getline(cpuinfo, line);)
        if (line.rfind("model name", 0) == 0) {
            model = line.substr(line.find(':') + 2);
            break;
        }
    const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGE_SIZE);
    const long gib = pages > 0 && pageSize > 0 ? long((double(pages) * double(pageSize)) / double(1 << 30) + 0.5) : 0;
    return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores, " + std::to_string(gib) +
           " GiB";
}

// What a grading runs: a change in any of it may change the reference's times.
std::string contentKey()
{
    const fs::path src = config::kSourceDir;
    uint64_t hash = 0xcbf29ce484222325ull;
    const fs::path rubric = src / "grader" / "rubric.json";
    mix(hash, readAll(rubric));
    try {
        for (const RubricImage &img : loadRubric(rubric.string()).m_Images)
            mix(hash, readAll(src / img.m_Scene));
    } catch (const std::exception &) {
        // The grading itself will say what is wrong with the rubric.
    }
    for (const char *name : {"TriangleMesh.cpp", "MeshLoader.cpp", "Triangle.cpp"})
        mix(hash, readAll(src / "solution" / name));
    // Programs and libraries: by size and time of change (reading them whole is slower).
    std::string files = std::string(config::kHiddenTests) + ";" + config::kProbeLibs + ";" + config::kRaytracerLibs;
    std::stringstream list(files);
    for (std::string f; std::getline(list, f, ';');) {
        std::error_code ec;
        if (f.empty() || f[0] == '-' || !fs::is_regular_file(f, ec))
            continue;
        const auto stamp = fs::last_write_time(f, ec).time_since_epoch().count();
        mix(hash, f + ":" + std::to_string(fs::file_size(f, ec)) + ":" + std::to_string(stamp));
    }
    return hex(hash);
}

bool load(const fs::path &path, const std::string &machine, const std::string &content, ReferenceTimes &out,
          bool anyMachine)
{
    std::ifstream in(path);
    if (!in)
        return false;
    try {
        const json j = json::parse(in);
        const std::string theirMachine = j.at("machine");
        if (!anyMachine && (theirMachine != machine || j.at("content") != content))
            return false;
        for (const auto &[name, t] : j.at("jobs").items())
            out.m_Jobs[name] = {t.at("wall").get<double>(), t.at("cpu").get<double>()};
        out.m_RenderThreads = j.at("render_threads");
        const std::string when = j.value("measured_at", "");
        out.m_Source = theirMachine == machine
                           ? "measured on this machine (" + machine + ") on " + when
                           : "measured on another machine (" + theirMachine + ") on " + when + ", not on this one";
        return true;
    } catch (const std::exception &) {
        return false;
    }
}

bool save(const fs::path &path, const std::string &machine, const std::string &content, const ReferenceTimes &t,
          const std::string &when)
{
    json jobs = json::object();
    for (const auto &[name, time] : t.m_Jobs)
        jobs[name] = {{"wall", time.m_Wall}, {"cpu", time.m_Cpu}};
    const json j = {{"comment", "the reference solution's time for each job of a grading (grader/grade/Limits.h), "
                                "written by raylab_grade; valid for this machine and content only"},
                    {"machine", machine},
                    {"content", content},
                    {"measured_at", when},
                    {"render_threads", t.m_RenderThreads},
                    {"jobs", jobs}};
    std::string error;
    return writeTextFileAtomically(path.string(), j.dump(1) + "\n", error);
}

std::string now()
{
    const std::time_t t = std::time(nullptr);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M", std::localtime(&t));
    return text;
}

// Grades the solution with the typical times' limits, recording each job's time.
ReferenceTimes measure(const GradeOptions &options, const std::string &machine)
{
    std::string tmpl = (fs::temp_directory_path() / "raylab-reference-XXXXXX").string();
    if (!mkdtemp(tmpl.data()))
        return {};
    const fs::path out = tmpl;
    GradeOptions o;
    o.m_Submission = (fs::path(config::kSourceDir) / "solution").string();
    o.m_OutDir = (out / "results").string();
    o.m_Lang = options.m_Lang;
    o.m_RenderThreads = options.m_RenderThreads;
    o.m_Quiet = true;
    o.m_UnsafeNoIsolation = true; // the reference solution is trusted code
    std::fprintf(stderr, "raylab_grade: timing the reference solution on this machine, once (cached in %s)...\n",
                 referenceTimesPath().c_str());
    ReferenceTimes times;
    const Limits typical({}, options.m_RenderThreads);
    const double score = gradeSubmissionWith(o, typical, &times);
    std::error_code ignored;
    fs::remove_all(out, ignored);
    if (score < 100) {
        std::fprintf(stderr, "raylab_grade: the reference solution scored %.2f, not 100: its times are not used\n",
                     score);
        return {};
    }
    times.m_Source = "measured on this machine (" + machine + ") on " + now();
    return times;
}

} // namespace

std::string referenceTimesPath() { return (fs::path(config::kBinaryDir) / "grader-reference-times.json").string(); }

ReferenceTimes referenceTimes(const GradeOptions &options, bool remeasure)
{
    const std::string machine = machineKey();
    const std::string content = contentKey();
    const fs::path cache = referenceTimesPath();
    ReferenceTimes times;
    if (!remeasure && load(cache, machine, content, times, false))
        return times;
    if (config::kHaveSolution) {
        // One grader measures; the others wait for it and read what it wrote.
        const int lock = open((cache.string() + ".lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
        if (lock >= 0)
            flock(lock, LOCK_EX);
        ReferenceTimes fresh;
        if (!remeasure && load(cache, machine, content, fresh, false)) {
            times = fresh;
        } else {
            times = measure(options, machine);
            if (!times.m_Jobs.empty() && !save(cache, machine, content, times, now()))
                std::fprintf(stderr, "raylab_grade: cannot write %s\n", cache.c_str());
        }
        if (lock >= 0)
            close(lock);
        if (!times.m_Jobs.empty())
            return times;
    }
    ReferenceTimes carried;
    if (load(fs::path(config::kSourceDir) / "grader" / "reference-times.json", machine, content, carried, true))
        return carried;
    return {};
}
