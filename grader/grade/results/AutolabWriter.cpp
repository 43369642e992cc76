#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "results/ResultWriters.h"

std::string autolabOutput(const ResultModel &m)
{
    std::string text = summaryText(m);
    if (m.m_Outcome == ResultModel::Outcome::GraderFailed)
        text += "\n" + m.m_Output + "\n";
    for (const TestResult &t : m.m_Tests) {
        if (t.m_Passed && testGroup(t) != "build")
            continue;
        char heading[256];
        std::snprintf(heading, sizeof heading, "\n--- %s (%.2f / %.2f)\n", t.m_Name.c_str(), t.m_Score, t.m_MaxScore);
        text += heading;
        if (t.m_Visibility != "visible")
            text += say(m, "(The feedback of this part is not shown.)\n", "(この項目の詳しい結果は表示しません。)\n");
        else if (!t.m_Output.empty())
            text += t.m_Output + (t.m_Output.back() == '\n' ? "" : "\n");
    }
    if (m.m_Outcome != ResultModel::Outcome::GraderFailed)
        text += "\n" + m.m_Output + (m.m_Output.empty() || m.m_Output.back() == '\n' ? "" : "\n");

    // One score per rubric suite, one for all images; the build is worth nothing itself.
    std::vector<std::pair<std::string, double>> sums;
    for (const TestResult &t : m.m_Tests) {
        std::string group = testGroup(t);
        if (group == "build")
            continue;
        if (group == "image")
            group = "images";
        if (sums.empty() || sums.back().first != group)
            sums.emplace_back(group, 0.0);
        sums.back().second += t.m_Score;
    }
    nlohmann::ordered_json scores = nlohmann::ordered_json::object();
    for (const auto &[group, sum] : sums)
        scores[group] = std::round(sum * 1e4) / 1e4; // an even split of points need not add up exactly
    return text +
           nlohmann::ordered_json{{"scores", scores}}.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) +
           "\n";
}
