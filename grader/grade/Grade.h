// Grading one submission: build, hidden tests, grading renders, image comparison,
// scores, results.json (Gradescope's schema), report.html and a terminal summary.
#pragma once

#include <string>

struct GradeOptions
{
    std::string m_Submission; // a folder or an archive
    std::string m_OutDir;     // results.json, report.html, images/ and work/ go here
    std::string m_Lang = "en"; // "en" or "ja": the language of the feedback
    int m_RenderThreads = 0;  // threads per render; 0: all cores
    bool m_Quiet = false;     // no terminal summary
};

// Grades one submission and writes its results. Returns the score. Throws
// std::runtime_error only when the grader itself cannot work (missing rubric,
// unwritable output folder); anything the submission does is a graded result.
double gradeSubmission(const GradeOptions &options);
