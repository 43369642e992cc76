// The words of the image comparison's verdicts, the HTML report and the students'
// self-check, in each language (Language.h): one table per language in Phrases.cpp.
#pragma once

#include <string>

#include "ImageDiff.h"
#include "core/Language.h"

enum class Phrase {
    // An image comparison's result in one line (diffMessage).
    DiffFound,             // {failing} {percent} {fail} {max} {x} {y}
    DiffFoundWithForgiven, // the same and {forgiven}
    DiffSizes,             // {refWidth} {refHeight} {testWidth} {testHeight}
    DiffFileError,         // {error}: the system's words for what could not be read or written
    // The numbers of a graded image (diffSummary).
    DiffSummary, // {verdict} {percent} {fail} {forgiven} {max} {x} {y}

    // The report.
    ReportTitle,
    SubmissionLabel,
    ScoreLabel,
    SandboxLabel,
    SummaryHeading,
    SuiteColumn,
    TestsColumn,
    PassedColumn,
    FailedColumn,
    TestsHeading,
    NoTests,
    NoOutput,
    MoreBytes, // {count}
    ImagesHeading,
    NoImages,
    HeatMap,
    HeatMapEqual,
    HeatMapSteps,
    HeatMapForgiven,
    ReferenceCaption,
    SubmissionCaption,
    DifferenceCaption,
    NoImage,
    Enlarged, // {where}
    FailingPixelsColumn,
    ForgivenPixelsColumn,
    MaxErrorColumn,
    VerdictColumn,
    // The pixel trace under a failed scene's images (TraceReport.h).
    TraceHeading, // {x} {y}
    TraceNoFindings,
    TraceLikelyCause,
    TraceWhole,
    TraceYours,
    TraceReference,
    TraceFirstDifference,
    TraceFailed, // {error}

    // The self-check (raylab_check) and its report.
    SelfCheckName,
    SelfCheckTitle,
    PublicTestsHeading,
    YoursCaption,
    TestPassed,
    TestFailed,
    TestSkipped,
    VerdictPass,
    VerdictWarning,
    VerdictFailure,
    VerdictSizeMismatch,
    VerdictFileError,
    VerdictNoImage,
    TestsDidNotRun,  // {error}
    Rendering,       // {scene}
    RaytracerFailed, // {status} {message}
    SameSceneAs,     // {other} {reference}
    PixelsDiffer,    // {percent}
    ReportAt,        // {report}
    CheckSummary,    // {failed} {tests} {differ} {images}

    Count // the number of phrases
};

// The phrase in lang with its values filled in.
std::string phrase(Phrase key, Lang lang, const MessageValues &values = {});

// The pattern of key in lang, nullptr when that language's table has none (for tests).
const char *phrasePattern(Phrase key, Lang lang);

// One line for people: what the comparison found, or what went wrong.
std::string diffMessage(const DiffResult &result, const DiffOptions &options, Lang lang);

// The verdict and the numbers of a graded image in one sentence.
std::string diffSummary(const DiffResult &result, const DiffOptions &options, Lang lang);

// The verdict in lang, for students (verdictName is the grader's, in English).
std::string verdictWords(DiffResult::Verdict verdict, Lang lang);
