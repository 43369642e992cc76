// raylab_check: the students' self-check. Renders each scene with their raytracer,
// compares it with the scene's reference image the way the grader does, and writes
// an HTML report.
//
//   raylab_check --raytracer PATH --out DIR SCENE.cfg...
//
// Paths are UTF-8 throughout (core/Platform.h), so folders named in Japanese work on
// Windows too.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "ImageDiff.h"
#include "RenderThresholds.h"
#include "Report.h"
#include "core/Platform.h"

namespace fs = std::filesystem;
using platform::pathFromUtf8;
using platform::pathToUtf8;

namespace {

int check(const std::vector<std::string> &args)
{
    std::string raytracer, outDir;
    std::vector<std::string> scenes;
    for (std::size_t i = 1; i < args.size(); i++) {
        const std::string &a = args[i];
        if (a == "--raytracer" && i + 1 < args.size())
            raytracer = args[++i];
        else if (a == "--out" && i + 1 < args.size())
            outDir = args[++i];
        else
            scenes.push_back(a);
    }
    if (raytracer.empty() || outDir.empty() || scenes.empty()) {
        std::fprintf(stderr, "usage: raylab_check --raytracer PATH --out DIR SCENE.cfg...\n");
        return 2;
    }
    const fs::path out = fs::absolute(pathFromUtf8(outDir));
    fs::create_directories(out / "images");
    const DiffOptions options = renderThresholds();
    ReportData report;
    report.m_Submission = "self-check / 自己チェック";
    int passed = 0, compared = 0;
    for (const std::string &scene : scenes) {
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
        std::printf("rendering %s ...\n", scene.c_str());
        std::fflush(stdout);
        ReportImageRow row;
        row.m_Scene = name;
        row.m_MaxScore = 1;
        row.m_RefPng = "images/" + pathToUtf8(ref.filename());
        if (platform::runProgram({raytracer, scene, "-o", pathToUtf8(img), "-q"}) != 0 || !fs::exists(img)) {
            row.m_Verdict = "NO IMAGE";
            row.m_Message = "the raytracer failed on this scene / このシーンでレイトレーサが失敗しました";
        } else {
            const DiffResult d = compareFiles(pathToUtf8(ref), pathToUtf8(img), options, pathToUtf8(diff));
            row.m_TestPng = "images/" + pathToUtf8(img.filename());
            if (fs::exists(diff))
                row.m_DiffPng = "images/" + pathToUtf8(diff.filename());
            row.m_FailingPercent = d.m_FailingPercent;
            row.m_ForgivenPixels = d.m_ForgivenPixels;
            row.m_MaxError = d.m_MaxError;
            row.m_Verdict = verdictName(d.m_Verdict);
            row.m_Message = d.m_Message;
            row.m_Score = partialCredit(d, options);
            if (d.m_Verdict == DiffResult::Verdict::Pass || d.m_Verdict == DiffResult::Verdict::Warning)
                passed++;
        }
        compared++;
        std::printf("  %-22s %s (%.3f%% of pixels differ)\n", name.c_str(), row.m_Verdict.c_str(),
                    row.m_FailingPercent);
        report.m_Score += row.m_Score;
        report.m_MaxScore += 1;
        report.m_Images.push_back(row);
    }
    const std::string reportPath = pathToUtf8(out / "report.html");
    writeHtmlReport(reportPath, report);
    std::printf("%d of %d images match their references; report: %s\n", passed, compared, reportPath.c_str());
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
