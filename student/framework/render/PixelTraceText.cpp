// The pixel trace written out: for people (in their language) and as JSON.
#include <cmath>
#include <cstdio>

#include "render/PixelTrace.h"
#include "render/PixelTraceFindings.h"

namespace {

// How many of a mesh's exact hits the text lists (the JSON lists all).
constexpr std::size_t kHitsListed = 8;

const char *rayKindName(RayKind kind)
{
    switch (kind) {
    case RayKind::Camera:
        return "camera";
    case RayKind::Bounce:
        return "bounce";
    case RayKind::Shadow:
        return "shadow";
    }
    return "camera";
}

const Text &rayKindText(RayKind kind)
{
    static const Text camera = {"camera ray", "カメラのレイ"};
    static const Text bounce = {"reflected ray", "反射のレイ"};
    static const Text shadow = {"shadow ray", "影のレイ"};
    return kind == RayKind::Camera ? camera : kind == RayKind::Bounce ? bounce : shadow;
}

std::string triangleCorners(const Triangle &tri)
{
    std::string s;
    for (int k = 0; k < 3; k++)
        s += "      v" + std::to_string(k) + " " + traceVector(tri.m_Vertices[k]) + "  n" + std::to_string(k) + " " +
             traceVector(tri.m_Normals[k]) + "  uv" + std::to_string(k) + " " + traceVector(tri.m_Texcoords[k]) + "\n";
    return s;
}

std::string exactText(const ObjectAnswer &a, Lang lang)
{
    std::string s = "    " +
                    say(Text{"exact: {count} triangles hit in ({tmin}, {tmax})",
                             "正解: 範囲 ({tmin}, {tmax}) で当たる三角形 {count} 個"},
                        lang,
                        {{"count", std::to_string(a.m_Exact.size())},
                         {"tmin", traceNumber(a.m_TMin)},
                         {"tmax", traceNumber(a.m_TMax)}}) +
                    "\n";
    const TriangleHit *nearest = nullptr;
    for (std::size_t i = 0; i < a.m_Exact.size(); i++) {
        const TriangleHit &h = a.m_Exact[i];
        if (!nearest || h.m_Isect.m_ParamT < nearest->m_Isect.m_ParamT)
            nearest = &h;
        if (i < kHitsListed)
            s += "      #" + std::to_string(h.m_Triangle) + " t = " + traceNumber(h.m_Isect.m_ParamT) +
                 "  (alpha, beta, gamma) = " +
                 traceVector(vec3(h.m_Isect.m_Alpha, h.m_Isect.m_Beta, h.m_Isect.m_Gamma)) + "\n";
    }
    if (a.m_Exact.size() > kHitsListed)
        s += "      ...\n";
    if (nearest)
        s += "    " +
             say(Text{"nearest: triangle {triangle}", "一番手前: 三角形 {triangle}"}, lang,
                 {{"triangle", std::to_string(nearest->m_Triangle)}}) +
             "\n" + triangleCorners((*a.m_pTriangles)[nearest->m_Triangle]);
    return s;
}

std::string answerText(const TracedRay &ray, const ObjectAnswer &a, Lang lang)
{
    std::string s = "  " + say(Text{"object {index} ({type}): ", "物体 {index} ({type}): "}, lang,
                               {{"index", std::to_string(a.m_Object)}, {"type", a.m_Type}});
    if (ray.m_Kind == RayKind::Shadow)
        s += std::string("shadowHit = ") + (a.m_Hit ? "true" : "false") + "\n";
    else if (!a.m_Hit)
        s += "hit = false\n";
    else
        s += "hit = true, t = " + traceNumber(a.m_Record.m_ParamT) + ", " +
             say(Text{"position {position}, normal {normal} (length {length}), texcoord {texcoord}",
                      "位置 {position}、法線 {normal} (長さ {length})、テクスチャ座標 {texcoord}"},
                 lang,
                 {{"position", traceVector(a.m_Record.m_HitPos)},
                  {"normal", traceVector(a.m_Record.m_Normal)},
                  {"length", traceNumber(glm::length(a.m_Record.m_Normal))},
                  {"texcoord", traceVector(a.m_Record.m_Texcoord)}}) +
             "\n";
    if (a.m_pTriangles)
        s += exactText(a, lang);
    return s;
}

std::string rayText(const TracedRay &ray, int index, Lang lang)
{
    std::string s = say(Text{"ray {index}: {kind}, depth {depth}", "レイ {index}: {kind}、深さ {depth}"}, lang,
                        {{"index", std::to_string(index)},
                         {"kind", say(rayKindText(ray.m_Kind), lang)},
                         {"depth", std::to_string(ray.m_Depth)}});
    if (ray.m_Parent >= 0)
        s += say(Text{", from ray {parent}", "、レイ {parent} から"}, lang, {{"parent", std::to_string(ray.m_Parent)}});
    s += "\n  " +
         say(Text{"origin {origin}, direction {direction}, t in ({tmin}, {tmax})",
                  "始点 {origin}、方向 {direction}、t の範囲 ({tmin}, {tmax})"},
             lang,
             {{"origin", traceVector(ray.m_Ray.m_Origin)},
              {"direction", traceVector(ray.m_Ray.m_Direction)},
              {"tmin", traceNumber(ray.m_TMin)},
              {"tmax", traceNumber(ray.m_TMax)}}) +
         "\n";
    for (const ObjectAnswer &a : ray.m_Answers)
        s += answerText(ray, a, lang);
    if (ray.m_Kind == RayKind::Shadow)
        s += "  " +
             say(ray.m_Blocked ? Text{"light blocked", "光は遮られる"} : Text{"light reaches", "光は届く"}, lang) +
             "\n";
    return s;
}

// JSON: a string with its quotes and escapes.
std::string quoted(const std::string &text)
{
    std::string s = "\"";
    for (const char c : text) {
        if (c == '"' || c == '\\') {
            s += '\\';
            s += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
            s += buf;
        } else {
            s += c;
        }
    }
    return s + "\"";
}

// JSON has no NaN or infinity: those are null.
std::string number(Real v)
{
    if (!std::isfinite(v))
        return "null";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

std::string array(const vec3 &v) { return "[" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + "]"; }
std::string array(const vec2 &v) { return "[" + number(v.x) + ", " + number(v.y) + "]"; }

std::string hitJson(const TriangleHit &h)
{
    return "{\"triangle\": " + std::to_string(h.m_Triangle) + ", \"t\": " + number(h.m_Isect.m_ParamT) +
           ", \"barycentric\": " + array(vec3(h.m_Isect.m_Alpha, h.m_Isect.m_Beta, h.m_Isect.m_Gamma)) + "}";
}

std::string triangleJson(const Triangle &tri)
{
    std::string v, n, uv;
    for (int k = 0; k < 3; k++) {
        const char *sep = k ? ", " : "";
        v += sep + array(tri.m_Vertices[k]);
        n += sep + array(tri.m_Normals[k]);
        uv += sep + array(tri.m_Texcoords[k]);
    }
    return "{\"vertices\": [" + v + "], \"normals\": [" + n + "], \"texcoords\": [" + uv + "]}";
}

std::string exactJson(const ObjectAnswer &a)
{
    std::string hits;
    const TriangleHit *nearest = nullptr;
    for (const TriangleHit &h : a.m_Exact) {
        hits += (hits.empty() ? "" : ", ") + hitJson(h);
        if (!nearest || h.m_Isect.m_ParamT < nearest->m_Isect.m_ParamT)
            nearest = &h;
    }
    std::string s = "{\"hits\": [" + hits + "], \"nearest\": ";
    if (nearest)
        s += "{\"hit\": " + hitJson(*nearest) +
             ", \"triangle\": " + triangleJson((*a.m_pTriangles)[nearest->m_Triangle]) + "}";
    else
        s += "null";
    return s + "}";
}

std::string answerJson(const TracedRay &ray, const ObjectAnswer &a)
{
    std::string s = "{\"object\": " + std::to_string(a.m_Object) + ", \"type\": " + quoted(a.m_Type) +
                    ", \"tmin\": " + number(a.m_TMin) + ", \"tmax\": " + number(a.m_TMax) +
                    ", \"hit\": " + (a.m_Hit ? "true" : "false");
    if (ray.m_Kind != RayKind::Shadow && a.m_Hit) {
        const HitRecord &r = a.m_Record;
        s += ", \"record\": {\"t\": " + number(r.m_ParamT) + ", \"position\": " + array(r.m_HitPos) +
             ", \"normal\": " + array(r.m_Normal) + ", \"normal_length\": " + number(glm::length(r.m_Normal)) +
             ", \"texcoord\": " + array(r.m_Texcoord) + "}";
    }
    if (a.m_pTriangles)
        s += ", \"exact\": " + exactJson(a);
    return s + "}";
}

std::string rayJson(const TracedRay &ray, int index)
{
    std::string s = "{\"index\": " + std::to_string(index) + ", \"kind\": " + quoted(rayKindName(ray.m_Kind)) +
                    ", \"parent\": " + (ray.m_Parent < 0 ? "null" : std::to_string(ray.m_Parent)) +
                    ", \"depth\": " + std::to_string(ray.m_Depth) + ", \"origin\": " + array(ray.m_Ray.m_Origin) +
                    ", \"direction\": " + array(ray.m_Ray.m_Direction) + ", \"tmin\": " + number(ray.m_TMin) +
                    ", \"tmax\": " + number(ray.m_TMax) + ", \"objects\": [";
    for (std::size_t i = 0; i < ray.m_Answers.size(); i++)
        s += (i ? ", " : "") + answerJson(ray, ray.m_Answers[i]);
    s += "]";
    if (ray.m_Kind == RayKind::Shadow)
        s += std::string(", \"blocked\": ") + (ray.m_Blocked ? "true" : "false");
    else
        s += ", \"colour\": " + array(ray.m_Colour);
    return s + "}";
}

} // namespace

std::string pixelTraceText(const PixelTrace &trace, Lang lang)
{
    // The colours come last (a ray's colour depends on the rays after it), so that two
    // traces of one pixel (a submission's and the reference's) first differ where their
    // rays do.
    std::string s = say(Text{"pixel ({x}, {y})", "画素 ({x}, {y})"}, lang,
                        {{"x", std::to_string(trace.m_Pixel.m_X)}, {"y", std::to_string(trace.m_Pixel.m_Y)}}) +
                    "\n";
    for (std::size_t i = 0; i < trace.m_Rays.size(); i++)
        s += rayText(trace.m_Rays[i], static_cast<int>(i), lang);
    for (std::size_t i = 0; i < trace.m_Rays.size(); i++)
        if (trace.m_Rays[i].m_Kind != RayKind::Shadow)
            s += say(Text{"ray {index} sees the colour {colour}", "レイ {index} の色 {colour}"}, lang,
                     {{"index", std::to_string(i)}, {"colour", traceVector(trace.m_Rays[i].m_Colour)}}) +
                 "\n";
    s += say(Text{"colour of the pixel {colour}", "画素の色 {colour}"}, lang,
             {{"colour", traceVector(trace.m_Colour)}}) +
         "\n";
    if (trace.m_Findings.empty())
        return s +
               say(Text{"no findings: every mesh's answer agrees with the exact one.",
                        "指摘なし: どのメッシュの答えも正解と一致します。"},
                   lang) +
               "\n";
    s += say(Text{"findings:", "指摘:"}, lang) + "\n";
    for (const Finding &f : trace.m_Findings)
        s += "  [" + std::string(findingName(f.m_Kind)) + "] " +
             say(Text{"ray {ray}, depth {depth}: ", "レイ {ray}、深さ {depth}: "}, lang,
                 {{"ray", std::to_string(f.m_Ray)}, {"depth", std::to_string(f.m_Depth)}}) +
             findingMessage(f, lang) + "\n";
    return s;
}

std::string pixelTraceJson(const PixelTrace &trace, Lang lang)
{
    std::string s = "{\"pixel\": [" + std::to_string(trace.m_Pixel.m_X) + ", " + std::to_string(trace.m_Pixel.m_Y) +
                    "], \"colour\": " + array(trace.m_Colour) + ", \"language\": " + quoted(langCode(lang)) +
                    ",\n \"rays\": [";
    for (std::size_t i = 0; i < trace.m_Rays.size(); i++)
        s += std::string(i ? ",\n  " : "\n  ") + rayJson(trace.m_Rays[i], static_cast<int>(i));
    s += "],\n \"findings\": [";
    for (std::size_t i = 0; i < trace.m_Findings.size(); i++) {
        const Finding &f = trace.m_Findings[i];
        s += std::string(i ? ",\n  " : "\n  ") + "{\"kind\": " + quoted(findingName(f.m_Kind)) +
             ", \"message\": " + quoted(findingMessage(f, lang)) + ", \"ray\": " + std::to_string(f.m_Ray) +
             ", \"depth\": " + std::to_string(f.m_Depth) + "}";
    }
    return s + "]}\n";
}
