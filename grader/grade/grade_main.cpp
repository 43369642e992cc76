// raylab_grade: grades one submission, or a whole class.
//
//   raylab_grade --submission DIR|ARCHIVE --out DIR [--format F] [--lang en|ja] [--threads N] [--deadline S] [--quiet]
//   raylab_grade --class DIR --out DIR [--jobs N] [--past DIR] [--lang en|ja] [--deadline S]
//   raylab_grade --failed-with REASON_FILE --out DIR [--format F] [--lang en|ja]
//   raylab_grade --calibrate
//   raylab_grade --list-renders
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "Calibration.h"
#include "GradeClass.h"
#include "Grade.h"
#include "Rubric.h"
#include "GraderConfig.h"
#include "results/FailedGrading.h"

namespace {

const char *kUsage = "usage: raylab_grade --submission DIR|ARCHIVE --out DIR [--format FORMAT] [--lang en|ja]\n"
                     "                    [--threads N] [--deadline SECONDS] [--unsafe-no-isolation] [--quiet]\n"
                     "       raylab_grade --class DIR --out DIR [--jobs N] [--lang en|ja] [--deadline SECONDS]\n"
                     "                    [--past DIR]\n"
                     "       raylab_grade --failed-with REASON_FILE --out DIR [--format FORMAT] [--lang en|ja]\n"
                     "       raylab_grade --calibrate\n"
                     "       raylab_grade --list-renders\n"
                     "\n"
                     "Grades a submission (a folder or a .zip/.tar/.tar.gz holding any of TriangleMesh.cpp,\n"
                     "MeshLoader.cpp, Triangle.cpp, or one of them alone) against the pristine framework:\n"
                     "hidden tests, grading renders compared with the references. A submission with none\n"
                     "of them, or an archive that cannot be read, scores 0 with the reason. Writes the\n"
                     "platform's results file and OUT/report.html. --format: gradescope (the default:\n"
                     "OUT/results.json, Gradescope's schema), prairielearn (OUT/results.json, PrairieLearn's,\n"
                     "images inside, under 1 MB) or autolab (OUT/autolab-output.txt: the feedback, then\n"
                     "{\"scores\": ...} as its last line).\n"
                     "With --class, grades every folder and archive in DIR into OUT/<name>/ and writes\n"
                     "OUT/gradebook.csv, OUT/class.html and (where Dolos is installed) similarity.csv and\n"
                     "similarity.html; --past DIR: past terms' submissions, compared but never graded.\n"
                     "--failed-with writes the results file of a grading that could not\n"
                     "be done: score 0, the reason read from REASON_FILE (its last 4000 bytes).\n"
                     "--list-renders prints the grading renders of the rubric, one per line: the scene,\n"
                     "width, height and reference image, separated by tabs (`make references` reads it).\n"
                     "\n"
                     "Every job's time limit is a multiple of the reference solution's time for it on this\n"
                     "machine, measured once and cached in the build folder (--calibrate measures again).\n"
                     "--deadline: the whole grading of one submission ends within SECONDS; what there was\n"
                     "no time for scores 0 with \"not run: the time budget was used up\".\n"
                     "Where the submission cannot be isolated (no bubblewrap, not root), grading is refused\n"
                     "unless --unsafe-no-isolation is given; the results then say so.\n"
                     "\n"
                     "Exit status: 0 when grading completed (whatever the score), 1 when the grader failed,\n"
                     "2 for bad arguments. The feedback language is --lang, else RAYLAB_LANG (en or ja), else ja\n"
                     "when LANG starts with ja, else en.\n";

[[noreturn]] void usage(const std::string &message)
{
    std::fprintf(stderr, "raylab_grade: %s\n\n%s", message.c_str(), kUsage);
    std::exit(2);
}

// --failed-with: the results file of a grading that could not be done, through the same
// writer as a grading's.
int writeFailedResults(const std::string &reasonFile, const GradeOptions &o)
{
    std::ifstream in(reasonFile, std::ios::binary);
    std::string reason(std::istreambuf_iterator<char>(in), {});
    if (!in.is_open())
        reason = "(" + reasonFile + " cannot be read)";
    const size_t kKeep = 4000;
    if (reason.size() > kKeep)
        reason = "..." + reason.substr(reason.size() - kKeep);
    while (!reason.empty() && (reason.back() == '\n' || reason.back() == ' '))
        reason.pop_back();
    try {
        std::filesystem::create_directories(o.m_OutDir);
        writeResults(failedGrading(reason, o.m_Lang, std::string(config::kSourceDir) + "/grader/rubric.json"),
                     o.m_Format, o.m_OutDir);
        return 0;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "raylab_grade: %s\n", e.what());
        return 1;
    }
}

// --list-renders: "scene<TAB>width<TAB>height<TAB>reference" per grading render.
int listRenders()
{
    try {
        for (const RubricImage &img : loadRubric(std::string(config::kSourceDir) + "/grader/rubric.json").m_Images)
            std::printf("%s\t%d\t%d\t%s\n", img.m_Scene.c_str(), img.m_Width, img.m_Height, img.m_Reference.c_str());
        return 0;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "raylab_grade: %s\n", e.what());
        return 1;
    }
}

} // namespace

int main(int argc, char **argv)
{
    GradeOptions o;
    std::string classDir, pastDir, failedWith;
    bool formatGiven = false;
    int jobs = 1;
    bool calibrate = false;
    o.m_Lang = langFromEnvironment();
    for (int i = 1; i < argc; i++) {
        const std::string a = argv[i];
        auto next = [&]() -> std::string {
            if (i + 1 >= argc)
                usage(a + " needs a value");
            return argv[++i];
        };
        if (a == "--submission")
            o.m_Submission = next();
        else if (a == "--class")
            classDir = next();
        else if (a == "--past")
            pastDir = next();
        else if (a == "--out")
            o.m_OutDir = next();
        else if (a == "--lang") {
            if (!parseLang(next(), o.m_Lang))
                usage("--lang must be en or ja");
        } else if (a == "--format") {
            if (!parseResultFormat(next(), o.m_Format))
                usage("--format must be gradescope, prairielearn or autolab");
            formatGiven = true;
        } else if (a == "--failed-with")
            failedWith = next();
        else if (a == "--jobs")
            jobs = std::atoi(next().c_str());
        else if (a == "--threads")
            o.m_RenderThreads = std::atoi(next().c_str());
        else if (a == "--deadline") {
            char *end = nullptr;
            const std::string text = next();
            o.m_DeadlineSeconds = std::strtod(text.c_str(), &end);
            if (text.empty() || *end != '\0' || !(o.m_DeadlineSeconds > 0))
                usage("--deadline needs a number of seconds greater than 0");
        } else if (a == "--calibrate")
            calibrate = true;
        else if (a == "--list-renders")
            return listRenders();
        else if (a == "--unsafe-no-isolation")
            o.m_UnsafeNoIsolation = true;
        else if (a == "--quiet" || a == "-q")
            o.m_Quiet = true;
        else if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        } else
            usage("unknown argument '" + a + "'");
    }
    if (calibrate) {
        try {
            const ReferenceTimes t = referenceTimes(o, true);
            if (t.m_Jobs.empty()) {
                std::fprintf(stderr, "raylab_grade: nothing measured (no reference solution here?)\n");
                return 1;
            }
            std::printf("%s: %zu jobs, %s\n", referenceTimesPath().c_str(), t.m_Jobs.size(), t.m_Source.c_str());
            return 0;
        } catch (const std::exception &e) {
            std::fprintf(stderr, "raylab_grade: %s\n", e.what());
            return 1;
        }
    }
    if (!failedWith.empty()) {
        if (o.m_OutDir.empty() || !o.m_Submission.empty() || !classDir.empty())
            usage("--failed-with takes --out, and neither --submission nor --class");
        return writeFailedResults(failedWith, o);
    }
    if (o.m_OutDir.empty() || (o.m_Submission.empty() == classDir.empty()))
        usage("give --out and exactly one of --submission and --class");
    if (!classDir.empty() && formatGiven && o.m_Format != ResultFormat::Gradescope)
        usage("--class writes Gradescope's results.json only (no --format)");
    if (jobs < 1)
        usage("--jobs must be at least 1");
    try {
        if (!classDir.empty())
            return gradeClass(classDir, o, jobs, argv[0], pastDir);
        gradeSubmission(o);
        return 0;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "raylab_grade: %s\n", e.what());
        return 1;
    }
}
