// raylab_check: the students' self-check. Renders each scene with their raytracer,
// compares it with the scene's reference image the way the grader does, and writes
// an HTML report.
//
//   raylab_check --raytracer PATH --out DIR [--lang en|ja] SCENE.cfg...
//
// The language of what it prints and of the report is --lang, else the environment's
// (RAYLAB_LANG, else LANG, see Language.h).
//
// Paths are UTF-8 throughout (core/Platform.h), so folders named in Japanese work on
// Windows too.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "ImageDiff.h"
#include "core/Language.h"
#include "Phrases.h"
#include "RenderThresholds.h"
#include "Report.h"
#include "core/Platform.h"

namespace fs = std::filesystem;
using platform::pathFromUtf8;
using platform::pathToUtf8;

namespace {

struct Arguments
{
    std::string m_Raytracer, m_OutDir;
    std::vector<std::string> m_Scenes;
    Lang m_Lang = langFromEnvironment();
};

// False (after printing the usage) when the command line is not one raylab_check takes.
bool parseArguments(const std::vector<std::string> &args, Arguments &a)
{
    bool badLang = false;
    for (std::size_t i = 1; i < args.size(); i++) {
        const bool valued = i + 1 < args.size();
        if (args[i] == "--raytracer" && valued)
            a.m_Raytracer = args[++i];
        else if (args[i] == "--out" && valued)
            a.m_OutDir = args[++i];
        else if (args[i] == "--lang" && valued)
            badLang = !parseLang(args[++i], a.m_Lang) || badLang;
        else
            a.m_Scenes.push_back(args[i]);
    }
    if (!a.m_Raytracer.empty() && !a.m_OutDir.empty() && !a.m_Scenes.empty() && !badLang)
        return true;
    std::fprintf(stderr, "usage: raylab_check --raytracer PATH --out DIR [--lang en|ja] SCENE.cfg...\n");
    return false;
}

int check(const std::vector<std::string> &args)
{
    Arguments a;
    if (!parseArguments(args, a))
        return 2;
    const std::string &raytracer = a.m_Raytracer;
    const Lang lang = a.m_Lang;
    const fs::path out = fs::absolute(pathFromUtf8(a.m_OutDir));
    fs::create_directories(out / "images");
    const DiffOptions options = renderThresholds();
    ReportData report;
    report.m_Lang = lang;
    report.m_Submission = phrase(Phrase::SelfCheckName, lang);
    int passed = 0, compared = 0;
    for (const std::string &scene : a.m_Scenes) {
        const fs::path s = pathFromUtf8(scene);
        const std::string name = pathToUtf8(s.stem());
        const fs::path reference = s.parent_path() / "references" / pathFromUtf8(name + ".png");
        if (!fs::exists(reference))
            continue;
        const fs::path ref = out / "images" / pathFromUtf8(name + ".reference.png");
        const fs::path img = out / "images" / pathFromUtf8(name + ".png");
        const fs::path diff = out / "images" / pathFromUtf8(name + ".diff.png");
        // Removed first rather than copied with overwrite_existing, which libstdc++ on
        // Windows (mingw-w64) refuses with "File exists".
        fs::remove(ref);
        fs::copy_file(reference, ref);
        fs::remove(img);
        std::printf("%s\n", phrase(Phrase::Rendering, lang, {{"scene", scene}}).c_str());
        std::fflush(stdout);
        ReportImageRow row;
        row.m_Scene = name;
        row.m_MaxScore = 1;
        row.m_RefPng = "images/" + pathToUtf8(ref.filename());
        if (platform::runProgram({raytracer, scene, "-o", pathToUtf8(img), "-q"}) != 0 || !fs::exists(img)) {
            row.m_Verdict = "NO IMAGE";
            row.m_Message = phrase(Phrase::RaytracerFailed, lang);
        } else {
            const DiffResult d = compareFiles(pathToUtf8(ref), pathToUtf8(img), options, pathToUtf8(diff));
            row.m_TestPng = "images/" + pathToUtf8(img.filename());
            if (fs::exists(diff))
                row.m_DiffPng = "images/" + pathToUtf8(diff.filename());
            row.m_FailingPercent = d.m_FailingPercent;
            row.m_ForgivenPixels = d.m_ForgivenPixels;
            row.m_MaxError = d.m_MaxError;
            row.m_Verdict = verdictName(d.m_Verdict);
            row.m_Message = diffMessage(d, options, lang);
            row.m_Score = partialCredit(d, options);
            if (d.m_Verdict == DiffResult::Verdict::Pass || d.m_Verdict == DiffResult::Verdict::Warning)
                passed++;
        }
        compared++;
        char percent[32];
        std::snprintf(percent, sizeof percent, "%.3f", row.m_FailingPercent);
        std::printf("  %-22s %s (%s)\n", name.c_str(), row.m_Verdict.c_str(),
                    phrase(Phrase::PixelsDiffer, lang, {{"percent", percent}}).c_str());
        report.m_Score += row.m_Score;
        report.m_MaxScore += 1;
        report.m_Images.push_back(row);
    }
    const std::string reportPath = pathToUtf8(out / "report.html");
    writeHtmlReport(reportPath, report);
    std::printf(
        "%s\n",
        phrase(Phrase::ImagesMatch, lang,
               {{"passed", std::to_string(passed)}, {"compared", std::to_string(compared)}, {"report", reportPath}})
            .c_str());
    return passed == compared ? 0 : 1;
}

} // namespace

int main(int argc, char **argv)
{
    platform::useUtf8Console();
    try {
        return check(platform::utf8Arguments(argc, argv));
    } catch (const std::exception &e) { // a folder or file that cannot be made or copied
        std::fprintf(stderr, "raylab_check: error: %s\n", e.what());
        return 2;
    }
}
