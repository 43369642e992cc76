#include "GradeClass.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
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
#include "Csv.h"
#include "Calibration.h"
#include "ClassFolder.h"
#include "ClassReport.h"
#include "Isolation.h"
#include "Submission.h"
#include "TrustedRun.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string stem(const fs::path &p) { return submissionName(p.string()); }

std::string fmt(double x)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", x);
    return buf;
}

// Grades every submission into out/<name>/, up to jobs at once; each one's driver
// result and wall-clock seconds.
std::vector<std::pair<TrustedResult, double>> gradeAll(const std::vector<fs::path> &subs, const fs::path &out,
                                                       const GradeOptions &options, int jobs, const std::string &self)
{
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
    std::vector<std::pair<TrustedResult, double>> results(subs.size());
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
                const auto start = std::chrono::steady_clock::now();
                results[i].first = runTrusted(argv, {}, 3600);
                results[i].second = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                std::printf("%-32s %s\n", stem(subs[i]).c_str(),
                            results[i].first.m_ExitCode == 0
                                ? "graded"
                                : ("grader failed: " + results[i].first.describe()).c_str());
                std::fflush(stdout);
            }
        });
    for (auto &t : pool)
        t.join();
    return results;
}

// Each submission's results.json, where it could be read.
std::vector<ClassMember> readResults(const std::vector<fs::path> &subs, const fs::path &out,
                                     const std::vector<std::pair<TrustedResult, double>> &runs)
{
    std::vector<ClassMember> members(subs.size());
    for (size_t i = 0; i < subs.size(); i++) {
        ClassMember &m = members[i];
        m.m_Name = stem(subs[i]);
        m.m_WallSeconds = runs[i].second;
        std::ifstream in(out / m.m_Name / "results.json");
        try {
            m.m_Results = json::parse(in);
            m.m_Results.at("score").get<double>();
            m.m_Results.at("tests").at(0);
            m.m_Graded = true;
        } catch (const std::exception &) {
            const std::string &output = runs[i].first.m_Output;
            m.m_Failure = runs[i].first.describe() + (output.empty() ? "" : ": " + output);
            m.m_Results = json();
        }
    }
    return members;
}

void writeFile(const fs::path &path, const std::string &text)
{
    std::string error;
    if (!writeTextFileAtomically(path.string(), text, error))
        throw std::runtime_error("cannot write " + path.string() + ": " + error);
}

// The gradebook: one row per submission, one column per test group (suite). Returns how
// many were not graded.
int writeGradebook(const fs::path &path, const std::vector<ClassMember> &members)
{
    std::vector<std::string> groups;
    std::vector<std::map<std::string, double>> perGroup(members.size());
    for (size_t i = 0; i < members.size(); i++) {
        if (!members[i].m_Graded)
            continue;
        for (const json &t : members[i].m_Results.at("tests")) {
            const std::string name = t.value("name", "");
            const std::string group = name.substr(0, name.find('/'));
            if (std::find(groups.begin(), groups.end(), group) == groups.end())
                groups.push_back(group);
            perGroup[i][group] += t.value("score", 0.0);
        }
    }
    std::ostringstream csv;
    csv << "submission,score,max_score,status";
    for (const auto &g : groups)
        csv << "," << csvField(g);
    csv << "\n";
    int failures = 0;
    for (size_t i = 0; i < members.size(); i++) {
        const ClassMember &m = members[i];
        csv << csvField(m.m_Name) << "," << fmt(m.m_Graded ? m.m_Results.value("score", 0.0) : 0) << ",100,"
            << csvField(m.m_Graded ? "graded" : "error: " + m.m_Failure.substr(0, m.m_Failure.find('\n')));
        for (const auto &g : groups)
            csv << "," << fmt(perGroup[i].count(g) ? perGroup[i][g] : 0);
        csv << "\n";
        failures += !m.m_Graded;
    }
    writeFile(path, csv.str());
    return failures;
}

// Runs raylab_similarity (beside this program) on the class; what it said, and its top
// pairs read back from similarity.csv.
void compareClass(const std::string &classDir, const std::string &pastDir, const fs::path &out, const std::string &self,
                  ClassReportData &data)
{
    const fs::path program = fs::path(self).parent_path() / "raylab_similarity";
    if (!fs::exists(program)) {
        data.m_SimilarityLine = "similarity: not computed: " + program.string() + " is not built";
        return;
    }
    std::vector<std::string> argv = {program.string(), "--class", classDir, "--out", out.string()};
    if (!pastDir.empty())
        argv.insert(argv.end(), {"--past", pastDir});
    const TrustedResult r = runTrusted(argv, {}, 1800);
    data.m_SimilarityLine = r.m_Output.substr(0, r.m_Output.find('\n'));
    if (r.m_ExitCode != 0 && data.m_SimilarityLine.empty())
        data.m_SimilarityLine = "similarity: not computed: raylab_similarity " + r.describe();
    std::ifstream csv(out / "similarity.csv");
    std::string line;
    std::getline(csv, line); // the header
    while (data.m_Similar.size() < 10 && std::getline(csv, line)) {
        const std::vector<std::string> fields = csvFields(line); // first,second,similarity,...
        SimilarPair p;
        if (fields.size() >= 3) {
            p.m_First = fields[0];
            p.m_Second = fields[1];
            p.m_Similarity = std::atof(fields[2].c_str());
        }
        data.m_Similar.push_back(p);
    }
    data.m_HaveSimilarityHtml = r.m_ExitCode == 0 && fs::exists(out / "similarity.html");
}

} // namespace

int gradeClass(const std::string &classDir, const GradeOptions &options, int jobs, const std::string &self,
               const std::string &pastDir)
{
    const std::vector<fs::path> subs = classSubmissions(classDir);
    const fs::path out = fs::absolute(options.m_OutDir);
    fs::create_directories(out);
    const auto runs = gradeAll(subs, out, options, jobs, self);

    ClassReportData data;
    data.m_Members = readResults(subs, out, runs);
    const int failures = writeGradebook(out / "gradebook.csv", data.m_Members);
    std::printf("gradebook: %s (%zu submissions, %d not graded)\n", (out / "gradebook.csv").c_str(), subs.size(),
                failures);
    compareClass(classDir, pastDir, out, self, data);
    std::printf("%s\n", data.m_SimilarityLine.c_str());
    writeFile(out / "class.html", renderClassReport(data));
    std::printf("class report: %s\n", (out / "class.html").c_str());
    return failures ? 1 : 0;
}
