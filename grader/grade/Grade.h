// Grading one submission: build, hidden tests, grading renders, image comparison,
// scores, the platform's results file (results/ResultWriters.h), report.html and a
// terminal summary.
#pragma once

#include <string>

#include "core/Language.h"
#include "Limits.h"
#include "results/ResultWriters.h"

struct GradeOptions
{
    std::string m_Submission;                         // a folder or an archive
    std::string m_OutDir;                             // the results file, report.html and images/ go here
    ResultFormat m_Format = ResultFormat::Gradescope; // which platform's results file
    Lang m_Lang = Lang::En;                           // the language of the feedback and the report
    int m_RenderThreads = 0;                          // threads per render; 0: all cores
    bool m_Quiet = false;                             // no terminal summary
    double m_DeadlineSeconds = 0;                     // the whole grading's time budget (see Schedule); 0: none
    bool m_UnsafeNoIsolation = false; // grade even where the submission cannot be isolated (Isolation.h)
};

// Grades one submission and writes its results, with the limits derived from the
// reference solution's times on this machine (referenceTimes(), Calibration.h).
// Returns the score. Throws std::runtime_error only when the grader itself cannot work
// (missing rubric, unwritable output folder) or must not (IsolationRefused); anything the
// submission does is a graded result.
double gradeSubmission(const GradeOptions &options);

// The same with these limits. When record is given, the time of every job that ended
// well goes into it: how the reference solution's times are measured.
double gradeSubmissionWith(const GradeOptions &options, const Limits &limits, ReferenceTimes *record);
