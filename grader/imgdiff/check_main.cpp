// raylab_check: the students' self-check. Renders each scene with their raytracer,
// compares it with the scene's reference image the way the grader does, and writes
// an HTML report.
//
//   raylab_check --raytracer PATH --out DIR SCENE.cfg...
#include <cstdio>
#include <filesystem>
#include <spawn.h>
#include <string>
#include <sys/wait.h>
#include <vector>

#include "ImageDiff.h"
#include "RenderThresholds.h"
#include "Report.h"

extern char **environ;
namespace fs = std::filesystem;

namespace {

int run(const std::vector<std::string> &argv)
{
    std::vector<char *> args;
    for (const std::string &a : argv)
        args.push_back(const_cast<char *>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid;
    if (posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), environ) != 0)
        return -1;
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace

int main(int argc, char **argv)
{
    std::string raytracer, outDir;
    std::vector<std::string> scenes;
    for (int i = 1; i < argc; i++) {
        const std::string a = argv[i];
        if (a == "--raytracer" && i + 1 < argc)
            raytracer = argv[++i];
        else if (a == "--out" && i + 1 < argc)
            outDir = argv[++i];
        else
            scenes.push_back(a);
    }
    if (raytracer.empty() || outDir.empty() || scenes.empty()) {
        std::fprintf(stderr, "usage: raylab_check --raytracer PATH --out DIR SCENE.cfg...\n");
        return 2;
    }
    const fs::path out = fs::absolute(outDir);
    fs::create_directories(out / "images");
    const DiffOptions options = renderThresholds();
    ReportData report;
    report.m_Submission = "self-check / 自己チェック";
    int passed = 0, compared = 0;
    for (const std::string &scene : scenes) {
        const fs::path s(scene);
        const fs::path reference = s.parent_path() / "references" / (s.stem().string() + ".png");
        if (!fs::exists(reference))
            continue;
        const std::string name = s.stem().string();
        const fs::path ref = out / "images" / (name + ".reference.png");
        const fs::path img = out / "images" / (name + ".png");
        const fs::path diff = out / "images" / (name + ".diff.png");
        fs::copy_file(reference, ref, fs::copy_options::overwrite_existing);
        fs::remove(img);
        std::printf("rendering %s ...\n", scene.c_str());
        std::fflush(stdout);
        ReportImageRow row;
        row.m_Scene = name;
        row.m_MaxScore = 1;
        row.m_RefPng = "images/" + ref.filename().string();
        if (run({raytracer, scene, "-o", img.string(), "-q"}) != 0 || !fs::exists(img)) {
            row.m_Verdict = "NO IMAGE";
            row.m_Message = "the raytracer failed on this scene / このシーンでレイトレーサが失敗しました";
        } else {
            const DiffResult d = compareFiles(ref.string(), img.string(), options, diff.string());
            row.m_TestPng = "images/" + img.filename().string();
            if (fs::exists(diff))
                row.m_DiffPng = "images/" + diff.filename().string();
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
    writeHtmlReport((out / "report.html").string(), report);
    std::printf("%d of %d images match their references; report: %s\n", passed, compared,
                (out / "report.html").c_str());
    return passed == compared ? 0 : 1;
}
