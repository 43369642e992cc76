// imgdiff: compares two images with OpenImageIO idiff's flags, output and exit codes, plus
// an optional tolerance for isolated silhouette pixels (-tolerate-neighbours).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <string>
#include <vector>

#include "ImageDiff.h"
#include "Phrases.h"

namespace {

constexpr int kUsageError = 4; // like a file error: no comparison was made

void printHelp()
{
    std::printf("Usage: imgdiff [options] REF TEST\n"
                "Compares image TEST with the reference REF, the way OpenImageIO's idiff does.\n"
                "A pixel's difference is its largest channel difference, 8-bit values read as value/255.\n"
                "\n"
                "  -fail A              a pixel fails when it differs by more than A (default 1e-06)\n"
                "  -failpercent P       FAILURE when more than P%% of the pixels fail (default 0)\n"
                "  -hardfail B          FAILURE when any pixel differs by more than B (default inf)\n"
                "  -warn A              a pixel warns when it differs by more than A (default 1e-06)\n"
                "  -warnpercent P       WARNING when more than P%% of the pixels warn (default 0)\n"
                "  -hardwarn B          WARNING when any pixel differs by more than B (default inf)\n"
                "  -tolerate-neighbours N\n"
                "                       forgive a failing pixel when its colour in TEST appears in REF\n"
                "                       within N pixels, its colour in REF appears in TEST within N\n"
                "                       pixels, and it lies on a thin line of failing pixels (a\n"
                "                       silhouette drawn one pixel off). Default 0: plain idiff.\n"
                "  -maxforgiven P       forgive at most P%% of the pixels (default 2)\n"
                "  -o FILE              write a difference heat map to FILE (PNG): black = equal,\n"
                "                       then blue, yellow, red as the difference grows; grey = forgiven\n"
                "  -q                   quiet: print only the verdict\n"
                "  -h, --help           print this help\n"
                "\n"
                "Exit status: 0 PASS, 1 WARNING, 2 FAILURE, 3 the sizes differ,\n"
                "             4 a file could not be read or written, or the command line is wrong.\n");
}

bool parseNonNegative(const char *text, double &value)
{
    char *end = nullptr;
    const double parsed = std::strtod(text, &end);
    if (end == text || *end != '\0' || std::isnan(parsed) || parsed < 0)
        return false;
    value = parsed;
    return true;
}

bool parseCount(const char *text, int &value)
{
    char *end = nullptr;
    const long parsed = std::strtol(text, &end, 10);
    if (end == text || *end != '\0' || parsed < 0 || parsed > kMaxTolerateNeighbours)
        return false;
    value = int(parsed);
    return true;
}

struct CommandLine
{
    DiffOptions m_Options;
    std::vector<std::string> m_Files;
    std::string m_DiffOut;
    bool m_Quiet = false;
    bool m_Help = false;
};

// Accepts "-flag" and "--flag". Returns false (having printed why) on a bad command line.
bool parseCommandLine(int argc, char **argv, CommandLine &cl)
{
    struct NumberFlag
    {
        const char *name;
        double *target;
    };
    DiffOptions &o = cl.m_Options;
    const NumberFlag numberFlags[] = {{"fail", &o.m_Fail},
                                      {"failpercent", &o.m_FailPercent},
                                      {"hardfail", &o.m_HardFail},
                                      {"warn", &o.m_Warn},
                                      {"warnpercent", &o.m_WarnPercent},
                                      {"hardwarn", &o.m_HardWarn},
                                      {"maxforgiven", &o.m_MaxForgivenPercent}};
    for (int i = 1; i < argc; i++) {
        const std::string arg = argv[i];
        if (arg.size() < 2 || arg[0] != '-') {
            cl.m_Files.push_back(arg);
            continue;
        }
        const std::string flag = arg.substr(arg[1] == '-' ? 2 : 1);
        if (flag == "h" || flag == "help") {
            cl.m_Help = true;
            return true;
        }
        if (flag == "q") {
            cl.m_Quiet = true;
            continue;
        }
        const bool takesValue = flag == "o" || flag == "tolerate-neighbours" ||
                                std::any_of(std::begin(numberFlags), std::end(numberFlags),
                                            [&flag](const NumberFlag &f) { return flag == f.name; });
        if (!takesValue) {
            std::fprintf(stderr, "imgdiff: unknown option '%s' (try --help)\n", arg.c_str());
            return false;
        }
        if (i + 1 >= argc) {
            std::fprintf(stderr, "imgdiff: option '%s' needs a value\n", arg.c_str());
            return false;
        }
        const char *value = argv[++i];
        bool ok = true;
        if (flag == "o")
            cl.m_DiffOut = value;
        else if (flag == "tolerate-neighbours")
            ok = parseCount(value, o.m_TolerateNeighbours);
        else
            for (const NumberFlag &f : numberFlags)
                if (flag == f.name)
                    ok = parseNonNegative(value, *f.target);
        if (!ok) {
            std::fprintf(stderr, "imgdiff: bad value '%s' for option '%s'%s\n", value, arg.c_str(),
                         flag == "tolerate-neighbours" ? " (expected a whole number from 0 to 16)"
                                                       : " (expected a number >= 0, or inf)");
            return false;
        }
    }
    if (cl.m_Files.size() != 2) {
        std::fprintf(stderr, "imgdiff: expected two image files, REF and TEST, got %zu (try --help)\n",
                     cl.m_Files.size());
        return false;
    }
    return true;
}

const char *channelName(int channel) { return channel == 0 ? "R" : channel == 1 ? "G" : "B"; }

void printReport(const CommandLine &cl, const DiffResult &r)
{
    const DiffOptions &o = cl.m_Options;
    const double pixels = double(r.m_Width) * double(r.m_Height);
    const double warnPercent = pixels > 0 ? 100.0 * double(r.m_WarningPixels) / pixels : 0.0;
    std::printf("  Mean error = %g\n", r.m_MeanError);
    std::printf("  RMS error = %g\n", r.m_RmsError);
    if (r.m_RmsError > 0)
        std::printf("  Peak SNR = %g\n", 20.0 * std::log10(1.0 / r.m_RmsError));
    else
        std::printf("  Peak SNR = inf\n");
    std::printf("  Max error  = %g @ (%d, %d, %s)\n", r.m_MaxError, r.m_MaxX, r.m_MaxY, channelName(r.m_MaxChannel));
    std::printf("  %ld pixels (%.3g%%) over %g\n", r.m_FailingPixels, r.m_FailingPercent, o.m_Fail);
    std::printf("  %ld pixels (%.3g%%) over %g\n", r.m_WarningPixels, warnPercent, o.m_Warn);
    if (o.m_TolerateNeighbours > 0)
        std::printf("  %ld pixels (%.3g%%) forgiven as silhouette pixels (within %d px)\n", r.m_ForgivenPixels,
                    pixels > 0 ? 100.0 * double(r.m_ForgivenPixels) / pixels : 0.0, o.m_TolerateNeighbours);
}

} // namespace

int main(int argc, char **argv)
{
    CommandLine cl;
    if (!parseCommandLine(argc, argv, cl))
        return kUsageError;
    if (cl.m_Help) {
        printHelp();
        return 0;
    }
    const std::string &refPath = cl.m_Files[0], &testPath = cl.m_Files[1];
    const DiffResult result = compareFiles(refPath, testPath, cl.m_Options, cl.m_DiffOut);
    // In English, as idiff, whose output this follows.
    const std::string message = diffMessage(result, cl.m_Options, Lang::En);

    if (!cl.m_Quiet)
        std::printf("Comparing \"%s\" and \"%s\"\n", refPath.c_str(), testPath.c_str());
    switch (result.m_Verdict) {
    case DiffResult::Verdict::FileError:
        std::fprintf(stderr, "imgdiff: %s\n", message.c_str());
        break;
    case DiffResult::Verdict::SizeMismatch:
        if (!cl.m_Quiet)
            std::printf("  %s\n", message.c_str());
        break;
    default:
        if (!cl.m_Quiet)
            printReport(cl, result);
        break;
    }
    std::printf("%s\n", verdictName(result.m_Verdict));
    return exitCode(result.m_Verdict);
}
