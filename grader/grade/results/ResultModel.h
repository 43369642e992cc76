// What a grading found, independent of where it is shown: the one model that every
// platform's results file is written from (ResultWriters.h).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/Language.h"

// One picture that goes with a test: a path relative to the results' folder.
struct ResultImage
{
    enum class Kind { Reference, Submission, Difference };
    Kind m_Kind = Kind::Reference;
    std::string m_Path;
};

// One graded part: the build, a hidden test, an image. The name's part before the first
// '/' is its group: "build", a rubric suite, or "image".
struct TestResult
{
    std::string m_Name;
    double m_Score = 0;
    double m_MaxScore = 0;
    bool m_Passed = false;
    std::string m_Output;                 // feedback in the grading's language
    std::string m_Visibility = "visible"; // the rubric's: visible | after_due_date | after_published | hidden
    std::vector<ResultImage> m_Images;    // images only: reference, submission, difference
};

struct ResultModel
{
    enum class Outcome {
        Graded,      // every part ran (or was recorded as not run) and scored
        BuildFailed, // the submission did not compile: every test scored 0
        GraderFailed // the grader itself could not grade; m_Output says why
    };
    Outcome m_Outcome = Outcome::Graded;
    Lang m_Lang = Lang::En;   // the language of the feedback
    std::string m_Submission; // its name
    double m_Score = 0;
    double m_MaxScore = 100;
    double m_Seconds = 0;
    std::string m_Output;   // the summary: what was graded, isolation, limits
    std::string m_BuildLog; // BuildFailed: the compiler's messages
    std::vector<TestResult> m_Tests;
    nlohmann::json m_Extra = nlohmann::json::object(); // for instructors (limits, isolation)
};

// The group of a test: its name up to the first '/'.
std::string testGroup(const TestResult &test);

// en or ja, as the model's language says.
std::string say(const ResultModel &model, const std::string &en, const std::string &ja);
