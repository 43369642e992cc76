// The writers, from a small model worked by hand: two tests, the second a failing image
// with its reference, the submission's image and the difference.
#include <gtest/gtest.h>

#include <cstdlib>
#include <unistd.h>
#include <filesystem>
#include <stb_image.h>
#include <string>
#include <vector>

#include "ImageDiff.h"
#include "results/EmbeddedPng.h"
#include "results/FailedGrading.h"
#include "results/ResultWriters.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// 64 x 32 pixels of a pattern that PNG cannot squeeze much (so that halving the size
// saves most of the bytes); the three images differ in their first pixel only.
unsigned char patternAt(int x, int y, int c)
{
    return static_cast<unsigned char>((x * 37 + y * 91 + c * 53 + (x * y) % 17 * 13) & 255);
}
RgbImage picture(unsigned char first)
{
    RgbImage img;
    img.m_Width = 64;
    img.m_Height = 32;
    for (int y = 0; y < img.m_Height; y++)
        for (int x = 0; x < img.m_Width; x++)
            for (int c = 0; c < 3; c++)
                img.m_Rgb.push_back(patternAt(x, y, c));
    img.m_Rgb[0] = first;
    return img;
}

class Results : public ::testing::Test
{
protected:
    void SetUp() override
    {
        m_Dir = fs::temp_directory_path() / ("raylab-results-test-" + std::to_string(::getpid()));
        fs::create_directories(m_Dir / "images");
        std::string error;
        ASSERT_TRUE(writePngAtomically((m_Dir / "images/scene.reference.png").string(), picture(255), error)) << error;
        ASSERT_TRUE(writePngAtomically((m_Dir / "images/scene.png").string(), picture(0), error)) << error;
        ASSERT_TRUE(writePngAtomically((m_Dir / "images/scene.diff.png").string(), picture(128), error)) << error;

        m_Model.m_Submission = "alice";
        m_Model.m_Score = 7.5;
        m_Model.m_MaxScore = 10;
        m_Model.m_Seconds = 1.5;
        m_Model.m_Output = "Graded alice";
        m_Model.m_Extra = {{"limits", {{"x", 1}}}};
        m_Model.m_Tests.push_back({"suite/a", 5, 5, true, "", "visible", {}});
        m_Model.m_Tests.push_back({"image/scene",
                                   2.5,
                                   5,
                                   false,
                                   "FAILURE: 12%\nmore",
                                   "visible",
                                   {{ResultImage::Kind::Reference, "images/scene.reference.png"},
                                    {ResultImage::Kind::Submission, "images/scene.png"},
                                    {ResultImage::Kind::Difference, "images/scene.diff.png"}}});
    }
    void TearDown() override { fs::remove_all(m_Dir); }

    fs::path m_Dir;
    ResultModel m_Model;
};

// An independent base64 decoder (RFC 4648), for reading the data: URLs back.
std::vector<unsigned char> fromBase64(const std::string &text)
{
    const std::string digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::vector<unsigned char> bytes;
    unsigned bits = 0;
    int count = 0;
    for (char c : text) {
        if (c == '=')
            break;
        const size_t v = digits.find(c);
        if (v == std::string::npos)
            return {};
        bits = bits << 6 | unsigned(v);
        if ((count += 6) >= 8) {
            count -= 8;
            bytes.push_back(static_cast<unsigned char>(bits >> count));
            bits &= (1u << count) - 1;
        }
    }
    return bytes;
}

// The pixels of a data:image/png;base64 URL, decoded by stb_image.
RgbImage decodeUrl(const std::string &url)
{
    const std::string prefix = "data:image/png;base64,";
    RgbImage img;
    if (url.rfind(prefix, 0) != 0)
        return img;
    const std::vector<unsigned char> png = fromBase64(url.substr(prefix.size()));
    if (png.size() < 8 || png[0] != 0x89 || png[1] != 'P' || png[2] != 'N' || png[3] != 'G')
        return img;
    int n = 0;
    unsigned char *data = stbi_load_from_memory(png.data(), int(png.size()), &img.m_Width, &img.m_Height, &n, 3);
    if (data)
        img.m_Rgb.assign(data, data + size_t(img.m_Width) * img.m_Height * 3);
    stbi_image_free(data);
    return img;
}

TEST(EmbeddedPng, Base64IsRfc4648s)
{
    // RFC 4648, section 10.
    const std::vector<std::pair<std::string, std::string>> vectors = {{"", ""},
                                                                      {"f", "Zg=="},
                                                                      {"fo", "Zm8="},
                                                                      {"foo", "Zm9v"},
                                                                      {"foob", "Zm9vYg=="},
                                                                      {"fooba", "Zm9vYmE="},
                                                                      {"foobar", "Zm9vYmFy"}};
    for (const auto &[plain, encoded] : vectors)
        EXPECT_EQ(base64(std::vector<unsigned char>(plain.begin(), plain.end())), encoded) << plain;
}

TEST(EmbeddedPng, ShrinkingAveragesEachBlockAndRoundsTheSizeUp)
{
    RgbImage img;
    img.m_Width = 3;
    img.m_Height = 1;
    img.m_Rgb = {0, 10, 20, 30, 41, 50, 200, 201, 202};
    const RgbImage half = shrunk(img, 2);
    ASSERT_EQ(half.m_Width, 2);
    ASSERT_EQ(half.m_Height, 1);
    // (0+30)/2, (10+41)/2 = 25.5 rounds to 26, (20+50)/2; the last column alone.
    EXPECT_EQ(half.m_Rgb, (std::vector<unsigned char>{15, 26, 35, 200, 201, 202}));
}

TEST_F(Results, GradescopeKeepsItsSchemaWithStatusAndTextFormat)
{
    const json expected = json::parse(R"({
      "score": 7.5, "max_score": 10, "execution_time": 1.5, "output": "Graded alice",
      "output_format": "text", "test_output_format": "text",
      "visibility": "visible", "stdout_visibility": "hidden", "extra_data": {"limits": {"x": 1}},
      "tests": [
        {"name": "suite/a", "score": 5, "max_score": 5, "status": "passed", "output": "",
         "output_format": "text", "visibility": "visible"},
        {"name": "image/scene", "score": 2.5, "max_score": 5, "status": "failed",
         "output": "FAILURE: 12%\nmore", "output_format": "text", "visibility": "visible"}]})");
    EXPECT_EQ(gradescopeResults(m_Model), expected);
}

TEST_F(Results, PrairieLearnScoresInZeroToOneWithTheFailingImagesInside)
{
    json j = prairieLearnResults(m_Model, m_Dir.string());
    ASSERT_TRUE(j["tests"][1].contains("images"));
    const json images = j["tests"][1]["images"];
    j["tests"][1].erase("images");
    const json expected = json::parse(R"({
      "gradable": true, "score": 0.75, "points": 7.5, "max_points": 10,
      "message": "Graded: 7.50 / 10", "output": "Graded alice",
      "tests": [
        {"name": "suite/a", "points": 5, "max_points": 5, "message": "Passed.", "output": ""},
        {"name": "image/scene", "points": 2.5, "max_points": 5, "message": "FAILURE: 12%",
         "output": "FAILURE: 12%\nmore"}]})");
    EXPECT_EQ(j, expected);
    ASSERT_EQ(images.size(), 3u);
    const char *labels[] = {"scene: reference", "scene: your image", "scene: difference"};
    const unsigned char firsts[] = {255, 0, 128};
    for (int i = 0; i < 3; i++) {
        EXPECT_EQ(images[i]["label"], labels[i]);
        const RgbImage img = decodeUrl(images[i]["url"]);
        EXPECT_EQ(img.m_Rgb, picture(firsts[i]).m_Rgb) << labels[i];
    }
}

TEST_F(Results, PrairieLearnScalesTheImagesDownToFitAndSaysSo)
{
    const size_t full = prairieLearnResults(m_Model, m_Dir.string()).dump().size() + 1;
    const json j = prairieLearnResults(m_Model, m_Dir.string(), full - 1);
    EXPECT_LT(j.dump().size() + 1, full - 1);
    EXPECT_NE(j["message"].get<std::string>().find("shown at 1/2 of their size"), std::string::npos) << j["message"];
    const RgbImage ref = decodeUrl(j["tests"][1]["images"][0]["url"]);
    ASSERT_EQ(ref.m_Width, 32);
    ASSERT_EQ(ref.m_Height, 16);
    // Each pixel the rounded mean of the 2 x 2 block it covers.
    for (int y = 1; y < 16; y += 7)
        for (int x = 1; x < 32; x += 9)
            for (int c = 0; c < 3; c++) {
                const int sum = patternAt(2 * x, 2 * y, c) + patternAt(2 * x + 1, 2 * y, c) +
                                patternAt(2 * x, 2 * y + 1, c) + patternAt(2 * x + 1, 2 * y + 1, c);
                EXPECT_NEAR(ref.m_Rgb[(size_t(y) * 32 + x) * 3 + c], sum / 4.0, 0.5) << x << "," << y << "," << c;
            }
}

TEST_F(Results, PrairieLearnLeavesImagesOutWhenEvenSmallOnesDoNotFit)
{
    ResultModel noImages = m_Model;
    noImages.m_Tests[1].m_Images.clear();
    const size_t bare = prairieLearnResults(noImages, m_Dir.string()).dump().size() + 1;
    const size_t cap = bare + 150; // room for the note, not for an image
    const json j = prairieLearnResults(m_Model, m_Dir.string(), cap);
    EXPECT_LT(j.dump().size() + 1, cap);
    EXPECT_FALSE(j["tests"][1].contains("images"));
    EXPECT_NE(j["message"].get<std::string>().find("The images of scene are left out"), std::string::npos)
        << j["message"];
}

TEST_F(Results, PrairieLearnKeepsBackWhatTheRubricHides)
{
    m_Model.m_Tests[1].m_Visibility = "after_due_date";
    const json j = prairieLearnResults(m_Model, m_Dir.string());
    EXPECT_EQ(j["tests"][1]["output"], "");
    EXPECT_EQ(j["tests"][1]["message"], "The feedback of this part is not shown before the due date.");
    EXPECT_FALSE(j["tests"][1].contains("images"));
}

TEST_F(Results, PrairieLearnReportsACompileErrorAsItsCGraderDoes)
{
    m_Model.m_Outcome = ResultModel::Outcome::BuildFailed;
    m_Model.m_Score = 0;
    m_Model.m_BuildLog = "Triangle.cpp:3: error: expected ';'\n";
    const json j = prairieLearnResults(m_Model, m_Dir.string());
    EXPECT_EQ(j["gradable"], false);
    EXPECT_EQ(j["score"], 0.0);
    EXPECT_EQ(j["message"], "Compilation errors, please fix and try again.\n\nTriangle.cpp:3: error: expected ';'\n");
}

TEST_F(Results, AutolabPrintsTheFeedbackThenTheScoresPerSuiteAsTheLastLine)
{
    const std::string expected = "alice: 7.50 / 10\n"
                                 "  suite                      5.00 /   5.00  ok\n"
                                 "  image                      2.50 /   5.00  1 failed\n"
                                 "\n--- image/scene (2.50 / 5.00)\n"
                                 "FAILURE: 12%\nmore\n"
                                 "\nGraded alice\n"
                                 "{\"scores\":{\"suite\":5.0,\"images\":2.5}}\n";
    EXPECT_EQ(autolabOutput(m_Model), expected);
}

TEST_F(Results, TheFilesGoWhereEachPlatformReadsThem)
{
    for (const char *name : {"gradescope", "prairielearn", "autolab"}) {
        ResultFormat format;
        ASSERT_TRUE(parseResultFormat(name, format));
        writeResults(m_Model, format, m_Dir.string());
        EXPECT_TRUE(fs::is_regular_file(m_Dir / resultFileName(format))) << name;
    }
    ResultFormat format;
    EXPECT_FALSE(parseResultFormat("moodle", format));
}

TEST(FailedGrading, ScoresZeroForEveryPartOfTheRubricAndSaysWhy)
{
    const ResultModel m = failedGrading("cannot list the hidden tests", Lang::En, RAYLAB_RUBRIC);
    // The lab's rubric: four suites and seven scenes.
    ASSERT_EQ(m.m_Tests.size(), 11u);
    const std::string autolab = autolabOutput(m);
    const std::string last = autolab.substr(autolab.rfind('\n', autolab.size() - 2) + 1);
    EXPECT_EQ(json::parse(last), json::parse(R"({"scores": {"hidden_mesh_hit": 0, "hidden_mesh_shadowHit": 0,
        "hidden_smooth_normals": 0, "hidden_interpolation": 0, "images": 0}})"));
    EXPECT_NE(autolab.find("cannot list the hidden tests"), std::string::npos);
    const json pl = prairieLearnResults(m, "/nonexistent");
    EXPECT_EQ(pl["gradable"], false);
    EXPECT_EQ(pl["score"], 0.0);
    EXPECT_NE(pl["message"].get<std::string>().find("cannot list the hidden tests"), std::string::npos);
    EXPECT_EQ(gradescopeResults(m)["score"], 0.0);
}

TEST(FailedGrading, WithoutARubricHasNoPartsButStillAReason)
{
    const ResultModel m = failedGrading("rubric.json: no such file", Lang::Ja, "/nonexistent/rubric.json");
    EXPECT_TRUE(m.m_Tests.empty());
    const std::string autolab = autolabOutput(m);
    EXPECT_EQ(autolab.substr(autolab.rfind('\n', autolab.size() - 2) + 1), "{\"scores\":{}}\n");
    EXPECT_NE(m.m_Output.find("採点プログラムが失敗"), std::string::npos);
    EXPECT_NE(m.m_Output.find("rubric.json: no such file"), std::string::npos);
}

} // namespace
