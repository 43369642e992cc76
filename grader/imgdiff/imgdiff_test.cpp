// Tests of the image comparison, the heat map, partial credit, the imgdiff command and the
// HTML report, on synthetic images whose expected counts are worked out by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stb_image_write.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "GtestResults.h"
#include "ImageDiff.h"
#include "Phrases.h"
#include "Report.h"

namespace fs = std::filesystem;

namespace {

constexpr Rgb8 kBlack{0, 0, 0};
constexpr Rgb8 kWhite{255, 255, 255};
constexpr Rgb8 kGrey{128, 128, 128};
constexpr Rgb8 kRed{220, 40, 40};
constexpr Rgb8 kGreen{40, 200, 60};

RgbImage solid(int w, int h, Rgb8 colour)
{
    RgbImage image;
    image.m_Width = w;
    image.m_Height = h;
    image.m_Rgb.resize(size_t(w) * h * 3);
    for (size_t i = 0; i < size_t(w) * h; i++) {
        image.m_Rgb[3 * i] = colour.r;
        image.m_Rgb[3 * i + 1] = colour.g;
        image.m_Rgb[3 * i + 2] = colour.b;
    }
    return image;
}

void set(RgbImage &image, int x, int y, Rgb8 colour)
{
    unsigned char *p = &image.m_Rgb[(size_t(y) * image.m_Width + x) * 3];
    p[0] = colour.r;
    p[1] = colour.g;
    p[2] = colour.b;
}

Rgb8 get(const RgbImage &image, int x, int y)
{
    const unsigned char *p = &image.m_Rgb[(size_t(y) * image.m_Width + x) * 3];
    return {p[0], p[1], p[2]};
}

bool operator==(Rgb8 a, Rgb8 b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

// Fills the axis-aligned rectangle [x0, x1) x [y0, y1).
void fillRect(RgbImage &image, int x0, int y0, int x1, int y1, Rgb8 colour)
{
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++)
            set(image, x, y, colour);
}

// Paints every pixel whose centre lies inside the circle, with shade(x, y).
void fillDisc(RgbImage &image, double cx, double cy, double r, const std::function<Rgb8(int, int)> &shade)
{
    for (int y = 0; y < image.m_Height; y++)
        for (int x = 0; x < image.m_Width; x++) {
            const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
            if (dx * dx + dy * dy < r * r)
                set(image, x, y, shade(x, y));
        }
}

void fillDisc(RgbImage &image, double cx, double cy, double r, Rgb8 colour)
{
    fillDisc(image, cx, cy, r, [colour](int, int) { return colour; });
}

long countDiffering(const RgbImage &a, const RgbImage &b)
{
    long n = 0;
    for (int y = 0; y < a.m_Height; y++)
        for (int x = 0; x < a.m_Width; x++)
            if (!(get(a, x, y) == get(b, x, y)))
                n++;
    return n;
}

unsigned char clampByte(double v) { return static_cast<unsigned char>(std::lround(std::clamp(v, 0.0, 255.0))); }

// A diffusely lit sphere, as a ray tracer with smooth or flat shading would draw it.
enum class Shading { Smooth, Flat, Flipped };

// coverage > 0 draws the silhouette at that radius instead, with the same shading: the
// pixels near the rim then flip between background and sphere, as they would with another
// intersection routine's rounding, and nothing else changes.
RgbImage litSphere(int size, double radius, Shading shading, int facets = 16, double coverage = 0)
{
    RgbImage image = solid(size, size, {20, 20, 40});
    const double c = size / 2.0;
    const double lx = 0.4, ly = -0.5, lz = 0.77; // towards the light, roughly unit length
    const double pi = std::acos(-1.0);
    fillDisc(image, c, c, coverage > 0 ? coverage : radius, [&](int x, int y) {
        double nx = (x + 0.5 - c) / radius, ny = (y + 0.5 - c) / radius;
        const double rim = std::hypot(nx, ny);
        if (rim > 1) { // beyond the shading radius: the rim's normal
            nx /= rim;
            ny /= rim;
        }
        double nz = std::sqrt(std::max(0.0, 1 - nx * nx - ny * ny));
        if (shading == Shading::Flat) { // the normal of the facet the point lies on
            double theta = std::acos(std::clamp(ny, -1.0, 1.0)), phi = std::atan2(nx, nz);
            theta = (std::floor(theta / pi * facets) + 0.5) * pi / facets;
            phi = (std::floor(phi / pi * facets) + 0.5) * pi / facets;
            nx = std::sin(theta) * std::sin(phi);
            ny = std::cos(theta);
            nz = std::sin(theta) * std::cos(phi);
        }
        double lambert = nx * lx + ny * ly + nz * lz;
        if (shading == Shading::Flipped)
            lambert = -lambert;
        const double v = 0.1 + 0.9 * std::max(0.0, lambert);
        return Rgb8{clampByte(255 * v * 0.9), clampByte(255 * v * 0.6), clampByte(255 * v * 0.3)};
    });
    return image;
}

// The thresholds recommended for grading 8-bit renders.
DiffOptions gradingOptions()
{
    DiffOptions o;
    o.m_Fail = 0.01;
    o.m_FailPercent = 0.1;
    o.m_Warn = 0.004;
    o.m_WarnPercent = 1;
    o.m_TolerateNeighbours = 1;
    o.m_MaxForgivenPercent = 2;
    return o;
}

DiffOptions withNeighbours(int n)
{
    DiffOptions o;
    o.m_TolerateNeighbours = n;
    o.m_MaxForgivenPercent = 100;
    return o;
}

// A fresh, empty directory for one test.
class TempDir
{
public:
    TempDir()
    {
        const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_Path = fs::temp_directory_path() /
                 ("imgdiff_test_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
        fs::remove_all(m_Path);
        fs::create_directories(m_Path);
    }
    ~TempDir() { fs::remove_all(m_Path); }
    std::string path(const std::string &name) const { return (m_Path / name).string(); }
    size_t fileCount() const { return size_t(std::distance(fs::directory_iterator(m_Path), fs::directory_iterator())); }

private:
    fs::path m_Path;
};

void writeOrFail(const std::string &path, const RgbImage &image)
{
    std::string error;
    ASSERT_TRUE(writePngAtomically(path, image, error)) << error;
}

std::string readFile(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

// ---------------------------------------------------------------------------------------
// idiff's rules

TEST(IdiffRules, IdenticalImagesPass)
{
    RgbImage a = solid(32, 16, kGrey);
    fillDisc(a, 16, 8, 5, kRed);
    const DiffResult r = compareImages(a, a, DiffOptions{});
    EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::Pass);
    EXPECT_EQ(r.m_Width, 32);
    EXPECT_EQ(r.m_Height, 16);
    EXPECT_EQ(r.m_FailingPixels, 0);
    EXPECT_EQ(r.m_WarningPixels, 0);
    EXPECT_EQ(r.m_ForgivenPixels, 0);
    EXPECT_EQ(r.m_MeanError, 0);
    EXPECT_EQ(r.m_MaxError, 0);
    EXPECT_EQ(exitCode(r.m_Verdict), 0);
}

TEST(IdiffRules, AnyDifferenceFailsWithTheDefaults)
{
    RgbImage ref = solid(10, 8, kGrey), test = ref;
    set(test, 5, 3, {128, 129, 128}); // one level in G
    const DiffResult r = compareImages(ref, test, DiffOptions{});
    EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::Fail);
    EXPECT_EQ(r.m_FailingPixels, 1);
    EXPECT_EQ(r.m_WarningPixels, 1);
    EXPECT_DOUBLE_EQ(r.m_FailingPercent, 100.0 / 80);
    EXPECT_DOUBLE_EQ(r.m_MaxError, 1 / 255.0);
    EXPECT_EQ(r.m_MaxX, 5);
    EXPECT_EQ(r.m_MaxY, 3);
    EXPECT_EQ(r.m_MaxChannel, 1);
    EXPECT_DOUBLE_EQ(r.m_MeanError, (1 / 255.0) / (3 * 80));
    EXPECT_EQ(exitCode(r.m_Verdict), 2);
}

TEST(IdiffRules, AFailingPixelIsOneStrictlyOverTheThreshold)
{
    RgbImage ref = solid(4, 4, kGrey), twoLevels = ref, threeLevels = ref;
    set(twoLevels, 1, 1, {130, 128, 128});
    set(threeLevels, 1, 1, {128, 128, 125});
    DiffOptions o;
    o.m_Fail = o.m_Warn = 2 / 255.0;
    EXPECT_EQ(compareImages(ref, twoLevels, o).m_Verdict, DiffResult::Verdict::Pass);
    EXPECT_EQ(compareImages(ref, threeLevels, o).m_Verdict, DiffResult::Verdict::Fail);
    EXPECT_EQ(compareImages(ref, threeLevels, o).m_FailingPixels, 1);
}

TEST(IdiffRules, FailPercentAllowsUpToThatShare)
{
    // 10,000 pixels; failpercent 0.1 allows 10 failing pixels, not 11.
    RgbImage ref = solid(100, 100, kGrey), ten = ref, eleven = ref;
    for (int i = 0; i < 10; i++)
        set(ten, 7 * i, 3, kWhite);
    eleven = ten;
    set(eleven, 99, 99, kWhite);
    DiffOptions o;
    o.m_FailPercent = o.m_WarnPercent = 0.1;
    const DiffResult r10 = compareImages(ref, ten, o), r11 = compareImages(ref, eleven, o);
    EXPECT_EQ(r10.m_FailingPixels, 10);
    EXPECT_DOUBLE_EQ(r10.m_FailingPercent, 0.1);
    EXPECT_EQ(r10.m_Verdict, DiffResult::Verdict::Pass);
    EXPECT_EQ(r11.m_FailingPixels, 11);
    EXPECT_EQ(r11.m_Verdict, DiffResult::Verdict::Fail);
}

TEST(IdiffRules, HardFailCatchesASinglePixel)
{
    RgbImage ref = solid(20, 20, kBlack), test = ref;
    set(test, 4, 4, {128, 0, 0}); // 128/255 = 0.50196
    DiffOptions o;
    o.m_FailPercent = o.m_WarnPercent = 100;
    EXPECT_EQ(compareImages(ref, test, o).m_Verdict, DiffResult::Verdict::Pass);
    o.m_HardFail = 0.5;
    EXPECT_EQ(compareImages(ref, test, o).m_Verdict, DiffResult::Verdict::Fail);
    o.m_HardFail = 0.6;
    EXPECT_EQ(compareImages(ref, test, o).m_Verdict, DiffResult::Verdict::Pass);
}

TEST(IdiffRules, WarningsLieBetweenWarnAndFail)
{
    RgbImage ref = solid(100, 100, kGrey), test = ref;
    set(test, 10, 10, {138, 128, 128}); // 10 levels = 0.039
    DiffOptions o;
    o.m_Fail = 0.1;
    o.m_Warn = 0.004;
    DiffResult r = compareImages(ref, test, o);
    EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::Warning);
    EXPECT_EQ(r.m_FailingPixels, 0);
    EXPECT_EQ(r.m_WarningPixels, 1);
    EXPECT_EQ(exitCode(r.m_Verdict), 1);
    o.m_WarnPercent = 0.01; // one pixel of 10,000 is allowed
    EXPECT_EQ(compareImages(ref, test, o).m_Verdict, DiffResult::Verdict::Pass);
    o.m_HardWarn = 0.02;
    EXPECT_EQ(compareImages(ref, test, o).m_Verdict, DiffResult::Verdict::Warning);
}

TEST(IdiffRules, MeanAndRmsErrorArePerChannelPerPixel)
{
    RgbImage ref = solid(2, 1, kBlack), test = ref;
    set(test, 0, 0, {3, 0, 0});
    set(test, 1, 0, {0, 6, 0});
    const DiffResult r = compareImages(ref, test, DiffOptions{});
    EXPECT_DOUBLE_EQ(r.m_MeanError, 9 / 255.0 / 6);
    EXPECT_DOUBLE_EQ(r.m_RmsError, std::sqrt((9.0 + 36.0) / (255.0 * 255.0) / 6));
    EXPECT_DOUBLE_EQ(r.m_MaxError, 6 / 255.0);
    EXPECT_EQ(r.m_MaxX, 1);
    EXPECT_EQ(r.m_MaxChannel, 1);
}

TEST(IdiffRules, MaxErrorIsTheFirstLargestInScanOrder)
{
    RgbImage ref = solid(5, 5, kBlack), test = ref;
    set(test, 3, 1, {0, 0, 50});
    set(test, 1, 2, {50, 0, 0});
    const DiffResult r = compareImages(ref, test, DiffOptions{});
    EXPECT_EQ(r.m_MaxX, 3);
    EXPECT_EQ(r.m_MaxY, 1);
    EXPECT_EQ(r.m_MaxChannel, 2);
}

TEST(IdiffRules, SizesMustMatch)
{
    const DiffResult r = compareImages(solid(8, 8, kGrey), solid(8, 9, kGrey), DiffOptions{});
    EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::SizeMismatch);
    EXPECT_EQ(r.m_TestWidth, 8);
    EXPECT_EQ(r.m_TestHeight, 9);
    EXPECT_EQ(diffMessage(r, DiffOptions{}, Lang::En), "images differ in size: reference 8x8, test 8x9");
    EXPECT_EQ(diffMessage(r, DiffOptions{}, Lang::Ja), "画像の大きさが違います: 参照画像 8x8、テスト画像 8x9");
    EXPECT_EQ(exitCode(r.m_Verdict), 3);
}

TEST(IdiffRules, MalformedImageDataIsAFileError)
{
    RgbImage bad = solid(8, 8, kGrey);
    bad.m_Rgb.pop_back();
    EXPECT_EQ(compareImages(bad, solid(8, 8, kGrey), DiffOptions{}).m_Verdict, DiffResult::Verdict::FileError);
    EXPECT_EQ(exitCode(DiffResult::Verdict::FileError), 4);
}

TEST(IdiffRules, EmptyImagesCompareEqual)
{
    const DiffResult r = compareImages(RgbImage{}, RgbImage{}, DiffOptions{});
    EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::Pass);
    EXPECT_EQ(r.m_FailingPixels, 0);
}

TEST(IdiffRules, VerdictNames)
{
    EXPECT_STREQ(verdictName(DiffResult::Verdict::Pass), "PASS");
    EXPECT_STREQ(verdictName(DiffResult::Verdict::Warning), "WARNING");
    EXPECT_STREQ(verdictName(DiffResult::Verdict::Fail), "FAILURE");
    EXPECT_STREQ(verdictName(DiffResult::Verdict::SizeMismatch), "SIZE MISMATCH");
    EXPECT_STREQ(verdictName(DiffResult::Verdict::FileError), "FILE ERROR");
}

// ---------------------------------------------------------------------------------------
// Silhouette tolerance: what it forgives

TEST(SilhouetteTolerance, OffByDefault)
{
    RgbImage ref = solid(100, 100, kBlack), test = ref;
    fillRect(ref, 40, 40, 60, 60, kWhite);
    fillRect(test, 41, 40, 61, 60, kWhite);
    const DiffResult r = compareImages(ref, test, DiffOptions{});
    EXPECT_EQ(r.m_FailingPixels, 40);
    EXPECT_EQ(r.m_ForgivenPixels, 0);
    EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::Fail);
}

TEST(SilhouetteTolerance, SquareOnePixelOffIsForgiven)
{
    // Columns 40 (reference white, test black) and 60 (the other way round), 20 rows each.
    RgbImage ref = solid(100, 100, kBlack), test = ref;
    fillRect(ref, 40, 40, 60, 60, kWhite);
    fillRect(test, 41, 40, 61, 60, kWhite);
    RgbImage heat;
    const DiffResult r = compareImages(ref, test, withNeighbours(1), &heat);
    EXPECT_EQ(r.m_FailingPixels, 0);
    EXPECT_EQ(r.m_ForgivenPixels, 40);
    EXPECT_EQ(r.m_WarningPixels, 0);
    EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::Pass);
    EXPECT_DOUBLE_EQ(r.m_MaxError, 1.0); // still reported, as idiff would
    EXPECT_EQ(r.m_MaxUnforgivenError, 0.0);
    EXPECT_TRUE(get(heat, 40, 45) == kForgivenColour);
    EXPECT_TRUE(get(heat, 60, 59) == kForgivenColour);
    EXPECT_TRUE(get(heat, 50, 50) == kBlack);
}

TEST(SilhouetteTolerance, SquareTwoPixelsOffNeedsTwoNeighbours)
{
    // Columns 40, 41 and 60, 61 fail, rows 40 to 59. With N = 1, column 40's reference
    // white is two pixels from the test's white, column 41's test black two from the
    // reference's black, and so on: nothing is forgiven but the four end pixels (41, 40),
    // (41, 59), (60, 40), (60, 59), whose window reaches round the square's corner and which
    // are closed along a diagonal. With N = 2 all 80 are forgiven.
    RgbImage ref = solid(100, 100, kBlack), test = ref;
    fillRect(ref, 40, 40, 60, 60, kWhite);
    fillRect(test, 42, 40, 62, 60, kWhite);
    RgbImage heat;
    const DiffResult one = compareImages(ref, test, withNeighbours(1), &heat);
    EXPECT_EQ(one.m_FailingPixels, 76);
    EXPECT_EQ(one.m_ForgivenPixels, 4);
    for (const auto &[x, y] : {std::pair{41, 40}, {41, 59}, {60, 40}, {60, 59}})
        EXPECT_TRUE(get(heat, x, y) == kForgivenColour) << x << ", " << y;
    EXPECT_EQ(one.m_Verdict, DiffResult::Verdict::Fail);
    const DiffResult two = compareImages(ref, test, withNeighbours(2));
    EXPECT_EQ(two.m_FailingPixels, 0);
    EXPECT_EQ(two.m_ForgivenPixels, 80);
}

// (a) a circle whose silhouette is one pixel off, every way round.
struct CircleCase
{
    const char *name;
    double dx, dy, dr; // shift of the centre, change of the radius, in pixels
};

void PrintTo(const CircleCase &c, std::ostream *os) { *os << c.name; }

class CircleSilhouette : public ::testing::TestWithParam<CircleCase>
{};

TEST_P(CircleSilhouette, PassesWithOneNeighbour)
{
    const CircleCase c = GetParam();
    for (double radius : {9.3, 23.0, 37.71, 50.5}) {
        for (double sub : {0.0, 0.25, 0.5}) {
            const double cx = 64 + sub, cy = 64 + sub / 2;
            RgbImage ref = solid(128, 128, kBlack), test = ref;
            fillDisc(ref, cx, cy, radius, kWhite);
            fillDisc(test, cx + c.dx, cy + c.dy, radius + c.dr, kWhite);
            const long differing = countDiffering(ref, test);
            ASSERT_GT(differing, 0);
            DiffOptions o = withNeighbours(1);
            const DiffResult r = compareImages(ref, test, o);
            EXPECT_EQ(r.m_ForgivenPixels, differing) << c.name << " radius " << radius << " offset " << sub;
            EXPECT_EQ(r.m_FailingPixels, 0) << c.name << " radius " << radius << " offset " << sub;
            EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::Pass);
            const DiffResult plain = compareImages(ref, test, DiffOptions{});
            EXPECT_EQ(plain.m_FailingPixels, differing);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(SilhouetteShifts, CircleSilhouette,
                         ::testing::Values(CircleCase{"right", 1, 0, 0}, CircleCase{"down", 0, 1, 0},
                                           CircleCase{"left", -1, 0, 0}, CircleCase{"diagonal", 1, 1, 0},
                                           CircleCase{"antidiagonal", -1, 1, 0}, CircleCase{"half right", 0.5, 0, 0},
                                           CircleCase{"grown", 0, 0, 1}, CircleCase{"shrunk", 0, 0, -1},
                                           CircleCase{"grown half", 0, 0, 0.5}),
                         [](const ::testing::TestParamInfo<CircleCase> &info) {
                             std::string name = info.param.name;
                             std::replace(name.begin(), name.end(), ' ', '_');
                             return name;
                         });

TEST(SilhouetteTolerance, FlatTriangleEdgesOnePixelOffAreForgiven)
{
    // Two flat-shaded "triangles" meeting on a diagonal edge; the test draws the edge one
    // pixel further right: the neighbour's colour, one pixel off, on a thin line.
    RgbImage ref = solid(64, 64, kBlack), test = ref;
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
            set(ref, x, y, x < y ? kRed : kGreen);
            set(test, x, y, x < y + 1 ? kRed : kGreen);
        }
    const DiffResult r = compareImages(ref, test, withNeighbours(1));
    EXPECT_EQ(countDiffering(ref, test), 64); // the diagonal x == y
    // (0, 0) and (63, 63) are corners: no axis has a passing pixel on both sides.
    EXPECT_EQ(r.m_ForgivenPixels, 62);
    EXPECT_EQ(r.m_FailingPixels, 2);
}

TEST(SilhouetteTolerance, AnIsolatedFlippedPixelIsForgivenAndSkipsHardFail)
{
    RgbImage ref = solid(30, 30, kBlack), test = ref;
    fillRect(ref, 10, 10, 20, 20, kWhite);
    test = ref;
    set(test, 15, 9, kWhite); // the object one pixel taller at one spot
    DiffOptions o;
    o.m_HardFail = 0.5;
    EXPECT_EQ(compareImages(ref, test, o).m_Verdict, DiffResult::Verdict::Fail);
    o.m_TolerateNeighbours = 1;
    const DiffResult r = compareImages(ref, test, o);
    EXPECT_EQ(r.m_ForgivenPixels, 1);
    EXPECT_EQ(r.m_FailingPixels, 0);
    EXPECT_EQ(r.m_WarningPixels, 0);
    EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::Pass);
}

TEST(SilhouetteTolerance, PixelsOnTheImageBorderNeedAnAxisAlongTheBorder)
{
    // Reference: one white pixel; test: also the pixel to its left is white.
    RgbImage ref = solid(20, 20, kBlack);
    set(ref, 6, 0, kWhite);
    RgbImage test = ref;
    set(test, 5, 0, kWhite);
    EXPECT_EQ(compareImages(ref, test, withNeighbours(1)).m_ForgivenPixels, 1); // along the top row
    RgbImage cornerRef = solid(20, 20, kBlack);
    set(cornerRef, 1, 0, kWhite);
    RgbImage cornerTest = cornerRef;
    set(cornerTest, 0, 0, kWhite);
    const DiffResult corner = compareImages(cornerRef, cornerTest, withNeighbours(1));
    EXPECT_EQ(corner.m_ForgivenPixels, 0); // no axis is closed on both sides in a corner
    EXPECT_EQ(corner.m_FailingPixels, 1);
}

TEST(SilhouetteTolerance, AtMostMaxForgivenPercentIsForgiven)
{
    // The square one pixel off: 40 candidates in 10,000 pixels. 0.1 % allows 10.
    RgbImage ref = solid(100, 100, kBlack), test = ref;
    fillRect(ref, 40, 40, 60, 60, kWhite);
    fillRect(test, 41, 40, 61, 60, kWhite);
    DiffOptions o = withNeighbours(1);
    o.m_MaxForgivenPercent = 0.1;
    const DiffResult r = compareImages(ref, test, o);
    EXPECT_EQ(r.m_ForgivenPixels, 10);
    EXPECT_EQ(r.m_FailingPixels, 30);
    EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::Fail);
}

TEST(SilhouetteTolerance, AThinLineOfSmallErrorsOnAGradientIsForgiven)
{
    // The limit of the rule, shown: on a gradient of one level per pixel, a one-pixel line
    // off by 3 levels looks like a silhouette one pixel off, and is forgiven.
    RgbImage ref = solid(100, 60, kBlack);
    for (int y = 0; y < 60; y++)
        for (int x = 0; x < 100; x++)
            set(ref, x, y, {static_cast<unsigned char>(50 + x), 80, 80});
    RgbImage test = ref;
    for (int y = 10; y < 50; y++)
        set(test, 30, y, {static_cast<unsigned char>(50 + 30 + 3), 80, 80});
    DiffOptions o = withNeighbours(1);
    o.m_Fail = 0.01;
    const DiffResult r = compareImages(ref, test, o);
    EXPECT_EQ(r.m_ForgivenPixels, 40);
    EXPECT_EQ(r.m_FailingPixels, 0);
}

// ---------------------------------------------------------------------------------------
// Silhouette tolerance: real mistakes still fail

TEST(RealMistakes, ErrorsHiddenUnderAGradientAreNotForgiven)
{
    // Reference: a gradient of one level per pixel. Test: a 40x40 patch 3 levels brighter.
    // Every patch pixel's colours appear within one pixel (rules 1 and 2 hold), but the
    // patch is solid, not a thin line: rule 3 forgives none of its 1600 pixels except its
    // four corners, which are closed along a diagonal.
    RgbImage ref = solid(100, 60, kBlack);
    for (int y = 0; y < 60; y++)
        for (int x = 0; x < 100; x++)
            set(ref, x, y, {static_cast<unsigned char>(50 + x), 80, 80});
    RgbImage test = ref;
    for (int y = 10; y < 50; y++)
        for (int x = 30; x < 70; x++)
            set(test, x, y, {static_cast<unsigned char>(50 + x + 3), 80, 80});
    DiffOptions o = withNeighbours(1);
    o.m_Fail = 0.01;
    const DiffResult r = compareImages(ref, test, o);
    EXPECT_EQ(r.m_FailingPixels, 1596);
    EXPECT_EQ(r.m_ForgivenPixels, 4);
    EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::Fail);
}

TEST(RealMistakes, FlatInsteadOfSmoothColourFails)
{
    // (b) A disc with a colour gradient (smooth) against the same disc in its mean colour
    // (flat), for gentle and steep gradients.
    for (double levelsPerPixel : {0.25, 1.0, 2.0, 4.0}) {
        RgbImage ref = solid(128, 128, kBlack), test = ref;
        fillDisc(ref, 64, 64, 40, [&](int x, int) {
            return Rgb8{clampByte(128 + (x + 0.5 - 64) * levelsPerPixel), 100, 60};
        });
        fillDisc(test, 64, 64, 40, Rgb8{128, 100, 60});
        const DiffResult r = compareImages(ref, test, gradingOptions());
        EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::Fail) << levelsPerPixel;
        EXPECT_GT(r.m_FailingPercent, 10.0) << levelsPerPixel;
        EXPECT_EQ(partialCredit(r, gradingOptions()), 0.0);
        // What can be forgiven is at most a thin strip where the two colours cross.
        EXPECT_LT(r.m_ForgivenPixels, 2 * 80) << levelsPerPixel;
    }
}

TEST(RealMistakes, FacetedSphereInsteadOfSmoothFails)
{
    const RgbImage smooth = litSphere(256, 100, Shading::Smooth);
    for (int facets : {8, 16, 32}) {
        const RgbImage flat = litSphere(256, 100, Shading::Flat, facets);
        const DiffResult r = compareImages(smooth, flat, gradingOptions());
        EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::Fail) << facets;
        EXPECT_GT(r.m_FailingPercent, 10.0) << facets;
        EXPECT_LT(r.m_ForgivenPixels, r.m_FailingPixels / 5) << facets;
    }
}

TEST(RealMistakes, FlippedNormalsFail)
{
    const RgbImage ref = litSphere(128, 50, Shading::Smooth), test = litSphere(128, 50, Shading::Flipped);
    const DiffResult r = compareImages(ref, test, gradingOptions());
    EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::Fail);
    EXPECT_GT(r.m_FailingPercent, 15.0);
}

TEST(RealMistakes, AMissingObjectFails)
{
    // (c) Reference: a red and a green disc; test: the green one only. The red disc's
    // colour appears nowhere in the test, so none of its pixels is forgiven.
    RgbImage ref = solid(128, 96, kBlack);
    fillDisc(ref, 80, 48, 20, kGreen);
    RgbImage test = ref;
    fillDisc(ref, 30, 48, 15, kRed);
    const long redArea = countDiffering(ref, test);
    const DiffResult r = compareImages(ref, test, gradingOptions());
    EXPECT_EQ(r.m_FailingPixels, redArea);
    EXPECT_EQ(r.m_ForgivenPixels, 0);
    EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::Fail);
    // And the other way round: an extra object.
    const DiffResult extra = compareImages(test, ref, gradingOptions());
    EXPECT_EQ(extra.m_FailingPixels, redArea);
    EXPECT_EQ(extra.m_ForgivenPixels, 0);
}

TEST(RealMistakes, ABackgroundOnlyImageFails)
{
    const RgbImage ref = litSphere(128, 50, Shading::Smooth);
    const RgbImage background = solid(128, 128, {20, 20, 40});
    const long objectArea = countDiffering(ref, background);
    const DiffResult r = compareImages(ref, background, gradingOptions());
    EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::Fail);
    EXPECT_EQ(r.m_ForgivenPixels, 0);
    // The object's darkest pixels are within the fail threshold of the background.
    EXPECT_GT(r.m_FailingPixels, objectArea * 9 / 10);
}

TEST(RealMistakes, TheWrongNearestObjectFails)
{
    // Two overlapping discs; the test draws the far one in front.
    RgbImage ref = solid(128, 128, kBlack), test = ref;
    fillDisc(ref, 50, 64, 30, kGreen);
    fillDisc(ref, 78, 64, 30, kRed); // red is nearer
    fillDisc(test, 78, 64, 30, kRed);
    fillDisc(test, 50, 64, 30, kGreen);
    const long overlap = countDiffering(ref, test);
    const DiffResult r = compareImages(ref, test, gradingOptions());
    EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::Fail);
    EXPECT_GT(r.m_FailingPixels, overlap * 9 / 10);
}

TEST(RealMistakes, ADifferentButCorrectSilhouetteStillPasses)
{
    // The lit sphere's silhouette drawn 0.1 pixel further out: 72 rim pixels (0.11 %) flip
    // from background to sphere. Without the tolerance that is over the 0.1 % allowed; with
    // it, half are forgiven. (The rest show a rim colour that no pixel nearby has: the
    // shading changes fast at a sphere's rim. They count against failpercent.)
    const RgbImage ref = litSphere(256, 100, Shading::Smooth);
    const RgbImage test = litSphere(256, 100, Shading::Smooth, 16, 100.1);
    EXPECT_EQ(countDiffering(ref, test), 72);
    DiffOptions plain = gradingOptions();
    plain.m_TolerateNeighbours = 0;
    EXPECT_EQ(compareImages(ref, test, plain).m_Verdict, DiffResult::Verdict::Fail);
    const DiffResult r = compareImages(ref, test, gradingOptions());
    EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::Pass) << diffMessage(r, gradingOptions(), Lang::En);
    EXPECT_EQ(r.m_ForgivenPixels + r.m_FailingPixels, 72);
    EXPECT_GE(r.m_ForgivenPixels, 30);
    EXPECT_EQ(partialCredit(r, gradingOptions()), 1.0);
}

// (d) Noise on 0.5 % of the pixels.
TEST(RealMistakes, SparseNoiseFollowsFailPercent)
{
    // 20,000 pixels; every 200th gets +6 levels in R (0.0235 > 0.01): 100 pixels, 0.5 %.
    const RgbImage ref = solid(200, 100, kGrey);
    RgbImage test = ref;
    for (int i = 7; i < 200 * 100; i += 200)
        set(test, i % 200, i / 200, {134, 128, 128});
    DiffOptions o = gradingOptions();
    DiffResult r = compareImages(ref, test, o);
    EXPECT_EQ(r.m_FailingPixels, 100);
    EXPECT_EQ(r.m_ForgivenPixels, 0); // the noisy colour appears nowhere in the reference
    EXPECT_DOUBLE_EQ(r.m_FailingPercent, 0.5);
    EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::Fail); // 0.5 % > 0.1 %
    EXPECT_NEAR(partialCredit(r, o), (1.0 - 0.5) / (1.0 - 0.1), 1e-12);
    o.m_FailPercent = 1;
    EXPECT_EQ(compareImages(ref, test, o).m_Verdict, DiffResult::Verdict::Pass);
    // Noise of 2 levels (0.0078) is within the fail threshold: only warnings.
    RgbImage faint = ref;
    for (int i = 7; i < 200 * 100; i += 200)
        set(faint, i % 200, i / 200, {130, 128, 128});
    r = compareImages(ref, faint, gradingOptions());
    EXPECT_EQ(r.m_FailingPixels, 0);
    EXPECT_EQ(r.m_WarningPixels, 100);
    EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::Pass); // 0.5 % of warnings < 1 %
}

TEST(RealMistakes, NoiseOnAGradientIsNotMaskedByIt)
{
    // One level per pixel; +6 levels is more than fail (2.55 levels) plus one step.
    RgbImage ref = solid(200, 100, kBlack);
    for (int y = 0; y < 100; y++)
        for (int x = 0; x < 200; x++)
            set(ref, x, y, {static_cast<unsigned char>(20 + x), 90, 90});
    RgbImage test = ref;
    for (int i = 7; i < 200 * 100; i += 200)
        set(test, i % 200, i / 200, {static_cast<unsigned char>(20 + i % 200 + 6), 90, 90});
    const DiffResult r = compareImages(ref, test, gradingOptions());
    EXPECT_EQ(r.m_FailingPixels, 100);
    EXPECT_EQ(r.m_ForgivenPixels, 0);
}

// ---------------------------------------------------------------------------------------
// Partial credit

namespace {
DiffResult failedWith(double percent)
{
    DiffResult r;
    r.m_Verdict = DiffResult::Verdict::Fail;
    r.m_FailingPercent = percent;
    return r;
}
} // namespace

TEST(ImagePartialCredit, PassAndWarningEarnEverything)
{
    DiffResult r;
    r.m_Verdict = DiffResult::Verdict::Pass;
    EXPECT_EQ(partialCredit(r, DiffOptions{}), 1.0);
    r.m_Verdict = DiffResult::Verdict::Warning;
    EXPECT_EQ(partialCredit(r, DiffOptions{}), 1.0);
}

TEST(ImagePartialCredit, SizeMismatchAndFileErrorEarnNothing)
{
    DiffResult r;
    r.m_Verdict = DiffResult::Verdict::SizeMismatch;
    EXPECT_EQ(partialCredit(r, gradingOptions()), 0.0);
    r.m_Verdict = DiffResult::Verdict::FileError;
    EXPECT_EQ(partialCredit(r, gradingOptions()), 0.0);
}

TEST(ImagePartialCredit, FallsLinearlyToZeroAtTenTimesFailPercent)
{
    DiffOptions o;
    o.m_FailPercent = 0.1; // full credit up to 0.1 %, none from 1 %
    EXPECT_NEAR(partialCredit(failedWith(0.1000001), o), 1.0, 1e-5);
    EXPECT_NEAR(partialCredit(failedWith(0.55), o), 0.5, 1e-12);
    EXPECT_NEAR(partialCredit(failedWith(0.91), o), 0.1, 1e-12);
    EXPECT_EQ(partialCredit(failedWith(1.0), o), 0.0);
    EXPECT_EQ(partialCredit(failedWith(40.0), o), 0.0);
}

TEST(ImagePartialCredit, ZeroCreditPercentCanBeSet)
{
    DiffOptions o;
    o.m_FailPercent = 0.1;
    o.m_ZeroCreditPercent = 5.1;
    EXPECT_NEAR(partialCredit(failedWith(2.6), o), 0.5, 1e-12);
    o.m_FailPercent = 0; // no room by default, but an explicit zero point gives some
    EXPECT_EQ(partialCredit(failedWith(2.55), o), 0.5);
    o.m_ZeroCreditPercent = 0;
    EXPECT_EQ(partialCredit(failedWith(0.001), o), 0.0);
}

TEST(ImagePartialCredit, HardFailEarnsNothing)
{
    DiffOptions o;
    o.m_FailPercent = 1;
    o.m_HardFail = 0.5;
    DiffResult r = failedWith(0.0);
    r.m_MaxUnforgivenError = 0.6;
    EXPECT_EQ(partialCredit(r, o), 0.0);
}

// ---------------------------------------------------------------------------------------
// Heat map, files

TEST(HeatMap, ColourRamp)
{
    EXPECT_TRUE(heatMapColour(0) == kBlack);
    EXPECT_TRUE(heatMapColour(1) == (Rgb8{255, 0, 0}));
    EXPECT_TRUE(heatMapColour(1.0 / 9) == (Rgb8{0, 0, 255}));   // sqrt = 1/3
    EXPECT_TRUE(heatMapColour(4.0 / 9) == (Rgb8{255, 255, 0})); // sqrt = 2/3
    EXPECT_GT(heatMapColour(1 / 255.0).b, 40);                  // one level is visible
    EXPECT_TRUE(heatMapColour(std::nan("")) == kBlack);
    // The ramp never makes the forgiven grey.
    for (int level = 0; level <= 255; level++) {
        const Rgb8 c = heatMapColour(level / 255.0);
        EXPECT_FALSE(c.r == c.g && c.g == c.b && c.r != 0) << level;
    }
}

TEST(HeatMap, ShowsDifferencesAndForgivenPixels)
{
    RgbImage ref = solid(30, 30, kBlack), test = ref;
    fillRect(ref, 10, 10, 20, 20, kWhite);
    fillRect(test, 10, 10, 20, 20, kWhite);
    set(test, 15, 9, kWhite);     // forgiven
    set(test, 2, 2, {0, 0, 255}); // fails by 1.0
    RgbImage heat;
    compareImages(ref, test, withNeighbours(1), &heat);
    ASSERT_EQ(heat.m_Width, 30);
    ASSERT_EQ(heat.m_Height, 30);
    EXPECT_TRUE(get(heat, 15, 9) == kForgivenColour);
    EXPECT_TRUE(get(heat, 2, 2) == (Rgb8{255, 0, 0}));
    EXPECT_TRUE(get(heat, 12, 12) == kBlack);
}

TEST(ImageFiles, CompareFilesWritesTheHeatMap)
{
    TempDir dir;
    RgbImage ref = solid(40, 30, kGrey), test = ref;
    set(test, 3, 4, kWhite);
    writeOrFail(dir.path("ref.png"), ref);
    writeOrFail(dir.path("test.png"), test);
    const DiffResult r = compareFiles(dir.path("ref.png"), dir.path("test.png"), DiffOptions{}, dir.path("diff.png"));
    EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::Fail);
    EXPECT_EQ(r.m_FailingPixels, 1);
    RgbImage heat, expected;
    std::string error;
    ASSERT_TRUE(loadImage(dir.path("diff.png"), heat, error)) << error;
    compareImages(ref, test, DiffOptions{}, &expected);
    EXPECT_EQ(heat.m_Width, 40);
    EXPECT_EQ(heat.m_Rgb, expected.m_Rgb);
    EXPECT_EQ(dir.fileCount(), 3u); // no temporary file left behind
}

TEST(ImageFiles, FileErrors)
{
    TempDir dir;
    writeOrFail(dir.path("ref.png"), solid(8, 8, kGrey));
    DiffResult r = compareFiles(dir.path("ref.png"), dir.path("missing.png"), DiffOptions{});
    EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::FileError);
    EXPECT_NE(r.m_Error.find("missing.png"), std::string::npos) << r.m_Error;
    EXPECT_NE(r.m_Error.find("No such file"), std::string::npos) << r.m_Error;
    EXPECT_EQ(diffMessage(r, DiffOptions{}, Lang::En), r.m_Error);
    EXPECT_EQ(diffMessage(r, DiffOptions{}, Lang::Ja), "画像ファイルを扱えませんでした: " + r.m_Error);
    std::ofstream(dir.path("garbage.png")) << "this is not a PNG";
    r = compareFiles(dir.path("garbage.png"), dir.path("ref.png"), DiffOptions{});
    EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::FileError);
    EXPECT_NE(r.m_Error.find("garbage.png"), std::string::npos) << r.m_Error;
    // A heat map that cannot be written is a file error too, and leaves nothing behind.
    r = compareFiles(dir.path("ref.png"), dir.path("ref.png"), DiffOptions{}, dir.path("no/such/dir/diff.png"));
    EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::FileError);
    EXPECT_EQ(dir.fileCount(), 2u);
}

TEST(ImageFiles, SizeMismatchWritesNoHeatMap)
{
    TempDir dir;
    writeOrFail(dir.path("a.png"), solid(8, 8, kGrey));
    writeOrFail(dir.path("b.png"), solid(9, 8, kGrey));
    const DiffResult r = compareFiles(dir.path("a.png"), dir.path("b.png"), DiffOptions{}, dir.path("diff.png"));
    EXPECT_EQ(r.m_Verdict, DiffResult::Verdict::SizeMismatch);
    EXPECT_FALSE(fs::exists(dir.path("diff.png")));
}

TEST(ImageFiles, GreyAndAlphaImagesLoadAsRgb)
{
    TempDir dir;
    const unsigned char grey[4] = {0, 100, 200, 255};
    const unsigned char rgba[8] = {10, 20, 30, 0, 40, 50, 60, 255};
    ASSERT_NE(stbi_write_png(dir.path("grey.png").c_str(), 2, 2, 1, grey, 2), 0);
    ASSERT_NE(stbi_write_png(dir.path("rgba.png").c_str(), 2, 1, 4, rgba, 8), 0);
    RgbImage image;
    std::string error;
    ASSERT_TRUE(loadImage(dir.path("grey.png"), image, error)) << error;
    EXPECT_TRUE(get(image, 0, 1) == (Rgb8{200, 200, 200}));
    ASSERT_TRUE(loadImage(dir.path("rgba.png"), image, error)) << error;
    EXPECT_TRUE(get(image, 0, 0) == (Rgb8{10, 20, 30}));
    EXPECT_TRUE(get(image, 1, 0) == (Rgb8{40, 50, 60}));
}

// ---------------------------------------------------------------------------------------
// The imgdiff command

namespace {

struct CommandRun
{
    int status;
    std::string out, err;
};

CommandRun runImgdiff(const TempDir &dir, const std::string &args)
{
    const std::string out = dir.path("stdout.txt"), err = dir.path("stderr.txt");
    const std::string command = std::string("'") + IMGDIFF_EXE + "' " + args + " >'" + out + "' 2>'" + err + "'";
    const int raw = std::system(command.c_str());
    CommandRun run{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, readFile(out), readFile(err)};
    fs::remove(out);
    fs::remove(err);
    return run;
}

// Reference and test images for the command-line tests, in dir.
void writeCliImages(const TempDir &dir)
{
    RgbImage ref = solid(100, 100, kBlack);
    fillRect(ref, 40, 40, 60, 60, kWhite);
    writeOrFail(dir.path("ref.png"), ref);
    RgbImage shifted = solid(100, 100, kBlack);
    fillRect(shifted, 41, 40, 61, 60, kWhite);
    writeOrFail(dir.path("shifted.png"), shifted);
    RgbImage tinted = ref;
    set(tinted, 50, 50, {245, 255, 255}); // 10 levels
    writeOrFail(dir.path("tinted.png"), tinted);
    writeOrFail(dir.path("small.png"), solid(50, 100, kBlack));
}

} // namespace

TEST(ImgdiffCommand, ExitCodes)
{
    TempDir dir;
    writeCliImages(dir);
    const std::string ref = "'" + dir.path("ref.png") + "' ";
    EXPECT_EQ(runImgdiff(dir, ref + ref).status, 0);
    EXPECT_EQ(runImgdiff(dir, ref + "'" + dir.path("tinted.png") + "' -fail 0.1 -warn 0.004").status, 1);
    EXPECT_EQ(runImgdiff(dir, ref + "'" + dir.path("tinted.png") + "'").status, 2);
    EXPECT_EQ(runImgdiff(dir, ref + "'" + dir.path("small.png") + "'").status, 3);
    EXPECT_EQ(runImgdiff(dir, ref + "'" + dir.path("missing.png") + "'").status, 4);
}

TEST(ImgdiffCommand, PrintsIdiffStyleReport)
{
    TempDir dir;
    writeCliImages(dir);
    const CommandRun run = runImgdiff(dir, "'" + dir.path("ref.png") + "' '" + dir.path("shifted.png") + "'");
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.out.find("Comparing \""), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("Mean error = "), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("RMS error = "), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("Max error  = 1 @ (40, 40, R)"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("40 pixels (0.4%) over 1e-06"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("\nFAILURE\n"), std::string::npos) << run.out;
}

TEST(ImgdiffCommand, ThresholdFlags)
{
    TempDir dir;
    writeCliImages(dir);
    const std::string pair = "'" + dir.path("ref.png") + "' '" + dir.path("tinted.png") + "' ";
    EXPECT_EQ(runImgdiff(dir, pair + "-fail 0.05 -warn 0.05").status, 0);
    EXPECT_EQ(runImgdiff(dir, pair + "-failpercent 0.01 -warnpercent 0.01").status, 0); // 1 of 10,000
    EXPECT_EQ(runImgdiff(dir, pair + "-failpercent 1 -warnpercent 1 -hardfail 0.03").status, 2);
    EXPECT_EQ(runImgdiff(dir, pair + "--fail 0.05 --warn 0.05 --hardwarn 0.03").status, 1);
}

TEST(ImgdiffCommand, TolerateNeighbours)
{
    TempDir dir;
    writeCliImages(dir);
    const std::string pair = "'" + dir.path("ref.png") + "' '" + dir.path("shifted.png") + "' ";
    const CommandRun run = runImgdiff(dir, pair + "-tolerate-neighbours 1");
    EXPECT_EQ(run.status, 0) << run.out << run.err;
    EXPECT_NE(run.out.find("0 pixels (0%) over 1e-06"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("40 pixels (0.4%) forgiven"), std::string::npos) << run.out;
    EXPECT_EQ(runImgdiff(dir, pair + "-tolerate-neighbours 1 -maxforgiven 0.1").status, 2);
    EXPECT_EQ(runImgdiff(dir, pair + "-tolerate-neighbours 0").status, 2);
}

TEST(ImgdiffCommand, WritesTheDifferenceImage)
{
    TempDir dir;
    writeCliImages(dir);
    const CommandRun run = runImgdiff(dir, "'" + dir.path("ref.png") + "' '" + dir.path("shifted.png") +
                                               "' -tolerate-neighbours 1 -o '" + dir.path("diff.png") + "'");
    EXPECT_EQ(run.status, 0);
    RgbImage heat;
    std::string error;
    ASSERT_TRUE(loadImage(dir.path("diff.png"), heat, error)) << error;
    EXPECT_TRUE(get(heat, 40, 45) == kForgivenColour);
    EXPECT_EQ(runImgdiff(dir, "'" + dir.path("ref.png") + "' '" + dir.path("ref.png") + "' -o '" +
                                  dir.path("nodir/diff.png") + "'")
                  .status,
              4);
}

TEST(ImgdiffCommand, QuietPrintsOnlyTheVerdict)
{
    TempDir dir;
    writeCliImages(dir);
    const CommandRun run = runImgdiff(dir, "-q '" + dir.path("ref.png") + "' '" + dir.path("shifted.png") + "'");
    EXPECT_EQ(run.status, 2);
    EXPECT_EQ(run.out, "FAILURE\n");
}

TEST(ImgdiffCommand, HelpAndBadCommandLines)
{
    TempDir dir;
    writeCliImages(dir);
    const CommandRun help = runImgdiff(dir, "--help");
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("Usage: imgdiff"), std::string::npos);
    EXPECT_NE(help.out.find("-failpercent"), std::string::npos);
    EXPECT_NE(help.out.find("-tolerate-neighbours"), std::string::npos);
    const std::string ref = "'" + dir.path("ref.png") + "' ";
    for (const std::string &args :
         {ref, ref + ref + ref, ref + ref + "-bogus", ref + ref + "-fail", ref + ref + "-fail abc",
          ref + ref + "-fail -1", ref + ref + "-tolerate-neighbours 1.5", ref + ref + "-tolerate-neighbours 17",
          ref + ref + "-failpercent nan"}) {
        const CommandRun run = runImgdiff(dir, args);
        EXPECT_EQ(run.status, 4) << args;
        EXPECT_NE(run.err.find("imgdiff: "), std::string::npos) << args;
    }
    EXPECT_EQ(runImgdiff(dir, ref + ref + "-hardfail inf").status, 0);
}

// ---------------------------------------------------------------------------------------
// The HTML report

namespace {
ReportData sampleReport()
{
    ReportData d;
    d.m_Submission = "student<42>";
    d.m_Score = 87.5;
    d.m_MaxScore = 100;
    d.m_Sandbox = "bubblewrap: no network, read-only framework";
    d.m_Tests.push_back({"hit.nearest", 5, 5, "passed", "ok"});
    d.m_Tests.push_back({"hit.tmin", 0, 5, "failed", "<script>alert('x')</script> & \"quotes\""});
    ReportImageRow img;
    img.m_Scene = "bunny_smooth";
    img.m_RefPng = "images/bunny_smooth.ref.png";
    img.m_TestPng = "images/bunny_smooth.test.png";
    img.m_DiffPng = "images/bunny_smooth.diff.png";
    img.m_FailingPercent = 0.25;
    img.m_ForgivenPixels = 17;
    img.m_MaxError = 0.5;
    img.m_Verdict = "FAILURE";
    img.m_Score = 2.5;
    img.m_MaxScore = 5;
    d.m_Images.push_back(img);
    return d;
}
} // namespace

TEST(HtmlReport, EscapesEverythingTheSubmissionControls)
{
    const std::string html = renderHtmlReport(sampleReport());
    EXPECT_EQ(html.find("<script"), std::string::npos);
    EXPECT_NE(html.find("&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt; &amp; &quot;quotes&quot;"), std::string::npos);
    EXPECT_NE(html.find("student&lt;42&gt;"), std::string::npos);
}

TEST(HtmlReport, ShowsImagesSideBySideWithTheirNumbers)
{
    const std::string html = renderHtmlReport(sampleReport());
    EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
    EXPECT_NE(html.find("<html lang=\"en\">"), std::string::npos);
    EXPECT_NE(html.find("<meta charset=\"utf-8\">"), std::string::npos);
    for (const char *text :
         {"<figcaption>Reference</figcaption>", "<figcaption>Submission</figcaption>",
          "<figcaption>Difference</figcaption>", "Grading report", "87.5 / 100", "2.5 / 5", "0.25 %", ">17<", "50 %",
          "src=\"images/bunny_smooth.ref.png\"", "src=\"images/bunny_smooth.test.png\"",
          "src=\"images/bunny_smooth.diff.png\"", "bubblewrap: no network", "hit.nearest", "Forgiven pixels"})
        EXPECT_NE(html.find(text), std::string::npos) << text;
    // The reference comes first, then the submission, then the difference.
    EXPECT_LT(html.find("bunny_smooth.ref.png"), html.find("bunny_smooth.test.png"));
    EXPECT_LT(html.find("bunny_smooth.test.png"), html.find("bunny_smooth.diff.png"));
}

TEST(HtmlReport, SpeaksOneLanguage)
{
    ReportData d = sampleReport();
    const std::string en = renderHtmlReport(d);
    for (const char *ja : {"参照画像", "採点レポート", "許容した画素", "lang=\"ja\""})
        EXPECT_EQ(en.find(ja), std::string::npos) << ja;
    d.m_Lang = Lang::Ja;
    const std::string ja = renderHtmlReport(d);
    EXPECT_NE(ja.find("<html lang=\"ja\">"), std::string::npos);
    for (const char *text : {"<figcaption>参照画像</figcaption>", "<figcaption>提出された画像</figcaption>",
                             "<figcaption>差分</figcaption>", "<h1>採点レポート</h1>", "<th>許容した画素</th>",
                             "<h2>概要</h2>", "87.5 / 100"})
        EXPECT_NE(ja.find(text), std::string::npos) << text;
    for (const char *english : {"Reference", "Grading report", "Forgiven pixels", "Summary", "Heat map"})
        EXPECT_EQ(ja.find(english), std::string::npos) << english;
}

TEST(Phrases, EveryPhraseInBothLanguagesWithTheSameValues)
{
    const auto names = [](const std::string &pattern) {
        std::vector<std::string> found;
        for (size_t open = pattern.find('{'); open != std::string::npos; open = pattern.find('{', open + 1))
            found.push_back(pattern.substr(open + 1, pattern.find('}', open) - open - 1));
        std::sort(found.begin(), found.end());
        return found;
    };
    for (int k = 0; k < int(Phrase::Count); k++) {
        const char *en = phrasePattern(Phrase(k), Lang::En), *ja = phrasePattern(Phrase(k), Lang::Ja);
        ASSERT_TRUE(en && ja) << "phrase " << k << " is missing in a language";
        EXPECT_NE(std::string(en), "") << k;
        EXPECT_EQ(names(en), names(ja)) << en;
        // Japanese text holds Japanese characters (their UTF-8 lead bytes: E3 to E9, EF).
        const std::string text = ja;
        EXPECT_TRUE(std::any_of(text.begin(), text.end(), [](char c) {
            const unsigned char u = static_cast<unsigned char>(c);
            return (u >= 0xE3 && u <= 0xE9) || u == 0xEF;
        })) << ja;
    }
}

TEST(Phrases, TheVerdictInEachLanguageWithItsNumbers)
{
    RgbImage ref = solid(10, 10, kBlack), test = ref;
    set(test, 3, 4, {255, 0, 0});
    DiffOptions o;
    o.m_TolerateNeighbours = 1;
    const DiffResult r = compareImages(ref, test, o);
    // One pixel of 100 fails (1 %), by 1.0 at (3, 4); a lone pixel is no silhouette line.
    EXPECT_EQ(diffMessage(r, o, Lang::En),
              "1 pixels (1%) differ by more than 1e-06, 0 forgiven as silhouette pixels; max error 1 at (3, 4)");
    EXPECT_EQ(diffMessage(r, o, Lang::Ja), "1 画素 (1%) の差が 1e-06 を超えています (ほかに 0 画素を輪郭の画素として"
                                           "許容)。最大誤差 1 (位置 (3, 4))");
    EXPECT_EQ(diffSummary(r, o, Lang::En), "FAILURE: 1.000% of pixels differ by more than 0.000 (0 isolated "
                                           "silhouette pixels forgiven); max difference 1.000 at (3, 4).");
    EXPECT_NE(diffSummary(r, o, Lang::Ja).find("FAILURE: 画素の 1.000% の差が 0.000 を超えています"),
              std::string::npos);
}

TEST(HtmlReport, ImagePathsAreUrlEncoded)
{
    ReportData d = sampleReport();
    d.m_Images[0].m_DiffPng = "images/a b#1\"<x>.png";
    const std::string html = renderHtmlReport(d);
    EXPECT_NE(html.find("src=\"images/a%20b%231%22%3Cx%3E.png\""), std::string::npos);
    EXPECT_EQ(html.find("<x>"), std::string::npos);
}

TEST(HtmlReport, MissingImageShowsAPlaceholder)
{
    ReportData d = sampleReport();
    d.m_Images[0].m_TestPng.clear();
    d.m_Images[0].m_Message = "the render crashed";
    const std::string html = renderHtmlReport(d);
    EXPECT_NE(html.find("no image"), std::string::npos);
    EXPECT_NE(html.find("the render crashed"), std::string::npos);
    EXPECT_EQ(html.find("bunny_smooth.test.png"), std::string::npos);
}

TEST(HtmlReport, HtmlEscapeKeepsUtf8AndReplacesWhatIsNot)
{
    EXPECT_EQ(htmlEscape("三角形メッシュ é"), "三角形メッシュ é");
    EXPECT_EQ(htmlEscape("a\tb\nc"), "a\tb\nc");
    EXPECT_EQ(htmlEscape(std::string("a\x01z")), "a\xEF\xBF\xBDz");
    EXPECT_EQ(htmlEscape(std::string("\xFF")), "\xEF\xBF\xBD");
    EXPECT_EQ(htmlEscape(std::string("\xC0\xAF")), "\xEF\xBF\xBD\xEF\xBF\xBD");                 // overlong '/'
    EXPECT_EQ(htmlEscape(std::string("\xED\xA0\x80")), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD"); // surrogate
    EXPECT_EQ(htmlEscape(std::string("x\xE3\x81")), "x\xEF\xBF\xBD\xEF\xBF\xBD");               // cut short
    EXPECT_EQ(htmlEscape(std::string("a\0b", 3)), "a\xEF\xBF\xBD"
                                                  "b");
}

TEST(HtmlReport, HugeOutputIsCut)
{
    ReportData d = sampleReport();
    d.m_Tests[0].m_Output = std::string(200000, 'x') + "END";
    const std::string html = renderHtmlReport(d);
    EXPECT_LT(html.size(), 100000u);
    EXPECT_EQ(html.find("END"), std::string::npos);
    EXPECT_NE(html.find("more bytes not shown"), std::string::npos);
}

TEST(HtmlReport, WritesAtomically)
{
    TempDir dir;
    writeHtmlReport(dir.path("report.html"), sampleReport());
    EXPECT_EQ(readFile(dir.path("report.html")), renderHtmlReport(sampleReport()));
    EXPECT_EQ(dir.fileCount(), 1u);
    EXPECT_THROW(writeHtmlReport(dir.path("no/such/dir/report.html"), sampleReport()), std::runtime_error);
    EXPECT_EQ(dir.fileCount(), 1u);
}

TEST(HtmlReport, OneRowPerTestUnderASummaryPerSuite)
{
    ReportData d = sampleReport();
    d.m_Tests = {{"hidden_mesh_hit/nearest", 2, 2, "passed", "fine"},
                 {"hidden_mesh_hit/tmin", 0, 2, "failed", "Pass tmin on."},
                 {"image/mesh_test", 6, 6, "passed", ""},
                 {"limits", 0, 0, "info", "20 x the reference"}};
    const std::string html = renderHtmlReport(d);
    // The summary: one row per graded suite, linked to its tests; "limits" only informs.
    const size_t summary = html.find("<table class=\"suites\">");
    ASSERT_NE(summary, std::string::npos);
    const std::string table = html.substr(summary, html.find("</table>", summary) - summary);
    EXPECT_NE(table.find("href=\"#suite-hidden_mesh_hit\">hidden_mesh_hit</a></td><td class=\"num\">2</td>"
                         "<td class=\"num pass\">1</td><td class=\"num fail\">1</td><td class=\"num\">2 / 4</td>"),
              std::string::npos)
        << table;
    EXPECT_NE(table.find("#suite-image"), std::string::npos);
    EXPECT_EQ(table.find("limits"), std::string::npos);
    // A failure is open, a pass folded; the feedback sits under the test's row.
    EXPECT_NE(html.find("<details class=\"test is-fail\" open><summary><span class=\"name\">tmin</span>"),
              std::string::npos);
    EXPECT_NE(html.find("<details class=\"test is-pass\"><summary><span class=\"name\">nearest</span>"),
              std::string::npos);
    EXPECT_NE(html.find("</summary><pre class=\"feedback\">Pass tmin on.</pre></details>"), std::string::npos);
    EXPECT_NE(html.find("<details class=\"test is-other\"><summary><span class=\"name\">limits</span>"),
              std::string::npos);
    EXPECT_LT(html.find("id=\"suite-hidden_mesh_hit\""), html.find("id=\"suite-image\""));
}

TEST(HtmlReport, NamesJapaneseFontsOfEveryPlatformBeforeSansSerif)
{
    const std::string html = renderHtmlReport(sampleReport());
    for (const char *font : {"\"Yu Gothic\"", "Meiryo", "\"Hiragino Sans\"", "\"Hiragino Kaku Gothic ProN\"",
                             "\"Noto Sans CJK JP\"", "\"IPAexGothic\""})
        EXPECT_NE(std::string(kJapaneseFonts).find(font), std::string::npos) << font;
    EXPECT_NE(html.find(std::string("--ja: ") + kJapaneseFonts + ";"), std::string::npos);
    EXPECT_NE(html.find("var(--ja), sans-serif"), std::string::npos);
}

TEST(HtmlReport, FeedbackKeepsOnlyOurOwnWords)
{
    EXPECT_EQ(withoutAssertionText("Expected equality of these values:\n  bad\n    Which is: 64\n  0\n"
                                   "3 of 8 normals are not of length 1.\n"),
              "3 of 8 normals are not of length 1.\n");
    EXPECT_EQ(withoutAssertionText("Value of: ok\n  Actual: false\nExpected: true\nNo hit.\n"
                                   "Expected: (blocked) > (400), actual: 3 vs 400\nToo few.\n"),
              "No hit.\nToo few.\n");
    EXPECT_EQ(withoutAssertionText("The difference between a and b is 1, which exceeds tol, where\n"
                                   "a evaluates to 1,\nb evaluates to 2, and\ntol evaluates to 0.5.\nOff by one."),
              "Off by one.");
    // Our own lines, indented ones included, stay; text that is only GoogleTest's stays too.
    EXPECT_EQ(withoutAssertionText("Triangle::hit:\n  Expected a hit at t = 2; got false.\n"),
              "Triangle::hit:\n  Expected a hit at t = 2; got false.\n");
    EXPECT_EQ(withoutAssertionText("Failed\n"), "Failed\n");
    ReportData d = sampleReport();
    d.m_Tests[1].m_Output = "Expected equality of these values:\n  bad\n    Which is: 64\n  0\nNormalise the sum.";
    const std::string html = renderHtmlReport(d);
    EXPECT_EQ(html.find("Which is"), std::string::npos);
    EXPECT_NE(html.find("<pre class=\"feedback\">Normalise the sum.</pre>"), std::string::npos);
}

TEST(HtmlReport, ZoomsOnTheRegionWithTheMostDifference)
{
    RgbImage heat;
    heat.m_Width = 200;
    heat.m_Height = 100;
    heat.m_Rgb.assign(3 * 200 * 100, 0);
    const auto paint = [&](int x, int y, Rgb8 c) {
        unsigned char *p = &heat.m_Rgb[3 * (size_t(y) * heat.m_Width + x)];
        p[0] = c.r, p[1] = c.g, p[2] = c.b;
    };
    EXPECT_FALSE(worstRegion(heat, 16).valid()); // nothing differs
    for (int y = 0; y < 100; y++)
        paint(5, y, kForgivenColour); // forgiven pixels count for nothing
    EXPECT_FALSE(worstRegion(heat, 16).valid());
    paint(20, 20, heatMapColour(1.0)); // one red pixel ...
    for (int y = 60; y < 70; y++)      // ... against a patch of 100 blue ones
        for (int x = 150; x < 160; x++)
            paint(x, y, heatMapColour(0.11));
    EXPECT_NEAR(differenceOfHeatColour(heatMapColour(0.11)), 0.11, 0.002);
    EXPECT_EQ(differenceOfHeatColour(kForgivenColour), 0);
    const ZoomRegion z = worstRegion(heat, 16);
    ASSERT_TRUE(z.valid());
    EXPECT_EQ(z.m_Width, 16);
    EXPECT_EQ(z.m_ImageWidth, 200);
    EXPECT_TRUE(z.m_X <= 150 && z.m_X + 16 >= 160 && z.m_Y <= 60 && z.m_Y + 16 >= 70) << z.m_X << "," << z.m_Y;
    EXPECT_EQ(zoomSide(512, 512), 64);
    EXPECT_EQ(zoomSide(100, 40), 16);

    // writeHtmlReport finds it in the difference image and frames it on all three images.
    TempDir dir;
    std::string error;
    ASSERT_TRUE(writePngAtomically(dir.path("diff.png"), heat, error)) << error;
    ReportData d = sampleReport();
    d.m_Images[0].m_DiffPng = "diff.png";
    writeHtmlReport(dir.path("report.html"), d);
    const std::string html = readFile(dir.path("report.html"));
    EXPECT_NE(html.find("class=\"zooms\""), std::string::npos);
    EXPECT_NE(html.find("aspect-ratio:16/16"), std::string::npos);
    EXPECT_NE(html.find("style=\"width:1250.0000%;left:-"), std::string::npos) << "200 px shown through 16";
    size_t marks = 0;
    for (size_t at = html.find("class=\"mark\""); at != std::string::npos; at = html.find("class=\"mark\"", at + 1))
        marks++;
    EXPECT_EQ(marks, 3u);
    EXPECT_EQ(renderHtmlReport(sampleReport()).find("class=\"zooms\""), std::string::npos);
}

// ---- The public tests' results (GtestResults.h) ------------------------------------------

// GoogleTest 1.12 writes each byte >= 0x80 of a message as its own \u00XX escape: "あ"
// (UTF-8 E3 81 82) as \u00E3\u0081\u0082. The self-check must show "あ", not "ã\u0081\u0082".
TEST(HtmlReport, ShowsThePixelTraceBesideTheReferencesFirstDifferenceMarked)
{
    // A failed scene's trace (TraceReport.h): the submission's and the reference's text
    // agree on their first two lines and differ on the third, which is marked in both;
    // the finding's kind and message and its likely cause (self_shadow: shadow acne) show,
    // escaped, the cause once though two findings name it.
    ReportData d = sampleReport();
    ReportImageRow &img = d.m_Images[0];
    img.m_Trace.m_Present = true;
    img.m_Trace.m_X = 12;
    img.m_Trace.m_Y = 34;
    img.m_Trace.m_Text = "pixel (12, 34)\nray 0: camera ray\n  shadowHit = true <a>\nend\n";
    img.m_Trace.m_Findings = {{"self_shadow", "the surface <b>shadows</b> itself"}, {"self_shadow", "again"}};
    img.m_ReferenceTrace = img.m_Trace;
    img.m_ReferenceTrace.m_Text = "pixel (12, 34)\nray 0: camera ray\n  shadowHit = false\nend\n";
    img.m_ReferenceTrace.m_Findings.clear();
    const std::string html = renderHtmlReport(d);
    EXPECT_NE(html.find("Pixel trace at (12, 34), the centre of the framed region"), std::string::npos);
    EXPECT_NE(html.find("<code>self_shadow</code> the surface &lt;b&gt;shadows&lt;/b&gt; itself"), std::string::npos);
    const std::string cause = "shadow acne: the surface shadows itself — see shadowHit&#39;s tmin";
    ASSERT_NE(html.find(cause), std::string::npos);
    EXPECT_EQ(html.find(cause, html.find(cause) + 1), std::string::npos);
    EXPECT_NE(html.find("<mark>  shadowHit = true &lt;a&gt;</mark>"), std::string::npos);
    EXPECT_NE(html.find("<mark>  shadowHit = false</mark>"), std::string::npos);
    EXPECT_EQ(html.find("<mark>ray 0"), std::string::npos);
    EXPECT_NE(html.find("Reference solution"), std::string::npos);
    // The self-check's report has no reference beside it and marks nothing.
    d.m_Kind = ReportKind::SelfCheck;
    const std::string own = renderHtmlReport(d);
    EXPECT_EQ(own.find("<mark>"), std::string::npos);
    EXPECT_EQ(own.find("Reference solution"), std::string::npos);
    EXPECT_NE(own.find("<code>self_shadow</code>"), std::string::npos);
    // No trace, no block.
    EXPECT_EQ(renderHtmlReport(sampleReport()).find("class=\"trace\""), std::string::npos);
}

TEST(TraceReport, FirstDifferingLine)
{
    EXPECT_EQ(firstDifferingLine({"a", "b"}, {"a", "b"}), 2u); // the same: past the end
    EXPECT_EQ(firstDifferingLine({"a", "b"}, {"a", "c"}), 1u);
    EXPECT_EQ(firstDifferingLine({"a"}, {"a", "b"}), 1u); // a line more counts
    EXPECT_EQ(firstDifferingLine({}, {"a"}), 0u);
}

TEST(TraceReport, TracedPixelIsTheFramedRegionsCentre)
{
    // A 16 x 16 square at (40, 8): its centre pixel is (48, 16).
    ZoomRegion zoom;
    zoom.m_X = 40;
    zoom.m_Y = 8;
    zoom.m_Width = zoom.m_Height = 16;
    zoom.m_ImageWidth = zoom.m_ImageHeight = 128;
    int x = 0, y = 0;
    ASSERT_TRUE(tracedPixel(zoom, x, y));
    EXPECT_EQ(x, 48);
    EXPECT_EQ(y, 16);
    EXPECT_FALSE(tracedPixel(ZoomRegion{}, x, y));
}

TEST(GtestResults, BytesEscapedOneByOneReadAsTheirUtf8)
{
    const fs::path file = fs::path(::testing::TempDir()) / "gtest_results_test.json";
    {
        std::ofstream out(file, std::ios::binary);
        out << R"({"testsuites": [{"name": "assignment_x", "testsuite": [
                 {"name": "fails", "status": "RUN", "result": "COMPLETED",
                  "failures": [{"failure": "\u00E3\u0081\u0082 t = 2"}, {"failure": "second"}]},
                 {"name": "passes", "status": "RUN", "result": "COMPLETED"},
                 {"name": "skips", "status": "RUN", "result": "SKIPPED", "skipped": [{"message": "caf\u00E9"}]},
                 {"name": "filtered_out", "status": "NOTRUN", "result": "SUPPRESSED"}]}]})";
    }
    std::vector<GtestCase> cases;
    std::string error;
    ASSERT_TRUE(readGtestJson(file.string(), cases, error)) << error;
    ASSERT_EQ(cases.size(), 3u); // the test not run is not listed
    EXPECT_EQ(cases[0].m_Suite, "assignment_x");
    EXPECT_EQ(cases[0].m_Name, "fails");
    EXPECT_EQ(cases[0].m_Outcome, GtestCase::Outcome::Failed);
    EXPECT_EQ(cases[0].m_Message, "\xE3\x81\x82 t = 2\n\nsecond"); // both failures, a blank line between
    EXPECT_EQ(cases[1].m_Outcome, GtestCase::Outcome::Passed);
    EXPECT_EQ(cases[1].m_Message, "");
    // The single byte E9 is not UTF-8 on its own: the character U+00E9 stays as it came.
    EXPECT_EQ(cases[2].m_Outcome, GtestCase::Outcome::Skipped);
    EXPECT_EQ(cases[2].m_Message, "caf\xC3\xA9");
    fs::remove(file);
}

TEST(GtestResults, WhatIsNotGoogleTestsJsonIsAnError)
{
    const fs::path file = fs::path(::testing::TempDir()) / "gtest_results_bad.json";
    for (const char *text : {"{\"testsuites\": [", "{\"tests\": 3}", "[1, 2]"}) {
        std::ofstream(file, std::ios::binary) << text;
        std::vector<GtestCase> cases;
        std::string error;
        EXPECT_FALSE(readGtestJson(file.string(), cases, error)) << text;
        EXPECT_NE(error.find(file.string()), std::string::npos) << error;
    }
    std::vector<GtestCase> cases;
    std::string error;
    fs::remove(file);
    EXPECT_FALSE(readGtestJson(file.string(), cases, error));
}
