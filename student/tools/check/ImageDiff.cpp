#include "ImageDiff.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stb_image.h>
#include <system_error>

#include "core/AtomicWrite.h"
#include "core/Platform.h"
#include "render/Image.h"

namespace fs = std::filesystem;

namespace {

// What the comparison decided for one pixel.
enum class PixelState : unsigned char { Matching, Failing, Forgiven };

bool isWellFormed(const RgbImage &image)
{
    return image.m_Width >= 0 && image.m_Height >= 0 &&
           image.m_Rgb.size() == size_t(image.m_Width) * size_t(image.m_Height) * 3;
}

// The largest absolute channel difference of two pixels, in 8-bit levels (0..255).
int levelDifference(const unsigned char *a, const unsigned char *b)
{
    int largest = 0;
    for (int c = 0; c < 3; c++)
        largest = std::max(largest, std::abs(int(a[c]) - int(b[c])));
    return largest;
}

double toUnit(int levels) { return levels / 255.0; }

// The window of one pixel, clipped to the image.
struct Window
{
    int x0, y0, x1, y1; // inclusive

    Window(int x, int y, int radius, int w, int h)
        : x0(std::max(0, x - radius)), y0(std::max(0, y - radius)), x1(std::min(w - 1, x + radius)),
          y1(std::min(h - 1, y + radius))
    {}
};

// The forgiveness rules of the header, for one image pair.
class SilhouetteTolerance
{
public:
    SilhouetteTolerance(const RgbImage &ref, const RgbImage &test, const std::vector<PixelState> &states, double fail,
                        int radius)
        : m_Ref(ref), m_Test(test), m_States(states), m_Fail(fail), m_Radius(radius)
    {}

    // Rules 1 to 3 for the failing pixel (x, y).
    bool mayForgive(int x, int y) const
    {
        const unsigned char *refPixel = pixel(m_Ref, x, y);
        const unsigned char *testPixel = pixel(m_Test, x, y);
        return appearsNearby(testPixel, m_Ref, x, y) && appearsNearby(refPixel, m_Test, x, y) && liesOnThinLine(x, y);
    }

private:
    static const unsigned char *pixel(const RgbImage &image, int x, int y)
    {
        return &image.m_Rgb[(size_t(y) * image.m_Width + x) * 3];
    }

    bool matches(const unsigned char *a, const unsigned char *b) const
    {
        return toUnit(levelDifference(a, b)) <= m_Fail;
    }

    // Whether colour matches some pixel of image within the window around (x, y).
    bool appearsNearby(const unsigned char *colour, const RgbImage &image, int x, int y) const
    {
        const Window win(x, y, m_Radius, image.m_Width, image.m_Height);
        for (int qy = win.y0; qy <= win.y1; qy++)
            for (int qx = win.x0; qx <= win.x1; qx++)
                if (matches(colour, pixel(image, qx, qy)))
                    return true;
        return false;
    }

    bool isFailing(int x, int y) const { return m_States[size_t(y) * m_Ref.m_Width + x] == PixelState::Failing; }

    // Whether, walking from (x, y) by (dx, dy) at most m_Radius steps, a non-failing pixel
    // comes before the image's edge.
    bool closedWithin(int x, int y, int dx, int dy) const
    {
        for (int step = 1; step <= m_Radius; step++) {
            const int qx = x + step * dx, qy = y + step * dy;
            if (qx < 0 || qy < 0 || qx >= m_Ref.m_Width || qy >= m_Ref.m_Height)
                return false;
            if (!isFailing(qx, qy))
                return true;
        }
        return false;
    }

    bool liesOnThinLine(int x, int y) const
    {
        static const int axes[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
        for (const auto &axis : axes)
            if (closedWithin(x, y, axis[0], axis[1]) && closedWithin(x, y, -axis[0], -axis[1]))
                return true;
        return false;
    }

    const RgbImage &m_Ref;
    const RgbImage &m_Test;
    const std::vector<PixelState> &m_States;
    double m_Fail;
    int m_Radius;
};

// Linear interpolation between two colours, t in [0, 1].
Rgb8 mix(Rgb8 a, Rgb8 b, double t)
{
    auto channel = [t](unsigned char u, unsigned char v) {
        return static_cast<unsigned char>(std::lround(u + (v - u) * t));
    };
    return {channel(a.r, b.r), channel(a.g, b.g), channel(a.b, b.b)};
}

} // namespace

DiffResult compareImages(const RgbImage &ref, const RgbImage &test, const DiffOptions &options, RgbImage *heatMap)
{
    DiffResult result;
    result.m_Width = ref.m_Width;
    result.m_Height = ref.m_Height;
    if (!isWellFormed(ref) || !isWellFormed(test)) {
        result.m_Verdict = DiffResult::Verdict::FileError;
        result.m_Error = "image data is malformed (size does not match width and height)";
        return result;
    }
    if (ref.m_Width != test.m_Width || ref.m_Height != test.m_Height) {
        result.m_Verdict = DiffResult::Verdict::SizeMismatch;
        result.m_TestWidth = test.m_Width;
        result.m_TestHeight = test.m_Height;
        return result;
    }

    const int w = ref.m_Width, h = ref.m_Height;
    const size_t pixels = size_t(w) * size_t(h);

    // Per-pixel differences, idiff's statistics, and which pixels fail.
    std::vector<int> levels(pixels);
    std::vector<PixelState> states(pixels, PixelState::Matching);
    double sum = 0, sumOfSquares = 0;
    int maxLevel = -1;
    for (int y = 0; y < h; y++) {
        for (int x = 0; x < w; x++) {
            const size_t i = size_t(y) * w + x;
            for (int c = 0; c < 3; c++) {
                const int d = std::abs(int(ref.m_Rgb[3 * i + c]) - int(test.m_Rgb[3 * i + c]));
                sum += toUnit(d);
                sumOfSquares += toUnit(d) * toUnit(d);
                if (d > maxLevel) {
                    maxLevel = d;
                    result.m_MaxX = x;
                    result.m_MaxY = y;
                    result.m_MaxChannel = c;
                }
            }
            levels[i] = levelDifference(&ref.m_Rgb[3 * i], &test.m_Rgb[3 * i]);
            if (toUnit(levels[i]) > options.m_Fail)
                states[i] = PixelState::Failing;
        }
    }
    if (pixels > 0) {
        result.m_MeanError = sum / (3.0 * static_cast<double>(pixels));
        result.m_RmsError = std::sqrt(sumOfSquares / (3.0 * static_cast<double>(pixels)));
        result.m_MaxError = toUnit(maxLevel);
    }

    // Forgiveness: first find every candidate against the unforgiven failing mask, then
    // forgive up to the limit.
    const int radius = std::clamp(options.m_TolerateNeighbours, 0, kMaxTolerateNeighbours);
    if (radius > 0) {
        const SilhouetteTolerance tolerance(ref, test, states, options.m_Fail, radius);
        std::vector<size_t> candidates;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++)
                if (states[size_t(y) * w + x] == PixelState::Failing && tolerance.mayForgive(x, y))
                    candidates.push_back(size_t(y) * w + x);
        const double limit = std::max(0.0, options.m_MaxForgivenPercent) / 100.0 * double(pixels);
        const size_t forgivable = std::min(candidates.size(), size_t(std::floor(limit)));
        for (size_t k = 0; k < forgivable; k++)
            states[candidates[k]] = PixelState::Forgiven;
    }

    int maxUnforgivenLevel = 0;
    for (size_t i = 0; i < pixels; i++) {
        if (states[i] == PixelState::Forgiven) {
            result.m_ForgivenPixels++;
            continue;
        }
        maxUnforgivenLevel = std::max(maxUnforgivenLevel, levels[i]);
        if (states[i] == PixelState::Failing)
            result.m_FailingPixels++;
        if (toUnit(levels[i]) > options.m_Warn)
            result.m_WarningPixels++;
    }
    result.m_MaxUnforgivenError = toUnit(maxUnforgivenLevel);
    result.m_FailingPercent = pixels > 0 ? 100.0 * double(result.m_FailingPixels) / double(pixels) : 0.0;

    // idiff's verdict: strictly more than the allowed share, or one pixel beyond the hard limit.
    const double allowedFailing = options.m_FailPercent / 100.0 * double(pixels);
    const double allowedWarning = options.m_WarnPercent / 100.0 * double(pixels);
    if (double(result.m_FailingPixels) > allowedFailing || result.m_MaxUnforgivenError > options.m_HardFail)
        result.m_Verdict = DiffResult::Verdict::Fail;
    else if (double(result.m_WarningPixels) > allowedWarning || result.m_MaxUnforgivenError > options.m_HardWarn)
        result.m_Verdict = DiffResult::Verdict::Warning;
    else
        result.m_Verdict = DiffResult::Verdict::Pass;

    if (heatMap) {
        heatMap->m_Width = w;
        heatMap->m_Height = h;
        heatMap->m_Rgb.assign(pixels * 3, 0);
        for (size_t i = 0; i < pixels; i++) {
            const Rgb8 colour = states[i] == PixelState::Forgiven ? kForgivenColour : heatMapColour(toUnit(levels[i]));
            heatMap->m_Rgb[3 * i] = colour.r;
            heatMap->m_Rgb[3 * i + 1] = colour.g;
            heatMap->m_Rgb[3 * i + 2] = colour.b;
        }
    }
    return result;
}

DiffResult compareFiles(const std::string &refPath, const std::string &testPath, const DiffOptions &options,
                        const std::string &diffOutPath)
{
    RgbImage ref, test;
    std::string error;
    DiffResult failed;
    failed.m_Verdict = DiffResult::Verdict::FileError;
    if (!loadImage(refPath, ref, error) || !loadImage(testPath, test, error)) {
        failed.m_Error = error;
        return failed;
    }
    RgbImage heatMap;
    DiffResult result = compareImages(ref, test, options, diffOutPath.empty() ? nullptr : &heatMap);
    const bool compared =
        result.m_Verdict != DiffResult::Verdict::SizeMismatch && result.m_Verdict != DiffResult::Verdict::FileError;
    if (compared && !diffOutPath.empty() && !writePngAtomically(diffOutPath, heatMap, error)) {
        result.m_Verdict = DiffResult::Verdict::FileError;
        result.m_Error = error;
    }
    return result;
}

double partialCredit(const DiffResult &result, const DiffOptions &options)
{
    switch (result.m_Verdict) {
    case DiffResult::Verdict::Pass:
    case DiffResult::Verdict::Warning:
        return 1.0;
    case DiffResult::Verdict::SizeMismatch:
    case DiffResult::Verdict::FileError:
        return 0.0;
    case DiffResult::Verdict::Fail:
        break;
    }
    if (result.m_MaxUnforgivenError > options.m_HardFail)
        return 0.0;
    const double full = options.m_FailPercent;
    const double none = options.m_ZeroCreditPercent > 0 ? options.m_ZeroCreditPercent : 10.0 * full;
    if (!(none > full))
        return 0.0;
    return std::clamp((none - result.m_FailingPercent) / (none - full), 0.0, 1.0);
}

const char *verdictName(DiffResult::Verdict verdict)
{
    switch (verdict) {
    case DiffResult::Verdict::Pass:
        return "PASS";
    case DiffResult::Verdict::Warning:
        return "WARNING";
    case DiffResult::Verdict::Fail:
        return "FAILURE";
    case DiffResult::Verdict::SizeMismatch:
        return "SIZE MISMATCH";
    case DiffResult::Verdict::FileError:
        return "FILE ERROR";
    }
    return "FILE ERROR";
}

int exitCode(DiffResult::Verdict verdict)
{
    switch (verdict) {
    case DiffResult::Verdict::Pass:
        return 0;
    case DiffResult::Verdict::Warning:
        return 1;
    case DiffResult::Verdict::Fail:
        return 2;
    case DiffResult::Verdict::SizeMismatch:
        return 3;
    case DiffResult::Verdict::FileError:
        return 4;
    }
    return 4;
}

Rgb8 heatMapColour(double difference)
{
    if (!(difference > 0)) // also NaN
        return {0, 0, 0};
    const double t = std::sqrt(std::min(difference, 1.0));
    constexpr Rgb8 black{0, 0, 0}, blue{0, 0, 255}, yellow{255, 255, 0}, red{255, 0, 0};
    if (t < 1.0 / 3)
        return mix(black, blue, t * 3);
    if (t < 2.0 / 3)
        return mix(blue, yellow, t * 3 - 1);
    return mix(yellow, red, t * 3 - 2);
}

namespace {

// The bytes of the file at path (UTF-8), read through std::filesystem and a file
// stream (wide names on Windows), never through stb_image's fopen of a narrow name.
// Missing files and folders get the same words on every system.
bool readFileBytes(const std::string &path, std::string &bytes, std::string &error)
{
    const fs::path file = platform::pathFromUtf8(path);
    std::error_code ignored;
    const fs::file_status status = fs::status(file, ignored);
    if (status.type() == fs::file_type::not_found) {
        error = "cannot read " + path + ": No such file or directory";
        return false;
    }
    if (status.type() == fs::file_type::directory) {
        error = "cannot read " + path + ": it is a folder, not a file";
        return false;
    }
    errno = 0;
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        error = "cannot read " + path + ": " + (errno != 0 ? platform::errorText(errno) : "cannot open the file");
        return false;
    }
    std::ostringstream content;
    content << in.rdbuf();
    if (in.bad()) {
        error = "cannot read " + path + ": read error";
        return false;
    }
    bytes = content.str();
    return true;
}

} // namespace

bool loadImage(const std::string &path, RgbImage &image, std::string &error)
{
    std::string bytes;
    if (!readFileBytes(path, bytes, error))
        return false;
    if (bytes.size() > static_cast<std::size_t>(INT_MAX)) {
        error = "cannot read " + path + ": the file is too large";
        return false;
    }
    int w = 0, h = 0, channels = 0;
    unsigned char *data = stbi_load_from_memory(reinterpret_cast<const stbi_uc *>(bytes.data()),
                                                static_cast<int>(bytes.size()), &w, &h, &channels, 3);
    if (!data) {
        const char *reason = stbi_failure_reason();
        error = "cannot read " + path + ": " + (reason ? reason : "unknown error");
        return false;
    }
    image.m_Width = w;
    image.m_Height = h;
    image.m_Rgb.assign(data, data + size_t(w) * size_t(h) * 3);
    stbi_image_free(data);
    return true;
}

bool writePngAtomically(const std::string &path, const RgbImage &image, std::string &error)
{
    if (!isWellFormed(image) || image.m_Width == 0 || image.m_Height == 0) {
        error = "cannot write " + path + ": the image is empty or malformed";
        return false;
    }
    // Encoded in memory and written by writeBytesToFile, which opens any file name.
    const std::vector<unsigned char> png = encodePng(image.m_Rgb.data(), image.m_Width, image.m_Height);
    if (png.empty()) {
        error = "cannot write " + path + ": the image cannot be encoded as PNG";
        return false;
    }
    return writeFileAtomically(
        path,
        [&png](const std::string &tmp, std::string &reason) {
            return writeBytesToFile(tmp, png.data(), png.size(), reason);
        },
        error);
}
