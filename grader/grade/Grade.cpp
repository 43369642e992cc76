#include "Grade.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <exception>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "core/AtomicWrite.h"
#include "Build.h"
#include "Calibration.h"
#include "GraderConfig.h"
#include "ImageDiff.h"
#include "Isolation.h"
#include "Limits.h"
#include "Phrases.h"
#include "Report.h"
#include "Rubric.h"
#include "Submission.h"
#include "TraceReport.h"
#include "TrustedRun.h"
#include "WorkDir.h"
#include "probe/ProbeClient.h"
#include "results/ResultWriters.h"
#include "sandbox/Sandbox.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// GoogleTest's JSON report writes each byte over 0x7F of a UTF-8 message as a "\u00XX"
// of its own, so the parsed text is the message's bytes read as Latin-1: gives the bytes
// back (text that is not such, or whose bytes are not UTF-8, stays as it is).
std::string utf8FromGtestJson(const std::string &text)
{
    std::string bytes;
    for (size_t i = 0; i < text.size(); i++) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c < 0x80)
            bytes += char(c);
        else if ((c == 0xC2 || c == 0xC3) && i + 1 < text.size())
            bytes += char(((c & 0x03) << 6) | (static_cast<unsigned char>(text[++i]) & 0x3F));
        else
            return text; // beyond U+00FF: not GoogleTest's escaping
    }
    try {
        (void)json(bytes).dump(); // throws on bytes that are not UTF-8
    } catch (const json::exception &) {
        return text;
    }
    return bytes;
}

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

// The width and height of a PNG file (from its IHDR chunk); 0, 0 when unreadable.
std::pair<int, int> pngSize(const fs::path &png)
{
    std::ifstream in(png, std::ios::binary);
    unsigned char header[24] = {};
    if (!in.read(reinterpret_cast<char *>(header), sizeof header))
        return {0, 0};
    const auto be32 = [&](int at) {
        return int(unsigned(header[at]) << 24 | unsigned(header[at + 1]) << 16 | unsigned(header[at + 2]) << 8 |
                   unsigned(header[at + 3]));
    };
    return {be32(16), be32(20)};
}

std::string secondsText(double s)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.1f s", s);
    return text;
}

// "14.2 MB", "80 kB", "900 bytes": what a program printed, for a student.
std::string bytesText(size_t bytes)
{
    char text[32];
    if (bytes >= 1000 * 1000)
        std::snprintf(text, sizeof text, "%.1f MB", double(bytes) / 1e6);
    else if (bytes >= 1000)
        std::snprintf(text, sizeof text, "%.0f kB", double(bytes) / 1e3);
    else
        std::snprintf(text, sizeof text, "%zu bytes", bytes);
    return text;
}

bool timeLimit(SandboxResult::Status status)
{
    return status == SandboxResult::Status::TimedOut || status == SandboxResult::Status::CpuLimit;
}

// Threads per render; they count against the sandbox's process limit: at most 16.
int renderThreads(const GradeOptions &o)
{
    if (o.m_RenderThreads > 0)
        return o.m_RenderThreads;
    return static_cast<int>(std::min(16u, std::max(1u, std::thread::hardware_concurrency())));
}

// One grading run: the submission's build, tests and renders, each as a job of the
// schedule (Limits.h).
class Grading
{
public:
    Grading(const GradeOptions &o, const Limits &limits, ReferenceTimes *record)
        : m_O(o), m_Limits(limits), m_Record(record), m_Start(std::chrono::steady_clock::now())
    {}

    double run();

private:
    std::string say(const std::string &en, const std::string &ja) const { return inLang(m_O.m_Lang, en, ja); }
    std::string notRunBudget() const
    {
        return say("Not run: the time budget was used up.", "実行していません: 採点の持ち時間を使い切りました。");
    }
    // For a job whose program printed more than the sandbox keeps: printing costs only
    // the time it takes, and this note.
    std::string printedNote(size_t printed, size_t kept) const
    {
        if (printed <= kept)
            return "";
        const std::string keptText = std::to_string(kept >> 10) + " KiB";
        return say("Your code printed " + bytesText(printed) + " (kept the first " + keptText +
                       "): remove debug output (cout, printf) before handing in; printing makes your code slower.",
                   "あなたのコードは " + bytesText(printed) + " 出力しました (最初の " + keptText +
                       " だけ残しました): 提出前にデバッグ出力 (cout, printf) "
                       "を消してください。出力すると遅くなります。") +
               "\n";
    }
    // The line that says why nothing was graded, or "".
    std::string unusableLine() const
    {
        return m_Unusable.empty() ? ""
                                  : say("Nothing could be graded (score 0): ", "採点できるものがありません (0 点): ") +
                                        m_Unusable + "\n";
    }
    // Why a test or image was not run when the build did not give programs to run.
    std::string notBuilt(bool image) const
    {
        if (!m_Unusable.empty())
            return image ? say("Not rendered: nothing in the submission could be graded (see 'build').",
                               "提出物に採点できるものがないのでレンダリングしていません ('build' を参照)。")
                         : say("Not run: nothing in the submission could be graded (see 'build').",
                               "提出物に採点できるものがないので実行していません ('build' を参照)。");
        return image ? say("Not rendered: the submission did not build (see 'build').",
                           "ビルドできなかったのでレンダリングしていません ('build' を参照)。")
                     : say("Not run: the submission did not build (see 'build').",
                           "ビルドできなかったので実行していません ('build' を参照)。");
    }
    // The framework staged beside the files in m_Work/src, and those built.
    BuildResult buildFiles(const fs::path &src)
    {
        stageBuildInputs((m_Work / "inputs").string());
        fs::copy(src / "models", m_Work / "inputs" / "models", fs::copy_options::recursive);
        return buildSubmission((m_Work / "src").string(), (m_Work / "build").string(), (m_Work / "inputs").string(),
                               [this](const std::string &job, SandboxSpec spec) {
                                   Schedule::Slot slot;
                                   SandboxResult r = runJob(job, std::move(spec), slot);
                                   // A compile killed at a limit the deadline shortened ran out of
                                   // budget, as a render does (gradeImage).
                                   if (slot.m_CutByDeadline && timeLimit(r.m_Status))
                                       r.m_Error = kBudgetUsedUp;
                                   return r;
                               });
    }
    std::string stoppedBudget(double seconds) const
    {
        return say("Stopped after " + secondsText(seconds) + ": the time budget was used up.",
                   secondsText(seconds) + " で打ち切りました: 採点の持ち時間を使い切りました。");
    }

    // The time a job took, added to its phase's (the part of its name before the first
    // '/'): results.json's limits.phase_seconds, class.html's slowest gradings.
    void addPhaseTime(const std::string &job, double wall)
    {
        std::lock_guard<std::mutex> lock(m_RecordMutex);
        m_PhaseSeconds[job.substr(0, job.find('/'))] += wall;
    }

    void recordTime(const std::string &job, double wall, double cpu)
    {
        if (!m_Record)
            return;
        std::lock_guard<std::mutex> lock(m_RecordMutex);
        ReferenceTime &t = m_Record->m_Jobs[job]; // the longest, for jobs measured many times
        t.m_Wall = std::max(t.m_Wall, wall);
        t.m_Cpu = std::max(t.m_Cpu, cpu);
    }

    SandboxResult runJob(const std::string &job, SandboxSpec spec, Schedule::Slot &slot);
    TestResult runHiddenTest(const std::string &suite, const std::string &test, const std::string &probe);
    std::string probeStartFailure(const std::string &probe);
    struct ImageOutcome
    {
        TestResult m_Test;
        ReportImageRow m_Row;
    };
    ImageOutcome gradeImage(const RubricImage &img, const Rubric &rubric, const BuildResult &build);
    SandboxResult render(const std::string &job, const RubricImage &img, const std::string &raytracer, int width,
                         int height, const fs::path &outputPng, Schedule::Slot &slot,
                         const std::vector<std::string> &extra = {});
    void traceWorstPixel(const RubricImage &img, const BuildResult &build, const fs::path &diff, ImageOutcome &out);
    ReportTrace traceSubmission(const RubricImage &img, const BuildResult &build, int x, int y);
    ReportTrace traceReference(const RubricImage &img, int x, int y);

    std::vector<std::string> plan(const Rubric &rubric,
                                  const std::vector<std::pair<std::string, std::string>> &hidden) const;
    json limitsJson() const;
    std::string limitsSummary() const;

    const GradeOptions &m_O;
    const Limits &m_Limits;
    ReferenceTimes *m_Record;
    std::string m_Unusable; // why nothing of the submission can be graded (Submission::m_Unusable)
    std::chrono::steady_clock::time_point m_Start;
    std::unique_ptr<Schedule> m_Schedule;
    std::mutex m_RecordMutex;                     // the tests and the renders record their times from two threads
    std::map<std::string, double> m_PhaseSeconds; // by phase: the time its jobs took
    fs::path m_Work, m_OutDir;
    int m_Threads = 1;
};

SandboxResult Grading::runJob(const std::string &job, SandboxSpec spec, Schedule::Slot &slot)
{
    slot = m_Schedule->start(job);
    if (!slot.m_Run) {
        SandboxResult r;
        r.m_Status = SandboxResult::Status::StartFailed;
        r.m_Error = kBudgetUsedUp;
        return r;
    }
    spec.m_Limits = sandboxLimitsFor(slot.m_Limit, spec.m_Limits);
    const SandboxResult r = runSandboxed(spec);
    addPhaseTime(job, r.m_WallSeconds);
    if (r.exitedCleanly())
        recordTime(job, r.m_WallSeconds, r.m_CpuSeconds);
    return r;
}

// Runs one hidden test in a process of its own and reads its verdict from the report
// that GoogleTest writes. The submission runs only inside the probe that test starts.
TestResult Grading::runHiddenTest(const std::string &suite, const std::string &test, const std::string &probe)
{
    TestResult t;
    t.m_Name = suite + "/" + test;
    const std::string job = "test/" + t.m_Name;
    const Schedule::Slot slot = m_Schedule->start(job);
    if (!slot.m_Run) {
        t.m_Output = notRunBudget();
        return t;
    }
    const fs::path report = m_Work / "grader" / ("hidden-" + suite + "." + test + ".json");
    const fs::path calls = m_Work / "grader" / "probe-calls.log";
    fs::remove(report);
    fs::remove(calls);
    const JobLimit query = m_Limits.forJob("probe.query");
    const double wall = slot.m_Limit.m_Wall;
    char numbers[160];
    std::snprintf(numbers, sizeof numbers,
                  "RAYLAB_PROBE_WALL_SECONDS=%.3f|RAYLAB_PROBE_CPU_SECONDS=%.3f|"
                  "RAYLAB_PROBE_DEADLINE=%.3f",
                  query.m_Wall, wall, monotonicSeconds() + wall);
    std::vector<std::string> env = {"RAYLAB_PROBE=" + probe, "RAYLAB_LANG=" + std::string(langCode(m_O.m_Lang)),
                                    "RAYLAB_PROBE_LOG=" + calls.string(), sandboxGroupEnvironment(),
                                    sandboxEnvironmentSetting()};
    std::stringstream split(numbers);
    for (std::string entry; std::getline(split, entry, '|');)
        env.push_back(entry);
    const auto started = std::chrono::steady_clock::now();
    // The test ends itself at its deadline (each call is cut to it); the grace is for
    // writing its report.
    const TrustedResult r = runTrusted({config::kHiddenTests, "--gtest_filter=" + suite + "." + test,
                                        "--gtest_output=json:" + report.string(), "--gtest_brief=1"},
                                       env, wall + 2);
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    addPhaseTime(job, took);
    bool ranOutOfTime = r.m_TimedOut;
    size_t printed = 0;
    std::ifstream log(calls);
    for (std::string function, ended; log >> function;) {
        double callWall = 0;
        size_t callPrinted = 0;
        log >> callWall >> ended >> callPrinted;
        if (ended == "answered")
            recordTime("probe.query", callWall, 0);
        ranOutOfTime = ranOutOfTime || ended == "wall-limit";
        printed += callPrinted;
    }
    try {
        std::ifstream in(report);
        const json j = json::parse(in);
        const json &tc = j.at("testsuites").at(0).at("testsuite").at(0);
        t.m_Passed = !tc.contains("failures");
        if (tc.contains("failures"))
            for (const json &f : tc["failures"]) {
                std::string msg = utf8FromGtestJson(f.value("failure", ""));
                // GoogleTest puts "file:line\n" first: the student needs only the message.
                const size_t nl = msg.find('\n');
                if (nl != std::string::npos && msg.substr(0, nl).find(".cpp:") != std::string::npos)
                    msg = msg.substr(nl + 1);
                if (msg.rfind("Failed\n", 0) == 0) // FAIL()'s own first line says nothing more
                    msg = msg.substr(7);
                t.m_Output += withoutAssertionText(msg) + "\n"; // only our own words
            }
    } catch (const std::exception &) {
        t.m_Passed = false;
        t.m_Output = r.m_TimedOut ? say("The test did not finish within its limit of " + secondsText(wall) + ".",
                                        "テストが制限時間 " + secondsText(wall) + " 以内に終わりませんでした。") +
                                        "\n"
                                  : say("The test could not finish: ", "テストが最後まで実行できませんでした: ") +
                                        r.describe() + "\n" + r.m_Output;
    }
    if (t.m_Passed)
        recordTime(job, took, 0);
    else if (slot.m_CutByDeadline && ranOutOfTime && took >= wall - 0.5)
        t.m_Output = stoppedBudget(took) + "\n" + t.m_Output;
    t.m_Output = printedNote(printed, ProbeLimits().m_MaxOutputBytes) + t.m_Output;
    return t;
}

// "" when the probe answers a question that runs none of the submission's code (an
// empty mesh, no rays) within its limit; else why not, for every test's feedback. A
// program that cannot even start (a static initialiser that never returns) so costs
// one limit, not one per test.
std::string Grading::probeStartFailure(const std::string &probe)
{
    const Schedule::Slot slot = m_Schedule->start("probe.start");
    if (!slot.m_Run)
        return notRunBudget();
    ProbeClient client(probe);
    ProbeLimits limits;
    limits.m_WallSeconds = slot.m_Limit.m_Wall;
    limits.m_CpuSeconds = slot.m_Limit.m_Cpu;
    client.setLimits(limits);
    try {
        client.meshHit({}, {});
        recordTime("probe.start", client.lastWallSeconds(), 0);
        return "";
    } catch (const ProbeFailure &f) {
        if (slot.m_CutByDeadline && f.kind() == ProbeFailure::Kind::TimedOut)
            return stoppedBudget(client.lastWallSeconds());
        return say("Not run: your program did not start properly, so no test could run: it was asked a question "
                   "that calls none of your functions (an empty mesh, no rays), and did not answer within " +
                       describeTimes(limits.m_WallSeconds, limits.m_CpuSeconds) +
                       ". Does something run before main (a static initializer) that is slow, loops or crashes?",
                   "実行していません: プログラムが正常に起動しなかったため、どのテストも実行できませんでした。"
                   "あなたの関数を一つも呼ばない問い合わせ (空のメッシュ、レイなし) に " +
                       describeTimes(limits.m_WallSeconds, limits.m_CpuSeconds) +
                       " 以内に答えませんでした。main より前に実行される処理 (静的初期化) が遅い、"
                       "止まらない、または異常終了していませんか?") +
               "\n" + f.what();
    }
}

SandboxResult Grading::render(const std::string &job, const RubricImage &img, const std::string &raytracer, int width,
                              int height, const fs::path &outputPng, Schedule::Slot &slot,
                              const std::vector<std::string> &extra)
{
    // The render sees a copy of the scene file, the models and its output folder;
    // nothing of the source tree (not the references).
    const fs::path dir = outputPng.parent_path();
    fs::create_directories(dir);
    const fs::path scene = m_Work / "inputs" / "scenes" / (img.m_Name + ".cfg");
    fs::create_directories(scene.parent_path());
    fs::copy_file(fs::path(config::kSourceDir) / img.m_Scene, scene, fs::copy_options::overwrite_existing);
    const fs::path models = m_Work / "inputs" / "models";
    SandboxSpec spec;
    spec.m_Argv = {raytracer, scene.string(), "-o", outputPng.string(), "-q", "--threads", std::to_string(m_Threads)};
    spec.m_Argv.insert(spec.m_Argv.end(), {"--width", std::to_string(width), "--height", std::to_string(height)});
    spec.m_Argv.insert(spec.m_Argv.end(), extra.begin(), extra.end());
    spec.m_ReadOnlyPaths = {raytracer, scene.string(), models.string()};
    spec.m_Environment = {"RAYLAB_MODELS_DIR=" + models.string()};
    if (!extra.empty()) // a pixel trace: its words in the report's language
        spec.m_Environment.push_back("RAYLAB_LANG=" + std::string(langCode(m_O.m_Lang)));
    spec.m_WritableDir = dir.string();
    const SandboxResult r = runJob(job, spec, slot);
    fs::remove(scene); // no other run sees this scene (a hidden one, maybe)
    return r;
}

Grading::ImageOutcome Grading::gradeImage(const RubricImage &img, const Rubric &rubric, const BuildResult &build)
{
    ImageOutcome out;
    out.m_Test.m_Name = "image/" + img.m_Name;
    out.m_Test.m_MaxScore = img.m_Points;
    out.m_Test.m_Visibility = img.m_Visibility;
    ReportImageRow &row = out.m_Row;
    row.m_Scene = img.m_Name;
    row.m_MaxScore = img.m_Points;

    // The reference goes into the report's folder only once the scene has been rendered.
    const fs::path images = m_OutDir / "images";
    fs::create_directories(images);
    const fs::path reference = fs::path(config::kSourceDir) / img.m_Reference;
    const fs::path ref = images / (img.m_Name + ".reference.png");
    row.m_RefPng = fs::relative(ref, m_OutDir).string();
    out.m_Test.m_Images.push_back({ResultImage::Kind::Reference, row.m_RefPng});
    const auto noImage = [&](const std::string &verdict, const std::string &message) {
        fs::copy_file(reference, ref, fs::copy_options::overwrite_existing);
        row.m_Verdict = verdict;
        out.m_Test.m_Output = row.m_Message = message;
        return out;
    };
    if (!build.m_Ok)
        return noImage(build.m_OutOfTime ? "NOT RUN" : "NOT BUILT",
                       build.m_OutOfTime ? notRunBudget() : notBuilt(true));

    // First a preview at 1/16 of the width and height: a raytracer that cannot finish
    // that within its limit would not finish the full image either, and costs one short
    // limit instead of a long one.
    const int width = img.m_Width, height = img.m_Height;
    const fs::path renderDir = m_Work / "render" / img.m_Name;
    const int pw = std::max(1, width / 16), ph = std::max(1, height / 16);
    Schedule::Slot slot;
    const SandboxResult preview =
        render("render.preview/" + img.m_Name, img, build.m_RaytracerPath, pw, ph, renderDir / "preview.png", slot);
    const auto budgetOrLimit = [&](const SandboxResult &r, const std::string &what) -> std::string {
        if (r.m_Status == SandboxResult::Status::StartFailed && r.m_Error == kBudgetUsedUp)
            return notRunBudget();
        if (slot.m_CutByDeadline && timeLimit(r.m_Status))
            return stoppedBudget(r.m_WallSeconds);
        return what;
    };
    if (!preview.exitedCleanly() && (timeLimit(preview.m_Status) || preview.m_Error == kBudgetUsedUp))
        return noImage(
            preview.m_Error == kBudgetUsedUp ? "NOT RUN" : "NO IMAGE",
            printedNote(preview.m_OutputBytes, preview.m_Limits.m_MaxOutputBytes) +
                budgetOrLimit(preview,
                              say("Not rendered at the grading size: the raytracer did not finish a " +
                                      std::to_string(pw) + "x" + std::to_string(ph) + " preview of this scene: ",
                                  "採点用のサイズではレンダリングしていません: この場面の " + std::to_string(pw) + "x" +
                                      std::to_string(ph) + " のプレビューが終わりませんでした: ") +
                                  preview.describe() + "\n" + preview.m_Output));

    const fs::path rendered = renderDir / "image.png";
    const SandboxResult r = render("render/" + img.m_Name, img, build.m_RaytracerPath, width, height, rendered, slot);
    const std::string printed = printedNote(r.m_OutputBytes, r.m_Limits.m_MaxOutputBytes);
    if (!r.exitedCleanly() || !fs::is_regular_file(rendered))
        return noImage(r.m_Error == kBudgetUsedUp ? "NOT RUN" : "NO IMAGE",
                       printed + budgetOrLimit(r, say("The raytracer did not produce an image: ",
                                                      "レイトレーサが画像を出力しませんでした: ") +
                                                      r.describe() + "\n" + r.m_Output));
    const fs::path test = images / (img.m_Name + ".png");
    const fs::path diff = images / (img.m_Name + ".diff.png");
    fs::copy_file(reference, ref, fs::copy_options::overwrite_existing);
    fs::copy_file(rendered, test, fs::copy_options::overwrite_existing);
    const DiffResult d = compareFiles(ref.string(), test.string(), rubric.m_Diff, diff.string());
    const double credit = partialCredit(d, rubric.m_Diff);

    row.m_TestPng = fs::relative(test, m_OutDir).string();
    out.m_Test.m_Images.push_back({ResultImage::Kind::Submission, row.m_TestPng});
    if (fs::exists(diff)) {
        row.m_DiffPng = fs::relative(diff, m_OutDir).string();
        out.m_Test.m_Images.push_back({ResultImage::Kind::Difference, row.m_DiffPng});
    }
    row.m_FailingPercent = d.m_FailingPercent;
    row.m_ForgivenPixels = d.m_ForgivenPixels;
    row.m_MaxError = d.m_MaxError;
    row.m_Verdict = verdictName(d.m_Verdict);
    row.m_Score = out.m_Test.m_Score = img.m_Points * credit;
    row.m_Message = diffMessage(d, rubric.m_Diff, m_O.m_Lang);
    out.m_Test.m_Passed = d.m_Verdict == DiffResult::Verdict::Pass || d.m_Verdict == DiffResult::Verdict::Warning;
    out.m_Test.m_Output = printed + diffSummary(d, rubric.m_Diff, m_O.m_Lang) + "\n" + row.m_Message + "\n" +
                          say("See report.html for the reference, your image and their difference.",
                              "参照画像・あなたの画像・差分は report.html で見られます。");
    if (!out.m_Test.m_Passed && fs::exists(diff))
        traceWorstPixel(img, build, diff, out);
    return out;
}

// A failed image: the pixel trace (raytracer --pixel) of the framed region's centre, with
// the submission's raytracer and, where the grader has it, the reference solution's, for
// the report; the likely cause its findings name goes into the test's feedback.
void Grading::traceWorstPixel(const RubricImage &img, const BuildResult &build, const fs::path &diff, ImageOutcome &out)
{
    RgbImage heatMap;
    std::string error;
    if (!loadImage(diff.string(), heatMap, error))
        return;
    ReportImageRow &row = out.m_Row;
    row.m_Zoom = worstRegion(heatMap, zoomSide(heatMap.m_Width, heatMap.m_Height));
    int x = 0, y = 0;
    if (!tracedPixel(row.m_Zoom, x, y))
        return;
    row.m_Trace = traceSubmission(img, build, x, y);
    if (config::kHaveSolution)
        row.m_ReferenceTrace = traceReference(img, x, y);
    const std::string causes = likelyCauses(row.m_Trace, m_O.m_Lang);
    if (!causes.empty())
        out.m_Test.m_Output += "\n" + say("Likely cause (the pixel trace of (", "考えられる原因 (画素 (") +
                               std::to_string(x) + ", " + std::to_string(y) +
                               say("), the centre of the framed region):\n", ") の追跡、枠の中心):\n") + causes;
}

// The submission's raytracer, sandboxed as a render is, traces (x, y) at the grading size:
// once as text, once as JSON.
ReportTrace Grading::traceSubmission(const RubricImage &img, const BuildResult &build, int x, int y)
{
    ReportTrace trace;
    const fs::path dir = m_Work / "render" / img.m_Name / "trace";
    const fs::path text = dir / "trace.txt", json = dir / "trace.json";
    for (const bool asJson : {false, true}) {
        Schedule::Slot slot;
        const std::string job = "render.preview/" + img.m_Name + (asJson ? ".trace-json" : ".trace");
        const fs::path file = asJson ? json : text;
        const std::vector<std::string> args = traceArguments(x, y, asJson, file.string());
        // traceArguments ends with -o FILE, which replaces render's own -o.
        const SandboxResult r = render(job, img, build.m_RaytracerPath, img.m_Width, img.m_Height, file, slot, args);
        if (!r.exitedCleanly()) {
            trace.m_Error = r.describe();
            return trace;
        }
    }
    readReportTrace(text.string(), json.string(), trace, trace.m_Error);
    return trace;
}

// The reference solution's raytracer (the grader's own program) traces the same pixel.
ReportTrace Grading::traceReference(const RubricImage &img, int x, int y)
{
    ReportTrace trace;
    const fs::path dir = m_Work / "grader" / "trace" / img.m_Name;
    fs::create_directories(dir);
    const fs::path text = dir / "trace.txt", json = dir / "trace.json";
    const std::string raytracer = config::kReferenceRaytracer;
    for (const bool asJson : {false, true}) {
        std::vector<std::string> argv = {raytracer,  (fs::path(config::kSourceDir) / img.m_Scene).string(),
                                         "--width",  std::to_string(img.m_Width),
                                         "--height", std::to_string(img.m_Height)};
        for (const std::string &a : traceArguments(x, y, asJson, (asJson ? json : text).string()))
            argv.push_back(a);
        const TrustedResult r = runTrusted(argv, {"RAYLAB_LANG=" + std::string(langCode(m_O.m_Lang))}, 30);
        if (r.m_ExitCode != 0) {
            trace.m_Error = r.describe() + "\n" + r.m_Output;
            return trace;
        }
    }
    readReportTrace(text.string(), json.string(), trace, trace.m_Error);
    return trace;
}

// Every job of the run in the order it runs.
std::vector<std::string> Grading::plan(const Rubric &rubric,
                                       const std::vector<std::pair<std::string, std::string>> &hidden) const
{
    std::vector<std::string> jobs;
    for (const std::string &file : assignmentFiles())
        jobs.push_back("build.compile/" + file);
    jobs.push_back("build.link/probe");
    jobs.push_back("build.link/raytracer");
    jobs.push_back("probe.start");
    for (const RubricSuite &suite : rubric.m_Suites)
        for (const auto &t : hidden)
            if (t.first == suite.m_Name)
                jobs.push_back("test/" + t.first + "/" + t.second);
    for (const RubricImage &img : rubric.m_Images) {
        jobs.push_back("render.preview/" + img.m_Name);
        jobs.push_back("render/" + img.m_Name);
    }
    return jobs;
}

// The limits each job really had, for results.json.
json Grading::limitsJson() const
{
    json jobs = json::array();
    for (const Schedule::Slot &s : m_Schedule->slots()) {
        json j = {{"job", s.m_Limit.m_Job},
                  {"run", s.m_Run},
                  {"wall_seconds", s.m_Limit.m_Wall},
                  {"basis", s.m_Limit.m_Basis},
                  {"cut_by_deadline", s.m_CutByDeadline}};
        if (s.m_Limit.m_Cpu > 0)
            j["cpu_seconds"] = s.m_Limit.m_Cpu;
        jobs.push_back(j);
    }
    json j = {{"references", m_Limits.references().m_Source.empty() ? "none measured: typical times"
                                                                    : m_Limits.references().m_Source},
              {"jobs", jobs},
              {"phase_seconds", json::object()}};
    for (const auto &[phase, seconds] : m_PhaseSeconds)
        j["phase_seconds"][phase] = seconds;
    if (m_Schedule->hasDeadline())
        j["deadline_seconds"] = m_Schedule->deadline();
    return j;
}

// Per profile: the range of the limits applied, how they were derived, what was cut.
std::string Grading::limitsSummary() const
{
    std::ostringstream text;
    text << say("Limits (each a multiple of the reference solution's time for the same job; ",
                "制限時間 (それぞれ、同じ仕事に参照解答がかかる時間の倍数。")
         << (m_Limits.references().m_Source.empty() ? say("no reference times measured on this machine: typical ones",
                                                          "この計算機での計測なし: 標準的な時間")
                                                    : m_Limits.references().m_Source)
         << "):\n";
    const JobLimit query = m_Limits.forJob("probe.query");
    for (const LimitProfile &p : limitProfiles()) {
        double lo = 1e300, hi = 0, cpuLo = 1e300, cpuHi = 0;
        int count = 0, cut = 0, notRun = 0;
        std::string basis;
        for (const Schedule::Slot &s : m_Schedule->slots()) {
            if (s.m_Limit.m_Job.substr(0, s.m_Limit.m_Job.find('/')) != p.m_Name)
                continue;
            count++;
            notRun += !s.m_Run;
            cut += s.m_CutByDeadline;
            lo = std::min(lo, s.m_Limit.m_Wall);
            hi = std::max(hi, s.m_Limit.m_Wall);
            cpuLo = std::min(cpuLo, s.m_Limit.m_Cpu);
            cpuHi = std::max(cpuHi, s.m_Limit.m_Cpu);
            basis = s.m_Limit.m_Basis;
        }
        if (p.m_Name == std::string("probe.query")) {
            count = 1;
            lo = hi = query.m_Wall;
            cpuLo = cpuHi = query.m_Cpu;
            basis = query.m_Basis;
        }
        if (count == 0)
            continue;
        char line[512];
        const auto range = [](double a, double b) {
            char t[64];
            if (b - a < 0.05)
                std::snprintf(t, sizeof t, "%.1f s", a);
            else
                std::snprintf(t, sizeof t, "%.1f-%.1f s", a, b);
            return std::string(t);
        };
        std::snprintf(line, sizeof line, "  %-15s %s wall%s; %g x the reference, at least %g s%s (%s)", p.m_Name,
                      range(lo, hi).c_str(), cpuHi > 0 ? (", " + range(cpuLo, cpuHi) + " CPU").c_str() : "", p.m_Factor,
                      p.m_MinWall, count > 1 ? (" [" + std::to_string(count) + " jobs]").c_str() : "", p.m_Job);
        text << line;
        if (count == 1)
            text << " - " << basis;
        if (cut)
            text << say("; " + std::to_string(cut) + " cut short by the deadline",
                        "; うち " + std::to_string(cut) + " 件は持ち時間のため短縮");
        if (notRun)
            text << say("; " + std::to_string(notRun) + " not run (time budget)",
                        "; うち " + std::to_string(notRun) + " 件は持ち時間のため未実行");
        text << "\n";
    }
    if (m_Schedule->hasDeadline()) {
        char line[160];
        std::snprintf(line, sizeof line, "  deadline        %.1f s for the whole grading (%.1f s used)\n",
                      m_Schedule->deadline(), m_Schedule->elapsed());
        text << line;
    }
    return text.str();
}

double Grading::run()
{
    const std::string unsafe = checkIsolation(m_O.m_UnsafeNoIsolation);
    m_OutDir = fs::absolute(m_O.m_OutDir);
    fs::create_directories(m_OutDir);
    closeOutputFolder(m_OutDir.string());
    const GraderDataClosed closed({config::kSourceDir, config::kBinaryDir}, config::kBinaryDir);
    const PrivateWorkDir workDir;
    m_Work = workDir.path();
    const fs::path src = config::kSourceDir;
    const Rubric rubric = loadRubric((src / "grader" / "rubric.json").string());
    for (const RubricImage &img : rubric.m_Images) {
        const auto [w, h] = pngSize(src / img.m_Reference);
        if (w != img.m_Width || h != img.m_Height)
            throw std::runtime_error(
                img.m_Reference + (w == 0 ? " cannot be read" : " is " + std::to_string(w) + "x" + std::to_string(h)) +
                ", but the rubric renders " + img.m_Name + " at " + std::to_string(img.m_Width) + "x" +
                std::to_string(img.m_Height) + " (run 'make references')");
    }
    m_Threads = renderThreads(m_O);
    if (m_Record)
        m_Record->m_RenderThreads = m_Threads;
    const auto hidden = listHiddenTests();
    for (const RubricSuite &suite : rubric.m_Suites)
        if (std::none_of(hidden.begin(), hidden.end(), [&](const auto &t) { return t.first == suite.m_Name; }))
            throw std::runtime_error("the rubric names suite " + suite.m_Name + ", which has no tests");
    m_Schedule = std::make_unique<Schedule>(m_Limits, plan(rubric, hidden), m_O.m_DeadlineSeconds, m_Start);

    std::vector<TestResult> tests;

    // 1. The files, and the build.
    const Submission sub =
        collectSubmission(m_O.m_Submission, (m_Work / "submission").string(), (m_Work / "src").string(),
                          (src / "student" / "assignment").string(), m_O.m_Lang);
    m_Unusable = sub.m_Unusable;
    TestResult build;
    build.m_Name = "build";
    build.m_Output = unusableLine();
    for (const SubmittedFile &f : sub.m_Files)
        build.m_Output +=
            f.m_Name + ": " +
            (f.m_Source.empty() ? f.m_Note : f.m_Source + (f.m_Note.empty() ? "" : " (" + f.m_Note + ")")) + "\n";
    for (const std::string &n : sub.m_Notes)
        build.m_Output += n + "\n";
    const BuildResult b = m_Unusable.empty() ? buildFiles(src) : BuildResult{};
    build.m_Passed = b.m_Ok;
    if (m_Unusable.empty())
        build.m_Output += b.m_Ok          ? say("Built.\n", "ビルドできました。\n")
                          : b.m_OutOfTime ? notRunBudget() + "\n"
                                          : say("The submission did not build:\n", "ビルドできませんでした:\n");
    build.m_Output += b.m_Log;
    tests.push_back(build);

    // 2. Grading renders and their comparison, in a thread of their own beside
    //    3. the hidden tests, each in its own process, once the probe is seen to start.
    std::vector<ImageOutcome> images(rubric.m_Images.size());
    std::exception_ptr renderError;
    std::thread renders([&] {
        try {
            for (size_t i = 0; i < images.size(); i++)
                images[i] = gradeImage(rubric.m_Images[i], rubric, b);
        } catch (...) {
            renderError = std::current_exception();
        }
    });
    struct Join // the render thread is joined on every way out of here
    {
        std::thread &m_Thread;
        ~Join()
        {
            if (m_Thread.joinable())
                m_Thread.join();
        }
    } join{renders};
    const std::string startFailure = b.m_Ok ? probeStartFailure(b.m_ProbePath) : "";
    for (const RubricSuite &suite : rubric.m_Suites) {
        const auto count =
            std::count_if(hidden.begin(), hidden.end(), [&](const auto &t) { return t.first == suite.m_Name; });
        for (const auto &t : hidden) {
            if (t.first != suite.m_Name)
                continue;
            TestResult r;
            if (b.m_Ok && startFailure.empty()) {
                r = runHiddenTest(t.first, t.second, b.m_ProbePath);
            } else {
                r.m_Name = t.first + "/" + t.second;
                r.m_Output = b.m_Ok ? startFailure : b.m_OutOfTime ? notRunBudget() : notBuilt(false);
            }
            r.m_MaxScore = suite.m_Points / double(count);
            r.m_Score = r.m_Passed ? r.m_MaxScore : 0;
            r.m_Visibility = suite.m_Visibility;
            tests.push_back(r);
        }
    }

    renders.join();
    if (renderError)
        std::rethrow_exception(renderError);
    ReportData report;
    for (const ImageOutcome &io : images) {
        tests.push_back(io.m_Test);
        report.m_Images.push_back(io.m_Row);
    }

    double score = 0;
    for (const TestResult &t : tests)
        score += t.m_Score;
    score = std::round(score * 1e4) / 1e4; // an even split of points need not add up exactly
    const double seconds = m_Schedule->elapsed();
    std::string sandbox = isolationDescription();
    if (!closed.description().empty())
        sandbox += "; " + closed.description();
    if (!unsafe.empty())
        sandbox = unsafe + "\n" + sandbox;
    const std::string limits = limitsSummary();
    const std::string summary = say("Graded ", "採点: ") + sub.m_Name + "\n" + unusableLine() + sandbox + "\n" + limits;

    // 4. Results, report, summary.
    ResultModel model;
    // A submission with nothing to grade is graded: 0, the reason in 'build' and on top.
    model.m_Outcome = !b.m_Ok && !b.m_OutOfTime && m_Unusable.empty() ? ResultModel::Outcome::BuildFailed
                                                                      : ResultModel::Outcome::Graded;
    model.m_Lang = m_O.m_Lang;
    model.m_Submission = sub.m_Name;
    model.m_Score = score;
    model.m_Seconds = seconds;
    model.m_Output = summary;
    model.m_BuildLog = b.m_Log;
    model.m_Tests = tests;
    model.m_Extra = {{"limits", limitsJson()}, {"isolation", sandbox}};
    if (!m_Unusable.empty())
        model.m_Extra["nothing_to_grade"] = m_Unusable; // why, for class.html
    writeResults(model, m_O.m_Format, m_OutDir.string());
    report.m_Lang = m_O.m_Lang;
    report.m_Submission = sub.m_Name;
    report.m_Score = score;
    report.m_MaxScore = 100;
    report.m_Sandbox = sandbox;
    for (const TestResult &t : tests)
        report.m_Tests.push_back({t.m_Name, t.m_Score, t.m_MaxScore, t.m_Passed ? "passed" : "failed", t.m_Output});
    report.m_Tests.push_back({"limits", 0, 0, "info", limits});
    writeHtmlReport((m_OutDir / "report.html").string(), report);
    if (!m_O.m_Quiet)
        std::fputs(summaryText(model).c_str(), stdout);
    return score;
}

} // namespace

double gradeSubmission(const GradeOptions &options)
{
    const Limits limits(referenceTimes(options), renderThreads(options));
    return gradeSubmissionWith(options, limits, nullptr);
}

double gradeSubmissionWith(const GradeOptions &options, const Limits &limits, ReferenceTimes *record)
{
    Grading grading(options, limits, record);
    return grading.run();
}
