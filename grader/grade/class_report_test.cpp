// class.html's parts (ClassReport.h) on small hand-written classes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "ClassReport.h"
#include "Csv.h"
#include "Messages.h"

using nlohmann::json;

namespace {

// The index of kind's pattern among the diagnoses class.html looks for, or -1.
int indexOf(hidden::Kind kind)
{
    const char *en = hidden::messagePattern(kind, Lang::En);
    const auto &all = diagnosisPatterns();
    const auto it =
        std::find_if(all.begin(), all.end(), [&](const Text &t) { return en && std::strcmp(t.m_En, en) == 0; });
    return it == all.end() ? -1 : static_cast<int>(it - all.begin());
}

// Feedback as a student reads it: a heading line, then the diagnosis (the hidden tests'
// whole message).
const char *kUnweightedEn =
    "MeshLoader::computeSmoothNormals on a fan of 3 triangles (4 vertices, 3 triangles).\n"
    "  * vertex 0: expected normal (0, 0, 1), got (0, 0.5, 0.8). This is the plain average of the UNIT face "
    "normals. The handout asks for the area-weighted average (eq. 5): add up the unnormalised cross products "
    "(v1 - v0) x (v2 - v0), whose length is twice the area, and normalise only the sum.\n";
const char *kReversedJa =
    "MeshLoader::computeSmoothNormals (頂点 3 個、三角形 1 個)。\n"
    "  * 頂点 0: 法線は (0, 0, 1) のはずが (0, 0, -1)。向きが逆です。面の法線は (v1 - v0) × "
    "(v2 - v0) で、頂点の順は tris[3*i], tris[3*i+1], tris[3*i+2] (外から見て反時計回り) です。\n";

} // namespace

TEST(ClassReport, theDiagnosisFoundMostOftenInEitherLanguage)
{
    ASSERT_GE(indexOf(hidden::Kind::UnweightedAverage), 0);
    ASSERT_GE(indexOf(hidden::Kind::NormalReversed), 0);
    // Headings and the way values are written are not diagnoses.
    EXPECT_EQ(indexOf(hidden::Kind::NormalsHeading), -1);
    EXPECT_EQ(indexOf(hidden::Kind::ExpectedGot), -1);

    const auto [which, count] = mostFrequentDiagnosis({kUnweightedEn, kReversedJa, kUnweightedEn, "Passed."});
    EXPECT_EQ(which, indexOf(hidden::Kind::UnweightedAverage));
    EXPECT_EQ(count, 2);
    const auto [ja, once] = mostFrequentDiagnosis({kReversedJa});
    EXPECT_EQ(ja, indexOf(hidden::Kind::NormalReversed));
    EXPECT_EQ(once, 1);
    EXPECT_EQ(mostFrequentDiagnosis({"nothing known here"}), std::make_pair(-1, 0));
}

TEST(ClassReport, pageOfAClassOfThree)
{
    // alice: 10 of 10 (one test passed); bob: 4 of 10, its test failed with a known
    // diagnosis and its build passed; carol: not graded.
    ClassReportData data;
    const json test = {{"name", "hidden_smooth_normals/fan"}, {"max_score", 10.0}};
    json alice = {{"score", 10.0}, {"max_score", 10.0}, {"execution_time", 3.5}, {"tests", json::array()}};
    alice["tests"].push_back(test);
    alice["tests"][0]["score"] = 10.0;
    alice["tests"][0]["status"] = "passed";
    json bob = alice;
    bob["score"] = 4.0;
    bob["tests"][0]["score"] = 4.0;
    bob["tests"][0]["status"] = "failed";
    bob["tests"][0]["output"] = kUnweightedEn;
    data.m_Members = {{"alice", true, "", 4.0, alice},
                      {"bob", true, "", 9.0, bob},
                      {"carol", false, "exited with status 1: cannot unpack carol.zip", 0.5, json()}};
    data.m_SimilarityLine = "similarity: not computed: Dolos is not installed";
    const std::string html = renderClassReport(data);

    // The histogram (640 x 200, 10 bars of 64 px, 16 px above for the counts, 18 below for
    // the labels): bob's 40 % in bar 4, alice's 100 % in the last; each bar the tallest,
    // 200 - 16 - 18 = 166 px.
    EXPECT_NE(html.find("<rect class=\"bar\" x=\"258.0\" y=\"16.0\" width=\"60.0\" height=\"166.0\""),
              std::string::npos);
    EXPECT_NE(html.find("<rect class=\"bar\" x=\"578.0\" y=\"16.0\" width=\"60.0\" height=\"166.0\""),
              std::string::npos);
    EXPECT_NE(html.find("<rect class=\"bar\" x=\"2.0\" y=\"182.0\" width=\"60.0\" height=\"0.0\""), std::string::npos);
    // The test: 1 of 2 passed, 50 % failed, the diagnosis in 1 of 1 failure, in both languages.
    EXPECT_NE(html.find("hidden_smooth_normals/fan</td><td>1/2</td><td>50 %</td>"), std::string::npos);
    EXPECT_NE(html.find("<b>100 %</b> (1/1): This is the plain average of the UNIT face normals."), std::string::npos);
    EXPECT_NE(html.find("これは単位面法線の単純平均です。"), std::string::npos);
    // carol with the first line of why, the links, the similarity line.
    EXPECT_NE(html.find("carol</td><td>not graded <span lang=\"ja\">採点できず</span></td><td>exited with status 1: "
                        "cannot unpack carol.zip</td>"),
              std::string::npos);
    EXPECT_NE(html.find("<a href=\"alice/report.html\">alice</a>"), std::string::npos);
    EXPECT_EQ(html.find("<a href=\"carol/report.html\">"), std::string::npos);
    EXPECT_NE(html.find("similarity: not computed: Dolos is not installed"), std::string::npos);
}

TEST(ClassReport, similarityCsvNamesWithCommasAndQuotesReadBack)
{
    // A submission named as a student may name an archive: csvField quotes it, csvFields
    // gives it back whole, its doubled quote single again.
    const std::string name = "yamada, \"taro\"";
    const std::vector<std::string> fields = csvFields(csvField(name) + ",bob,0.875");
    ASSERT_EQ(fields.size(), 3u);
    EXPECT_EQ(fields[0], name);
    EXPECT_EQ(fields[1], "bob");
    EXPECT_EQ(fields[2], "0.875");
}
