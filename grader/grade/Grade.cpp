#include "Grade.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "AtomicWrite.h"
#include "Build.h"
#include "GraderConfig.h"
#include "ImageDiff.h"
#include "Report.h"
#include "Rubric.h"
#include "Submission.h"
#include "TrustedRun.h"
#include "sandbox/Sandbox.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// One line of results.json's tests[].
struct TestResult
{
    std::string m_Name;
    double m_Score = 0;
    double m_MaxScore = 0;
    bool m_Passed = false;
    std::string m_Output;
    std::string m_Visibility = "visible";
};

bool japanese(const GradeOptions &o) { return o.m_Lang == "ja"; }

std::string say(const GradeOptions &o, const std::string &en, const std::string &ja)
{
    return japanese(o) ? ja : en;
}

// The file appears complete or not at all (see AtomicWrite.h); failing is a grader error.
void writeAtomically(const fs::path &path, const std::string &text)
{
    std::string error;
    if (!writeTextFileAtomically(path.string(), text, error))
        throw std::runtime_error("cannot write " + path.string() + ": " + error);
}

// A folder of this grading run's own under /tmp, open for traversal (0711) so that the
// sandbox's throwaway user can reach what it is shown, wherever the lab and the output
// folder lie. Removed when grading ends.
class PrivateWorkDir
{
public:
    PrivateWorkDir()
    {
        std::string tmpl = (fs::temp_directory_path() / "raylab-grade-XXXXXX").string();
        if (!mkdtemp(tmpl.data()))
            throw std::runtime_error("cannot make a work folder in " + fs::temp_directory_path().string());
        m_Path = tmpl;
        fs::permissions(m_Path, fs::perms::owner_all | fs::perms::group_exec | fs::perms::others_exec);
    }
    ~PrivateWorkDir()
    {
        std::error_code ignored;
        if (!std::getenv("RAYLAB_KEEP_WORK"))
            fs::remove_all(m_Path, ignored);
    }
    const fs::path &path() const { return m_Path; }

private:
    fs::path m_Path;
};

// ---- hidden tests ----------------------------------------------------------

// "suite.test" names of the hidden tests, in their order.
std::vector<std::pair<std::string, std::string>> listHiddenTests()
{
    const TrustedResult r = runTrusted({config::kHiddenTests, "--gtest_list_tests"}, {}, 60);
    if (r.m_ExitCode != 0)
        throw std::runtime_error("cannot list the hidden tests: " + r.m_Output);
    std::vector<std::pair<std::string, std::string>> tests;
    std::istringstream in(r.m_Output);
    std::string suite;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line.rfind("Running main", 0) == 0)
            continue;
        const std::string name = line.substr(0, line.find_first_of(" #"));
        if (line[0] != ' ')
            suite = name.substr(0, name.size() - 1); // drop the trailing '.'
        else if (!name.empty() || line.find_first_not_of(' ') != std::string::npos)
            tests.emplace_back(suite, line.substr(2, line.find_first_of(" #", 2) - 2));
    }
    return tests;
}

// Runs one hidden test in a process of its own and reads its verdict from the report
// that GoogleTest writes. The submission runs only inside the probe that test starts.
TestResult runHiddenTest(const std::string &suite, const std::string &test, const std::string &probe,
                         const fs::path &workDir, const GradeOptions &o)
{
    TestResult t;
    t.m_Name = suite + "/" + test;
    const fs::path report = workDir / ("hidden-" + suite + "." + test + ".json");
    fs::remove(report);
    const TrustedResult r = runTrusted(
        {config::kHiddenTests, "--gtest_filter=" + suite + "." + test,
         "--gtest_output=json:" + report.string(), "--gtest_brief=1"},
        {"RAYLAB_PROBE=" + probe, "RAYLAB_LANG=" + o.m_Lang}, 120);
    json j;
    try {
        std::ifstream in(report);
        j = json::parse(in);
        const json &tc = j.at("testsuites").at(0).at("testsuite").at(0);
        t.m_Passed = !tc.contains("failures");
        if (tc.contains("failures"))
            for (const json &f : tc["failures"]) {
                std::string msg = f.value("failure", "");
                // GoogleTest puts "file:line\n" first: the student needs only the message.
                const size_t nl = msg.find('\n');
                if (nl != std::string::npos && msg.substr(0, nl).find(".cpp:") != std::string::npos)
                    msg = msg.substr(nl + 1);
                if (msg.rfind("Failed\n", 0) == 0) // FAIL()'s own first line says nothing more
                    msg = msg.substr(7);
                t.m_Output += msg + "\n";
            }
    } catch (const std::exception &) {
        t.m_Passed = false;
        t.m_Output = say(o, "The test could not finish: ", "テストが最後まで実行できませんでした: ") +
                     r.describe() + "\n" + r.m_Output;
    }
    return t;
}

// ---- images ----------------------------------------------------------------

struct ImageOutcome
{
    TestResult m_Test;
    ReportImageRow m_Row;
};

ImageOutcome gradeImage(const RubricImage &img, const Rubric &rubric, const std::string &raytracer,
                        const fs::path &outDir, const fs::path &work, const GradeOptions &o, bool built)
{
    ImageOutcome out;
    out.m_Test.m_Name = "image/" + img.m_Name;
    out.m_Test.m_MaxScore = img.m_Points;
    out.m_Test.m_Visibility = img.m_Visibility;
    ReportImageRow &row = out.m_Row;
    row.m_Scene = img.m_Name;
    row.m_MaxScore = img.m_Points;

    const fs::path src = config::kSourceDir;
    const fs::path images = outDir / "images";
    fs::create_directories(images);
    const fs::path ref = images / (img.m_Name + ".reference.png");
    fs::copy_file(src / img.m_Reference, ref, fs::copy_options::overwrite_existing);
    row.m_RefPng = fs::relative(ref, outDir).string();
    if (!built) {
        row.m_Verdict = "NOT BUILT";
        out.m_Test.m_Output = say(o, "Not rendered: the submission did not build (see 'build').",
                                  "ビルドできなかったのでレンダリングしていません ('build' を参照)。");
        row.m_Message = out.m_Test.m_Output;
        return out;
    }

    // The render sees a copy of the scene file, the models and its output folder;
    // nothing of the source tree (not the references).
    const fs::path renderDir = work / "render" / img.m_Name;
    fs::create_directories(renderDir);
    const fs::path scene = work / "inputs" / "scenes" / (img.m_Name + ".cfg");
    fs::create_directories(scene.parent_path());
    fs::copy_file(src / img.m_Scene, scene, fs::copy_options::overwrite_existing);
    const fs::path models = work / "inputs" / "models";
    const fs::path rendered = renderDir / "image.png";
    SandboxSpec spec;
    // Threads count against the sandbox's process limit: at most 16.
    const int threads = o.m_RenderThreads > 0
                            ? o.m_RenderThreads
                            : static_cast<int>(std::min(16u, std::max(1u, std::thread::hardware_concurrency())));
    spec.m_Argv = {raytracer, scene.string(), "-o", rendered.string(), "-q",
                   "--threads", std::to_string(threads)};
    spec.m_ReadOnlyPaths = {raytracer, scene.string(), models.string()};
    spec.m_Environment = {"RAYLAB_MODELS_DIR=" + models.string()};
    spec.m_WritableDir = renderDir.string();
    spec.m_Limits.m_CpuSeconds = 240;
    spec.m_Limits.m_WallSeconds = 120;
    spec.m_Limits.m_MemoryBytes = size_t(2) << 30;
    const SandboxResult r = runSandboxed(spec);
    if (!r.exitedCleanly() || !fs::is_regular_file(rendered)) {
        row.m_Verdict = "NO IMAGE";
        out.m_Test.m_Output = say(o, "The raytracer did not produce an image: ",
                                  "レイトレーサが画像を出力しませんでした: ") + r.describe() + "\n" + r.m_Output;
        row.m_Message = out.m_Test.m_Output;
        return out;
    }
    const fs::path test = images / (img.m_Name + ".png");
    const fs::path diff = images / (img.m_Name + ".diff.png");
    fs::copy_file(rendered, test, fs::copy_options::overwrite_existing);
    const DiffResult d = compareFiles(ref.string(), test.string(), rubric.m_Diff, diff.string());
    const double credit = partialCredit(d, rubric.m_Diff);

    row.m_TestPng = fs::relative(test, outDir).string();
    if (fs::exists(diff))
        row.m_DiffPng = fs::relative(diff, outDir).string();
    row.m_FailingPercent = d.m_FailingPercent;
    row.m_ForgivenPixels = d.m_ForgivenPixels;
    row.m_MaxError = d.m_MaxError;
    row.m_Verdict = verdictName(d.m_Verdict);
    row.m_Score = out.m_Test.m_Score = img.m_Points * credit;
    row.m_Message = d.m_Message;
    out.m_Test.m_Passed = d.m_Verdict == DiffResult::Verdict::Pass ||
                          d.m_Verdict == DiffResult::Verdict::Warning;
    char numbers[256];
    std::snprintf(numbers, sizeof numbers, "%s: %.3f%% of pixels differ by more than %.3f "
                  "(%ld isolated silhouette pixels forgiven); max difference %.3f at (%d, %d).",
                  verdictName(d.m_Verdict), d.m_FailingPercent, rubric.m_Diff.m_Fail,
                  d.m_ForgivenPixels, d.m_MaxError, d.m_MaxX, d.m_MaxY);
    out.m_Test.m_Output = std::string(numbers) + "\n" + d.m_Message + "\n" +
                          say(o, "See report.html for the reference, your image and their difference.",
                              "参照画像・あなたの画像・差分は report.html で見られます。");
    return out;
}

// ---- output ----------------------------------------------------------------

json resultsJson(const std::vector<TestResult> &tests, double score, double seconds,
                 const std::string &output)
{
    json j;
    j["score"] = score;
    j["max_score"] = 100;
    j["execution_time"] = seconds;
    j["output"] = output;
    j["visibility"] = "visible";
    j["stdout_visibility"] = "hidden";
    j["tests"] = json::array();
    for (const TestResult &t : tests) {
        j["tests"].push_back({{"name", t.m_Name},
                              {"score", t.m_Score},
                              {"max_score", t.m_MaxScore},
                              {"status", t.m_Passed ? "passed" : "failed"},
                              {"output", t.m_Output},
                              {"visibility", t.m_Visibility}});
    }
    return j;
}

void printSummary(const std::string &name, const std::vector<TestResult> &tests, double score)
{
    std::map<std::string, std::pair<double, double>> groups; // group -> (score, max)
    std::map<std::string, int> failed;
    std::vector<std::string> order;
    for (const TestResult &t : tests) {
        const std::string group = t.m_Name.substr(0, t.m_Name.find('/'));
        if (!groups.count(group))
            order.push_back(group);
        groups[group].first += t.m_Score;
        groups[group].second += t.m_MaxScore;
        if (!t.m_Passed)
            failed[group]++;
    }
    std::printf("%s: %.2f / 100\n", name.c_str(), score);
    for (const std::string &g : order)
        std::printf("  %-24s %6.2f / %6.2f  %s\n", g.c_str(), groups[g].first, groups[g].second,
                    failed[g] ? (std::to_string(failed[g]) + " failed").c_str() : "ok");
}

} // namespace

double gradeSubmission(const GradeOptions &o)
{
    const auto start = std::chrono::steady_clock::now();
    const fs::path outDir = fs::absolute(o.m_OutDir);
    fs::create_directories(outDir);
    const PrivateWorkDir workDir;
    const fs::path &work = workDir.path();
    const fs::path src = config::kSourceDir;
    const Rubric rubric = loadRubric((src / "grader" / "rubric.json").string());

    std::vector<TestResult> tests;
    std::string summary;

    // 1. The files, and the build.
    const Submission sub = collectSubmission(o.m_Submission, (work / "submission").string(),
                                             (work / "src").string(),
                                             (src / "student" / "assignment").string());
    TestResult build;
    build.m_Name = "build";
    for (const SubmittedFile &f : sub.m_Files)
        build.m_Output += f.m_Name + ": " + (f.m_Source.empty() ? f.m_Note : f.m_Source +
                          (f.m_Note.empty() ? "" : " (" + f.m_Note + ")")) + "\n";
    for (const std::string &n : sub.m_Notes)
        build.m_Output += n + "\n";
    stageBuildInputs((work / "inputs").string());
    fs::copy(src / "models", work / "inputs" / "models", fs::copy_options::recursive);
    const BuildResult b = buildSubmission((work / "src").string(), (work / "build").string(),
                                          (work / "inputs").string());
    build.m_Passed = b.m_Ok;
    build.m_Output += b.m_Ok ? say(o, "Built.\n", "ビルドできました。\n")
                             : say(o, "The submission did not build:\n", "ビルドできませんでした:\n");
    build.m_Output += b.m_Log;
    tests.push_back(build);

    // 2. Hidden tests, each in its own process.
    const auto hidden = listHiddenTests();
    for (const RubricSuite &suite : rubric.m_Suites) {
        int count = 0;
        for (const auto &t : hidden)
            count += t.first == suite.m_Name;
        if (count == 0)
            throw std::runtime_error("the rubric names suite " + suite.m_Name + ", which has no tests");
        for (const auto &t : hidden) {
            if (t.first != suite.m_Name)
                continue;
            TestResult r;
            if (b.m_Ok) {
                r = runHiddenTest(t.first, t.second, b.m_ProbePath, work, o);
            } else {
                r.m_Name = t.first + "/" + t.second;
                r.m_Output = say(o, "Not run: the submission did not build (see 'build').",
                                 "ビルドできなかったので実行していません ('build' を参照)。");
            }
            r.m_MaxScore = suite.m_Points / count;
            r.m_Score = r.m_Passed ? r.m_MaxScore : 0;
            r.m_Visibility = suite.m_Visibility;
            tests.push_back(r);
        }
    }

    // 3. Grading renders and their comparison.
    ReportData report;
    for (const RubricImage &img : rubric.m_Images) {
        ImageOutcome io = gradeImage(img, rubric, b.m_RaytracerPath, outDir, work, o, b.m_Ok);
        tests.push_back(io.m_Test);
        report.m_Images.push_back(io.m_Row);
    }

    double score = 0;
    for (const TestResult &t : tests)
        score += t.m_Score;
    score = std::round(score * 1e4) / 1e4; // an even split of points need not add up exactly
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string sandbox = sandboxDescription();
    summary = say(o, "Graded ", "採点: ") + sub.m_Name + "\n" + sandbox + "\n";

    // 4. Results, report, summary.
    writeAtomically(outDir / "results.json", resultsJson(tests, score, seconds, summary).dump(2) + "\n");
    report.m_Submission = sub.m_Name;
    report.m_Score = score;
    report.m_MaxScore = 100;
    report.m_Sandbox = sandbox;
    for (const TestResult &t : tests)
        report.m_Tests.push_back({t.m_Name, t.m_Score, t.m_MaxScore, t.m_Passed ? "passed" : "failed",
                                  t.m_Output});
    writeHtmlReport((outDir / "report.html").string(), report);
    if (!o.m_Quiet)
        printSummary(sub.m_Name, tests, score);
    return score;
}
