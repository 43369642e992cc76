#include "GradeClass.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/AtomicWrite.h"
#include "Calibration.h"
#include "Isolation.h"
#include "Submission.h"
#include "TrustedRun.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

bool isSubmission(const fs::directory_entry &e)
{
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] == '.')
        return false;
    return e.is_directory() || (e.is_regular_file() && isSubmissionFileName(name));
}

std::string stem(const fs::path &p) { return submissionName(p.string()); }

std::string csvField(const std::string &s)
{
    if (s.find_first_of(",\"\n") == std::string::npos)
        return s;
    std::string q = "\"";
    for (char c : s)
        q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string fmt(double x)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", x);
    return buf;
}

} // namespace

int gradeClass(const std::string &classDir, const GradeOptions &options, int jobs, const std::string &self)
{
    std::vector<fs::path> subs;
    for (const auto &e : fs::directory_iterator(classDir))
        if (isSubmission(e))
            subs.push_back(e.path());
    std::sort(subs.begin(), subs.end());
    const fs::path out = fs::absolute(options.m_OutDir);
    fs::create_directories(out);

    // Renders share the cores among the graders running at once.
    const int cores = std::max(1u, std::thread::hardware_concurrency());
    const int threads = std::max(1, cores / jobs);
    // Measured (if need be) before the graders start, so that they all find it.
    GradeOptions timing = options;
    timing.m_RenderThreads = threads;
    referenceTimes(timing);
    checkIsolation(options.m_UnsafeNoIsolation); // refused for one, refused for all
    std::vector<std::string> extra;
    if (options.m_DeadlineSeconds > 0)
        extra = {"--deadline", std::to_string(options.m_DeadlineSeconds)};
    if (options.m_UnsafeNoIsolation)
        extra.push_back("--unsafe-no-isolation");
    std::vector<TrustedResult> results(subs.size());
    std::vector<std::thread> pool;
    std::atomic<size_t> next{0};
    for (int j = 0; j < jobs; j++)
        pool.emplace_back([&]() {
            for (size_t i; (i = next.fetch_add(1)) < subs.size();) {
                const fs::path dir = out / stem(subs[i]);
                std::vector<std::string> argv = {self,
                                                 "--submission",
                                                 subs[i].string(),
                                                 "--out",
                                                 dir.string(),
                                                 "--lang",
                                                 langCode(options.m_Lang),
                                                 "--threads",
                                                 std::to_string(threads),
                                                 "--quiet"};
                argv.insert(argv.end(), extra.begin(), extra.end());
                results[i] = runTrusted(argv, {}, 3600);
                std::printf("%-32s %s\n", stem(subs[i]).c_str(),
                            results[i].m_ExitCode == 0 ? "graded"
                                                       : ("grader failed: " + results[i].describe()).c_str());
                std::fflush(stdout);
            }
        });
    for (auto &t : pool)
        t.join();

    // The gradebook: one row per submission, one column per test group.
    std::vector<std::string> groups;
    std::vector<std::map<std::string, double>> perGroup(subs.size());
    std::vector<double> scores(subs.size(), 0);
    std::vector<std::string> status(subs.size());
    for (size_t i = 0; i < subs.size(); i++) {
        std::ifstream in(out / stem(subs[i]) / "results.json");
        try {
            const json j = json::parse(in);
            scores[i] = j.at("score");
            for (const json &t : j.at("tests")) {
                const std::string name = t.at("name");
                const std::string group = name.substr(0, name.find('/'));
                if (std::find(groups.begin(), groups.end(), group) == groups.end())
                    groups.push_back(group);
                perGroup[i][group] += t.at("score").get<double>();
            }
            status[i] = "graded";
        } catch (const std::exception &) {
            status[i] = "error: " + results[i].describe();
        }
    }
    std::ostringstream csv;
    csv << "submission,score,max_score,status";
    for (const auto &g : groups)
        csv << "," << csvField(g);
    csv << "\n";
    int failures = 0;
    for (size_t i = 0; i < subs.size(); i++) {
        csv << csvField(stem(subs[i])) << "," << fmt(scores[i]) << ",100," << csvField(status[i]);
        for (const auto &g : groups)
            csv << "," << fmt(perGroup[i].count(g) ? perGroup[i][g] : 0);
        csv << "\n";
        failures += status[i] != "graded";
    }
    std::string error;
    if (!writeTextFileAtomically((out / "gradebook.csv").string(), csv.str(), error))
        throw std::runtime_error("cannot write the gradebook: " + error);
    std::printf("gradebook: %s (%zu submissions, %d not graded)\n", (out / "gradebook.csv").c_str(), subs.size(),
                failures);
    return failures ? 1 : 0;
}
