#include "results/ResultModel.h"

std::string testGroup(const TestResult &test) { return test.m_Name.substr(0, test.m_Name.find('/')); }

std::string say(const ResultModel &model, const std::string &en, const std::string &ja)
{
    return inLang(model.m_Lang, en, ja);
}
