#include "SimilarityReport.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "Report.h"
#include "core/AtomicWrite.h"
#include "Csv.h"

namespace similarity {

namespace {

void write(const std::string &path, const std::string &text)
{
    std::string error;
    if (!writeTextFileAtomically(path, text, error))
        throw std::runtime_error("cannot write " + path + ": " + error);
}

std::vector<std::string> lines(const std::string &text)
{
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        out.push_back(line);
    return out;
}

bool within(const std::vector<std::pair<int, int>> &ranges, int row)
{
    return std::any_of(ranges.begin(), ranges.end(), [&](const auto &r) { return r.first <= row && row <= r.second; });
}

// One side of a pair: its lines, each marked as a piece's heading, matching, the
// template's or the student's own.
std::string codeColumn(const Entry &entry, const std::vector<std::pair<int, int>> &matched)
{
    std::string html = "<pre class=\"code\">";
    const std::vector<std::string> rows = lines(entry.m_Source);
    for (int i = 0; i < static_cast<int>(rows.size()); i++) {
        const bool heading = rows[i].rfind("// ", 0) == 0 && rows[i].find(".cpp: ") != std::string::npos;
        const char *cls = heading                           ? "piece"
                          : within(matched, i)              ? "match"
                          : within(entry.m_TemplateRows, i) ? "template"
                                                            : "own";
        html += "<span class=\"" + std::string(cls) + "\">" + htmlEscape(rows[i].empty() ? " " : rows[i]) + "</span>";
    }
    return html + "</pre>";
}

const char *const kStyle = R"(
body { font-family: "Segoe UI", "Helvetica Neue", Arial, var(--ja), sans-serif; margin: 24px; color: #222; }
pre, code { font-family: Consolas, Menlo, "DejaVu Sans Mono", "Noto Sans Mono CJK JP", var(--ja), monospace; }
table.pairs { border-collapse: collapse; margin-bottom: 16px; }
table.pairs td, table.pairs th { border: 1px solid #ccc; padding: 2px 8px; text-align: left; }
.side { display: flex; gap: 12px; }
.side > div { flex: 1 1 0; min-width: 0; }
pre.code { font-size: 12px; overflow-x: auto; border: 1px solid #ddd; padding: 4px; margin: 0; }
pre.code span { display: block; }
.match { background: #ffe08a; }
.template { color: #aaa; }
.piece { color: #06c; font-weight: bold; }
.note { color: #555; }
)";

} // namespace

std::string similarityText(double similarity)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", similarity);
    return buf;
}

void writeSimilarityCsv(const std::string &path, const Outcome &outcome)
{
    std::ostringstream csv;
    csv << "first,second,similarity,longest_fragment,overlap,first_covered,second_covered,first_total,second_total\n";
    for (const Pair &p : outcome.m_Pairs)
        csv << csvField(outcome.m_Entries[p.m_First].m_Name) << "," << csvField(outcome.m_Entries[p.m_Second].m_Name)
            << "," << similarityText(p.m_Similarity) << "," << p.m_Longest << "," << p.m_Overlap << ","
            << p.m_FirstCovered << "," << p.m_SecondCovered << "," << p.m_FirstTotal << "," << p.m_SecondTotal << "\n";
    write(path, csv.str());
}

void writeSimilarityHtml(const std::string &path, const Outcome &outcome, int topPairs)
{
    std::string style = kStyle;
    style = ":root { --ja: " + std::string(kJapaneseFonts) + "; }" + style;
    std::string html = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
                       "<title>Similarity / 類似度</title><style>" +
                       style + "</style></head><body>\n<h1>Similarity <span lang=\"ja\">類似度</span></h1>\n";
    html += "<p class=\"note\">Only what students wrote in the assignment regions is compared; the skeleton's "
            "lines (grey) never count. A high score is a question to ask, not a verdict.<br><span lang=\"ja\">"
            "比べるのは課題の領域に学生が書いたコードだけです。スケルトンの行 (灰色) は数えません。"
            "類似度が高いことは確かめるきっかけであって、判定ではありません。</span></p>\n"
            "<p class=\"note\"><span class=\"match\">code the two share</span> <span class=\"match\" lang=\"ja\">"
            "2 人に共通のコード</span> · <span class=\"template\">the skeleton's, not counted</span> <span "
            "class=\"template\" lang=\"ja\">スケルトンのもの (数えない)</span></p>\n";
    html += "<table class=\"pairs\"><tr><th>#</th><th>first <span lang=\"ja\">1 人目</span></th>"
            "<th>second <span lang=\"ja\">2 人目</span></th><th>similarity <span lang=\"ja\">類似度</span></th>"
            "<th>longest fragment <span lang=\"ja\">最長の一致</span></th></tr>\n";
    const std::size_t shown = std::min(outcome.m_Pairs.size(), static_cast<std::size_t>(std::max(0, topPairs)));
    for (std::size_t i = 0; i < shown; i++) {
        const Pair &p = outcome.m_Pairs[i];
        html += "<tr><td><a href=\"#pair" + std::to_string(i + 1) + "\">" + std::to_string(i + 1) + "</a></td><td>" +
                htmlEscape(outcome.m_Entries[p.m_First].m_Name) + "</td><td>" +
                htmlEscape(outcome.m_Entries[p.m_Second].m_Name) + "</td><td>" + similarityText(p.m_Similarity) +
                "</td><td>" + std::to_string(p.m_Longest) + "</td></tr>\n";
    }
    html += "</table>\n";
    for (const std::string &n : outcome.m_NotCompared)
        html += "<p class=\"note\">not compared <span lang=\"ja\">比較できず</span>: " + htmlEscape(n) + "</p>\n";
    for (std::size_t i = 0; i < shown; i++) {
        const Pair &p = outcome.m_Pairs[i];
        std::vector<std::pair<int, int>> first, second;
        for (const Pair::Fragment &f : p.m_Fragments) {
            first.emplace_back(f.m_FirstBegin, f.m_FirstEnd);
            second.emplace_back(f.m_SecondBegin, f.m_SecondEnd);
        }
        const Entry &a = outcome.m_Entries[p.m_First], &b = outcome.m_Entries[p.m_Second];
        html += "<h2 id=\"pair" + std::to_string(i + 1) + "\">" + std::to_string(i + 1) + ". " + htmlEscape(a.m_Name) +
                " &amp; " + htmlEscape(b.m_Name) + ": " + similarityText(p.m_Similarity) + "</h2>\n";
        html += "<div class=\"side\"><div>" + codeColumn(a, first) + "</div><div>" + codeColumn(b, second) +
                "</div></div>\n";
    }
    html += "</body></html>\n";
    write(path, html);
}

} // namespace similarity
