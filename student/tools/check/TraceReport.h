// The pixel trace (raytracer --pixel X,Y, docs/pixel-trace.md) as the reports show it
// under a failed scene's images: the trace of the framed region's centre, its findings,
// the likely cause they name, and (the grader's report) the reference solution's trace of
// the same pixel beside it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "ZoomRegion.h"
#include "core/Language.h"

struct TraceFinding
{
    std::string m_Kind; // a stable kind: "missed_hit", "self_shadow", ... (docs/pixel-trace.md)
    std::string m_Message;
};

struct ReportTrace
{
    bool m_Present = false; // false: nothing traced (m_Error may say why)
    int m_X = 0, m_Y = 0;
    std::vector<TraceFinding> m_Findings;
    std::string m_Text;  // the whole trace, as the raytracer wrote it
    std::string m_Error; // why there is no trace, when one was asked for
};

// The pixel a report traces: the centre of the framed region. False when there is none.
bool tracedPixel(const ZoomRegion &zoom, int &x, int &y);

// The raytracer's arguments after the scene for the trace of (x, y) written to file:
// --pixel X,Y [--json] -o file.
std::vector<std::string> traceArguments(int x, int y, bool json, const std::string &file);

// The trace from the two files the raytracer wrote (traceArguments, text and JSON).
// False with the reason in error when they cannot be read or are not a trace.
bool readReportTrace(const std::string &textFile, const std::string &jsonFile, ReportTrace &trace, std::string &error);

// Runs raytracer on scene to trace (x, y), in lang, into folder/<stem>.trace.txt and .json.
ReportTrace runPixelTrace(const std::string &raytracer, const std::string &scene, int x, int y,
                          const std::filesystem::path &folder, const std::string &stem, Lang lang);

// The likely causes the trace's findings name, one line per kind found, in lang ("shadow
// acne: the surface shadows itself — see shadowHit's tmin"); "" when there is no finding.
std::string likelyCauses(const ReportTrace &trace, Lang lang);

// The index of the first line where a and b differ (a line past the shorter one counts
// as different); a.size() lines when they are the same text.
std::size_t firstDifferingLine(const std::vector<std::string> &a, const std::vector<std::string> &b);
