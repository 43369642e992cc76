#include "render/PixelTraceFindings.h"

#include <cmath>
#include <cstdio>
#include <functional>

namespace {

// How far a length may be from 1, a t or a position from the exact one, a texcoord
// outside its triangle, relative to their size: far above rounding, far below any
// mistake a finding is about.
constexpr Real kTolerance = 1e-6;

const MessageRow<FindingKind> kFindingTexts[] = {
    {FindingKind::MissedHit,
     {"TriangleMesh::hit found no hit, but triangle {triangle} is hit at t = {t}, inside ({tmin}, {tmax}). "
      "Look at the TODO in TriangleMesh::hit: ask every triangle, with tmin and the nearest t so far.",
      "TriangleMesh::hit は交点なしと答えましたが、三角形 {triangle} が t = {t} で当たります (範囲 ({tmin}, {tmax}) "
      "の中)。TriangleMesh::hit の TODO を確かめてください: すべての三角形に、tmin とそれまでで一番手前の t "
      "で問い合わせます。"}},
    {FindingKind::NotNearest,
     {"TriangleMesh::hit answered t = {got}, but triangle {triangle} is nearer, at t = {t}. "
      "Look at the TODO in TriangleMesh::hit: keep the nearest hit, and ask each triangle only for hits nearer "
      "than it.",
      "TriangleMesh::hit は t = {got} と答えましたが、三角形 {triangle} の方が手前です (t = {t})。"
      "TriangleMesh::hit の TODO を確かめてください: 一番手前の交点を残し、各三角形にはそれより手前の交点だけを"
      "問い合わせます。"}},
    {FindingKind::HitOutsideInterval,
     {"TriangleMesh::hit answered t = {got}, outside the interval ({tmin}, {tmax}) it was asked for. "
      "Look at the TODO in TriangleMesh::hit: pass tmin and tmax on to the triangles.",
      "TriangleMesh::hit は t = {got} と答えましたが、問い合わせの範囲 ({tmin}, {tmax}) の外です。"
      "TriangleMesh::hit の TODO を確かめてください: tmin と tmax を三角形に渡します。"}},
    {FindingKind::RecordNotOfNearest,
     {"TriangleMesh::hit's record is not that of the nearest hit (triangle {triangle}, t = {t}): its position "
      "{position} is not r.at(t) = {expected}. Look at the TODO in TriangleMesh::hit: keep the whole record of "
      "the nearest hit.",
      "TriangleMesh::hit の交点情報が一番手前の交点 (三角形 {triangle}、t = {t}) のものではありません: 位置 "
      "{position} が r.at(t) = {expected} と違います。TriangleMesh::hit の TODO を確かめてください: "
      "一番手前の交点の情報を丸ごと残します。"}},
    {FindingKind::FalseBlocker,
     {"TriangleMesh::shadowHit said the light is blocked, but no triangle lies between the point and the light "
      "(t in ({tmin}, {tmax})). Look at the TODO in TriangleMesh::shadowHit: only hits with tmin < t < tmax block.",
      "TriangleMesh::shadowHit は光が遮られると答えましたが、点と光源の間 (t が ({tmin}, {tmax}) の範囲) "
      "に三角形はありません。TriangleMesh::shadowHit の TODO を確かめてください: tmin < t < tmax "
      "の交点だけが光を遮ります。"}},
    {FindingKind::SelfShadow,
     {"shadow acne: the surface shadows itself. TriangleMesh::shadowHit said the light is blocked, but the only "
      "triangle on the shadow ray is triangle {triangle}, the surface the ray starts from (t = {t}). See "
      "shadowHit's tmin: pass tmin on to the triangles.",
      "シャドウアクネ: 面が自分自身に影を落としています。TriangleMesh::shadowHit は光が遮られると答えましたが、"
      "影のレイの上にある三角形はレイの出発点の面 (三角形 {triangle}、t = {t}) だけです。shadowHit の tmin "
      "を確かめてください: tmin を三角形に渡します。"}},
    {FindingKind::MissedBlocker,
     {"TriangleMesh::shadowHit said the light is not blocked, but triangle {triangle} blocks it at t = {t}, "
      "inside ({tmin}, {tmax}). Look at the TODO in TriangleMesh::shadowHit: return true as soon as any triangle "
      "blocks.",
      "TriangleMesh::shadowHit は光が遮られないと答えましたが、三角形 {triangle} が t = {t} で遮ります "
      "(範囲 ({tmin}, {tmax}) の中)。TriangleMesh::shadowHit の TODO を確かめてください: どれか 1 "
      "つの三角形が遮ればすぐ true を返します。"}},
    {FindingKind::NormalNotUnit,
     {"the normal in the hit record has length {length}, not 1. Look at the TODO in Triangle::hit: normalise the "
      "interpolated normal (eq. 6).",
      "交点情報の法線の長さが 1 ではなく {length} です。Triangle::hit の TODO を確かめてください: "
      "補間した法線を正規化します (式 6)。"}},
    {FindingKind::NormalNotFinite,
     {"the normal in the hit record is not a finite number: {normal}. Look at the TODO in Triangle::hit (a "
      "division by a length of 0?) and at the vertex normals from MeshLoader::computeSmoothNormals.",
      "交点情報の法線が有限の数ではありません: {normal}。Triangle::hit の TODO (長さ 0 での割り算?) と、"
      "MeshLoader::computeSmoothNormals の頂点法線を確かめてください。"}},
    {FindingKind::TexcoordNotFinite,
     {"the texture coordinate in the hit record is not a finite number: {texcoord}. Look at the TODO in "
      "Triangle::hit: interpolate the texcoords with alpha, beta, gamma.",
      "交点情報のテクスチャ座標が有限の数ではありません: {texcoord}。Triangle::hit の TODO を確かめてください: "
      "テクスチャ座標を alpha, beta, gamma で補間します。"}},
    {FindingKind::NormalOpposesFace,
     {"the normal {normal} points to the other side of triangle {triangle} from all three of its vertex normals. "
      "Look at the TODO in Triangle::hit: the weights alpha, beta, gamma belong to v0, v1, v2 and are all >= 0.",
      "法線 {normal} が、三角形 {triangle} の 3 つの頂点法線とは面の反対側を向いています。Triangle::hit の "
      "TODO を確かめてください: 重み alpha, beta, gamma は v0, v1, v2 のもので、どれも 0 以上です。"}},
    {FindingKind::VertexNormalNotUnit,
     {"vertex {corner} of triangle {triangle} has a normal of length {length}, not 1. Look at the TODO "
      "vertex-normals in MeshLoader::computeSmoothNormals: normalise the sum.",
      "三角形 {triangle} の頂点 {corner} の法線の長さが 1 ではなく {length} です。"
      "MeshLoader::computeSmoothNormals の TODO vertex-normals を確かめてください: 和を正規化します。"}},
    {FindingKind::VertexNormalZero,
     {"vertex {corner} of triangle {triangle} has the normal (0, 0, 0), though the triangle uses it. Look at the "
      "TODO face-normals in MeshLoader::computeSmoothNormals: every triangle adds its face normal to each of its "
      "three vertices.",
      "三角形 {triangle} の頂点 {corner} の法線が (0, 0, 0) です (三角形が使っている頂点なのに)。"
      "MeshLoader::computeSmoothNormals の TODO face-normals を確かめてください: "
      "どの三角形も、自分の 3 つの頂点すべてに面法線を足します。"}},
    {FindingKind::TexcoordOutsideTriangle,
     {"the texture coordinate {texcoord} is not inside the triangle of the vertex texcoords of triangle "
      "{triangle}. Look at the TODO in Triangle::hit (interpolate with alpha, beta, gamma) and at "
      "TriangleMesh::hit (keep the whole record of the nearest hit).",
      "テクスチャ座標 {texcoord} が、三角形 {triangle} の頂点のテクスチャ座標が作る三角形の中にありません。"
      "Triangle::hit の TODO (alpha, beta, gamma で補間) と TriangleMesh::hit (一番手前の交点の情報を丸ごと残す) "
      "を確かめてください。"}},
};

// record_not_of_nearest when no triangle at all is hit at the record's t.
const Text kNoTriangleAtT = {
    "TriangleMesh::hit answered t = {got}, but no triangle is hit there: the record is not that of any "
    "triangle's hit. Look at the TODO in TriangleMesh::hit: keep the whole record of the nearest hit.",
    "TriangleMesh::hit は t = {got} と答えましたが、そこで当たる三角形はありません: "
    "どの三角形の交点情報でもありません。TriangleMesh::hit の TODO を確かめてください: "
    "一番手前の交点の情報を丸ごと残します。"};

using Emit = std::function<void(FindingKind, const Text *, MessageValues)>;

bool isFinite(const vec3 &v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool isFinite(const vec2 &v) { return std::isfinite(v.x) && std::isfinite(v.y); }
bool isUnit(Real length) { return std::fabs(length - 1) <= kTolerance; }
bool sameT(Real a, Real b) { return std::fabs(a - b) <= kTolerance * std::max(Real(1), std::fabs(b)); }

// The nearest of hits (the lowest index among equal t, as brute force keeps the first).
const TriangleHit *nearestOf(const std::vector<TriangleHit> &hits)
{
    const TriangleHit *nearest = nullptr;
    for (const TriangleHit &h : hits)
        if (!nearest || h.m_Isect.m_ParamT < nearest->m_Isect.m_ParamT)
            nearest = &h;
    return nearest;
}

const TriangleHit *hitAt(const std::vector<TriangleHit> &hits, Real t)
{
    for (const TriangleHit &h : hits)
        if (sameT(h.m_Isect.m_ParamT, t))
            return &h;
    return nullptr;
}

Real cross2(const vec2 &a, const vec2 &b) { return a.x * b.y - a.y * b.x; }

// Is uv inside the triangle of tri's vertex texcoords (within kTolerance)? A triangle of
// no area (a mesh without texcoords: all (0, 0)): inside its bounding box.
bool insideTexcoords(const Triangle &tri, const vec2 &uv)
{
    const vec2 &t0 = tri.m_Texcoords[0], &t1 = tri.m_Texcoords[1], &t2 = tri.m_Texcoords[2];
    const Real area = cross2(t1 - t0, t2 - t0);
    const Real size = std::max({Real(1), glm::length(t1 - t0), glm::length(t2 - t0)});
    if (std::fabs(area) <= kTolerance * size * size) {
        const vec2 lo = glm::min(t0, glm::min(t1, t2)), hi = glm::max(t0, glm::max(t1, t2));
        const Real slack = kTolerance * size;
        return uv.x >= lo.x - slack && uv.x <= hi.x + slack && uv.y >= lo.y - slack && uv.y <= hi.y + slack;
    }
    const Real b1 = cross2(uv - t0, t2 - t0) / area;
    const Real b2 = cross2(t1 - t0, uv - t0) / area;
    return b1 >= -kTolerance && b2 >= -kTolerance && 1 - b1 - b2 >= -kTolerance;
}

// Is n on the other side of the face from all three vertex normals?
bool opposesFace(const Triangle &tri, const vec3 &n)
{
    const vec3 face = tri.faceNormal();
    int front = 0, back = 0;
    for (const vec3 &vn : tri.m_Normals) {
        front += glm::dot(vn, face) > 0;
        back += glm::dot(vn, face) < 0;
    }
    const Real side = glm::dot(n, face);
    return (front == 3 && side < 0) || (back == 3 && side > 0);
}

// What is wrong with a record of triangle index tri itself (its normal and texcoord), and
// with tri's vertex normals.
void recordFindings(const HitRecord &rec, const Triangle &tri, std::size_t index, const Emit &emit)
{
    const std::string triangle = std::to_string(index);
    if (!isFinite(rec.m_Normal))
        emit(FindingKind::NormalNotFinite, nullptr, {{"normal", traceVector(rec.m_Normal)}});
    else if (!isUnit(glm::length(rec.m_Normal)))
        emit(FindingKind::NormalNotUnit, nullptr, {{"length", traceNumber(glm::length(rec.m_Normal))}});
    if (isFinite(rec.m_Normal) && opposesFace(tri, rec.m_Normal))
        emit(FindingKind::NormalOpposesFace, nullptr, {{"normal", traceVector(rec.m_Normal)}, {"triangle", triangle}});
    if (!isFinite(rec.m_Texcoord))
        emit(FindingKind::TexcoordNotFinite, nullptr, {{"texcoord", traceVector(rec.m_Texcoord)}});
    else if (!insideTexcoords(tri, rec.m_Texcoord))
        emit(FindingKind::TexcoordOutsideTriangle, nullptr,
             {{"texcoord", traceVector(rec.m_Texcoord)}, {"triangle", triangle}});
    for (int k = 0; k < 3; k++) {
        const Real length = glm::length(tri.m_Normals[k]);
        const MessageValues where = {{"corner", std::to_string(k)}, {"triangle", triangle}};
        if (length == 0)
            emit(FindingKind::VertexNormalZero, nullptr, where);
        else if (!isUnit(length)) {
            MessageValues values = where;
            values.push_back({"length", traceNumber(length)});
            emit(FindingKind::VertexNormalNotUnit, nullptr, values);
        }
    }
}

MessageValues interval(const ObjectAnswer &a)
{
    return {{"tmin", traceNumber(a.m_TMin)}, {"tmax", traceNumber(a.m_TMax)}};
}

MessageValues withHit(MessageValues values, const TriangleHit &h)
{
    values.push_back({"triangle", std::to_string(h.m_Triangle)});
    values.push_back({"t", traceNumber(h.m_Isect.m_ParamT)});
    return values;
}

void hitFindings(const TracedRay &ray, const ObjectAnswer &a, const Emit &emit)
{
    const TriangleHit *nearest = nearestOf(a.m_Exact);
    if (!a.m_Hit) {
        if (nearest)
            emit(FindingKind::MissedHit, nullptr, withHit(interval(a), *nearest));
        return;
    }
    const HitRecord &rec = a.m_Record;
    const Real t = rec.m_ParamT;
    const std::pair<std::string, std::string> got = {"got", traceNumber(t)};
    if (!(t > a.m_TMin && t < a.m_TMax)) {
        MessageValues values = interval(a);
        values.push_back(got);
        emit(FindingKind::HitOutsideInterval, nullptr, values);
        return;
    }
    const TriangleHit *match = hitAt(a.m_Exact, t);
    if (!match) {
        emit(FindingKind::RecordNotOfNearest, &kNoTriangleAtT, {got});
        return;
    }
    if (!sameT(match->m_Isect.m_ParamT, nearest->m_Isect.m_ParamT)) {
        emit(FindingKind::NotNearest, nullptr, withHit({got}, *nearest));
    } else {
        const vec3 expected = ray.m_Ray.at(t);
        if (glm::length(rec.m_HitPos - expected) > kTolerance * std::max(Real(1), glm::length(expected)))
            emit(FindingKind::RecordNotOfNearest, nullptr,
                 withHit({{"position", traceVector(rec.m_HitPos)}, {"expected", traceVector(expected)}}, *match));
    }
    recordFindings(rec, (*a.m_pTriangles)[match->m_Triangle], match->m_Triangle, emit);
}

void shadowFindings(const ObjectAnswer &a, const Emit &emit)
{
    if (a.m_Hit && a.m_Exact.empty()) {
        if (!a.m_StartsOn.empty() && a.m_Beyond.empty())
            emit(FindingKind::SelfShadow, nullptr, withHit({}, a.m_StartsOn.front()));
        else
            emit(FindingKind::FalseBlocker, nullptr, interval(a));
    } else if (!a.m_Hit && !a.m_Exact.empty()) {
        emit(FindingKind::MissedBlocker, nullptr, withHit(interval(a), *nearestOf(a.m_Exact)));
    }
}

} // namespace

const FindingKind kAllFindingKinds[14] = {
    FindingKind::MissedHit,          FindingKind::NotNearest,
    FindingKind::HitOutsideInterval, FindingKind::RecordNotOfNearest,
    FindingKind::FalseBlocker,       FindingKind::SelfShadow,
    FindingKind::MissedBlocker,      FindingKind::NormalNotUnit,
    FindingKind::NormalNotFinite,    FindingKind::TexcoordNotFinite,
    FindingKind::NormalOpposesFace,  FindingKind::VertexNormalNotUnit,
    FindingKind::VertexNormalZero,   FindingKind::TexcoordOutsideTriangle,
};

const char *findingName(FindingKind kind)
{
    switch (kind) {
    case FindingKind::MissedHit:
        return "missed_hit";
    case FindingKind::NotNearest:
        return "not_nearest";
    case FindingKind::HitOutsideInterval:
        return "hit_outside_interval";
    case FindingKind::RecordNotOfNearest:
        return "record_not_of_nearest";
    case FindingKind::FalseBlocker:
        return "false_blocker";
    case FindingKind::SelfShadow:
        return "self_shadow";
    case FindingKind::MissedBlocker:
        return "missed_blocker";
    case FindingKind::NormalNotUnit:
        return "normal_not_unit";
    case FindingKind::NormalNotFinite:
        return "normal_not_finite";
    case FindingKind::TexcoordNotFinite:
        return "texcoord_not_finite";
    case FindingKind::NormalOpposesFace:
        return "normal_opposes_face";
    case FindingKind::VertexNormalNotUnit:
        return "vertex_normal_not_unit";
    case FindingKind::VertexNormalZero:
        return "vertex_normal_zero";
    case FindingKind::TexcoordOutsideTriangle:
        return "texcoord_outside_triangle";
    }
    return "unknown";
}

std::string findingMessage(const Finding &finding, Lang lang)
{
    const Text *text = finding.m_pText ? finding.m_pText : &rowOf(kFindingTexts, finding.m_Kind)->m_Text;
    return say(*text, lang, finding.m_Values);
}

void addFindings(const TracedRay &ray, int index, std::vector<Finding> &findings)
{
    const Emit emit = [&](FindingKind kind, const Text *text, MessageValues values) {
        findings.push_back({kind, text, std::move(values), index, ray.m_Depth});
    };
    for (const ObjectAnswer &a : ray.m_Answers) {
        if (!a.m_pTriangles)
            continue;
        if (ray.m_Kind == RayKind::Shadow)
            shadowFindings(a, emit);
        else
            hitFindings(ray, a, emit);
    }
}

std::string traceNumber(Real v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

std::string traceVector(const vec3 &v)
{
    return "(" + traceNumber(v.x) + ", " + traceNumber(v.y) + ", " + traceNumber(v.z) + ")";
}

std::string traceVector(const vec2 &v) { return "(" + traceNumber(v.x) + ", " + traceNumber(v.y) + ")"; }
