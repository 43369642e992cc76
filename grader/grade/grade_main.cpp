// raylab_grade: grades one submission, or a whole class.
//
//   raylab_grade --submission DIR|ARCHIVE --out DIR [--lang en|ja] [--threads N] [--deadline S] [--quiet]
//   raylab_grade --class DIR --out DIR [--jobs N] [--lang en|ja] [--deadline S]
//   raylab_grade --calibrate
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "Calibration.h"
#include "Class.h"
#include "Grade.h"

namespace {

const char *kUsage =
    "usage: raylab_grade --submission DIR|ARCHIVE --out DIR [--lang en|ja] [--threads N]\n"
    "                    [--deadline SECONDS] [--unsafe-no-isolation] [--quiet]\n"
    "       raylab_grade --class DIR --out DIR [--jobs N] [--lang en|ja] [--deadline SECONDS]\n"
    "       raylab_grade --calibrate\n"
    "\n"
    "Grades a submission (a folder or a .zip/.tar.gz holding any of TriangleMesh.cpp,\n"
    "MeshLoader.cpp, Triangle.cpp) against the pristine framework: hidden tests, grading\n"
    "renders compared with the references. Writes OUT/results.json (Gradescope's schema)\n"
    "and OUT/report.html. With --class, grades every folder and archive in DIR into\n"
    "OUT/<name>/ and writes OUT/gradebook.csv.\n"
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

} // namespace

int main(int argc, char **argv)
{
    GradeOptions o;
    std::string classDir;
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
        else if (a == "--out")
            o.m_OutDir = next();
        else if (a == "--lang") {
            if (!parseLang(next(), o.m_Lang))
                usage("--lang must be en or ja");
        }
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
    if (o.m_OutDir.empty() || (o.m_Submission.empty() == classDir.empty()))
        usage("give --out and exactly one of --submission and --class");
    if (jobs < 1)
        usage("--jobs must be at least 1");
    try {
        if (!classDir.empty())
            return gradeClass(classDir, o, jobs, argv[0]);
        gradeSubmission(o);
        return 0;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "raylab_grade: %s\n", e.what());
        return 1;
    }
}
