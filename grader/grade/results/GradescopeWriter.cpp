#include "results/ResultWriters.h"

using nlohmann::json;

json gradescopeResults(const ResultModel &model)
{
    json j;
    j["score"] = model.m_Score;
    j["max_score"] = model.m_MaxScore;
    j["execution_time"] = model.m_Seconds;
    j["output"] = model.m_Output;
    j["output_format"] = "text";
    j["test_output_format"] = "text";
    j["visibility"] = "visible";
    j["stdout_visibility"] = "hidden";
    j["extra_data"] = model.m_Extra;
    j["tests"] = json::array();
    for (const TestResult &t : model.m_Tests)
        j["tests"].push_back({{"name", t.m_Name},
                              {"score", t.m_Score},
                              {"max_score", t.m_MaxScore},
                              {"status", t.m_Passed ? "passed" : "failed"},
                              {"output", t.m_Output},
                              {"output_format", "text"},
                              {"visibility", t.m_Visibility}});
    return j;
}
