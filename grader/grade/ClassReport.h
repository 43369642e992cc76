// class.html: what a class got right and wrong, beside gradebook.csv. One self-contained
// page, readable without script at 1280 px, in English and Japanese side by side: the
// score histogram and each suite's distribution (inline SVG); per hidden test and per
// grading scene how many passed, sorted by failure rate, with the diagnosis that fired
// most (the hidden tests' messages, hidden/Messages.h, found in the feedback); the
// submissions that did not build or ran out of time, with the first line of the reason;
// the slowest gradings and the limits applied; a link to each report.html; the top
// similarity pairs. grader/grade/class_report_in_browser.cmake checks it in Chromium.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/Language.h"

struct ClassMember
{
    std::string m_Name;       // the submission's name: its report is <m_Name>/report.html
    bool m_Graded = false;    // results.json was read
    std::string m_Failure;    // when not graded: what went wrong with the grader
    double m_WallSeconds = 0; // the whole grading, as the class's driver timed it
    nlohmann::json m_Results; // its results.json (Gradescope's schema) when graded
};

struct SimilarPair
{
    std::string m_First, m_Second;
    double m_Similarity = 0;
};

struct ClassReportData
{
    std::vector<ClassMember> m_Members;
    std::vector<SimilarPair> m_Similar; // most similar first; empty when not computed
    std::string m_SimilarityLine;       // where similarity.html is, or why there is none
    bool m_HaveSimilarityHtml = false;
};

// The page's HTML.
std::string renderClassReport(const ClassReportData &data);

// The most frequent hidden-test diagnosis in outputs (each a failed test's feedback, in
// either language): its index among diagnosisPatterns(), and in how many outputs it
// appears; {-1, 0} when none does.
std::pair<int, int> mostFrequentDiagnosis(const std::vector<std::string> &outputs);

// The diagnoses class.html looks for: the hidden tests' messages about a mistake (not
// their headings or how values are written), as {English, Japanese} patterns.
const std::vector<Text> &diagnosisPatterns();
