#include "Report.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "Phrases.h"
#include "core/AtomicWrite.h"

namespace {

constexpr size_t kMaxOutputBytes = 64 * 1024;
const char *const kReplacement = "\xEF\xBF\xBD"; // U+FFFD

// The length of the valid UTF-8 sequence starting at text[i], or 0 when it is not valid
// (bad lead byte, missing continuation, overlong form, surrogate, beyond U+10FFFF).
size_t validSequenceLength(const std::string &text, size_t i)
{
    const auto byte = [&text](size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byte(i);
    size_t length;
    unsigned codePoint;
    if (lead < 0x80)
        return 1;
    if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2;
        codePoint = lead & 0x1Fu;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3;
        codePoint = lead & 0x0Fu;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4;
        codePoint = lead & 0x07u;
    } else {
        return 0;
    }
    if (i + length > text.size())
        return 0;
    for (size_t k = 1; k < length; k++) {
        if ((byte(i + k) & 0xC0) != 0x80)
            return 0;
        codePoint = (codePoint << 6) | (byte(i + k) & 0x3Fu);
    }
    const bool overlong = (length == 3 && codePoint < 0x800) || (length == 4 && codePoint < 0x10000);
    const bool surrogate = codePoint >= 0xD800 && codePoint <= 0xDFFF;
    if (overlong || surrogate || codePoint > 0x10FFFF)
        return 0;
    return length;
}

// Cuts text to at most maxBytes without splitting a UTF-8 sequence, and says so.
std::string truncated(const std::string &text, size_t maxBytes, Lang lang)
{
    if (text.size() <= maxBytes)
        return text;
    size_t cut = maxBytes;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80)
        cut--;
    return text.substr(0, cut) + "\n" + phrase(Phrase::MoreBytes, lang, {{"count", std::to_string(text.size() - cut)}});
}

// A score or percentage for people: up to two decimals, no trailing zeros.
std::string number(double value)
{
    if (!std::isfinite(value))
        return value > 0 ? "inf" : value < 0 ? "-inf" : "nan";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.2f", value);
    std::string text = buffer;
    while (text.back() == '0')
        text.pop_back();
    if (text.back() == '.')
        text.pop_back();
    return text == "-0" ? "0" : text;
}

std::string percent(double value)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.3g", value);
    return std::string(buffer) + " %";
}

// A CSS class from a fixed list, never from the text itself: anything but a pass, a
// warning or information ("failed", "FAILURE", "SIZE MISMATCH", "NOT BUILT", ...) shows
// as a failure.
const char *statusClass(const std::string &status)
{
    if (status == "passed" || status == "PASS")
        return "pass";
    if (status == "WARNING")
        return "warn";
    if (status.empty() || status == "info")
        return "other";
    return "fail";
}

// A relative file path as a URL path: bytes other than letters, digits, '-', '.', '_',
// '~' and '/' are percent-encoded, so that '#', '?', '%' or spaces in a name still work.
std::string urlPath(const std::string &path)
{
    static const char hex[] = "0123456789ABCDEF";
    std::string url;
    for (const char ch : path) {
        const unsigned char c = static_cast<unsigned char>(ch);
        const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                           c == '.' || c == '_' || c == '~' || c == '/';
        if (plain) {
            url += ch;
        } else {
            url += '%';
            url += hex[c >> 4];
            url += hex[c & 15];
        }
    }
    return url;
}

// Text without line breaks for a table cell or a heading.
std::string oneLine(std::string text)
{
    for (char &c : text)
        if (c == '\n' || c == '\r')
            c = ' ';
    return text;
}

bool startsWith(const std::string &text, const char *prefix) { return text.rfind(prefix, 0) == 0; }

// The part of a test's name before the first '/': "hidden_mesh_hit/Nearest" is in the
// suite "hidden_mesh_hit", "build" in its own.
std::string suiteOf(const std::string &name) { return name.substr(0, name.find('/')); }

// A fragment identifier made only of letters, digits, '-' and '_'.
std::string anchor(const char *prefix, const std::string &name)
{
    std::string id = prefix;
    for (const char c : name)
        id += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
    return id;
}

// A percentage of a length, for inline CSS.
std::string cssPercent(double part, double whole)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.4f%%", whole > 0 ? 100 * part / whole : 0.0);
    return buffer;
}

const char *const kStyle = R"(
:root { --ja: JAPANESE_FONTS; }
body { font-family: "Segoe UI", "Helvetica Neue", Arial, var(--ja), sans-serif; margin: 24px; color: #222; line-height: 1.45; }
pre, code { font-family: Consolas, Menlo, "DejaVu Sans Mono", "Noto Sans Mono CJK JP", var(--ja), monospace; }
h1 { margin: 0 0 0.2em 0; }
h2 { margin: 1.4em 0 0.4em 0; border-bottom: 2px solid #ddd; }
h3 { margin: 1em 0 0.3em 0; }
.summary { font-size: 1.2em; }
.sandbox { color: #555; white-space: pre-wrap; }
table { border-collapse: collapse; margin: 0.5em 0 1em 0; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.7em; text-align: left; vertical-align: top; }
th { background: #f0f0f0; }
td.num, th.num { text-align: right; white-space: nowrap; }
.pass { color: #176f2c; font-weight: bold; }
.warn { color: #8a6d00; font-weight: bold; }
.fail { color: #b00020; font-weight: bold; }
.other { color: #444; font-weight: bold; }
details.test { border: 1px solid #ddd; border-left: 6px solid #999; margin: 0 0 4px 0; background: #fff; }
details.test.is-pass { border-left-color: #2e9e4a; }
details.test.is-warn { border-left-color: #c9a100; }
details.test.is-fail { border-left-color: #c62828; }
details.test > summary { display: flex; gap: 1em; align-items: baseline; padding: 0.3em 0.6em; cursor: pointer; }
details.test > summary::before { content: "\25B8"; color: #777; }
details.test[open] > summary::before { content: "\25BE"; }
details.test > summary::-webkit-details-marker { display: none; }
summary .name { flex: 1 1 auto; overflow-wrap: anywhere; }
summary .status { flex: 0 0 6em; }
summary .score { flex: 0 0 6em; text-align: right; white-space: nowrap; }
.feedback { display: block; white-space: pre-wrap; overflow-wrap: anywhere; background: #f7f7f7; margin: 0; padding: 0.5em 0.8em; border-top: 1px solid #e4e4e4; max-height: 70vh; overflow: auto; font-size: 0.9em; }
.nooutput { margin: 0; padding: 0.3em 0.8em; color: #777; border-top: 1px solid #e4e4e4; }
section.scene { border-top: 1px solid #ccc; padding-top: 0.5em; margin-top: 1em; }
.images, .zooms { display: grid; grid-template-columns: repeat(3, minmax(0, 1fr)); gap: 12px; }
figure { margin: 0; min-width: 0; }
.frame { position: relative; line-height: 0; }
.frame img, .zoom img { image-rendering: pixelated; }
.frame img { display: block; width: 100%; height: auto; border: 1px solid #999; box-sizing: border-box; }
.mark { position: absolute; outline: 2px solid #00c8ff; box-shadow: 0 0 0 1px #000; pointer-events: none; }
.zoom { position: relative; overflow: hidden; border: 1px solid #999; box-sizing: border-box; }
.zoom img { position: absolute; display: block; max-width: none; height: auto; }
.zoomnote { margin: 0.6em 0 0.3em 0; color: #444; font-size: 0.9em; }
figcaption { text-align: center; font-size: 0.9em; margin-top: 0.2em; }
.noimage { aspect-ratio: 1; border: 1px dashed #999; display: flex; align-items: center; justify-content: center; color: #777; }
table.numbers { margin-top: 0.6em; }
.trace { margin: 0.8em 0 0 0; }
.trace h4 { margin: 0 0 0.3em 0; }
.trace ul { margin: 0.2em 0 0.5em 0; }
.trace .causes { background: #fff4e5; border-left: 4px solid #e08a00; padding: 0.3em 0.8em; white-space: pre-wrap; margin: 0.3em 0; }
.traces { display: grid; grid-template-columns: repeat(auto-fit, minmax(0, 1fr)); gap: 12px; }
.traces pre { white-space: pre-wrap; overflow-wrap: anywhere; background: #f7f7f7; margin: 0; padding: 0.5em 0.8em; max-height: 50vh; overflow: auto; font-size: 0.8em; }
.traces mark { background: #ffe082; }
.legend span.swatch { display: inline-block; width: 1em; height: 1em; border: 1px solid #777; vertical-align: middle; }
)";

std::string style()
{
    std::string css = kStyle;
    const std::string placeholder = "JAPANESE_FONTS";
    css.replace(css.find(placeholder), placeholder.size(), kJapaneseFonts);
    return css;
}

void appendFigure(std::string &html, const std::string &path, const std::string &caption, const ZoomRegion &zoom,
                  Lang lang)
{
    html += "<figure>";
    if (path.empty()) {
        html += "<div class=\"noimage\">" + phrase(Phrase::NoImage, lang) + "</div>";
    } else {
        html += "<div class=\"frame\"><img class=\"full\" src=\"" + htmlEscape(urlPath(path)) + "\" alt=\"" +
                htmlEscape(path) + "\">";
        if (zoom.valid())
            html += "<div class=\"mark\" style=\"left:" + cssPercent(zoom.m_X, zoom.m_ImageWidth) +
                    ";top:" + cssPercent(zoom.m_Y, zoom.m_ImageHeight) +
                    ";width:" + cssPercent(zoom.m_Width, zoom.m_ImageWidth) +
                    ";height:" + cssPercent(zoom.m_Height, zoom.m_ImageHeight) + "\"></div>";
        html += "</div>";
    }
    html += "<figcaption>" + caption + "</figcaption></figure>\n";
}

// The zoom's square of one image: the whole image scaled so that the region fills the box.
void appendZoom(std::string &html, const std::string &path, const ZoomRegion &zoom)
{
    html += "<div class=\"zoom\" style=\"aspect-ratio:" + std::to_string(zoom.m_Width) + "/" +
            std::to_string(zoom.m_Height) + "\">";
    if (!path.empty())
        html += "<img src=\"" + htmlEscape(urlPath(path)) +
                "\" alt=\"\" style=\"width:" + cssPercent(zoom.m_ImageWidth, zoom.m_Width) + ";left:-" +
                cssPercent(zoom.m_X, zoom.m_Width) + ";top:-" + cssPercent(zoom.m_Y, zoom.m_Height) + "\">";
    html += "</div>\n";
}

struct SuiteTally
{
    std::string m_Name;
    int m_Passed = 0, m_Failed = 0, m_Other = 0;
    double m_Score = 0, m_MaxScore = 0;
};

// The suites in the order their first test comes.
std::vector<SuiteTally> suites(const std::vector<ReportTestRow> &tests)
{
    std::vector<SuiteTally> out;
    for (const ReportTestRow &t : tests) {
        const std::string name = suiteOf(t.m_Name);
        auto it = std::find_if(out.begin(), out.end(), [&](const SuiteTally &s) { return s.m_Name == name; });
        if (it == out.end())
            it = out.insert(out.end(), SuiteTally{name});
        const std::string c = statusClass(t.m_Status);
        (c == "pass" || c == "warn" ? it->m_Passed : c == "fail" ? it->m_Failed : it->m_Other)++;
        it->m_Score += t.m_Score;
        it->m_MaxScore += t.m_MaxScore;
    }
    return out;
}

// The score column's heading, and a cell of it: only in a grading report.
std::string scoreHeading(const ReportData &data, const char *cellClass)
{
    return data.m_Kind == ReportKind::Grading
               ? "<th" + std::string(cellClass) + ">" + phrase(Phrase::ScoreLabel, data.m_Lang) + "</th>"
               : "";
}

std::string scoreCell(const ReportData &data, double score, double maxScore)
{
    return data.m_Kind == ReportKind::Grading
               ? "<td class=\"num\">" + number(score) + " / " + number(maxScore) + "</td>"
               : "";
}

void appendSummary(std::string &html, const ReportData &data)
{
    const Lang lang = data.m_Lang;
    const std::vector<SuiteTally> all = suites(data.m_Tests);
    html += "<h2>" + phrase(Phrase::SummaryHeading, lang) + "</h2>\n<table class=\"suites\">\n<tr><th>" +
            phrase(Phrase::SuiteColumn, lang) + "</th><th class=\"num\">" + phrase(Phrase::TestsColumn, lang) +
            "</th><th class=\"num\">" + phrase(Phrase::PassedColumn, lang) + "</th><th class=\"num\">" +
            phrase(Phrase::FailedColumn, lang) + "</th>" + scoreHeading(data, " class=\"num\"") + "</tr>\n";
    for (const SuiteTally &s : all) {
        if (s.m_Passed + s.m_Failed == 0)
            continue; // only information, nothing graded
        html += "<tr><td><a href=\"#" + anchor("suite-", s.m_Name) + "\">" + htmlEscape(s.m_Name) +
                "</a></td><td class=\"num\">" + std::to_string(s.m_Passed + s.m_Failed) +
                "</td><td class=\"num pass\">" + std::to_string(s.m_Passed) + "</td><td class=\"num" +
                (s.m_Failed > 0 ? " fail" : "") + "\">" + std::to_string(s.m_Failed) + "</td>" +
                scoreCell(data, s.m_Score, s.m_MaxScore) + "</tr>\n";
    }
    html += "</table>\n";
}

void appendTest(std::string &html, const ReportTestRow &t, const std::string &suite, Lang lang)
{
    const std::string c = statusClass(t.m_Status);
    const bool inSuite = t.m_Name.size() > suite.size() && t.m_Name.compare(0, suite.size() + 1, suite + "/") == 0;
    html += "<details class=\"test is-" + c + "\"" + (c == "fail" ? " open" : "") + "><summary><span class=\"name\">" +
            htmlEscape(inSuite ? t.m_Name.substr(suite.size() + 1) : t.m_Name) + "</span><span class=\"status " + c +
            "\">" + htmlEscape(oneLine(t.m_StatusShown.empty() ? t.m_Status : t.m_StatusShown)) +
            "</span><span class=\"score\">";
    if (t.m_MaxScore > 0 || t.m_Score != 0)
        html += number(t.m_Score) + " / " + number(t.m_MaxScore);
    html += "</span></summary>";
    const std::string text = withoutAssertionText(t.m_Output);
    if (text.empty())
        html += "<p class=\"nooutput\">" + phrase(Phrase::NoOutput, lang) + "</p>";
    else
        html += "<pre class=\"feedback\">" + htmlEscape(truncated(text, kMaxOutputBytes, lang)) + "</pre>";
    html += "</details>\n";
}

void appendTests(std::string &html, const std::vector<ReportTestRow> &tests, ReportKind kind, Lang lang)
{
    html += "<h2>" + phrase(kind == ReportKind::Grading ? Phrase::TestsHeading : Phrase::PublicTestsHeading, lang) +
            "</h2>\n";
    if (tests.empty()) {
        html += "<p>" + phrase(Phrase::NoTests, lang) + "</p>\n";
        return;
    }
    for (const SuiteTally &s : suites(tests)) {
        html += "<section class=\"suite\" id=\"" + anchor("suite-", s.m_Name) + "\">\n<h3>" + htmlEscape(s.m_Name);
        if (s.m_MaxScore > 0)
            html += " — " + number(s.m_Score) + " / " + number(s.m_MaxScore);
        html += "</h3>\n";
        for (const ReportTestRow &t : tests)
            if (suiteOf(t.m_Name) == s.m_Name)
                appendTest(html, t, s.m_Name, lang);
        html += "</section>\n";
    }
}

std::vector<std::string> linesOf(const std::string &text)
{
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    return lines;
}

// One trace's text as a <pre>, line `marked` highlighted (none when past the end).
std::string tracePre(const std::vector<std::string> &lines, std::size_t marked, Lang lang)
{
    std::string text;
    for (std::size_t i = 0; i < lines.size(); i++) {
        const std::string line = htmlEscape(lines[i]);
        text += (i == marked ? "<mark>" + line + "</mark>" : line) + "\n";
    }
    return "<pre>" + truncated(text, kMaxOutputBytes, lang) + "</pre>";
}

// Under a failed scene's images: the pixel trace's findings and likely causes, then the
// whole trace folded (the grader's report: beside the reference solution's, the first
// differing line marked in both).
void appendTrace(std::string &html, const ReportImageRow &img, ReportKind kind, Lang lang)
{
    const ReportTrace &t = img.m_Trace;
    if (!t.m_Present) {
        if (!t.m_Error.empty())
            html += "<p class=\"trace\">" + htmlEscape(phrase(Phrase::TraceFailed, lang, {{"error", t.m_Error}})) +
                    "</p>\n";
        return;
    }
    html +=
        "<div class=\"trace\">\n<h4>" +
        htmlEscape(phrase(Phrase::TraceHeading, lang, {{"x", std::to_string(t.m_X)}, {"y", std::to_string(t.m_Y)}})) +
        "</h4>\n";
    const std::string causes = likelyCauses(t, lang);
    if (!causes.empty())
        html += "<div class=\"causes\"><b>" + phrase(Phrase::TraceLikelyCause, lang) + "</b>\n" + htmlEscape(causes) +
                "</div>\n";
    if (t.m_Findings.empty())
        html += "<p>" + htmlEscape(phrase(Phrase::TraceNoFindings, lang)) + "</p>\n";
    else {
        html += "<ul>\n";
        for (const TraceFinding &f : t.m_Findings)
            html += "<li><code>" + htmlEscape(f.m_Kind) + "</code> " + htmlEscape(f.m_Message) + "</li>\n";
        html += "</ul>\n";
    }
    const std::vector<std::string> yours = linesOf(t.m_Text);
    const bool beside = kind == ReportKind::Grading && img.m_ReferenceTrace.m_Present;
    const std::vector<std::string> reference = beside ? linesOf(img.m_ReferenceTrace.m_Text) : yours;
    const std::size_t marked = beside ? firstDifferingLine(yours, reference) : yours.size();
    html += "<details><summary>" + phrase(Phrase::TraceWhole, lang) +
            (beside ? " (" + phrase(Phrase::TraceFirstDifference, lang) + ")" : "") +
            "</summary>\n<div class=\"traces\">\n";
    if (beside)
        html += "<div><b>" + phrase(Phrase::TraceYours, lang) + "</b>" + tracePre(yours, marked, lang) +
                "</div>\n<div><b>" + phrase(Phrase::TraceReference, lang) + "</b>" + tracePre(reference, marked, lang) +
                "</div>\n";
    else
        html += "<div>" + tracePre(yours, marked, lang) + "</div>\n";
    html += "</div>\n</details>\n</div>\n";
}

void appendImages(std::string &html, const ReportData &data)
{
    const std::vector<ReportImageRow> &images = data.m_Images;
    const Lang lang = data.m_Lang;
    html += "<h2>" + phrase(Phrase::ImagesHeading, lang) + "</h2>\n";
    if (images.empty()) {
        html += "<p>" + phrase(Phrase::NoImages, lang) + "</p>\n";
        return;
    }
    html += "<p class=\"legend\">" + phrase(Phrase::HeatMap, lang) + ": " +
            "<span class=\"swatch\" style=\"background:#000\"></span> " + phrase(Phrase::HeatMapEqual, lang) +
            " &nbsp; <span class=\"swatch\" style=\"background:#0000ff\"></span> " +
            "<span class=\"swatch\" style=\"background:#ffff00\"></span> " +
            "<span class=\"swatch\" style=\"background:#ff0000\"></span> " + phrase(Phrase::HeatMapSteps, lang) +
            " &nbsp; <span class=\"swatch\" style=\"background:#606060\"></span> " +
            phrase(Phrase::HeatMapForgiven, lang) + "</p>\n";
    for (const ReportImageRow &img : images) {
        const ZoomRegion &zoom = img.m_Zoom;
        const std::string verdict =
            htmlEscape(oneLine(img.m_VerdictShown.empty() ? img.m_Verdict : img.m_VerdictShown));
        html += "<section class=\"scene\" id=\"" + anchor("scene-", img.m_Scene) + "\">\n<h3>" +
                htmlEscape(img.m_Scene) + " — <span class=\"" + statusClass(img.m_Verdict) + "\">" + verdict +
                "</span></h3>\n";
        html += "<div class=\"images\">\n";
        appendFigure(html, img.m_RefPng, phrase(Phrase::ReferenceCaption, lang), zoom, lang);
        appendFigure(
            html, img.m_TestPng,
            phrase(data.m_Kind == ReportKind::Grading ? Phrase::SubmissionCaption : Phrase::YoursCaption, lang), zoom,
            lang);
        appendFigure(html, img.m_DiffPng, phrase(Phrase::DifferenceCaption, lang), zoom, lang);
        html += "</div>\n";
        if (zoom.valid()) {
            const std::string where = std::to_string(zoom.m_Width) + "×" + std::to_string(zoom.m_Height) + " px (" +
                                      std::to_string(zoom.m_X) + ", " + std::to_string(zoom.m_Y) + ")";
            html += "<p class=\"zoomnote\">" + phrase(Phrase::Enlarged, lang, {{"where", where}}) +
                    "</p>\n<div class=\"zooms\">\n";
            for (const std::string *path : {&img.m_RefPng, &img.m_TestPng, &img.m_DiffPng})
                appendZoom(html, *path, zoom);
            html += "</div>\n";
        }
        html += "<table class=\"numbers\">\n<tr><th>" + phrase(Phrase::FailingPixelsColumn, lang) + "</th><th>" +
                phrase(Phrase::ForgivenPixelsColumn, lang) + "</th><th>" + phrase(Phrase::MaxErrorColumn, lang) +
                "</th><th>" + phrase(Phrase::VerdictColumn, lang) + "</th>" + scoreHeading(data, "") + "</tr>\n";
        html += "<tr><td class=\"num\">" + percent(img.m_FailingPercent) + "</td><td class=\"num\">" +
                std::to_string(img.m_ForgivenPixels) + "</td><td class=\"num\">" + number(img.m_MaxError * 100) +
                " %</td><td class=\"" + statusClass(img.m_Verdict) + "\">" + verdict + "</td>" +
                scoreCell(data, img.m_Score, img.m_MaxScore) + "</tr>\n";
        html += "</table>\n";
        if (!img.m_Message.empty())
            html +=
                "<pre class=\"feedback\">" + htmlEscape(truncated(img.m_Message, kMaxOutputBytes, lang)) + "</pre>\n";
        appendTrace(html, img, data.m_Kind, lang);
        html += "</section>\n";
    }
}

// The lines GoogleTest writes for a failed assertion, before the message given with <<.
// Returns how many lines from `first` belong to one such block (0: none starts there).
size_t assertionLines(const std::vector<std::string> &lines, size_t first)
{
    const std::string &head = lines[first];
    size_t n = 1;
    const auto indented = [&](size_t i) { return i < lines.size() && startsWith(lines[i], "  "); };
    if (head == "Failed")
        return 1;
    if (head == "Expected equality of these values:" || startsWith(head, "Expected: ") ||
        startsWith(head, "Value of: ")) {
        while (first + n < lines.size() && (indented(first + n) || startsWith(lines[first + n], "Expected: ") ||
                                            startsWith(lines[first + n], "Which is: ")))
            n++;
        return n;
    }
    if (startsWith(head, "The difference between ") && head.find(", where") != std::string::npos) {
        while (first + n < lines.size()) {
            const std::string &line = lines[first + n++];
            if (line.find(" evaluates to ") != std::string::npos && !line.empty() && line.back() == '.')
                break;
        }
        return n;
    }
    return 0;
}

} // namespace

std::string htmlEscape(const std::string &text)
{
    std::string out;
    out.reserve(text.size() + text.size() / 8);
    for (size_t i = 0; i < text.size();) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        const size_t length = validSequenceLength(text, i);
        if (length == 0) {
            out += kReplacement;
            i++;
            continue;
        }
        if (length > 1) {
            out.append(text, i, length);
            i += length;
            continue;
        }
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&#39;";
            break;
        case '\t':
        case '\n':
        case '\r':
            out += char(c);
            break;
        default:
            if (c < 0x20 || c == 0x7F)
                out += kReplacement;
            else
                out += char(c);
        }
        i++;
    }
    return out;
}

const char *const kJapaneseFonts = "\"Hiragino Sans\", \"Hiragino Kaku Gothic ProN\", \"Yu Gothic UI\", "
                                   "\"Yu Gothic\", YuGothic, Meiryo, \"Noto Sans CJK JP\", \"Noto Sans JP\", "
                                   "\"IPAexGothic\", \"IPAGothic\"";

std::string withoutAssertionText(const std::string &output)
{
    std::vector<std::string> lines;
    std::istringstream in(output);
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    std::string kept;
    for (size_t i = 0; i < lines.size();) {
        const size_t n = assertionLines(lines, i);
        if (n > 0)
            i += n;
        else
            kept += lines[i++] + "\n";
    }
    if (kept.find_first_not_of(" \n") == std::string::npos)
        return output;
    if (!output.empty() && output.back() != '\n')
        kept.pop_back();
    return kept;
}

std::string renderHtmlReport(const ReportData &data)
{
    std::string html;
    const Lang lang = data.m_Lang;
    html += "<!DOCTYPE html>\n<html lang=\"" + std::string(langCode(lang)) + "\">\n<head>\n<meta charset=\"utf-8\">\n";
    html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
    const bool grading = data.m_Kind == ReportKind::Grading;
    const std::string title = phrase(grading ? Phrase::ReportTitle : Phrase::SelfCheckTitle, lang);
    html += "<title>" + title + ": " + htmlEscape(data.m_Submission) + "</title>\n";
    html += "<style>" + style() + "</style>\n</head>\n<body>\n";
    html += "<h1>" + title + "</h1>\n";
    if (grading)
        html += "<p class=\"summary\">" + phrase(Phrase::SubmissionLabel, lang) + ": <b>" +
                htmlEscape(data.m_Submission) + "</b> &nbsp; " + phrase(Phrase::ScoreLabel, lang) + ": <b>" +
                number(data.m_Score) + " / " + number(data.m_MaxScore) + "</b></p>\n";
    else
        html += "<p class=\"summary\"><b>" + htmlEscape(data.m_Headline) + "</b></p>\n";
    if (!data.m_Sandbox.empty())
        html +=
            "<p class=\"sandbox\">" + phrase(Phrase::SandboxLabel, lang) + ": " + htmlEscape(data.m_Sandbox) + "</p>\n";
    appendSummary(html, data);
    appendTests(html, data.m_Tests, data.m_Kind, lang);
    appendImages(html, data);
    html += "</body>\n</html>\n";
    return html;
}

void writeHtmlReport(const std::string &path, const ReportData &data)
{
    ReportData filled = data;
    const size_t slash = path.find_last_of("/\\");
    const std::string folder = slash == std::string::npos ? "" : path.substr(0, slash + 1);
    for (ReportImageRow &img : filled.m_Images) {
        RgbImage heatMap;
        std::string ignored; // no heat map to read: no zoom, the rest of the report stands
        if (!img.m_Zoom.valid() && !img.m_DiffPng.empty() && loadImage(folder + img.m_DiffPng, heatMap, ignored))
            img.m_Zoom = worstRegion(heatMap, zoomSide(heatMap.m_Width, heatMap.m_Height));
    }
    std::string error;
    if (!writeTextFileAtomically(path, renderHtmlReport(filled), error))
        throw std::runtime_error(error);
}
