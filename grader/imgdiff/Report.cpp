#include "Report.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "AtomicWrite.h"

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
std::string truncated(const std::string &text, size_t maxBytes)
{
    if (text.size() <= maxBytes)
        return text;
    size_t cut = maxBytes;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80)
        cut--;
    return text.substr(0, cut) + "\n… (" + std::to_string(text.size() - cut) +
           " more bytes not shown / 以下省略)";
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

// A CSS class from a fixed list, never from the text itself: anything but a pass or a
// warning ("failed", "FAILURE", "SIZE MISMATCH", "NOT BUILT", ...) shows as a failure.
const char *statusClass(const std::string &status)
{
    if (status == "passed" || status == "PASS")
        return "pass";
    if (status == "WARNING")
        return "warn";
    if (status.empty())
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
        const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                           c == '-' || c == '.' || c == '_' || c == '~' || c == '/';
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

// "English / 日本語", the Japanese marked as such.
std::string bilingual(const char *english, const char *japanese)
{
    return std::string(english) + " / <span lang=\"ja\">" + japanese + "</span>";
}

const char *const kStyle = R"(
body { font-family: sans-serif; margin: 1.5em; color: #222; max-width: 1400px; }
h1 { margin-bottom: 0.2em; }
.summary { font-size: 1.2em; }
.sandbox { color: #555; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em 0; }
th, td { border: 1px solid #ccc; padding: 0.3em 0.6em; text-align: left; vertical-align: top; }
th { background: #f0f0f0; }
td.num { text-align: right; white-space: nowrap; }
.pass { color: #176f2c; font-weight: bold; }
.warn { color: #8a6d00; font-weight: bold; }
.fail { color: #b00020; font-weight: bold; }
.other { color: #444; font-weight: bold; }
pre { white-space: pre-wrap; word-break: break-word; background: #f7f7f7; padding: 0.5em; margin: 0.3em 0; max-height: 30em; overflow: auto; }
section.scene { border-top: 1px solid #ccc; padding-top: 0.5em; margin-top: 1em; }
.images { display: flex; flex-wrap: wrap; gap: 1em; }
figure { margin: 0; }
figure img { display: block; max-width: 420px; width: 100%; height: auto; border: 1px solid #999; image-rendering: pixelated; }
figcaption { text-align: center; font-size: 0.9em; margin-top: 0.2em; }
.noimage { width: 256px; height: 256px; border: 1px dashed #999; display: flex; align-items: center; justify-content: center; color: #777; }
.legend span.swatch { display: inline-block; width: 1em; height: 1em; border: 1px solid #777; vertical-align: middle; }
)";

void appendFigure(std::string &html, const std::string &path, const std::string &caption)
{
    html += "<figure>";
    if (path.empty())
        html += "<div class=\"noimage\">" + bilingual("no image", "画像なし") + "</div>";
    else
        html += "<img src=\"" + htmlEscape(urlPath(path)) + "\" alt=\"" + htmlEscape(path) + "\">";
    html += "<figcaption>" + caption + "</figcaption></figure>\n";
}

void appendTests(std::string &html, const std::vector<ReportTestRow> &tests)
{
    html += "<h2>" + bilingual("Tests", "テスト") + "</h2>\n";
    if (tests.empty()) {
        html += "<p>" + bilingual("No tests.", "テストはありません。") + "</p>\n";
        return;
    }
    html += "<table>\n<tr><th>" + bilingual("Test", "テスト") + "</th><th>" + bilingual("Score", "得点") +
            "</th><th>" + bilingual("Status", "結果") + "</th><th>" + bilingual("Output", "出力") + "</th></tr>\n";
    for (const ReportTestRow &t : tests) {
        html += "<tr><td>" + htmlEscape(t.m_Name) + "</td><td class=\"num\">" + number(t.m_Score) + " / " +
                number(t.m_MaxScore) + "</td><td class=\"" + statusClass(t.m_Status) + "\">" +
                htmlEscape(t.m_Status) + "</td><td>";
        if (!t.m_Output.empty())
            html += "<pre>" + htmlEscape(truncated(t.m_Output, kMaxOutputBytes)) + "</pre>";
        html += "</td></tr>\n";
    }
    html += "</table>\n";
}

void appendImages(std::string &html, const std::vector<ReportImageRow> &images)
{
    html += "<h2>" + bilingual("Images", "画像の比較") + "</h2>\n";
    if (images.empty()) {
        html += "<p>" + bilingual("No images.", "画像はありません。") + "</p>\n";
        return;
    }
    html += "<p class=\"legend\">" + bilingual("Heat map", "ヒートマップ") + ": " +
            "<span class=\"swatch\" style=\"background:#000\"></span> " + bilingual("equal", "一致") +
            " &nbsp; <span class=\"swatch\" style=\"background:#0000ff\"></span> " +
            "<span class=\"swatch\" style=\"background:#ffff00\"></span> " +
            "<span class=\"swatch\" style=\"background:#ff0000\"></span> " +
            bilingual("difference 1 %, 11 %, 44 %, 100 %", "差 1 %・11 %・44 %・100 %") +
            " &nbsp; <span class=\"swatch\" style=\"background:#606060\"></span> " +
            bilingual("forgiven silhouette pixel", "許容した輪郭の画素") + "</p>\n";
    for (const ReportImageRow &img : images) {
        html += "<section class=\"scene\">\n<h3>" + htmlEscape(img.m_Scene) + " — <span class=\"" +
                statusClass(img.m_Verdict) + "\">" + htmlEscape(img.m_Verdict) + "</span></h3>\n";
        html += "<div class=\"images\">\n";
        appendFigure(html, img.m_RefPng, bilingual("Reference", "参照画像"));
        appendFigure(html, img.m_TestPng, bilingual("Submission", "提出された画像"));
        appendFigure(html, img.m_DiffPng, bilingual("Difference", "差分"));
        html += "</div>\n<table>\n";
        html += "<tr><th>" + bilingual("Failing pixels", "不一致の画素") + "</th><td class=\"num\">" +
                percent(img.m_FailingPercent) + "</td></tr>\n";
        html += "<tr><th>" + bilingual("Forgiven pixels", "許容した画素") + "</th><td class=\"num\">" +
                std::to_string(img.m_ForgivenPixels) + "</td></tr>\n";
        html += "<tr><th>" + bilingual("Max error", "最大誤差") + "</th><td class=\"num\">" +
                number(img.m_MaxError * 100) + " %</td></tr>\n";
        html += "<tr><th>" + bilingual("Verdict", "判定") + "</th><td class=\"" + statusClass(img.m_Verdict) +
                "\">" + htmlEscape(img.m_Verdict) + "</td></tr>\n";
        html += "<tr><th>" + bilingual("Score", "得点") + "</th><td class=\"num\">" + number(img.m_Score) +
                " / " + number(img.m_MaxScore) + "</td></tr>\n";
        html += "</table>\n";
        if (!img.m_Message.empty())
            html += "<pre>" + htmlEscape(truncated(img.m_Message, kMaxOutputBytes)) + "</pre>\n";
        html += "</section>\n";
    }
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

std::string renderHtmlReport(const ReportData &data)
{
    std::string html;
    html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
    html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
    html += "<title>Grading report / 採点レポート: " + htmlEscape(data.m_Submission) + "</title>\n";
    html += "<style>" + std::string(kStyle) + "</style>\n</head>\n<body>\n";
    html += "<h1>" + bilingual("Grading report", "採点レポート") + "</h1>\n";
    html += "<p class=\"summary\">" + bilingual("Submission", "提出物") + ": <b>" + htmlEscape(data.m_Submission) +
            "</b> &nbsp; " + bilingual("Score", "得点") + ": <b>" + number(data.m_Score) + " / " +
            number(data.m_MaxScore) + "</b></p>\n";
    if (!data.m_Sandbox.empty())
        html += "<p class=\"sandbox\">" + bilingual("Sandbox", "サンドボックス") + ": " +
                htmlEscape(data.m_Sandbox) + "</p>\n";
    appendTests(html, data.m_Tests);
    appendImages(html, data.m_Images);
    html += "</body>\n</html>\n";
    return html;
}

void writeHtmlReport(const std::string &path, const ReportData &data)
{
    std::string error;
    if (!writeTextFileAtomically(path, renderHtmlReport(data), error))
        throw std::runtime_error(error);
}
