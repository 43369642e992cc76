// Student-facing wording of the hidden tests' failure messages: English, or Japanese
// when the environment variable RAYLAB_LANG is "ja", and the formatting of the values
// (vectors, rays, hit records) that the messages quote.
#pragma once

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <sstream>
#include <string>

#include "probe/ProbeClient.h"
#include "core/Ray.h"

namespace feedback
{

// True when the messages are to be in Japanese (RAYLAB_LANG=ja).
inline bool japanese()
{
    static const bool ja = [] {
        const char *lang = std::getenv("RAYLAB_LANG");
        return lang != nullptr && std::strcmp(lang, "ja") == 0;
    }();
    return ja;
}

} // namespace feedback

// The message in the student's language.
inline std::string say(const char *en, const char *ja) { return feedback::japanese() ? ja : en; }
inline std::string say(const std::string &en, const std::string &ja)
{
    return feedback::japanese() ? ja : en;
}

// A number as a student reads it: up to 9 significant digits, "NaN", "infinity".
inline std::string num(Real x)
{
    if (std::isnan(x))
        return "NaN";
    if (std::isinf(x))
        return x > 0 ? "infinity" : "-infinity";
    if (x == 0)
        return "0"; // not "-0"
    std::ostringstream s;
    s << std::setprecision(9) << x;
    return s.str();
}

inline std::string str(const vec3 &v) { return "(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ")"; }
inline std::string str(const vec2 &v) { return "(" + num(v.x) + ", " + num(v.y) + ")"; }

inline std::string str(const Ray &r)
{
    return say("from " + str(r.m_Origin) + " in direction " + str(r.m_Direction),
               "始点 " + str(r.m_Origin) + "、方向 " + str(r.m_Direction));
}

// "ray from (..) in direction (..), tmin = .., tmax = .."
inline std::string str(const RayQuery &q)
{
    // The tests write "no upper bound" as 1e30.
    const bool unbounded = q.m_Tmax >= 1e29;
    const std::string tmax = unbounded ? say("1e30 (no limit)", "1e30 (上限なし)") : num(q.m_Tmax);
    return say("ray " + str(q.m_Ray) + ", tmin = " + num(q.m_Tmin) + ", tmax = " + tmax,
               "レイ (" + str(q.m_Ray) + ")、tmin = " + num(q.m_Tmin) + "、tmax = " + tmax);
}

// A triangle's three vertices.
inline std::string str(const TriangleSpec &t)
{
    return "[" + str(t.m_Vertices[0]) + ", " + str(t.m_Vertices[1]) + ", " + str(t.m_Vertices[2]) + "]";
}

inline std::string materialName(int id)
{
    if (id == HitAnswer::kNullMaterial)
        return say("no material (m_pMaterial == nullptr)", "マテリアルなし (m_pMaterial == nullptr)");
    if (id == HitAnswer::kForeignMaterial)
        return say("a material pointer that belongs to no triangle",
                   "どの三角形のものでもないマテリアルのポインタ");
    return say("material " + std::to_string(id), "マテリアル " + std::to_string(id));
}

// Every field of what a hit function returned.
inline std::string str(const HitAnswer &a)
{
    if (!a.m_Hit)
        return say("false (no hit)", "false (交差なし)");
    return say("true with t = " + num(a.m_ParamT) + ", hit point " + str(a.m_HitPos) + ", normal " +
                   str(a.m_Normal) + ", texcoord " + str(a.m_Texcoord) + ", " + materialName(a.m_Material),
               "true、t = " + num(a.m_ParamT) + "、交点 " + str(a.m_HitPos) + "、法線 " + str(a.m_Normal) +
                   "、テクスチャ座標 " + str(a.m_Texcoord) + "、" + materialName(a.m_Material));
}

inline std::string yesNo(bool b) { return b ? "true" : "false"; }
