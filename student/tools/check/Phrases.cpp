#include "Phrases.h"

#include <cstdio>

namespace {

using Row = MessageRow<Phrase>;

const Row kEnglish[] = {
    {Phrase::DiffFound, "{failing} pixels ({percent}%) differ by more than {fail}; max error {max} at ({x}, {y})"},
    {Phrase::DiffFoundWithForgiven, "{failing} pixels ({percent}%) differ by more than {fail}, {forgiven} forgiven "
                                    "as silhouette pixels; max error {max} at ({x}, {y})"},
    {Phrase::DiffSizes, "images differ in size: reference {refWidth}x{refHeight}, test {testWidth}x{testHeight}"},
    {Phrase::DiffFileError, "{error}"},
    {Phrase::DiffSummary, "{verdict}: {percent}% of pixels differ by more than {fail} ({forgiven} isolated "
                          "silhouette pixels forgiven); max difference {max} at ({x}, {y})."},

    {Phrase::ReportTitle, "Grading report"},
    {Phrase::SubmissionLabel, "Submission"},
    {Phrase::ScoreLabel, "Score"},
    {Phrase::SandboxLabel, "Sandbox"},
    {Phrase::SummaryHeading, "Summary"},
    {Phrase::SuiteColumn, "Suite"},
    {Phrase::TestsColumn, "Tests"},
    {Phrase::PassedColumn, "Passed"},
    {Phrase::FailedColumn, "Failed"},
    {Phrase::TestsHeading, "Tests"},
    {Phrase::NoTests, "No tests."},
    {Phrase::NoOutput, "No output."},
    {Phrase::MoreBytes, "… ({count} more bytes not shown)"},
    {Phrase::ImagesHeading, "Images"},
    {Phrase::NoImages, "No images."},
    {Phrase::HeatMap, "Heat map"},
    {Phrase::HeatMapEqual, "equal"},
    {Phrase::HeatMapSteps, "difference 1 %, 11 %, 44 %, 100 %"},
    {Phrase::HeatMapForgiven, "forgiven silhouette pixel"},
    {Phrase::ReferenceCaption, "Reference"},
    {Phrase::SubmissionCaption, "Submission"},
    {Phrase::DifferenceCaption, "Difference"},
    {Phrase::NoImage, "no image"},
    {Phrase::Enlarged, "Enlarged: the {where} with the most difference, framed above"},
    {Phrase::FailingPixelsColumn, "Failing pixels"},
    {Phrase::ForgivenPixelsColumn, "Forgiven pixels"},
    {Phrase::MaxErrorColumn, "Max error"},
    {Phrase::VerdictColumn, "Verdict"},

    {Phrase::SelfCheckName, "self-check"},
    {Phrase::Rendering, "rendering {scene} ..."},
    {Phrase::RaytracerFailed, "the raytracer failed on this scene"},
    {Phrase::PixelsDiffer, "{percent}% of pixels differ"},
    {Phrase::ImagesMatch, "{passed} of {compared} images match their references; report: {report}"},
};

const Row kJapanese[] = {
    {Phrase::DiffFound, "{failing} 画素 ({percent}%) の差が {fail} を超えています。最大誤差 {max} (位置 ({x}, {y}))"},
    {Phrase::DiffFoundWithForgiven, "{failing} 画素 ({percent}%) の差が {fail} を超えています (ほかに {forgiven} "
                                    "画素を輪郭の画素として許容)。最大誤差 {max} (位置 ({x}, {y}))"},
    {Phrase::DiffSizes, "画像の大きさが違います: 参照画像 {refWidth}x{refHeight}、テスト画像 {testWidth}x{testHeight}"},
    {Phrase::DiffFileError, "画像ファイルを扱えませんでした: {error}"},
    {Phrase::DiffSummary, "{verdict}: 画素の {percent}% の差が {fail} を超えています (孤立した輪郭の画素 "
                          "{forgiven} 個は許容)。最大の差 {max} (位置 ({x}, {y}))。"},

    {Phrase::ReportTitle, "採点レポート"},
    {Phrase::SubmissionLabel, "提出物"},
    {Phrase::ScoreLabel, "得点"},
    {Phrase::SandboxLabel, "サンドボックス"},
    {Phrase::SummaryHeading, "概要"},
    {Phrase::SuiteColumn, "スイート"},
    {Phrase::TestsColumn, "テスト数"},
    {Phrase::PassedColumn, "成功"},
    {Phrase::FailedColumn, "失敗"},
    {Phrase::TestsHeading, "テスト"},
    {Phrase::NoTests, "テストはありません。"},
    {Phrase::NoOutput, "出力はありません。"},
    {Phrase::MoreBytes, "… (以下 {count} バイト省略)"},
    {Phrase::ImagesHeading, "画像の比較"},
    {Phrase::NoImages, "画像はありません。"},
    {Phrase::HeatMap, "ヒートマップ"},
    {Phrase::HeatMapEqual, "一致"},
    {Phrase::HeatMapSteps, "差 1 %・11 %・44 %・100 %"},
    {Phrase::HeatMapForgiven, "許容した輪郭の画素"},
    {Phrase::ReferenceCaption, "参照画像"},
    {Phrase::SubmissionCaption, "提出された画像"},
    {Phrase::DifferenceCaption, "差分"},
    {Phrase::NoImage, "画像なし"},
    {Phrase::Enlarged, "拡大: 差が最も大きい {where} の領域 (上の枠)"},
    {Phrase::FailingPixelsColumn, "不一致の画素"},
    {Phrase::ForgivenPixelsColumn, "許容した画素"},
    {Phrase::MaxErrorColumn, "最大誤差"},
    {Phrase::VerdictColumn, "判定"},

    {Phrase::SelfCheckName, "自己チェック"},
    {Phrase::Rendering, "{scene} をレンダリング中 ..."},
    {Phrase::RaytracerFailed, "このシーンでレイトレーサが失敗しました"},
    {Phrase::PixelsDiffer, "画素の {percent}% が異なる"},
    {Phrase::ImagesMatch, "{compared} 枚中 {passed} 枚の画像が参照画像と一致しました。レポート: {report}"},
};

std::string formatted(const char *format, double value)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, format, value);
    return buffer;
}

} // namespace

const char *phrasePattern(Phrase key, Lang lang)
{
    const Row *row = lang == Lang::Ja ? rowOf(kJapanese, key) : rowOf(kEnglish, key);
    return row ? row->m_Pattern : nullptr;
}

std::string phrase(Phrase key, Lang lang, const MessageValues &values)
{
    const char *pattern = phrasePattern(key, lang);
    return pattern ? fillIn(pattern, values) : std::string();
}

std::string diffMessage(const DiffResult &r, const DiffOptions &options, Lang lang)
{
    if (r.m_Verdict == DiffResult::Verdict::FileError)
        return phrase(Phrase::DiffFileError, lang, {{"error", r.m_Error}});
    if (r.m_Verdict == DiffResult::Verdict::SizeMismatch)
        return phrase(Phrase::DiffSizes, lang,
                      {{"refWidth", std::to_string(r.m_Width)},
                       {"refHeight", std::to_string(r.m_Height)},
                       {"testWidth", std::to_string(r.m_TestWidth)},
                       {"testHeight", std::to_string(r.m_TestHeight)}});
    return phrase(options.m_TolerateNeighbours > 0 ? Phrase::DiffFoundWithForgiven : Phrase::DiffFound, lang,
                  {{"failing", std::to_string(r.m_FailingPixels)},
                   {"percent", formatted("%.3g", r.m_FailingPercent)},
                   {"fail", formatted("%g", options.m_Fail)},
                   {"forgiven", std::to_string(r.m_ForgivenPixels)},
                   {"max", formatted("%g", r.m_MaxError)},
                   {"x", std::to_string(r.m_MaxX)},
                   {"y", std::to_string(r.m_MaxY)}});
}

std::string diffSummary(const DiffResult &r, const DiffOptions &options, Lang lang)
{
    return phrase(Phrase::DiffSummary, lang,
                  {{"verdict", verdictName(r.m_Verdict)},
                   {"percent", formatted("%.3f", r.m_FailingPercent)},
                   {"fail", formatted("%.3f", options.m_Fail)},
                   {"forgiven", std::to_string(r.m_ForgivenPixels)},
                   {"max", formatted("%.3f", r.m_MaxError)},
                   {"x", std::to_string(r.m_MaxX)},
                   {"y", std::to_string(r.m_MaxY)}});
}
