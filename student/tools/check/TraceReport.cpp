#include "TraceReport.h"

#include <cstdlib>

#include <nlohmann/json.hpp>

#include "core/Platform.h"
#include "mesh/ReadFile.h"

namespace {

struct Cause
{
    const char *m_Kind;
    Text m_Text;
};

// What each finding kind most likely means for the image, and where to look.
const Cause kCauses[] = {
    {"missed_hit",
     {"triangles are missed: see how TriangleMesh::hit asks every triangle",
      "当たるはずの三角形が見落とされています: TriangleMesh::hit "
      "がすべての三角形に問い合わせているか確かめてください"}},
    {"not_nearest",
     {"a farther triangle is shown: see how TriangleMesh::hit keeps the nearest hit",
      "奥の三角形が表示されています: TriangleMesh::hit が一番手前の交点を残しているか確かめてください"}},
    {"hit_outside_interval",
     {"hits outside (tmin, tmax) count: see how TriangleMesh::hit passes tmin and tmax on",
      "範囲 (tmin, tmax) の外の交点が使われています: TriangleMesh::hit が tmin と tmax "
      "を渡しているか確かめてください"}},
    {"record_not_of_nearest",
     {"the hit record is not the nearest hit's: see what TriangleMesh::hit copies into record",
      "交点情報が一番手前の交点のものではありません: TriangleMesh::hit が record に何を入れているか確かめてください"}},
    {"false_blocker",
     {"shadows where nothing blocks the light: see the interval TriangleMesh::shadowHit tests",
      "光を遮るものがないのに影になっています: TriangleMesh::shadowHit が調べる範囲を確かめてください"}},
    {"self_shadow",
     {"shadow acne: the surface shadows itself — see shadowHit's tmin",
      "シャドウアクネ: 面が自分自身に影を落としています — shadowHit の tmin を確かめてください"}},
    {"missed_blocker",
     {"light passes through a blocker: see how TriangleMesh::shadowHit answers when any triangle blocks",
      "遮るものがあるのに光が届いています: どれかの三角形が遮ったときの TriangleMesh::shadowHit "
      "の答えを確かめてください"}},
    {"normal_not_unit",
     {"the shading normal is not of length 1: see the normalisation in Triangle::hit",
      "シェーディング法線の長さが 1 ではありません: Triangle::hit の正規化を確かめてください"}},
    {"normal_not_finite",
     {"the normal is NaN: see Triangle::hit and the vertex normals of computeSmoothNormals",
      "法線が NaN です: Triangle::hit と computeSmoothNormals の頂点法線を確かめてください"}},
    {"texcoord_not_finite",
     {"the texture coordinate is NaN: see the interpolation in Triangle::hit",
      "テクスチャ座標が NaN です: Triangle::hit の補間を確かめてください"}},
    {"normal_opposes_face",
     {"the normal points to the wrong side: see the weights in Triangle::hit",
      "法線が反対側を向いています: Triangle::hit の重みを確かめてください"}},
    {"vertex_normal_not_unit",
     {"vertex normals are not of length 1: see the TODO vertex-normals in computeSmoothNormals",
      "頂点法線の長さが 1 ではありません: computeSmoothNormals の TODO vertex-normals を確かめてください"}},
    {"vertex_normal_zero",
     {"vertex normals are (0, 0, 0): see the TODO face-normals in computeSmoothNormals",
      "頂点法線が (0, 0, 0) です: computeSmoothNormals の TODO face-normals を確かめてください"}},
    {"texcoord_outside_triangle",
     {"texture coordinates are not the hit triangle's: see Triangle::hit and what TriangleMesh::hit copies",
      "テクスチャ座標が当たった三角形のものではありません: Triangle::hit と TriangleMesh::hit "
      "がコピーするものを確かめてください"}},
};

} // namespace

bool tracedPixel(const ZoomRegion &zoom, int &x, int &y)
{
    if (!zoom.valid())
        return false;
    x = zoom.m_X + zoom.m_Width / 2;
    y = zoom.m_Y + zoom.m_Height / 2;
    return true;
}

std::vector<std::string> traceArguments(int x, int y, bool json, const std::string &file)
{
    std::vector<std::string> args = {"--pixel", std::to_string(x) + "," + std::to_string(y)};
    if (json)
        args.push_back("--json");
    args.insert(args.end(), {"-o", file});
    return args;
}

bool readReportTrace(const std::string &textFile, const std::string &jsonFile, ReportTrace &trace, std::string &error)
{
    try {
        trace.m_Text = readWholeFile(textFile);
        const nlohmann::json j = nlohmann::json::parse(readWholeFile(jsonFile));
        trace.m_X = j.at("pixel").at(0).get<int>();
        trace.m_Y = j.at("pixel").at(1).get<int>();
        trace.m_Findings.clear();
        for (const nlohmann::json &f : j.at("findings"))
            trace.m_Findings.push_back({f.at("kind").get<std::string>(), f.at("message").get<std::string>()});
    } catch (const std::exception &e) {
        error = e.what();
        return false;
    }
    trace.m_Present = true;
    return true;
}

ReportTrace runPixelTrace(const std::string &raytracer, const std::string &scene, int x, int y,
                          const std::filesystem::path &folder, const std::string &stem, Lang lang)
{
    ReportTrace trace;
    const std::string text = platform::pathToUtf8(folder / platform::pathFromUtf8(stem + ".trace.txt"));
    const std::string json = platform::pathToUtf8(folder / platform::pathFromUtf8(stem + ".trace.json"));
    // The trace's words in the report's language: the raytracer reads RAYLAB_LANG.
    const char *before = std::getenv("RAYLAB_LANG");
    const std::string saved = before ? before : "";
    const std::string code = langCode(lang);
    platform::setEnvironment("RAYLAB_LANG", &code);
    const std::filesystem::path errors = folder / platform::pathFromUtf8(stem + ".trace.stderr.txt");
    int status = 0;
    for (const bool asJson : {false, true}) {
        std::vector<std::string> argv = {raytracer, scene};
        for (const std::string &a : traceArguments(x, y, asJson, asJson ? json : text))
            argv.push_back(a);
        status = status ? status : platform::runProgram(argv, errors);
    }
    platform::setEnvironment("RAYLAB_LANG", before ? &saved : nullptr);
    if (status != 0)
        trace.m_Error = "raytracer --pixel: exit status " + std::to_string(status);
    else
        readReportTrace(text, json, trace, trace.m_Error);
    return trace;
}

std::string likelyCauses(const ReportTrace &trace, Lang lang)
{
    std::string causes;
    for (const Cause &c : kCauses)
        for (const TraceFinding &f : trace.m_Findings)
            if (f.m_Kind == c.m_Kind) {
                causes += (causes.empty() ? "" : "\n") + say(c.m_Text, lang);
                break;
            }
    return causes;
}

std::size_t firstDifferingLine(const std::vector<std::string> &a, const std::vector<std::string> &b)
{
    std::size_t i = 0;
    while (i < a.size() && i < b.size() && a[i] == b[i])
        i++;
    return i < a.size() || i < b.size() ? i : a.size();
}
