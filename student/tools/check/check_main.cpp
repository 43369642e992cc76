// raylab_check: the students' self-check. Runs the public tests on their code, renders
// each scene with their raytracer, compares it with the scene's reference image the way
// the grader does (SceneReference.h says which reference), and writes an HTML report of
// both. Its last line says how many tests failed and how many images differ; it exits
// with 0 only when no test failed and every image matches.
//
//   raylab_check --tests PATH --raytracer PATH --out DIR [--lang en|ja] SCENE.cfg...
//   raylab_check --scene-content SCENE.cfg   (the line tools/references.sh records)
//
// The language of what it prints and of the report is --lang, else the environment's
// (RAYLAB_LANG, else the locale, see Language.h).
//
// Paths are UTF-8 throughout (core/Platform.h), so folders named in Japanese work on
// Windows too.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "GtestResults.h"
#include "ImageDiff.h"
#include "Phrases.h"
#include "RenderThresholds.h"
#include "Report.h"
#include "SceneReference.h"
#include "TraceReport.h"
#include "core/Language.h"
#include "core/InputError.h"
#include "core/Platform.h"
#include "mesh/ReadFile.h"

namespace fs = std::filesystem;
using platform::pathFromUtf8;
using platform::pathToUtf8;

namespace {

struct Arguments
{
    std::string m_Tests, m_Raytracer, m_OutDir;
    std::vector<std::string> m_Scenes;
    Lang m_Lang = langFromEnvironment();
};

// False (after printing the usage) when the command line is not one raylab_check takes.
bool parseArguments(const std::vector<std::string> &args, Arguments &a)
{
    bool badLang = false;
    for (std::size_t i = 1; i < args.size(); i++) {
        const bool valued = i + 1 < args.size();
        if (args[i] == "--tests" && valued)
            a.m_Tests = args[++i];
        else if (args[i] == "--raytracer" && valued)
            a.m_Raytracer = args[++i];
        else if (args[i] == "--out" && valued)
            a.m_OutDir = args[++i];
        else if (args[i] == "--lang" && valued)
            badLang = !parseLang(args[++i], a.m_Lang) || badLang;
        else
            a.m_Scenes.push_back(args[i]);
    }
    if (!a.m_Tests.empty() && !a.m_Raytracer.empty() && !a.m_OutDir.empty() && !a.m_Scenes.empty() && !badLang)
        return true;
    std::fprintf(stderr, "usage: raylab_check --tests PATH --raytracer PATH --out DIR [--lang en|ja] SCENE.cfg...\n");
    return false;
}

// What the report holds, counted for its last line.
struct Tally
{
    int m_Tests = 0, m_FailedTests = 0, m_Images = 0, m_DifferingImages = 0;
};

bool imageMatches(const ReportImageRow &row) { return row.m_Verdict == "PASS" || row.m_Verdict == "WARNING"; }

Tally tallyOf(const ReportData &report)
{
    Tally t;
    t.m_Tests = static_cast<int>(report.m_Tests.size());
    for (const ReportTestRow &row : report.m_Tests)
        t.m_FailedTests += row.m_Status == "failed" ? 1 : 0;
    t.m_Images = static_cast<int>(report.m_Images.size());
    for (const ReportImageRow &row : report.m_Images)
        t.m_DifferingImages += imageMatches(row) ? 0 : 1;
    return t;
}

// What the raytracer wrote to its stderr file ("" when it wrote none).
std::string fileText(const fs::path &path)
{
    try {
        return readWholeFile(pathToUtf8(path));
    } catch (const InputError &) {
        return "";
    }
}

// Runs the public tests (their own output goes to the console as it comes) and puts each
// test in the report. A run that wrote no results counts as one failed test.
void runPublicTests(const Arguments &a, const fs::path &out, ReportData &report)
{
    const Lang lang = a.m_Lang;
    const fs::path results = out / "public_tests.json";
    fs::remove(results);
    const int status = platform::runProgram(
        {a.m_Tests, "--gtest_brief=1", "--gtest_color=no", "--gtest_output=json:" + pathToUtf8(results)});
    std::vector<GtestCase> cases;
    std::string error;
    if (!readGtestJson(pathToUtf8(results), cases, error)) {
        error = a.m_Tests + " (exit status " + std::to_string(status) + "): " + error;
        ReportTestRow row;
        row.m_Name = "public_tests";
        row.m_Status = "failed";
        row.m_StatusShown = phrase(Phrase::TestFailed, lang);
        row.m_Output = phrase(Phrase::TestsDidNotRun, lang, {{"error", error}});
        std::printf("%s\n", row.m_Output.c_str());
        report.m_Tests.push_back(row);
        return;
    }
    for (const GtestCase &c : cases) {
        ReportTestRow row;
        // The report groups by the part before the first '/'; a parameterised suite's own
        // '/' ("Instance/Suite") stays inside the group's name.
        std::string suite = c.m_Suite;
        for (char &ch : suite)
            if (ch == '/')
                ch = '.';
        row.m_Name = suite + "/" + c.m_Name;
        row.m_Output = c.m_Message;
        switch (c.m_Outcome) {
        case GtestCase::Outcome::Passed:
            row.m_Status = "passed";
            row.m_StatusShown = phrase(Phrase::TestPassed, lang);
            break;
        case GtestCase::Outcome::Failed:
            row.m_Status = "failed";
            row.m_StatusShown = phrase(Phrase::TestFailed, lang);
            break;
        case GtestCase::Outcome::Skipped:
            row.m_Status = "skipped";
            row.m_StatusShown = phrase(Phrase::TestSkipped, lang);
            break;
        }
        report.m_Tests.push_back(row);
    }
}

// Renders one scene and compares it with its reference; false when the scene has none.
// The row of a scene the raytracer rendered no image of: what the raytracer said.
void describeNoImage(ReportImageRow &row, int status, const fs::path &errors, Lang lang)
{
    row.m_Verdict = "NO IMAGE";
    row.m_VerdictShown = phrase(Phrase::VerdictNoImage, lang);
    std::string message = fileText(errors);
    while (!message.empty() && (message.back() == '\n' || message.back() == '\r'))
        message.pop_back();
    row.m_Message = phrase(Phrase::RaytracerFailed, lang, {{"status", std::to_string(status)}, {"message", message}});
    std::printf("  %-22s %s\n", row.m_Scene.c_str(), row.m_VerdictShown.c_str());
    std::printf("    %s\n", row.m_Message.c_str());
}

// The row of a rendered scene, compared with its reference.
void describeComparison(ReportImageRow &row, const fs::path &ref, const fs::path &img, const fs::path &diff, Lang lang)
{
    const DiffResult d = compareFiles(pathToUtf8(ref), pathToUtf8(img), renderThresholds(), pathToUtf8(diff));
    row.m_TestPng = "images/" + pathToUtf8(img.filename());
    if (fs::exists(diff))
        row.m_DiffPng = "images/" + pathToUtf8(diff.filename());
    row.m_FailingPercent = d.m_FailingPercent;
    row.m_ForgivenPixels = d.m_ForgivenPixels;
    row.m_MaxError = d.m_MaxError;
    row.m_Verdict = verdictName(d.m_Verdict);
    row.m_VerdictShown = verdictWords(d.m_Verdict, lang);
    row.m_Message = diffMessage(d, renderThresholds(), lang);
    row.m_Score = partialCredit(d, renderThresholds());
    char percent[32];
    std::snprintf(percent, sizeof percent, "%.3f", row.m_FailingPercent);
    std::printf("  %-22s %s (%s)\n", row.m_Scene.c_str(), row.m_VerdictShown.c_str(),
                phrase(Phrase::PixelsDiffer, lang, {{"percent", percent}}).c_str());
}

// A scene whose image differs: the framed region (the heat map's worst square) and the
// pixel trace of its centre with the student's raytracer, shown under the images.
void traceWorstPixel(const Arguments &a, const std::string &scene, const fs::path &diff, ReportImageRow &row)
{
    RgbImage heatMap;
    std::string error;
    if (!loadImage(pathToUtf8(diff), heatMap, error))
        return;
    row.m_Zoom = worstRegion(heatMap, zoomSide(heatMap.m_Width, heatMap.m_Height));
    int x = 0, y = 0;
    if (!tracedPixel(row.m_Zoom, x, y))
        return;
    row.m_Trace = runPixelTrace(a.m_Raytracer, scene, x, y, diff.parent_path(), row.m_Scene, a.m_Lang);
    std::string causes = likelyCauses(row.m_Trace, a.m_Lang);
    for (std::size_t at = 0; (at = causes.find('\n', at)) != std::string::npos; at += 5)
        causes.replace(at, 1, "\n    ");
    if (!causes.empty())
        std::printf("    %s\n", causes.c_str());
}

bool checkScene(const Arguments &a, const std::string &scene, const fs::path &out, ReportData &report)
{
    const Lang lang = a.m_Lang;
    const fs::path s = pathFromUtf8(scene);
    const std::string name = pathToUtf8(s.stem());
    std::string sameAs;
    const fs::path reference = referenceFor(s, sameAs);
    if (!fs::exists(reference))
        return false;
    const fs::path ref = out / "images" / pathFromUtf8(name + ".reference.png");
    const fs::path img = out / "images" / pathFromUtf8(name + ".png");
    const fs::path diff = out / "images" / pathFromUtf8(name + ".diff.png");
    const fs::path errors = out / "images" / pathFromUtf8(name + ".stderr.txt");
    // Removed first rather than copied with overwrite_existing, which libstdc++ on
    // Windows (mingw-w64) refuses with "File exists".
    fs::remove(ref);
    fs::copy_file(reference, ref);
    fs::remove(img);
    fs::remove(diff);
    std::printf("%s\n", phrase(Phrase::Rendering, lang, {{"scene", scene}}).c_str());
    ReportImageRow row;
    row.m_Scene = name;
    row.m_MaxScore = 1;
    row.m_RefPng = "images/" + pathToUtf8(ref.filename());
    const int status = platform::runProgram({a.m_Raytracer, scene, "-o", pathToUtf8(img), "-q"}, errors);
    if (status != 0 || !fs::exists(img))
        describeNoImage(row, status, errors, lang);
    else
        describeComparison(row, ref, img, diff, lang);
    if (!row.m_DiffPng.empty() && !imageMatches(row))
        traceWorstPixel(a, scene, diff, row);
    if (!sameAs.empty()) {
        const std::string note = phrase(
            Phrase::SameSceneAs, lang,
            {{"other", sameAs}, {"reference", pathToUtf8(reference.parent_path().filename() / reference.filename())}});
        std::printf("    %s\n", note.c_str());
        row.m_Message = note + "\n" + row.m_Message;
    }
    report.m_Images.push_back(row);
    return true;
}

int check(const std::vector<std::string> &args)
{
    Arguments a;
    if (!parseArguments(args, a))
        return 2;
    const Lang lang = a.m_Lang;
    const fs::path out = fs::absolute(pathFromUtf8(a.m_OutDir));
    fs::create_directories(out / "images");
    ReportData report;
    report.m_Kind = ReportKind::SelfCheck;
    report.m_Lang = lang;
    report.m_Submission = phrase(Phrase::SelfCheckName, lang);
    runPublicTests(a, out, report);
    for (const std::string &scene : a.m_Scenes)
        checkScene(a, scene, out, report);
    const Tally tally = tallyOf(report);
    report.m_Headline = phrase(Phrase::CheckSummary, lang,
                               {{"failed", std::to_string(tally.m_FailedTests)},
                                {"tests", std::to_string(tally.m_Tests)},
                                {"differ", std::to_string(tally.m_DifferingImages)},
                                {"images", std::to_string(tally.m_Images)}});
    const std::string reportPath = pathToUtf8(out / "report.html");
    writeHtmlReport(reportPath, report);
    std::printf("%s\n%s\n", phrase(Phrase::ReportAt, lang, {{"report", reportPath}}).c_str(),
                report.m_Headline.c_str());
    return tally.m_FailedTests == 0 && tally.m_DifferingImages == 0 ? 0 : 1;
}

} // namespace

int main(int argc, char **argv)
{
    platform::useUtf8Console();
    try {
        const std::vector<std::string> args = platform::utf8Arguments(argc, argv);
        // For tools/references.sh: what SceneReference.h records of a scene.
        if (args.size() == 3 && args[1] == "--scene-content") {
            const std::string content = sceneContent(pathFromUtf8(args[2]));
            std::printf("%s\n", content.c_str());
            return content.empty() ? 2 : 0;
        }
        return check(args);
    } catch (const std::exception &e) { // a folder or file that cannot be made or copied
        std::fprintf(stderr, "raylab_check: error: %s\n", e.what());
        return 2;
    }
}
