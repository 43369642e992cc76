#include "results/FailedGrading.h"

#include <exception>

#include "Rubric.h"

ResultModel failedGrading(const std::string &reason, Lang lang, const std::string &rubricPath)
{
    ResultModel m;
    m.m_Outcome = ResultModel::Outcome::GraderFailed;
    m.m_Lang = lang;
    m.m_Submission = say(m, "(not graded)", "(未採点)");
    m.m_Output = say(m, "The grader failed, so this submission was not graded (score 0). The reason:\n",
                     "採点プログラムが失敗したため、この提出は採点していません (0 点)。理由:\n") +
                 reason;
    m.m_Extra["grader_failed"] = reason;
    const std::string notGraded = say(m, "Not graded: the grader failed.", "採点プログラムが失敗したため未採点です。");
    try {
        const Rubric rubric = loadRubric(rubricPath);
        for (const RubricSuite &s : rubric.m_Suites)
            m.m_Tests.push_back({s.m_Name + "/" + s.m_Title, 0, s.m_Points, false, notGraded, s.m_Visibility, {}});
        for (const RubricImage &img : rubric.m_Images)
            m.m_Tests.push_back({"image/" + img.m_Name, 0, img.m_Points, false, notGraded, img.m_Visibility, {}});
    } catch (const std::exception &e) {
        m.m_Extra["rubric"] = e.what(); // the parts are not known: no tests
    }
    return m;
}
