#include "Phrases.h"

#include <cstdio>

namespace {

using Row = MessageRow<Phrase>;

const Row kTexts[] = {
    {Phrase::DiffFound,
     {"{failing} pixels ({percent}%) differ by more than {fail}; max error {max} at ({x}, {y})",
      "{failing} 画素 ({percent}%) の差が {fail} を超えています。最大誤差 {max} (位置 ({x}, {y}))"}},
    {Phrase::DiffFoundWithForgiven,
     {"{failing} pixels ({percent}%) differ by more than {fail}, {forgiven} forgiven as silhouette pixels; max error "
      "{max} at ({x}, {y})",
      "{failing} 画素 ({percent}%) の差が {fail} を超えています (ほかに {forgiven} "
      "画素を輪郭の画素として許容)。最大誤差 {max} (位置 ({x}, {y}))"}},

    {Phrase::DiffSizes,
     {"images differ in size: reference {refWidth}x{refHeight}, test {testWidth}x{testHeight}",
      "画像の大きさが違います: 参照画像 {refWidth}x{refHeight}、テスト画像 {testWidth}x{testHeight}"}},
    {Phrase::DiffFileError, {"{error}", "画像ファイルを扱えませんでした: {error}"}},
    {Phrase::DiffSummary,
     {"{verdict}: {percent}% of pixels differ by more than {fail} ({forgiven} isolated silhouette pixels forgiven); "
      "max difference {max} at ({x}, {y}).",
      "{verdict}: 画素の {percent}% の差が {fail} を超えています (孤立した輪郭の画素 {forgiven} 個は許容)。最大の差 "
      "{max} (位置 ({x}, {y}))。"}},

    {Phrase::ReportTitle, {"Grading report", "採点レポート"}},
    {Phrase::SubmissionLabel, {"Submission", "提出物"}},
    {Phrase::ScoreLabel, {"Score", "得点"}},
    {Phrase::SandboxLabel, {"Sandbox", "サンドボックス"}},
    {Phrase::SummaryHeading, {"Summary", "概要"}},
    {Phrase::SuiteColumn, {"Suite", "スイート"}},
    {Phrase::TestsColumn, {"Tests", "テスト数"}},
    {Phrase::PassedColumn, {"Passed", "成功"}},
    {Phrase::FailedColumn, {"Failed", "失敗"}},
    {Phrase::TestsHeading, {"Tests", "テスト"}},
    {Phrase::NoTests, {"No tests.", "テストはありません。"}},
    {Phrase::NoOutput, {"No output.", "出力はありません。"}},
    {Phrase::MoreBytes, {"… ({count} more bytes not shown)", "… (以下 {count} バイト省略)"}},
    {Phrase::ImagesHeading, {"Images", "画像の比較"}},
    {Phrase::NoImages, {"No images.", "画像はありません。"}},
    {Phrase::HeatMap, {"Heat map", "ヒートマップ"}},
    {Phrase::HeatMapEqual, {"equal", "一致"}},
    {Phrase::HeatMapSteps, {"difference 1 %, 11 %, 44 %, 100 %", "差 1 %・11 %・44 %・100 %"}},
    {Phrase::HeatMapForgiven, {"forgiven silhouette pixel", "許容した輪郭の画素"}},
    {Phrase::ReferenceCaption, {"Reference", "参照画像"}},
    {Phrase::SubmissionCaption, {"Submission", "提出された画像"}},
    {Phrase::DifferenceCaption, {"Difference", "差分"}},
    {Phrase::NoImage, {"no image", "画像なし"}},
    {Phrase::Enlarged,
     {"Enlarged: the {where} with the most difference, framed above", "拡大: 差が最も大きい {where} の領域 (上の枠)"}},
    {Phrase::FailingPixelsColumn, {"Failing pixels", "不一致の画素"}},
    {Phrase::ForgivenPixelsColumn, {"Forgiven pixels", "許容した画素"}},
    {Phrase::MaxErrorColumn, {"Max error", "最大誤差"}},
    {Phrase::VerdictColumn, {"Verdict", "判定"}},

    {Phrase::TraceHeading,
     {"Pixel trace at ({x}, {y}), the centre of the framed region (raytracer --pixel {x},{y})",
      "画素 ({x}, {y}) の追跡 (枠の中心。raytracer --pixel {x},{y})"}},
    {Phrase::TraceNoFindings,
     {"No finding: at this pixel every mesh's answer agrees with the exact one.",
      "指摘なし: この画素では、どのメッシュの答えも正解と一致します。"}},
    {Phrase::TraceLikelyCause, {"Likely cause", "考えられる原因"}},
    {Phrase::TraceWhole, {"The whole trace", "追跡の全体"}},
    {Phrase::TraceYours, {"This submission", "この提出物"}},
    {Phrase::TraceReference, {"Reference solution", "参照解答"}},
    {Phrase::TraceFirstDifference, {"the first line that differs is marked", "最初に違う行に印があります"}},
    {Phrase::TraceFailed, {"The pixel could not be traced: {error}", "画素を追跡できませんでした: {error}"}},
    {Phrase::SelfCheckName, {"self-check", "自己チェック"}},
    {Phrase::SelfCheckTitle, {"Self-check", "自己チェック"}},
    {Phrase::PublicTestsHeading, {"Public tests", "公開テスト"}},
    {Phrase::YoursCaption, {"Yours", "あなたの画像"}},
    {Phrase::TestPassed, {"passed", "成功"}},
    {Phrase::TestFailed, {"failed", "失敗"}},
    {Phrase::TestSkipped, {"skipped", "スキップ"}},
    {Phrase::VerdictPass, {"PASS", "一致"}},
    {Phrase::VerdictWarning, {"WARNING", "ほぼ一致"}},
    {Phrase::VerdictFailure, {"FAILURE", "不一致"}},
    {Phrase::VerdictSizeMismatch, {"SIZE MISMATCH", "大きさが違う"}},
    {Phrase::VerdictFileError, {"FILE ERROR", "ファイルのエラー"}},
    {Phrase::VerdictNoImage, {"NO IMAGE", "画像なし"}},
    {Phrase::TestsDidNotRun,
     {"the public tests did not run to the end: {error}", "公開テストが最後まで実行されませんでした: {error}"}},
    {Phrase::Rendering, {"rendering {scene} ...", "{scene} をレンダリング中 ..."}},
    {Phrase::RaytracerFailed,
     {"the raytracer failed on this scene (exit status {status}):\n{message}",
      "このシーンでレイトレーサが失敗しました (終了コード {status}):\n{message}"}},
    {Phrase::SameSceneAs,
     {"now the same scene as {other}: compared with {reference}",
      "{other} と同じシーンになったので {reference} と比べます"}},
    {Phrase::PixelsDiffer, {"{percent}% of pixels differ", "画素の {percent}% が異なる"}},
    {Phrase::ReportAt, {"report: {report}", "レポート: {report}"}},
    {Phrase::CheckSummary,
     {"{failed} of {tests} tests failed, {differ} of {images} images differ",
      "テスト {tests} 個中 {failed} 個が失敗、画像 {images} 枚中 {differ} 枚が参照画像と異なります"}},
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
    const Row *row = rowOf(kTexts, key);
    return row ? patternIn(row->m_Text, lang) : nullptr;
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

std::string verdictWords(DiffResult::Verdict verdict, Lang lang)
{
    switch (verdict) {
    case DiffResult::Verdict::Pass:
        return phrase(Phrase::VerdictPass, lang);
    case DiffResult::Verdict::Warning:
        return phrase(Phrase::VerdictWarning, lang);
    case DiffResult::Verdict::Fail:
        return phrase(Phrase::VerdictFailure, lang);
    case DiffResult::Verdict::SizeMismatch:
        return phrase(Phrase::VerdictSizeMismatch, lang);
    case DiffResult::Verdict::FileError:
        break;
    }
    return phrase(Phrase::VerdictFileError, lang);
}
