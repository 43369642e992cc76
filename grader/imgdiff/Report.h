// The grader's HTML report: one self-contained file with the tests' results and, per
// grading scene, the reference, the submission's image and the difference heat map side by
// side with their numbers. Headings are in English with Japanese alongside.
#pragma once

#include <string>
#include <vector>

struct ReportTestRow
{
    std::string m_Name;
    double m_Score = 0;
    double m_MaxScore = 0;
    std::string m_Status; // "passed", "failed", or anything else (shown as is)
    std::string m_Output; // feedback text; may hold anything a submission printed (the
                          // report shows the first 64 KiB)
};

struct ReportImageRow
{
    std::string m_Scene;
    // Paths relative to the report; an empty path shows "no image".
    std::string m_RefPng;
    std::string m_TestPng;
    std::string m_DiffPng;
    double m_FailingPercent = 0;
    long m_ForgivenPixels = 0;
    double m_MaxError = 0;
    std::string m_Verdict; // e.g. verdictName(...): "PASS", "WARNING", "FAILURE", ...
    double m_Score = 0;
    double m_MaxScore = 0;
    std::string m_Message; // optional: one more line, e.g. why there is no image
};

struct ReportData
{
    std::string m_Submission;
    double m_Score = 0;
    double m_MaxScore = 0;
    std::string m_Sandbox; // one line: how the submission was isolated
    std::vector<ReportTestRow> m_Tests;
    std::vector<ReportImageRow> m_Images;
};

// Text made safe to place in HTML, as element content or as a quoted attribute value:
// & < > " ' are escaped, bytes that are not valid UTF-8 and control characters other than
// tab, newline and carriage return become U+FFFD.
std::string htmlEscape(const std::string &text);

// The whole report as one HTML document.
std::string renderHtmlReport(const ReportData &data);

// Writes renderHtmlReport(data) to path atomically (temporary file, then rename).
// Throws std::runtime_error when it cannot.
void writeHtmlReport(const std::string &path, const ReportData &data);
