#include "results/ResultWriters.h"

#include <cstdio>
#include <map>
#include <stdexcept>
#include <vector>

#include "core/AtomicWrite.h"

bool parseResultFormat(const std::string &name, ResultFormat &format)
{
    static const std::map<std::string, ResultFormat> kNames = {{"gradescope", ResultFormat::Gradescope},
                                                               {"prairielearn", ResultFormat::PrairieLearn},
                                                               {"autolab", ResultFormat::Autolab}};
    const auto found = kNames.find(name);
    if (found == kNames.end())
        return false;
    format = found->second;
    return true;
}

std::string resultFileName(ResultFormat format)
{
    return format == ResultFormat::Autolab ? "autolab-output.txt" : "results.json";
}

std::string summaryText(const ResultModel &model)
{
    struct Group
    {
        std::string m_Name;
        double m_Score = 0, m_Max = 0;
        int m_Failed = 0;
    };
    std::vector<Group> groups;
    for (const TestResult &t : model.m_Tests) {
        const std::string name = testGroup(t);
        if (groups.empty() || groups.back().m_Name != name)
            groups.push_back({name});
        groups.back().m_Score += t.m_Score;
        groups.back().m_Max += t.m_MaxScore;
        groups.back().m_Failed += !t.m_Passed;
    }
    char line[256];
    std::snprintf(line, sizeof line, "%s: %.2f / %g\n", model.m_Submission.c_str(), model.m_Score, model.m_MaxScore);
    std::string text = line;
    for (const Group &g : groups) {
        std::snprintf(line, sizeof line, "  %-24s %6.2f / %6.2f  %s\n", g.m_Name.c_str(), g.m_Score, g.m_Max,
                      g.m_Failed ? (std::to_string(g.m_Failed) + " failed").c_str() : "ok");
        text += line;
    }
    return text;
}

std::string resultsText(const ResultModel &model, ResultFormat format, const std::string &resultsDir)
{
    const auto dump = [](const nlohmann::json &j) {
        return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
    };
    switch (format) {
    case ResultFormat::Gradescope:
        return dump(gradescopeResults(model));
    case ResultFormat::PrairieLearn:
        // No indentation: the file's size is what PrairieLearn limits (measured so).
        return prairieLearnResults(model, resultsDir).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) +
               "\n";
    case ResultFormat::Autolab:
        return autolabOutput(model);
    }
    return "";
}

void writeResults(const ResultModel &model, ResultFormat format, const std::string &resultsDir)
{
    const std::string path = resultsDir + "/" + resultFileName(format);
    std::string error;
    if (!writeTextFileAtomically(path, resultsText(model, format, resultsDir), error))
        throw std::runtime_error("cannot write " + path + ": " + error);
}
