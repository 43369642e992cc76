#include "ClassReport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "Messages.h"
#include "Report.h"

using nlohmann::json;

namespace {

// ------------------------------------------------------------------ finding diagnoses

// The longest piece of pattern between its {placeholders}: what any text made from the
// pattern holds, whatever the values.
std::string fixedPart(const std::string &pattern)
{
    std::string best, piece;
    for (std::size_t i = 0; i <= pattern.size(); i++) {
        if (i == pattern.size() || pattern[i] == '{' || pattern[i] == '\n') {
            if (piece.size() > best.size())
                best = piece;
            piece.clear();
            if (i < pattern.size() && pattern[i] == '{')
                i = std::min(pattern.find('}', i), pattern.size() - 1);
        } else {
            piece += pattern[i];
        }
    }
    return best;
}

// The diagnoses' fixed parts in both languages, by index into diagnosisPatterns().
const std::vector<std::pair<std::string, std::string>> &fingerprints()
{
    static const std::vector<std::pair<std::string, std::string>> prints = [] {
        std::vector<std::pair<std::string, std::string>> p;
        for (const Text &t : diagnosisPatterns())
            p.emplace_back(fixedPart(t.m_En), fixedPart(t.m_Ja));
        return p;
    }();
    return prints;
}

// Whether text holds part (never an empty or missing one).
bool holds(const std::string &text, const char *part) { return part && *part && text.find(part) != std::string::npos; }

// ------------------------------------------------------------------ reading results

std::string suiteOf(const std::string &test) { return test.substr(0, test.find('/')); }

std::string firstLine(const std::string &text)
{
    const std::size_t a = text.find_first_not_of(" \n\r\t");
    if (a == std::string::npos)
        return "";
    return text.substr(a, text.find('\n', a) - a);
}

// Signs in a test's feedback that the submission ran out of time (Grade.cpp's words,
// the hidden tests' TimedOut message).
bool ranOutOfTime(const std::string &output)
{
    static const Text kSigns[] = {
        {"did not finish within its limit", "以内に終わりませんでした"},
        {"the time budget was used up", "採点の持ち時間を使い切りました"},
        {hidden::messagePattern(hidden::Kind::TimedOut, Lang::En),
         hidden::messagePattern(hidden::Kind::TimedOut, Lang::Ja)},
    };
    for (const Text &s : kSigns)
        if (holds(output, s.m_En) || holds(output, s.m_Ja))
            return true;
    return false;
}

// The first line of a failed build's log that names an error (else its first line): what
// follows Grade.cpp's "did not build" line, in either language.
std::string buildError(const std::string &output)
{
    static const char *const kDidNotBuild[] = {"The submission did not build:\n", "ビルドできませんでした:\n"};
    std::string log = output;
    for (const char *heading : kDidNotBuild) {
        const std::size_t at = output.find(heading);
        if (at != std::string::npos) {
            log = output.substr(at + std::string(heading).size());
            break;
        }
    }
    std::istringstream lines(log);
    for (std::string line; std::getline(lines, line);)
        if (line.find("error") != std::string::npos)
            return firstLine(line);
    return firstLine(log);
}

// What kept a graded submission from a fair run: nothing in it could be graded, it did
// not build, or it ran out of time; {"", ""} when none. The second is the first line of
// the reason.
std::pair<Text, std::string> trouble(const json &results)
{
    const json extra = results.value("extra_data", json::object());
    if (extra.contains("nothing_to_grade"))
        return {{"nothing to grade", "採点できるものなし"}, firstLine(extra.value("nothing_to_grade", ""))};
    for (const json &t : results.at("tests")) {
        const std::string name = t.value("name", ""), output = t.value("output", "");
        if (name == "build" && t.value("status", "") != "passed")
            return {{"did not build", "ビルドできず"}, buildError(output)};
        if (t.value("status", "") != "passed" && ranOutOfTime(output))
            return {{"ran out of time", "時間切れ"}, name + ": " + firstLine(output)};
    }
    return {{"", ""}, ""};
}

// ------------------------------------------------------------------ writing

std::string bi(const std::string &en, const std::string &ja) { return en + " <span lang=\"ja\">" + ja + "</span>"; }
std::string bi(const Text &t) { return bi(t.m_En, t.m_Ja); }

std::string number(double x, int decimals = 1)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
    return buf;
}

std::string percentOf(long part, long whole) { return whole ? number(100.0 * part / whole, 0) + " %" : "-"; }

// A bar chart of counts as inline SVG: labels under the bars, each count above its bar.
std::string barChart(const std::vector<long> &counts, const std::vector<std::string> &labels, int width, int height,
                     const std::string &title)
{
    const long most = std::max<long>(1, *std::max_element(counts.begin(), counts.end()));
    const double slot = static_cast<double>(width) / counts.size(), top = 16, bottom = 18;
    std::string svg = "<svg class=\"chart\" width=\"" + std::to_string(width) + "\" height=\"" +
                      std::to_string(height) + "\" viewBox=\"0 0 " + std::to_string(width) + " " +
                      std::to_string(height) + "\" role=\"img\"><title>" + htmlEscape(title) + "</title>";
    for (std::size_t i = 0; i < counts.size(); i++) {
        const double h = (height - top - bottom) * counts[i] / most, x = i * slot;
        svg += "<rect class=\"bar\" x=\"" + number(x + 2) + "\" y=\"" + number(height - bottom - h) + "\" width=\"" +
               number(slot - 4) + "\" height=\"" + number(h) + "\" fill=\"#4a7fc1\"/>";
        if (counts[i])
            svg += "<text x=\"" + number(x + slot / 2) + "\" y=\"" + number(height - bottom - h - 3) +
                   "\" text-anchor=\"middle\" font-size=\"11\">" + std::to_string(counts[i]) + "</text>";
        svg += "<text x=\"" + number(x + slot / 2) + "\" y=\"" + number(height - 4) +
               "\" text-anchor=\"middle\" font-size=\"10\">" + htmlEscape(labels[i]) + "</text>";
    }
    return svg + "</svg>";
}

// Ten bins of a share 0..1 (1 falls in the last).
std::vector<long> tenBins(const std::vector<double> &shares)
{
    std::vector<long> bins(10, 0);
    for (double s : shares)
        bins[std::min(9, std::max(0, static_cast<int>(std::floor(s * 10))))]++;
    return bins;
}

std::vector<std::string> tenLabels(double whole)
{
    std::vector<std::string> labels;
    for (int i = 0; i < 10; i++)
        labels.push_back(number(whole * i / 10, 0));
    return labels;
}

void appendDistributions(std::string &html, const ClassReportData &data)
{
    std::vector<double> scores;
    std::map<std::string, std::pair<std::vector<double>, double>> suites; // shares, max
    for (const ClassMember &m : data.m_Members) {
        if (!m.m_Graded)
            continue;
        scores.push_back(m.m_Results.value("score", 0.0) / std::max(1e-9, m.m_Results.value("max_score", 100.0)));
        std::map<std::string, std::pair<double, double>> got;
        for (const json &t : m.m_Results.at("tests"))
            if (t.value("max_score", 0.0) > 0) {
                got[suiteOf(t.value("name", ""))].first += t.value("score", 0.0);
                got[suiteOf(t.value("name", ""))].second += t.value("max_score", 0.0);
            }
        for (const auto &[suite, points] : got) {
            suites[suite].first.push_back(points.first / points.second);
            suites[suite].second = points.second;
        }
    }
    html += "<h2>" + bi("Scores", "得点の分布") + "</h2>\n<div class=\"charts\"><figure>" +
            barChart(tenBins(scores), tenLabels(100), 640, 200, "score histogram") + "<figcaption>" +
            bi("score (bars of 10 points; 100 in the last)", "得点 (10 点刻み、100 点は最後の棒)") +
            "</figcaption></figure></div>\n<h3>" + bi("Per suite", "課題ごと") + "</h3>\n<div class=\"charts\">";
    for (const auto &[suite, v] : suites)
        html += "<figure>" + barChart(tenBins(v.first), tenLabels(v.second), 300, 130, suite) + "<figcaption>" +
                htmlEscape(suite) + " (" + bi("of " + number(v.second), "満点 " + number(v.second)) +
                ")</figcaption></figure>";
    html += "</div>\n";
}

// A pattern as a reader sees it: its {values} as "…".
std::string unfilled(const std::string &pattern)
{
    std::string out;
    for (std::size_t i = 0; i < pattern.size(); i++) {
        if (pattern[i] == '{' && pattern.find('}', i) != std::string::npos) {
            out += "…";
            i = pattern.find('}', i);
        } else {
            out += pattern[i];
        }
    }
    return out;
}

struct TestTally
{
    std::string m_Name;
    long m_Passed = 0, m_Run = 0;
    std::vector<std::string> m_FailedOutputs;
};

std::vector<TestTally> tallyTests(const std::vector<ClassMember> &members)
{
    std::vector<TestTally> tests;
    std::map<std::string, std::size_t> at;
    for (const ClassMember &m : members) {
        if (!m.m_Graded)
            continue;
        for (const json &t : m.m_Results.at("tests")) {
            const std::string name = t.value("name", "");
            if (t.value("max_score", 0.0) <= 0)
                continue;
            if (!at.count(name)) {
                at[name] = tests.size();
                tests.push_back({name, 0, 0, {}});
            }
            TestTally &tally = tests[at[name]];
            tally.m_Run++;
            if (t.value("status", "") == "passed")
                tally.m_Passed++;
            else
                tally.m_FailedOutputs.push_back(t.value("output", ""));
        }
    }
    std::stable_sort(tests.begin(), tests.end(), [](const TestTally &a, const TestTally &b) {
        return (a.m_Run - a.m_Passed) * b.m_Run > (b.m_Run - b.m_Passed) * a.m_Run;
    });
    return tests;
}

void appendTests(std::string &html, const ClassReportData &data)
{
    html += "<h2>" + bi("Hidden tests and scenes, most failed first", "隠しテストとシーン (失敗の多い順)") +
            "</h2>\n<table class=\"wide\"><colgroup><col style=\"width: 30%\"><col style=\"width: 9%\"><col "
            "style=\"width: 9%\"><col></colgroup><tr><th>" +
            bi("test or scene", "テスト・シーン") + "</th><th>" + bi("passed", "合格") + "</th><th>" +
            bi("failed", "不合格") + "</th><th>" +
            bi("most frequent diagnosis among the failures", "不合格で最も多かった診断") + "</th></tr>\n";
    for (const TestTally &t : tallyTests(data.m_Members)) {
        const long failed = t.m_Run - t.m_Passed;
        std::string diagnosis;
        const auto [which, count] = mostFrequentDiagnosis(t.m_FailedOutputs);
        if (which >= 0) {
            const Text &p = diagnosisPatterns()[which];
            diagnosis = "<b>" + percentOf(count, failed) + "</b> (" + std::to_string(count) + "/" +
                        std::to_string(failed) + "): " + htmlEscape(unfilled(p.m_En)) + "<br><span lang=\"ja\">" +
                        htmlEscape(unfilled(p.m_Ja)) + "</span>";
        }
        html += "<tr><td class=\"name\">" + htmlEscape(t.m_Name) + "</td><td>" + std::to_string(t.m_Passed) + "/" +
                std::to_string(t.m_Run) + "</td><td>" + percentOf(failed, t.m_Run) + "</td><td class=\"diagnosis\">" +
                diagnosis + "</td></tr>\n";
    }
    html += "</table>\n";
}

void appendTrouble(std::string &html, const ClassReportData &data)
{
    std::string rows;
    for (const ClassMember &m : data.m_Members) {
        if (!m.m_Graded) {
            rows += "<tr><td>" + htmlEscape(m.m_Name) + "</td><td>" + bi("not graded", "採点できず") + "</td><td>" +
                    htmlEscape(firstLine(m.m_Failure)) + "</td></tr>\n";
            continue;
        }
        const auto [what, reason] = trouble(m.m_Results);
        if (*what.m_En)
            rows += "<tr><td><a href=\"" + htmlEscape(m.m_Name) + "/report.html\">" + htmlEscape(m.m_Name) +
                    "</a></td><td>" + bi(what) + "</td><td><code>" + htmlEscape(reason) + "</code></td></tr>\n";
    }
    html += "<h2>" + bi("Did not build, ran out of time, not graded", "ビルドできず・時間切れ・採点できず") + "</h2>\n";
    html += rows.empty()
                ? "<p>" + bi("None.", "ありません。") + "</p>\n"
                : "<table class=\"wide\"><colgroup><col style=\"width: 20%\"><col style=\"width: 15%\">"
                  "<col></colgroup><tr><th>" +
                      bi("submission", "提出") + "</th><th>" + bi("what", "内容") + "</th><th>" +
                      bi("the first line of the reason", "理由の 1 行目") + "</th></tr>\n" + rows + "</table>\n";
}

// The limits of the first graded submission that ran a job, by phase (the part of a job's name
// before its first '/'): how many jobs, and their wall-clock limits.
void appendLimits(std::string &html, const ClassReportData &data)
{
    const auto it = std::find_if(data.m_Members.begin(), data.m_Members.end(), [](const ClassMember &m) {
        return m.m_Graded && m.m_Results.contains("extra_data") && m.m_Results["extra_data"].contains("limits") &&
               !m.m_Results["extra_data"]["limits"].value("jobs", json::array()).empty();
    });
    if (it == data.m_Members.end())
        return;
    const json &limits = it->m_Results["extra_data"]["limits"];
    std::map<std::string, std::pair<double, double>> wall; // phase: least, most
    std::map<std::string, long> jobs;
    for (const json &j : limits.value("jobs", json::array())) {
        const std::string name = j.value("job", "");
        const std::string phase = name.substr(0, name.find('/'));
        const double w = j.value("wall_seconds", 0.0);
        auto &range = wall.emplace(phase, std::make_pair(w, w)).first->second;
        range = {std::min(range.first, w), std::max(range.second, w)};
        jobs[phase]++;
    }
    html += "<h3>" + bi("Limits applied", "適用した制限") + "</h3>\n<p class=\"note\">" +
            htmlEscape(limits.value("references", "")) + "</p>\n<table><tr><th>" + bi("phase", "段階") + "</th><th>" +
            bi("jobs", "ジョブ数") + "</th><th>" + bi("wall-clock limit per job", "ジョブごとの制限時間") +
            "</th></tr>\n";
    for (const auto &[phase, range] : wall)
        html += "<tr><td>" + htmlEscape(phase) + "</td><td>" + std::to_string(jobs[phase]) + "</td><td>" +
                number(range.first) + (range.second > range.first ? "–" + number(range.second) : "") + " s</td></tr>\n";
    html += "</table>\n";
}

// "build.compile 2.1, test 3.4, render 5.0": the time each phase's jobs took
// (results.json's limits.phase_seconds; the two lanes of a grading overlap), or "-".
std::string phaseTimes(const ClassMember &m)
{
    if (!m.m_Graded || !m.m_Results.contains("extra_data") || !m.m_Results["extra_data"].contains("limits"))
        return "-";
    std::string text;
    const json phases = m.m_Results["extra_data"]["limits"].value("phase_seconds", json::object());
    for (const auto &[phase, seconds] : phases.items())
        if (seconds.is_number())
            text += (text.empty() ? "" : ", ") + phase + " " + number(seconds.get<double>());
    return text.empty() ? "-" : text;
}

void appendSlowest(std::string &html, const ClassReportData &data)
{
    std::vector<const ClassMember *> slow;
    for (const ClassMember &m : data.m_Members)
        slow.push_back(&m);
    std::stable_sort(slow.begin(), slow.end(),
                     [](const ClassMember *a, const ClassMember *b) { return a->m_WallSeconds > b->m_WallSeconds; });
    slow.resize(std::min<std::size_t>(slow.size(), 10));
    html += "<h2>" + bi("Slowest gradings", "採点に時間がかかった提出") + "</h2>\n<table><tr><th>" +
            bi("submission", "提出") + "</th><th>" + bi("grading (s)", "採点 (秒)") + "</th><th>" +
            bi("of which timed by the grader (s)", "うち採点器の計測 (秒)") + "</th><th>" +
            bi("time in each phase's jobs (s)", "段階ごとのジョブの時間 (秒)") + "</th></tr>\n";
    for (const ClassMember *m : slow)
        html += "<tr><td>" + htmlEscape(m->m_Name) + "</td><td>" + number(m->m_WallSeconds) + "</td><td>" +
                (m->m_Graded ? number(m->m_Results.value("execution_time", 0.0)) : "-") + "</td><td>" +
                htmlEscape(phaseTimes(*m)) + "</td></tr>\n";
    html += "</table>\n";
    appendLimits(html, data);
}

void appendMembers(std::string &html, const ClassReportData &data)
{
    html += "<h2>" + bi("Every submission", "すべての提出") + "</h2>\n<table><tr><th>" + bi("submission", "提出") +
            "</th><th>" + bi("score", "得点") + "</th></tr>\n";
    for (const ClassMember &m : data.m_Members)
        html += "<tr><td>" +
                (m.m_Graded ? "<a href=\"" + htmlEscape(m.m_Name) + "/report.html\">" + htmlEscape(m.m_Name) + "</a>"
                            : htmlEscape(m.m_Name)) +
                "</td><td>" +
                (m.m_Graded ? number(m.m_Results.value("score", 0.0), 2) : bi("not graded", "採点できず")) +
                "</td></tr>\n";
    html += "</table>\n";
}

void appendSimilarity(std::string &html, const ClassReportData &data)
{
    html += "<h2>" + bi("Most similar pairs", "類似度の高い組") + "</h2>\n<p class=\"note\">" +
            bi("Over the assignment regions only, the skeleton not counting. A high score is a question to ask, "
               "not a verdict.",
               "課題の領域だけを比べ、スケルトンは数えません。類似度が高いことは確かめるきっかけであって、判定では"
               "ありません。") +
            "</p>\n<p>" + htmlEscape(data.m_SimilarityLine) +
            (data.m_HaveSimilarityHtml ? " <a href=\"similarity.html\">similarity.html</a>" : "") + "</p>\n";
    if (data.m_Similar.empty())
        return;
    html += "<table><tr><th>" + bi("first", "1 人目") + "</th><th>" + bi("second", "2 人目") + "</th><th>" +
            bi("similarity", "類似度") + "</th></tr>\n";
    for (std::size_t i = 0; i < std::min<std::size_t>(10, data.m_Similar.size()); i++)
        html += "<tr><td>" + htmlEscape(data.m_Similar[i].m_First) + "</td><td>" +
                htmlEscape(data.m_Similar[i].m_Second) + "</td><td>" + number(data.m_Similar[i].m_Similarity, 3) +
                "</td></tr>\n";
    html += "</table>\n";
}

const char *const kStyle = R"(
body { font-family: "Segoe UI", "Helvetica Neue", Arial, var(--ja), sans-serif; margin: 24px; color: #222; line-height: 1.4; }
code { font-family: Consolas, Menlo, "DejaVu Sans Mono", "Noto Sans Mono CJK JP", var(--ja), monospace; word-break: break-all; }
table { border-collapse: collapse; margin-bottom: 12px; }
td, th { border: 1px solid #ccc; padding: 2px 8px; text-align: left; vertical-align: top; }
table.wide { width: 100%; table-layout: fixed; }
table.wide td { overflow-wrap: anywhere; }
.charts { display: flex; flex-wrap: wrap; gap: 16px; }
figure { margin: 0; }
figcaption, .note { color: #555; font-size: 90%; }
span[lang="ja"] { color: #444; }
)";

} // namespace

const std::vector<Text> &diagnosisPatterns()
{
    static const std::vector<Text> patterns = [] {
        using hidden::Kind;
        // The kinds that name a mistake: running the submission, and each function's
        // findings (Diagnosis.h), not the headings nor how values are written.
        const std::pair<Kind, Kind> ranges[] = {{Kind::NotBuilt, Kind::AnswerCount},
                                                {Kind::MeshMissedHit, Kind::TexcoordWeightsOrder}};
        std::vector<Text> p;
        for (const auto &[first, last] : ranges)
            for (int k = static_cast<int>(first); k <= static_cast<int>(last); k++) {
                const char *en = hidden::messagePattern(static_cast<Kind>(k), Lang::En);
                const char *ja = hidden::messagePattern(static_cast<Kind>(k), Lang::Ja);
                if (en && ja && fixedPart(en).size() >= 12 && fixedPart(ja).size() >= 12)
                    p.push_back({en, ja});
            }
        return p;
    }();
    return patterns;
}

std::pair<int, int> mostFrequentDiagnosis(const std::vector<std::string> &outputs)
{
    const auto &prints = fingerprints();
    std::vector<int> counts(prints.size(), 0);
    for (const std::string &o : outputs)
        for (std::size_t i = 0; i < prints.size(); i++)
            counts[i] += holds(o, prints[i].first.c_str()) || holds(o, prints[i].second.c_str());
    int best = -1;
    for (std::size_t i = 0; i < counts.size(); i++)
        if (counts[i] > 0 && (best < 0 || counts[i] > counts[best]))
            best = static_cast<int>(i);
    return {best, best < 0 ? 0 : counts[best]};
}

std::string renderClassReport(const ClassReportData &data)
{
    long graded = 0;
    for (const ClassMember &m : data.m_Members)
        graded += m.m_Graded;
    std::string html =
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
        "<meta name=\"viewport\" content=\"width=device-width\">\n<title>Class / クラスの結果</title><style>:root { "
        "--ja: " +
        std::string(kJapaneseFonts) + "; }" + kStyle + "</style></head><body>\n<h1>" + bi("The class", "クラスの結果") +
        "</h1>\n<p>" +
        bi(std::to_string(data.m_Members.size()) + " submissions, " + std::to_string(graded) + " graded.",
           "提出 " + std::to_string(data.m_Members.size()) + " 件、採点 " + std::to_string(graded) + " 件。") +
        " <a href=\"gradebook.csv\">gradebook.csv</a></p>\n";
    appendDistributions(html, data);
    appendTests(html, data);
    appendTrouble(html, data);
    appendSlowest(html, data);
    appendSimilarity(html, data);
    appendMembers(html, data);
    return html + "</body></html>\n";
}
