// Comparing a rendered image with its reference, in the manner of OpenImageIO's idiff,
// plus a tolerance for the isolated silhouette pixels that a different but correct
// intersection routine produces.
//
// idiff's rules, which this follows:
//   - the difference of a pixel is its largest absolute channel difference, with 8-bit
//     values read as value / 255, so it lies in [0, 1];
//   - a pixel fails when its difference is > fail, and warns when it is > warn;
//   - the comparison FAILS when more than failpercent % of the pixels fail, or when any
//     pixel differs by more than hardfail; otherwise it WARNS when more than warnpercent %
//     of the pixels warn, or any pixel differs by more than hardwarn; otherwise it PASSES.
//
// Our addition, off unless m_TolerateNeighbours > 0: a failing pixel is forgiven when
//   1. its test colour matches (difference <= fail) a reference pixel within
//      m_TolerateNeighbours pixels (a square window of side 2N+1), and
//   2. its reference colour matches a test pixel in that window (both ways round, so a
//      missing or an extra object is not forgiven), and
//   3. it lies on a thin line of failing pixels: along at least one of the four axes
//      (horizontal, vertical, the two diagonals) a non-failing pixel lies within N steps on
//      both sides. A silhouette drawn one pixel off makes such a line; a mistake hidden
//      under a colour gradient makes a solid patch, and the patch is not forgiven.
// At most m_MaxForgivenPercent % of the image is forgiven; the remaining candidates (in
// scan order) count as failing. Forgiven pixels count neither as failing nor as warning,
// and do not take part in the hardfail and hardwarn tests.
#pragma once

#include <limits>
#include <string>
#include <vector>

// An 8-bit RGB image, row-major, row 0 at the top: m_Rgb.size() == 3 * m_Width * m_Height.
struct RgbImage
{
    int m_Width = 0;
    int m_Height = 0;
    std::vector<unsigned char> m_Rgb;
};

constexpr int kMaxTolerateNeighbours = 16;

struct DiffOptions
{
    double m_Fail = 1e-6;     // a pixel fails when its difference is > this
    double m_FailPercent = 0; // the comparison fails when more than this % of pixels fail
    double m_HardFail = std::numeric_limits<double>::infinity(); // ... or one pixel is > this
    double m_Warn = 1e-6;                                        // a pixel warns when its difference is > this
    double m_WarnPercent = 0; // the comparison warns when more than this % of pixels warn
    double m_HardWarn = std::numeric_limits<double>::infinity(); // ... or one pixel is > this
    int m_TolerateNeighbours = 0;    // N: window radius for forgiving silhouette pixels; 0 = off;
                                     // at most kMaxTolerateNeighbours
    double m_MaxForgivenPercent = 2; // forgive at most this % of the image's pixels
    // Partial credit (partialCredit): the failing percent at which an image earns nothing;
    // 0 means 10 * m_FailPercent.
    double m_ZeroCreditPercent = 0;
};

struct DiffResult
{
    enum class Verdict { Pass, Warning, Fail, SizeMismatch, FileError };

    Verdict m_Verdict = Verdict::FileError;
    int m_Width = 0; // of the reference
    int m_Height = 0;
    int m_TestWidth = 0; // of the test image (on a size mismatch)
    int m_TestHeight = 0;
    long m_FailingPixels = 0;    // difference > fail and not forgiven
    long m_ForgivenPixels = 0;   // difference > fail but forgiven (see above)
    long m_WarningPixels = 0;    // difference > warn and not forgiven
    double m_FailingPercent = 0; // 100 * m_FailingPixels / pixels
    double m_MeanError = 0;      // mean absolute difference per channel per pixel
    double m_RmsError = 0;       // root mean square of the same
    double m_MaxError = 0;       // the largest channel difference of any pixel, forgiven or not
    int m_MaxX = 0;              // where m_MaxError is (first in scan order)
    int m_MaxY = 0;
    int m_MaxChannel = 0;            // 0 = R, 1 = G, 2 = B
    double m_MaxUnforgivenError = 0; // the largest difference of the pixels not forgiven
    std::string m_Error;             // FileError: what could not be read or written, and why
};
// In words, in the reader's language: diffMessage (Phrases.h).

// Compares test with ref. When heatMap is given, it receives the difference heat map
// (see heatMapColour), unless the sizes differ.
DiffResult compareImages(const RgbImage &ref, const RgbImage &test, const DiffOptions &options,
                         RgbImage *heatMap = nullptr);

// Loads both files and compares them. When diffOutPath is not empty and the sizes match,
// writes the heat map there as PNG (atomically); failing to write it is a FileError.
DiffResult compareFiles(const std::string &refPath, const std::string &testPath, const DiffOptions &options,
                        const std::string &diffOutPath = "");

// Score fraction in [0, 1] for partial credit per image:
//   Pass or Warning: 1.
//   Fail: 0 when a pixel not forgiven exceeds hardfail; otherwise falls linearly from 1 at
//         failing percent == m_FailPercent to 0 at m_ZeroCreditPercent (default
//         10 * m_FailPercent), and is 0 beyond. With m_FailPercent 0 and no
//         m_ZeroCreditPercent there is no room: any failure earns 0.
//   SizeMismatch, FileError: 0.
double partialCredit(const DiffResult &result, const DiffOptions &options);

// "PASS", "WARNING", "FAILURE", "SIZE MISMATCH", "FILE ERROR".
const char *verdictName(DiffResult::Verdict verdict);

// idiff's exit status: 0 pass, 1 warning, 2 failure, 3 size mismatch, 4 file error.
int exitCode(DiffResult::Verdict verdict);

// The heat map's colour for a pixel with the given difference in [0, 1]: black for 0,
// then a ramp over sqrt(difference) (so small differences show) through blue (0.11) and
// yellow (0.44) to red (1).
struct Rgb8
{
    unsigned char r, g, b;
};
Rgb8 heatMapColour(double difference);
// The colour of forgiven pixels in the heat map: a dim grey, which the ramp never makes.
constexpr Rgb8 kForgivenColour = {96, 96, 96};

// Loads an image file as 8-bit RGB (grey is expanded, alpha dropped, 16 bits reduced).
// Paths here are UTF-8, on every platform.
bool loadImage(const std::string &path, RgbImage &image, std::string &error);

// Writes image as PNG, atomically (temporary file beside path, then renamed over it).
bool writePngAtomically(const std::string &path, const RgbImage &image, std::string &error);
