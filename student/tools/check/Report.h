// The grader's HTML report (and, as ReportKind::SelfCheck, the students' self-check's):
// one self-contained file that reads like a test report at
// 1280 px: a summary table with a row per suite; then per suite one row per test (name,
// status, score) with its feedback full-width under it, open for a failure and folded for
// a pass; then per grading scene the reference, the submission's image and the
// difference heat map side by side on one row, with the region of the most difference
// enlarged under them. Its words are in the report's language (ReportData::m_Lang,
// Phrases.h); the fonts named first cover Japanese on Windows, macOS and Linux
// (kJapaneseFonts).
// grader/imgdiff/report_in_browser.cmake checks the layout in headless Chromium.
#pragma once

#include <string>
#include <vector>

#include "core/Language.h"
#include "TraceReport.h"
#include "ZoomRegion.h"

struct ReportTestRow
{
    std::string m_Name;
    double m_Score = 0;
    double m_MaxScore = 0;
    std::string m_Status;        // "passed", "failed", or anything else (shown as is)
    std::string m_Output;        // feedback text; may hold anything a submission printed (the
                                 // report shows the first 64 KiB)
    std::string m_StatusShown{}; // when not empty, shown instead of m_Status (in the report's language)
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
    // The region shown enlarged; when invalid, writeHtmlReport finds it in m_DiffPng.
    ZoomRegion m_Zoom;
    std::string m_VerdictShown{}; // when not empty, shown instead of m_Verdict (verdictWords)
    // A failed scene: the pixel trace of the framed region's centre, shown under the
    // images; the grader's report has the reference solution's beside it.
    ReportTrace m_Trace{};
    ReportTrace m_ReferenceTrace{};
};

// A grading report shows a submission's score; a self-check's has no score, its own title
// and words, and a headline (what raylab_check printed last).
enum class ReportKind { Grading, SelfCheck };

struct ReportData
{
    ReportKind m_Kind = ReportKind::Grading;
    Lang m_Lang = Lang::En; // the language of the report's own words
    std::string m_Headline; // the self-check's: under the title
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

// The CSS font-family list of the report's text, ahead of sans-serif: fonts with Japanese
// glyphs on Windows (Yu Gothic, Meiryo), macOS (Hiragino) and Linux (Noto Sans CJK JP,
// IPAexGothic).
extern const char *const kJapaneseFonts;

// Feedback in our own words: GoogleTest's assertion text ("Expected equality of these
// values:", "Which is: 64", "Value of: ...", "Expected: (a) > (b), actual: ...", "The
// difference between ...", a lone "Failed") is dropped wherever a line starts such a
// block (our own messages never start a line so); the message that follows stays. Text that is nothing but such lines
// is kept as it is.
std::string withoutAssertionText(const std::string &output);

// The whole report as one HTML document.
std::string renderHtmlReport(const ReportData &data);

// Writes renderHtmlReport(data) to path atomically (temporary file, then rename); an
// image row with a difference image and no valid m_Zoom gets the worstRegion of that
// image (its path relative to the report's folder).
// Throws std::runtime_error when it cannot.
void writeHtmlReport(const std::string &path, const ReportData &data);
