#include <algorithm>
#include <cstdio>

#include "results/EmbeddedPng.h"
#include "results/ResultWriters.h"

using nlohmann::json;

namespace {

size_t dumpedSize(const json &j)
{
    return j.dump(-1, ' ', false, json::error_handler_t::replace).size() + 1; // + the file's newline
}

std::string firstLine(const std::string &text)
{
    const size_t start = text.find_first_not_of('\n');
    if (start == std::string::npos)
        return "";
    return text.substr(start, text.find('\n', start) - start);
}

// What a student is told about a part whose feedback the rubric keeps back.
std::string withheld(const ResultModel &m, const std::string &visibility)
{
    if (visibility == "after_due_date" || visibility == "after_published")
        return say(m, "The feedback of this part is not shown before the due date.",
                   "この項目の詳しい結果は締め切りまで表示しません。");
    return say(m, "The feedback of this part is not shown.", "この項目の詳しい結果は表示しません。");
}

std::string imageLabel(const ResultModel &m, const std::string &scene, ResultImage::Kind kind)
{
    switch (kind) {
    case ResultImage::Kind::Reference:
        return scene + say(m, ": reference", ": 参照画像");
    case ResultImage::Kind::Submission:
        return scene + say(m, ": your image", ": あなたの画像");
    case ResultImage::Kind::Difference:
        break;
    }
    return scene + say(m, ": difference", ": 差分");
}

// The images of one failing test, decoded once.
struct SceneImages
{
    size_t m_Test = 0;                                      // index into tests[]
    std::vector<std::pair<std::string, RgbImage>> m_Images; // label, pixels
};

// tests[i].images for the scenes [0, count) at 1/factor of their size.
void attach(json &j, const std::vector<SceneImages> &scenes, size_t count, int factor)
{
    for (json &t : j["tests"])
        t.erase("images");
    for (size_t s = 0; s < count; s++) {
        json images = json::array();
        for (const auto &[label, pixels] : scenes[s].m_Images) {
            const std::string url = pngDataUrl(pixels, factor);
            if (!url.empty())
                images.push_back({{"label", label}, {"url", url}});
        }
        j["tests"][scenes[s].m_Test]["images"] = images;
    }
}

// Cuts the longest texts until the file without images fits: feedback this long (a
// flood of compiler messages) is of no use whole.
void cutTexts(json &j, size_t maxBytes, const std::string &cut)
{
    while (dumpedSize(j) >= maxBytes) {
        std::string *longest = nullptr;
        for (const char *key : {"message", "output"})
            if (!longest || j[key].get_ref<std::string &>().size() > longest->size())
                longest = &j[key].get_ref<std::string &>();
        for (json &t : j["tests"])
            for (const char *key : {"message", "output"})
                if (t[key].get_ref<std::string &>().size() > longest->size())
                    longest = &t[key].get_ref<std::string &>();
        if (longest->size() < 2 * cut.size())
            return; // nothing long is left to cut: the caller sees what remains
        longest->resize(longest->size() / 2);
        *longest += cut;
    }
}

} // namespace

json prairieLearnResults(const ResultModel &m, const std::string &resultsDir, size_t maxBytes)
{
    json j;
    const bool gradable = m.m_Outcome == ResultModel::Outcome::Graded;
    j["gradable"] = gradable;
    j["score"] = m.m_MaxScore > 0 ? std::clamp(m.m_Score / m.m_MaxScore, 0.0, 1.0) : 0.0;
    j["points"] = m.m_Score;
    j["max_points"] = m.m_MaxScore;
    std::string message;
    if (m.m_Outcome == ResultModel::Outcome::BuildFailed)
        message = say(m, "Compilation errors, please fix and try again.\n\n",
                      "コンパイルエラーがあります。直してからもう一度提出してください。\n\n") +
                  m.m_BuildLog;
    else if (m.m_Outcome == ResultModel::Outcome::GraderFailed)
        message = m.m_Output;
    else {
        char score[64];
        std::snprintf(score, sizeof score, "%.2f / %g", m.m_Score, m.m_MaxScore);
        message = say(m, "Graded: ", "採点結果: ") + score;
    }
    j["message"] = message;
    j["output"] = m.m_Output;
    j["tests"] = json::array();

    std::vector<SceneImages> scenes;
    std::vector<std::string> sceneNames;
    for (const TestResult &t : m.m_Tests) {
        const bool shown = t.m_Visibility == "visible";
        j["tests"].push_back({{"name", t.m_Name},
                              {"points", t.m_Score},
                              {"max_points", t.m_MaxScore},
                              {"message", !shown       ? withheld(m, t.m_Visibility)
                                          : t.m_Passed ? say(m, "Passed.", "合格です。")
                                                       : firstLine(t.m_Output)},
                              {"output", shown ? t.m_Output : ""}});
        if (!shown || t.m_Passed || t.m_Images.empty())
            continue;
        SceneImages s;
        s.m_Test = j["tests"].size() - 1;
        const std::string scene = t.m_Name.substr(t.m_Name.find('/') + 1);
        for (const ResultImage &img : t.m_Images) {
            RgbImage pixels;
            std::string error;
            if (loadImage(resultsDir + "/" + img.m_Path, pixels, error))
                s.m_Images.emplace_back(imageLabel(m, scene, img.m_Kind), std::move(pixels));
        }
        if (!s.m_Images.empty()) {
            scenes.push_back(std::move(s));
            sceneNames.push_back(scene);
        }
    }
    cutTexts(j, maxBytes, say(m, "\n[... cut to keep the results under 1 MB]", "\n[... 1 MB 以内に収めるため省略]"));

    // The largest images that fit: full size, then 1/2, 1/4, ... of it; at the smallest,
    // as many scenes as fit. The message says what was done.
    const std::string baseMessage = j["message"];
    const auto finish = [&](size_t count, int factor) {
        attach(j, scenes, count, factor);
        std::string note;
        if (factor > 1 && count > 0)
            note += "\n" + say(m,
                               "The images are shown at 1/" + std::to_string(factor) +
                                   " of their size to keep these results under PrairieLearn's 1 MB limit.",
                               "結果を PrairieLearn の上限 1 MB に収めるため、画像は 1/" + std::to_string(factor) +
                                   " の大きさで表示しています。");
        if (count < scenes.size()) {
            std::string left;
            for (size_t s = count; s < scenes.size(); s++)
                left += (left.empty() ? "" : ", ") + sceneNames[s];
            note +=
                "\n" +
                say(m, "The images of " + left + " are left out to keep these results under PrairieLearn's 1 MB limit.",
                    "結果を PrairieLearn の上限 1 MB に収めるため、" + left + " の画像は載せていません。");
        }
        j["message"] = baseMessage + note;
        return dumpedSize(j) < maxBytes;
    };
    const int kFactors[] = {1, 2, 4, 8, 16};
    for (int factor : kFactors)
        if (finish(scenes.size(), factor))
            return j;
    for (size_t count = scenes.size(); count-- > 0;)
        if (finish(count, kFactors[4]))
            break;
    return j;
}
