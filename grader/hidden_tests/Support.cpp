#include "Support.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <map>

namespace hidden
{

namespace
{

using oracle::PlaneHit;
using oracle::Verdict;

bool finite(const vec3 &v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const vec2 &v) { return std::isfinite(v.x) && std::isfinite(v.y); }
Real dist(const vec3 &a, const vec3 &b) { return std::sqrt(glm::dot(a - b, a - b)); }
Real dist(const vec2 &a, const vec2 &b) { return std::sqrt(glm::dot(a - b, a - b)); }
Real len(const vec3 &a) { return std::sqrt(glm::dot(a, a)); }
bool unset(Real x) { return x == HitAnswer::kUnsetValue; }
bool unset(const vec3 &v) { return unset(v.x) || unset(v.y) || unset(v.z); }
bool unset(const vec2 &v) { return unset(v.x) || unset(v.y); }

std::string join(const std::vector<std::string> &parts, const std::string &sep)
{
    std::string s;
    for (size_t i = 0; i < parts.size(); i++)
        s += (i ? sep : "") + parts[i];
    return s;
}

// The last line of a failure report: how many of how many answers were wrong, e.g.
// "3 of 40 rays were answered wrongly." / "40 本のレイのうち 3 本の結果が間違っています。"
std::string tally(int wrong, size_t total, const std::string &en, const std::string &jaOf, const std::string &jaRest)
{
    return say("\n  " + std::to_string(wrong) + " of " + std::to_string(total) + " " + en,
               "\n  " + std::to_string(total) + " " + jaOf + std::to_string(wrong) + jaRest);
}

std::string kindWords(ProbeFailure::Kind kind)
{
    switch (kind) {
    case ProbeFailure::Kind::NotBuilt:
        return say("Your code did not build, so this could not be tested (see the compiler's messages).",
                   "コードがビルドできなかったため、テストできませんでした (コンパイラのメッセージを見てください)。");
    case ProbeFailure::Kind::Crashed:
        return say("Your code crashed (for example: an array index out of range, a null pointer, "
                   "or deleting something twice).",
                   "コードが異常終了しました (配列の範囲外アクセス、ヌルポインタ、二重 delete など)。");
    case ProbeFailure::Kind::TimedOut:
        return say("Your code took too long (an endless loop?).",
                   "時間がかかりすぎました (無限ループになっていませんか?)。");
    case ProbeFailure::Kind::MemoryLimit:
        return say("Your code used too much memory.", "メモリを使いすぎました。");
    case ProbeFailure::Kind::OutputLimit:
        return say("Your code printed too much.", "出力 (cout / printf) が多すぎます。");
    case ProbeFailure::Kind::BadAnswer:
        return say("The answer that came back from your code was damaged (is memory being overwritten?).",
                   "コードから返ってきた答えが壊れていました (メモリを壊していませんか?)。");
    }
    return "";
}

// Timeouts cost the probe's whole time limit each, so after one in a test the rest of
// that test is not run, and after kMaxTimeouts of one function it is not called again.
constexpr int kMaxTimeouts = 3;

struct TimeoutBook
{
    std::string m_Test;                      // the test the count below belongs to
    bool m_TimedOutInTest = false;
    std::map<std::string, int> m_PerFunction; // timeouts of each function so far
};

TimeoutBook &timeouts()
{
    static TimeoutBook book;
    return book;
}

std::string currentTest()
{
    const ::testing::TestInfo *info = ::testing::UnitTest::GetInstance()->current_test_info();
    return info ? std::string(info->test_suite_name()) + "." + info->name() : std::string();
}

bool guarded(const char *function, const std::string &what, const std::function<void()> &call)
{
    TimeoutBook &book = timeouts();
    if (book.m_Test != currentTest()) {
        book.m_Test = currentTest();
        book.m_TimedOutInTest = false;
    }
    if (book.m_TimedOutInTest || book.m_PerFunction[function] >= kMaxTimeouts) {
        ADD_FAILURE() << say(std::string(function) + ": " + what + " was not tested, because your code already took "
                                 "too long (an endless loop?) " +
                                 (book.m_TimedOutInTest ? "earlier in this test." : "in several earlier tests."),
                             std::string(function) + ": " + what + " はテストしませんでした。" +
                                 (book.m_TimedOutInTest ? "このテストの前の入力" : "これまでのいくつかのテスト") +
                                 "で、すでに時間がかかりすぎていたためです (無限ループ?)。");
        return false;
    }
    try {
        call();
        return true;
    } catch (const ProbeFailure &e) {
        if (e.kind() == ProbeFailure::Kind::TimedOut) {
            book.m_TimedOutInTest = true;
            book.m_PerFunction[function]++;
        }
        ADD_FAILURE() << say(std::string(function) + ": could not test " + what + ". " + kindWords(e.kind()) +
                                 "\nDetails: " + e.what(),
                             std::string(function) + ": " + what + " をテストできませんでした。" +
                                 kindWords(e.kind()) + "\n詳細: " + e.what());
    } catch (const std::exception &e) {
        ADD_FAILURE() << say(std::string(function) + ": could not test " + what + ": " + e.what(),
                             std::string(function) + ": " + what + " をテストできませんでした: " + e.what());
    }
    return false;
}

template <class T> bool sizeOk(const char *function, const std::vector<T> &got, size_t want, const std::string &what)
{
    if (got.size() == want)
        return true;
    ADD_FAILURE() << say(std::string(function) + ": for " + what + " " + std::to_string(want) +
                             " answers were expected, " + std::to_string(got.size()) + " came back.",
                         std::string(function) + ": " + what + " について " + std::to_string(want) +
                             " 個の答えを期待しましたが、" + std::to_string(got.size()) + " 個返ってきました。");
    return false;
}

// ---------------------------------------------------------------------------
// TriangleMesh::hit

struct TriInfo
{
    const TriangleSpec *m_Spec = nullptr;
    int m_Pos = -1; // position in m_Triangles
    PlaneHit m_Plane;
    Verdict m_Verdict = Verdict::Miss;
};

std::vector<TriInfo> analyse(const std::vector<TriangleSpec> &mesh, const RayQuery &q)
{
    std::vector<TriInfo> info(mesh.size());
    for (size_t i = 0; i < mesh.size(); i++) {
        info[i].m_Spec = &mesh[i];
        info[i].m_Pos = int(i);
        info[i].m_Plane =
            oracle::planeHit(q.m_Ray, mesh[i].m_Vertices[0], mesh[i].m_Vertices[1], mesh[i].m_Vertices[2]);
        info[i].m_Verdict = oracle::classify(info[i].m_Plane, q.m_Tmin, q.m_Tmax);
    }
    return info;
}

const TriInfo *byId(const std::vector<TriInfo> &info, int id)
{
    for (const TriInfo &t : info)
        if (t.m_Spec->m_Material == id)
            return &t;
    return nullptr;
}

std::string triName(const TriInfo &t)
{
    return say("triangle " + std::to_string(t.m_Spec->m_Material) + " (m_Triangles[" + std::to_string(t.m_Pos) +
                   "])",
               "三角形 " + std::to_string(t.m_Spec->m_Material) + " (m_Triangles[" + std::to_string(t.m_Pos) + "])");
}

// At the start of an English sentence.
std::string cap(std::string s)
{
    if (!feedback::japanese() && !s.empty() && s[0] >= 'a' && s[0] <= 'z')
        s[0] = char(s[0] - 'a' + 'A');
    return s;
}

vec3 hitPoint(const Ray &r, Real t) { return r.m_Origin + t * r.m_Direction; }

Real posTol(const Ray &r, Real t) { return 1e-5 * std::max<Real>(1, len(r.m_Origin) + std::fabs(t) * len(r.m_Direction)); }

std::string recordOf(const TriInfo &t, const Ray &r)
{
    const Real tt = t.m_Plane.m_T;
    return say("the hit of " + triName(t) + ": t = " + num(tt) + ", hit point " + str(hitPoint(r, tt)) +
                   ", normal " + str(t.m_Spec->m_Normals[0]) + ", texcoord " + str(t.m_Spec->m_Texcoords[0]) +
                   ", material " + std::to_string(t.m_Spec->m_Material),
               triName(t) + " との交差: t = " + num(tt) + "、交点 " + str(hitPoint(r, tt)) + "、法線 " +
                   str(t.m_Spec->m_Normals[0]) + "、テクスチャ座標 " + str(t.m_Spec->m_Texcoords[0]) +
                   "、マテリアル " + std::to_string(t.m_Spec->m_Material));
}

// What is wrong in the record `a`, taken as the hit of triangle t.
std::vector<std::string> fieldProblems(const TriInfo &t, const Ray &r, const HitAnswer &a)
{
    std::vector<std::string> p;
    const Real tt = t.m_Plane.m_T;
    const Real tTol = oracle::tolT(tt) * (t.m_Plane.m_Cos < oracle::kGrazingCos ? 100 : 1);
    if (unset(a.m_ParamT))
        p.push_back(say("record.m_ParamT was never written", "record.m_ParamT に値が入っていません"));
    else if (!(std::fabs(a.m_ParamT - tt) <= tTol))
        p.push_back(say("t is " + num(a.m_ParamT) + " instead of " + num(tt),
                        "t が " + num(tt) + " ではなく " + num(a.m_ParamT) + " です"));
    const vec3 pos = hitPoint(r, tt);
    if (unset(a.m_HitPos))
        p.push_back(say("record.m_HitPos was never written", "record.m_HitPos に値が入っていません"));
    else if (!finite(a.m_HitPos) || !(dist(a.m_HitPos, pos) <= posTol(r, tt)))
        p.push_back(say("the hit point is " + str(a.m_HitPos) + " instead of " + str(pos),
                        "交点が " + str(pos) + " ではなく " + str(a.m_HitPos) + " です"));
    // The normal's sign is not judged here: a Triangle::hit that flips normals towards
    // the ray is a mistake in Triangle.cpp, which the interpolation tests catch; these
    // tests grade TriangleMesh.cpp.
    const vec3 n = t.m_Spec->m_Normals[0];
    if (unset(a.m_Normal))
        p.push_back(say("record.m_Normal was never written", "record.m_Normal に値が入っていません"));
    else if (!finite(a.m_Normal) || !(dist(a.m_Normal, n) <= kNormalTol || dist(a.m_Normal, -n) <= kNormalTol))
        p.push_back(say("the normal is " + str(a.m_Normal) + " instead of " + str(n),
                        "法線が " + str(n) + " ではなく " + str(a.m_Normal) + " です"));
    const vec2 tc = t.m_Spec->m_Texcoords[0];
    if (unset(a.m_Texcoord))
        p.push_back(say("record.m_Texcoord was never written", "record.m_Texcoord に値が入っていません"));
    else if (!finite(a.m_Texcoord) || !(dist(a.m_Texcoord, tc) <= kTexTol))
        p.push_back(say("the texcoord is " + str(a.m_Texcoord) + " instead of " + str(tc),
                        "テクスチャ座標が " + str(tc) + " ではなく " + str(a.m_Texcoord) + " です"));
    if (a.m_Material != t.m_Spec->m_Material) {
        if (a.m_Material == HitAnswer::kUnsetMaterial)
            p.push_back(say("record.m_pMaterial was never written", "record.m_pMaterial に値が入っていません"));
        else
            p.push_back(say("the material is " + materialName(a.m_Material) + " instead of material " +
                                std::to_string(t.m_Spec->m_Material),
                            "マテリアルが マテリアル " + std::to_string(t.m_Spec->m_Material) + " ではなく " +
                                materialName(a.m_Material) + " です"));
    }
    return p;
}

// Why triangle t does not count for q (its verdict is Miss), as a sentence. shadow:
// worded for shadowHit.
std::string whyNotCounted(const TriInfo &t, const RayQuery &q, bool shadow = false)
{
    const PlaneHit &h = t.m_Plane;
    const std::string name = triName(t);
    if (!h.m_Valid)
        return say(cap(name) + " has no area or is parallel to the ray: it can never be hit.",
                   name + " は面積が 0 か、レイと平行なので、交差することはありません。");
    if (h.minBary() < -oracle::kEdgeMargin)
        return say("The ray passes outside " + name + " (it does not go through that triangle at all).",
                   "レイは " + name + " の外側を通ります (その三角形を通っていません)。");
    const std::string passOn =
        shadow ? say("pass tmin and tmax on to each triangle's shadowHit", "tmin と tmax を各三角形の shadowHit に渡しましょう")
               : say("pass tmin, and tmax or the nearest t so far, on to each triangle's hit",
                     "tmin と、tmax またはそれまでで一番近い t を、各三角形の hit に渡しましょう");
    if (h.m_T <= q.m_Tmin) {
        if (h.m_T < 0 && q.m_Tmin >= 0)
            return say(cap(name) + " is behind the ray's origin (t = " + num(h.m_T) + "), so it does not count.",
                       name + " はレイの始点より後ろ (t = " + num(h.m_T) + ") なので数えません。");
        return say(cap(name) + " is at t = " + num(h.m_T) + ", which is not greater than tmin = " + num(q.m_Tmin) +
                       ", so it does not count (only tmin < t < tmax counts: " + passOn + ").",
                   name + " は t = " + num(h.m_T) + " で、tmin = " + num(q.m_Tmin) +
                       " より大きくないので数えません (tmin < t < tmax だけが有効です。" + passOn + ")。");
    }
    return say(cap(name) + " is at t = " + num(h.m_T) + ", which is not less than tmax = " + num(q.m_Tmax) +
                   (shadow ? " (the light)" : "") + ", so it does not count (only tmin < t < tmax counts: " + passOn +
                   ").",
               name + " は t = " + num(h.m_T) + " で、tmax = " + num(q.m_Tmax) + (shadow ? " (光源)" : "") +
                   " より小さくないので数えません (tmin < t < tmax だけが有効です。" + passOn + ")。");
}

bool contains(const std::vector<int> &ids, int id) { return std::find(ids.begin(), ids.end(), id) != ids.end(); }

// When t lies just inside one end of (tmin, tmax) (within 1 % of |t|, beyond rounding):
// a hint that an epsilon of the submission's own shrinks the interval; else "".
std::string boundEpsilonHint(Real t, const RayQuery &q)
{
    const Real near = 1e-2 * std::max(Real(1e-300), std::fabs(t));
    const bool afterTmin = t - q.m_Tmin > oracle::tolT(t) && t - q.m_Tmin < near;
    const bool beforeTmax = q.m_Tmax - t > oracle::tolT(t) && q.m_Tmax - t < near;
    if (!afterTmin && !beforeTmax)
        return "";
    const std::string gap = num(afterTmin ? t - q.m_Tmin : q.m_Tmax - t);
    return afterTmin ? say(" That hit lies only " + gap + " after tmin, but inside the interval: does the code "
                               "add an epsilon of its own to tmin? Pass tmin on as it is.",
                           " その交点は tmin のわずか " + gap + " 後ですが、範囲の内側です。tmin に自分で epsilon "
                               "を足していませんか? tmin はそのまま渡しましょう。")
                     : say(" That hit lies only " + gap + " before tmax, but inside the interval: does the code "
                               "subtract an epsilon of its own from tmax? Pass tmax on as it is.",
                           " その交点は tmax のわずか " + gap + " 手前ですが、範囲の内側です。tmax から自分で "
                               "epsilon を引いていませんか? tmax はそのまま渡しましょう。");
}

} // namespace


// ---------------------------------------------------------------------------

bool runMeshHit(const std::vector<TriangleSpec> &mesh, const std::vector<RayQuery> &queries,
                std::vector<HitAnswer> &answers, const std::string &what)
{
    return guarded("TriangleMesh::hit", what,
                   [&] { answers = ProbeClient().meshHit(mesh, queries); }) &&
           sizeOk("TriangleMesh::hit", answers, queries.size(), what);
}

bool runShadowHit(const std::vector<TriangleSpec> &mesh, const std::vector<RayQuery> &queries,
                  std::vector<bool> &answers, const std::string &what)
{
    return guarded("TriangleMesh::shadowHit", what,
                   [&] { answers = ProbeClient().meshShadowHit(mesh, queries); }) &&
           sizeOk("TriangleMesh::shadowHit", answers, queries.size(), what);
}

bool runTriangleHit(const TriangleSpec &triangle, const std::vector<RayQuery> &queries,
                    std::vector<HitAnswer> &answers, const std::string &what)
{
    return guarded("Triangle::hit", what, [&] { answers = ProbeClient().triangleHit(triangle, queries); }) &&
           sizeOk("Triangle::hit", answers, queries.size(), what);
}

bool runSmoothNormals(const std::vector<vec3> &verts, const std::vector<unsigned int> &tris,
                      std::vector<vec3> &normals, const std::string &what)
{
    return guarded("MeshLoader::computeSmoothNormals", what,
                   [&] { normals = ProbeClient().smoothNormals(verts, tris); }) &&
           sizeOk("MeshLoader::computeSmoothNormals", normals, verts.size(), what);
}

vec2 tagOf(int id) { return vec2(0.001 * (id + 1), 0.5 + 0.0005 * (id + 1)); }

TriangleSpec meshTri(const vec3 &v0, const vec3 &v1, const vec3 &v2, int id)
{
    TriangleSpec t;
    t.m_Vertices[0] = v0;
    t.m_Vertices[1] = v1;
    t.m_Vertices[2] = v2;
    const vec3 n = oracle::unitFaceNormal(v0, v1, v2);
    for (int k = 0; k < 3; k++) {
        t.m_Normals[k] = n;
        t.m_Texcoords[k] = tagOf(id);
    }
    t.m_Material = id;
    return t;
}

int positionOf(const std::vector<TriangleSpec> &mesh, int id)
{
    for (size_t i = 0; i < mesh.size(); i++)
        if (mesh[i].m_Material == id)
            return int(i);
    return -1;
}

RayQuery query(const vec3 &origin, const vec3 &direction, Real tmin, Real tmax)
{
    RayQuery q;
    q.m_Ray = Ray(origin, direction);
    q.m_Tmin = tmin;
    q.m_Tmax = tmax;
    return q;
}

TriangleSpec slab(Real cx, Real cy, Real s, Real z0, Real a, Real b, bool down, int id)
{
    const auto at = [&](Real dx, Real dy) { return vec3(cx + dx, cy + dy, z0 + a * dx + b * dy); };
    const vec3 v0 = at(-3 * s, -3 * s), v1 = at(6 * s, -3 * s), v2 = at(-3 * s, 6 * s);
    return down ? meshTri(v0, v2, v1, id) : meshTri(v0, v1, v2, id);
}

TriangleSpec exactSquare(Real z, int id, bool down)
{
    const vec3 v0(-1, -1, z), v1(3, -1, z), v2(-1, 3, z);
    return down ? meshTri(v0, v2, v1, id) : meshTri(v0, v1, v2, id);
}

std::string idList(const std::vector<TriangleSpec> &mesh, size_t max)
{
    std::string s;
    for (size_t i = 0; i < mesh.size() && i < max; i++)
        s += (i ? ", " : "") + std::to_string(mesh[i].m_Material);
    if (mesh.size() > max)
        s += say(" and " + std::to_string(mesh.size() - max) + " more", " ほか " + std::to_string(mesh.size() - max) + " 個");
    return s;
}

Acceptable hitOf(std::vector<int> ids)
{
    Acceptable a;
    a.m_Ids = std::move(ids);
    return a;
}

Acceptable noHit()
{
    Acceptable a;
    a.m_MissOk = true;
    return a;
}

Acceptable oracleAcceptable(const std::vector<TriangleSpec> &mesh, const RayQuery &q)
{
    const std::vector<TriInfo> info = analyse(mesh, q);
    Real nearest = std::numeric_limits<Real>::infinity();
    for (const TriInfo &t : info)
        if (t.m_Verdict == Verdict::Hit)
            nearest = std::min(nearest, t.m_Plane.m_T);
    Acceptable a;
    a.m_MissOk = std::isinf(nearest);
    for (const TriInfo &t : info) {
        if (t.m_Verdict == Verdict::Miss)
            continue;
        // A triangle may be the answer unless a clear hit is clearly nearer.
        if (std::isinf(nearest) || t.m_Plane.m_T <= nearest + 2 * oracle::tolT(nearest))
            a.m_Ids.push_back(t.m_Spec->m_Material);
    }
    return a;
}

std::string judgeMeshHit(const std::vector<TriangleSpec> &mesh, const RayQuery &q, const HitAnswer &got,
                         const Acceptable &want)
{
    const std::vector<TriInfo> info = analyse(mesh, q);
    const Ray &r = q.m_Ray;

    // The expected answer, in words.
    std::vector<const TriInfo *> wanted;
    for (int id : want.m_Ids)
        if (const TriInfo *t = byId(info, id))
            wanted.push_back(t);
    std::string expected;
    if (wanted.empty()) {
        expected = say("false (no triangle is hit with tmin < t < tmax)",
                       "false (tmin < t < tmax で交差する三角形はない)");
    } else if (wanted.size() == 1) {
        expected = (want.m_MissOk ? say("either false (the ray only grazes an edge) or ",
                                        "false (レイが辺をかすめるだけなので) か ")
                                  : std::string()) +
                   recordOf(*wanted[0], r);
    } else {
        std::vector<std::string> names;
        for (const TriInfo *t : wanted)
            names.push_back(triName(*t) + " (t = " + num(t->m_Plane.m_T) + ")");
        expected = (want.m_MissOk ? say("either false or ", "false か ") : std::string()) +
                   say("the hit of one of " + join(names, ", ") +
                           " (they are hit at the same t, so either is right), with every field of the record "
                           "from that one triangle",
                       join(names, "、") +
                           " のどれか 1 つとの交差 (同じ t で交差するのでどれでもよい)。ただし record "
                           "のすべての値がその 1 つの三角形のものであること");
    }
    const std::string head = say("Expected " + expected + ". Got " + str(got) + ".",
                                 "期待される結果: " + expected + "。実際の結果: " + str(got) + "。");

    if (!got.m_Hit) {
        if (want.m_MissOk)
            return "";
        return head + " " +
               say("TriangleMesh::hit returned false although " + triName(*wanted[0]) + " is hit at t = " +
                       num(wanted[0]->m_Plane.m_T) + ", inside (tmin, tmax). Test every triangle of m_Triangles "
                       "with its hit function and return true when one of them was hit.",
                   triName(*wanted[0]) + " と t = " + num(wanted[0]->m_Plane.m_T) +
                       " (tmin と tmax の間) で交差するのに、TriangleMesh::hit が false を返しました。"
                       "m_Triangles のすべての三角形を hit 関数で調べ、どれかと交差したら true を返しましょう。") +
               boundEpsilonHint(wanted[0]->m_Plane.m_T, q);
    }

    // A hit: whose record is it?
    if (contains(want.m_Ids, got.m_Material)) {
        const TriInfo *t = byId(info, got.m_Material);
        const std::vector<std::string> problems = fieldProblems(*t, r, got);
        if (problems.empty())
            return "";
        std::string hint;
        // A field taken from another triangle: the record mixes two triangles.
        for (const TriInfo &other : info) {
            if (&other == t || other.m_Verdict == Verdict::Miss)
                continue;
            const bool tFromOther = std::fabs(got.m_ParamT - other.m_Plane.m_T) <= oracle::tolT(other.m_Plane.m_T) &&
                                    std::fabs(got.m_ParamT - t->m_Plane.m_T) > oracle::tolT(t->m_Plane.m_T);
            const bool nFromOther = dist(got.m_Normal, other.m_Spec->m_Normals[0]) <= kNormalTol &&
                                    dist(got.m_Normal, t->m_Spec->m_Normals[0]) > kNormalTol;
            if (tFromOther || nFromOther) {
                hint = say(" Part of the record comes from " + triName(other) +
                               ": copy the whole record of the nearest triangle (record = that triangle's "
                               "HitRecord), not some fields of one triangle and some of another.",
                           " record の一部が " + triName(other) +
                               " のものになっています。一番手前の三角形の HitRecord をまるごと record "
                               "にコピーしましょう (別々の三角形の値を混ぜないこと)。");
                break;
            }
        }
        return head + " " + say("The record is that of " + triName(*t) + ", but ", triName(*t) + " の record ですが、") +
               join(problems, say("; ", "。")) + say(".", "。") + hint;
    }

    const TriInfo *g = byId(info, got.m_Material);
    if (g == nullptr) {
        // The material does not name a triangle: say what else is known.
        std::string hint = say(" The record's material is " + materialName(got.m_Material) +
                                   ": record.m_pMaterial must be the hit triangle's m_pMaterial (copy the whole "
                                   "record of the nearest hit).",
                               " record のマテリアルが " + materialName(got.m_Material) +
                                   " です。record.m_pMaterial は交差した三角形の m_pMaterial でなければなりません "
                                   "(一番手前の交差の record をまるごとコピーしましょう)。");
        if (wanted.empty())
            hint = say(" No triangle is hit inside (tmin, tmax), so hit must return false.",
                       " tmin と tmax の間で交差する三角形はないので、false を返すべきです。") +
                   hint;
        return head + hint;
    }

    if (g->m_Verdict == Verdict::Miss)
        return head + " " + say("The record is that of " + triName(*g) + ". ", triName(*g) + " の record です。") +
               whyNotCounted(*g, q);

    // g is really hit, but it is not the nearest.
    int firstHit = -1, lastHit = -1;
    for (const TriInfo &t : info) {
        if (t.m_Verdict == Verdict::Miss)
            continue;
        if (firstHit < 0)
            firstHit = t.m_Pos;
        lastHit = t.m_Pos;
    }
    std::string hint;
    const TriInfo *nearest = wanted.empty() ? nullptr : wanted[0];
    const std::string nearestText =
        nearest ? say(triName(*nearest) + " at t = " + num(nearest->m_Plane.m_T),
                      "t = " + num(nearest->m_Plane.m_T) + " の " + triName(*nearest))
                : std::string();
    const std::string nearBound = nearest ? boundEpsilonHint(nearest->m_Plane.m_T, q) : std::string();
    if (nearest && !nearBound.empty() && got.m_ParamT > nearest->m_Plane.m_T)
        hint = say("The record comes from " + triName(*g) + " at t = " + num(g->m_Plane.m_T) +
                       ", farther than " + nearestText + ".",
                   "record が " + triName(*g) + " (t = " + num(g->m_Plane.m_T) + ") のものですが、" +
                       nearestText + " の方が手前です。") +
               nearBound;
    else if (nearest && std::fabs(got.m_ParamT - nearest->m_Plane.m_T) <= oracle::tolT(nearest->m_Plane.m_T))
        hint = say("t is that of the nearest triangle, " + nearestText + ", but the other fields come from " +
                       triName(*g) + ": when a nearer hit is found, copy its whole record.",
                   "t は一番手前の " + nearestText + " のものですが、ほかの値は " + triName(*g) +
                       " のものです。より手前の交差が見つかったら、その record をまるごとコピーしましょう。");
    else if (g->m_Pos == lastHit && g->m_Pos != firstHit)
        hint = say("The record comes from " + triName(*g) + " at t = " + num(g->m_Plane.m_T) +
                       ", the LAST triangle in m_Triangles that the ray hits, not from the nearest one (" +
                       nearestText + "): it seems that every hit overwrites `record`. Copy a hit into record "
                       "only when its t is smaller than the nearest t found so far.",
                   "record が一番手前の " + nearestText + " ではなく、" + triName(*g) + " (t = " +
                       num(g->m_Plane.m_T) + ") のものです。これは m_Triangles の中でレイが交差する「最後の」"
                       "三角形です。交差するたびに record を上書きしているようです。それまでで一番近い t "
                       "より小さいときだけ record を更新しましょう。");
    else if (g->m_Pos == firstHit)
        hint = say("The record comes from " + triName(*g) + " at t = " + num(g->m_Plane.m_T) +
                       ", the FIRST triangle in m_Triangles that the ray hits, not from the nearest one (" +
                       nearestText + "): it seems the loop stops at the first hit. Test every triangle and keep "
                       "the nearest hit.",
                   "record が一番手前の " + nearestText + " ではなく、" + triName(*g) + " (t = " +
                       num(g->m_Plane.m_T) + ") のものです。これは m_Triangles の中でレイが交差する「最初の」"
                       "三角形です。最初の交差でループを抜けているようです。すべての三角形を調べて、"
                       "一番手前の交差を残しましょう。");
    else
        hint = say("The record comes from " + triName(*g) + " at t = " + num(g->m_Plane.m_T) +
                       ", which is farther than " + nearestText + ": keep the hit with the smallest t.",
                   "record が " + triName(*g) + " (t = " + num(g->m_Plane.m_T) + ") のものですが、" +
                       nearestText + " の方が手前です。t が一番小さい交差を残しましょう。");
    return head + " " + hint;
}

int checkMeshHits(const std::vector<TriangleSpec> &mesh, const std::vector<RayQuery> &queries,
                  const std::vector<Acceptable> &wants, const std::string &what, int maxReported)
{
    // Self-check of the hand-worked expectations against the oracle: a hand-made
    // scene must be unambiguous, and the two must agree. A mismatch is the grader's
    // mistake (the solution fails too, which CI catches).
    for (size_t i = 0; i < queries.size(); i++) {
        const Acceptable o = oracleAcceptable(mesh, queries[i]);
        std::vector<int> a = o.m_Ids, b = wants[i].m_Ids;
        std::sort(a.begin(), a.end());
        std::sort(b.begin(), b.end());
        if (a != b || o.m_MissOk != wants[i].m_MissOk) {
            ADD_FAILURE() << "grader self-check: for " << what << ", query " << i << " (" << str(queries[i])
                          << ") the hand-worked answer and the oracle disagree (a mistake in the hidden test)";
            return -1;
        }
    }
    std::vector<HitAnswer> answers;
    if (!runMeshHit(mesh, queries, answers, what))
        return -1;
    std::vector<std::string> reports;
    int wrong = 0;
    for (size_t i = 0; i < queries.size(); i++) {
        const std::string problem = judgeMeshHit(mesh, queries[i], answers[i], wants[i]);
        if (problem.empty())
            continue;
        if (wrong++ < maxReported)
            reports.push_back("  * " + str(queries[i]) + ":\n    " + problem);
    }
    if (wrong > 0) {
        ADD_FAILURE() << say("TriangleMesh::hit on " + what + ":\n", "TriangleMesh::hit: " + what + ":\n")
                      << join(reports, "\n")
                      << tally(wrong, queries.size(), "rays were answered wrongly.", "本のレイのうち ",
                               " 本の結果が間違っています。");
    }
    return wrong;
}

// ---------------------------------------------------------------------------
// shadowHit

int oracleBlocked(const std::vector<TriangleSpec> &mesh, const RayQuery &q)
{
    bool maybe = false;
    for (const TriInfo &t : analyse(mesh, q)) {
        if (t.m_Verdict == Verdict::Hit)
            return 1;
        if (t.m_Verdict == Verdict::EitherWay)
            maybe = true;
    }
    return maybe ? -1 : 0;
}

int checkShadowHits(const std::vector<TriangleSpec> &mesh, const std::vector<RayQuery> &queries,
                    const std::vector<int> &wants, const std::vector<std::string> &why, const std::string &what,
                    int maxReported)
{
    for (size_t i = 0; i < queries.size(); i++) {
        const int o = oracleBlocked(mesh, queries[i]);
        if (wants[i] >= 0 && o != wants[i]) {
            ADD_FAILURE() << "grader self-check: for " << what << ", query " << i << " (" << str(queries[i])
                          << ") the hand-worked answer and the oracle disagree (a mistake in the hidden test)";
            return -1;
        }
    }
    std::vector<bool> answers;
    if (!runShadowHit(mesh, queries, answers, what))
        return -1;
    std::vector<std::string> reports;
    int wrong = 0;
    for (size_t i = 0; i < queries.size(); i++) {
        if (wants[i] < 0 || bool(wants[i]) == answers[i])
            continue;
        if (wrong++ >= maxReported)
            continue;
        const RayQuery &q = queries[i];
        const std::vector<TriInfo> info = analyse(mesh, q);
        std::string reason = i < why.size() ? why[i] : std::string();
        if (wants[i] == 1) {
            for (const TriInfo &t : info) {
                if (t.m_Verdict != Verdict::Hit)
                    continue;
                if (reason.empty())
                    reason = say(triName(t) + " blocks it at t = " + num(t.m_Plane.m_T),
                                 triName(t) + " が t = " + num(t.m_Plane.m_T) + " で遮っています");
                break;
            }
            reports.push_back(
                "  * " + str(q) + ":\n    " +
                say("Expected true (" + reason + "); got false. Return true as soon as one triangle's shadowHit "
                        "(or hit) finds a blocker with tmin < t < tmax.",
                    "期待される結果: true (" + reason + ")。実際の結果: false。どれか 1 つの三角形の shadowHit "
                        "(または hit) が tmin < t < tmax で遮ったら、すぐに true を返しましょう。"));
        } else {
            // Name the (at most 2) triangles on the ray's line nearest to the interval,
            // and why they do not count.
            std::vector<std::pair<Real, const TriInfo *>> onLine;
            for (const TriInfo &t : info) {
                if (t.m_Plane.m_Valid && t.m_Plane.minBary() >= -oracle::kEdgeMargin) {
                    const Real tt = t.m_Plane.m_T;
                    onLine.emplace_back(tt < q.m_Tmin ? q.m_Tmin - tt : tt - q.m_Tmax, &t);
                }
            }
            std::sort(onLine.begin(), onLine.end(),
                      [](const auto &a, const auto &b) { return a.first < b.first; });
            std::vector<std::string> notCounted;
            for (size_t k = 0; k < onLine.size() && k < 2; k++)
                notCounted.push_back(whyNotCounted(*onLine[k].second, q, true));
            if (reason.empty())
                reason = say("no triangle lies on the ray with tmin < t < tmax", "tmin < t < tmax の範囲でレイ上にある三角形はありません");
            reports.push_back("  * " + str(q) + ":\n    " +
                              say("Expected false (" + reason + "); got true.", "期待される結果: false (" + reason +
                                                                                    ")。実際の結果: true。") +
                              (notCounted.empty() ? std::string() : " " + join(notCounted, " ")));
        }
    }
    if (wrong > 0) {
        ADD_FAILURE() << say("TriangleMesh::shadowHit on " + what + ":\n", "TriangleMesh::shadowHit: " + what + ":\n")
                      << join(reports, "\n")
                      << tally(wrong, queries.size(), "shadow rays were answered wrongly.", "本のシャドウレイのうち ",
                               " 本の結果が間違っています。");
    }
    return wrong;
}

// ---------------------------------------------------------------------------
// computeSmoothNormals

int checkNormals(const std::vector<vec3> &verts, const std::vector<unsigned int> &tris, const std::vector<vec3> &got,
                 const std::vector<vec3> &handExpected, const std::string &what, int maxReported)
{
    std::vector<Real> lengthOfSum, sumOfLengths;
    const std::vector<vec3> exact = oracle::smoothNormals(verts, tris, &lengthOfSum, &sumOfLengths);
    const std::vector<vec3> plain = oracle::plainAverageNormals(verts, tris);
    if (!handExpected.empty()) {
        for (size_t v = 0; v < verts.size(); v++) {
            if (!(dist(handExpected[v], exact[v]) <= 1e-9)) {
                ADD_FAILURE() << "grader self-check: the hand-worked normal of vertex " << v << " is "
                              << str(handExpected[v]) << " but the oracle computes " << str(exact[v])
                              << " (a mistake in the hidden test, not in the submission)";
                return -1;
            }
        }
    }
    const std::vector<vec3> &expected = handExpected.empty() ? exact : handExpected;

    std::vector<std::string> reports;
    int wrong = 0;
    for (size_t v = 0; v < verts.size(); v++) {
        const vec3 e = expected[v];
        const vec3 g = got[v];
        const bool zero = lengthOfSum[v] == 0;
        // Where the face normals largely cancel, the direction is ill-conditioned (float
        // rounding in the sum is magnified by sumOfLengths / lengthOfSum): any finite
        // answer of length 0 or 1 is accepted there.
        const bool cancels = !zero && lengthOfSum[v] < 1e-2 * sumOfLengths[v];
        bool ok;
        if (!finite(g))
            ok = false;
        else if (zero)
            ok = len(g) <= 1e-9;
        else if (cancels)
            ok = len(g) <= 1e-9 || std::fabs(len(g) - 1) <= kNormalTol;
        else
            ok = dist(g, e) <= kNormalTol;
        if (ok)
            continue;
        if (wrong++ >= maxReported)
            continue;

        // Which triangles use v.
        std::vector<std::string> users;
        std::vector<size_t> userTris;
        for (size_t i = 0; i + 2 < tris.size(); i += 3) {
            if (tris[i] == v || tris[i + 1] == v || tris[i + 2] == v) {
                userTris.push_back(i / 3);
                if (users.size() < 4)
                    users.push_back(say("triangle ", "三角形 ") + std::to_string(i / 3) + " = (" +
                                    std::to_string(tris[i]) + ", " + std::to_string(tris[i + 1]) + ", " +
                                    std::to_string(tris[i + 2]) + ")");
            }
        }
        if (userTris.size() > 4)
            users.push_back(say("and " + std::to_string(userTris.size() - 4) + " more",
                                "ほか " + std::to_string(userTris.size() - 4) + " 個"));
        const std::string usedBy =
            userTris.empty()
                ? say("used by no triangle", "どの三角形にも使われていない")
                : say("used by " + std::to_string(userTris.size()) + " triangle" + (userTris.size() > 1 ? "s" : "") +
                          ": " + join(users, ", "),
                      std::to_string(userTris.size()) + " 個の三角形が使用: " + join(users, "、"));

        std::string hint;
        const Real gl = finite(g) ? len(g) : 0;
        if (!finite(g))
            hint = say("It is not a number (NaN or infinite): a vector of length 0 was normalised. When the sum "
                       "has length 0 (a vertex no triangle uses, or only zero-area triangles), store (0,0,0).",
                       "数値ではありません (NaN か無限大)。長さ 0 のベクトルを正規化しています。和の長さが 0 のとき "
                       "(どの三角形にも使われない頂点や、面積 0 の三角形だけの頂点) は (0,0,0) にしましょう。");
        else if (zero)
            hint = say("This vertex is used by no triangle with an area, so its normal must stay (0,0,0).",
                       "この頂点は面積のある三角形に使われていないので、法線は (0,0,0) のままでなければなりません。");
        else if (gl == 0)
            hint = say("It is (0,0,0): nothing was written to normals[v] for a vertex that triangles use.",
                       "(0,0,0) です。三角形に使われている頂点なのに normals[v] に何も書かれていません。");
        else if (dist(g, -e) <= kNormalTol)
            hint = say("It points the opposite way: the face normal is (v1 - v0) x (v2 - v0) with the vertices in "
                       "the order tris[3*i], tris[3*i+1], tris[3*i+2] (counter-clockwise seen from outside).",
                       "向きが逆です。面の法線は (v1 - v0) × (v2 - v0) で、頂点の順は tris[3*i], tris[3*i+1], "
                       "tris[3*i+2] (外から見て反時計回り) です。");
        else if (std::fabs(gl - 1) > kNormalTol && dist(g / gl, e) <= kNormalTol)
            hint = say("Its direction is right but its length is " + num(gl) + ": normalise the sum.",
                       "向きは正しいのですが長さが " + num(gl) + " です。和を正規化しましょう。");
        else if (std::fabs(gl - 1) > kNormalTol)
            hint = say("It is not of length 1 (length " + num(gl) + "), and its direction is wrong too.",
                       "長さが 1 ではなく (" + num(gl) + ")、向きも違います。");
        else if (dist(g, plain[v]) <= kNormalTol && dist(plain[v], e) > kNormalTol)
            hint = say("This is the plain average of the UNIT face normals. The handout asks for the area-weighted "
                       "average (eq. 5): add up the unnormalised cross products (v1 - v0) x (v2 - v0), whose length "
                       "is twice the area, and normalise only the sum.",
                       "これは単位面法線の単純平均です。課題は面積による加重平均 (式 5) です。正規化しない外積 "
                       "(v1 - v0) × (v2 - v0) (長さが面積の 2 倍) を足し合わせ、和だけを正規化しましょう。");
        else {
            for (size_t i : userTris) {
                const vec3 face = oracle::unitFaceNormal(verts[tris[3 * i]], verts[tris[3 * i + 1]], verts[tris[3 * i + 2]]);
                if (userTris.size() > 1 && dist(g, face) <= kNormalTol && dist(face, e) > kNormalTol) {
                    hint = say("It is the normal of just one of the triangles that use this vertex (triangle " +
                                   std::to_string(i) + "): add the face normals of ALL its triangles "
                                   "(vertexFace[v]) instead of overwriting.",
                               "この頂点を使う三角形のうち 1 つ (三角形 " + std::to_string(i) +
                                   ") の法線だけになっています。上書きせず、すべての三角形 (vertexFace[v]) "
                                   "の面法線を足し合わせましょう。");
                    break;
                }
            }
            if (hint.empty())
                hint = say("Check which vertices each triangle uses: triangle i is tris[3*i], tris[3*i+1], "
                           "tris[3*i+2], and every one of its three vertices gets its face normal.",
                           "各三角形の頂点を確認しましょう: 三角形 i は tris[3*i], tris[3*i+1], tris[3*i+2] で、"
                           "その 3 頂点すべてに面法線を足します。");
        }
        reports.push_back("  * " + say("vertex ", "頂点 ") + std::to_string(v) + " " + str(verts[v]) + " (" +
                          usedBy + "): " +
                          say("expected normal " + str(e) + ", got " + str(g) + ". ",
                              "期待される法線 " + str(e) + "、実際の結果 " + str(g) + "。") +
                          hint);
    }
    if (wrong > 0) {
        ADD_FAILURE() << say("MeshLoader::computeSmoothNormals on " + what + " (" + std::to_string(verts.size()) +
                                 " vertices, " + std::to_string(tris.size() / 3) + " triangles).\n",
                             "MeshLoader::computeSmoothNormals: " + what + " (頂点 " +
                                 std::to_string(verts.size()) + " 個、三角形 " + std::to_string(tris.size() / 3) +
                                 " 個)。\n")
                      << join(reports, "\n")
                      << tally(wrong, verts.size(), "vertex normals are wrong.", "個の頂点法線のうち ",
                               " 個が間違っています。");
    }
    return wrong;
}

// ---------------------------------------------------------------------------
// Triangle::hit

namespace
{

const char *kWeightName[3] = {"alpha", "beta", "gamma"};

vec3 combine(const vec3 n[3], const Real w[3])
{
    oracle::LVec s;
    for (int i = 0; i < 3; i++)
        s = s + oracle::LD(w[i]) * oracle::LVec(n[i]);
    return s.toVec3();
}

vec2 combine(const vec2 t[3], const Real w[3])
{
    long double x = 0, y = 0;
    for (int i = 0; i < 3; i++) {
        x += (long double)w[i] * t[i].x;
        y += (long double)w[i] * t[i].y;
    }
    return vec2(Real(x), Real(y));
}

// Weights permuted: n_i weighted by w[perm[i]]. The five wrong permutations.
const int kWrongPerms[5][3] = {{0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};

std::string permWords(const int perm[3])
{
    std::vector<std::string> en, ja;
    for (int i = 0; i < 3; i++) {
        en.push_back("m_Normals[" + std::to_string(i) + "] by " + kWeightName[perm[i]]);
        ja.push_back("m_Normals[" + std::to_string(i) + "] に " + kWeightName[perm[i]]);
    }
    return say(join(en, ", "), join(ja, "、"));
}

} // namespace

std::string judgeTriangleHit(const TriangleSpec &tri, const RayQuery &q, const HitAnswer &got)
{
    const PlaneHit h = oracle::planeHit(q.m_Ray, tri.m_Vertices[0], tri.m_Vertices[1], tri.m_Vertices[2]);
    const Verdict v = oracle::classify(h, q.m_Tmin, q.m_Tmax);
    const std::string baryText = "alpha = " + num(h.m_Bary[0]) + ", beta = " + num(h.m_Bary[1]) +
                                 ", gamma = " + num(h.m_Bary[2]);
    if (v == Verdict::Miss) {
        if (!got.m_Hit)
            return "";
        return say("Expected false (the ray does not hit the triangle with tmin < t < tmax; it meets its plane at t = " +
                       num(h.m_T) + " with " + baryText + "). Got " + str(got) +
                       ". Keep the framework's test at the top of Triangle::hit: return false when "
                       "intersectTriangle finds no hit.",
                   "期待される結果: false (tmin < t < tmax で三角形と交差しない。平面とは t = " + num(h.m_T) + "、" +
                       baryText + " で交わる)。実際の結果: " + str(got) +
                       "。Triangle::hit の最初にある交差判定 (intersectTriangle が false なら false を返す) "
                       "はそのままにしましょう。");
    }
    if (!got.m_Hit) {
        if (v == Verdict::EitherWay)
            return "";
        return say("Expected a hit at t = " + num(h.m_T) + " (" + baryText + "); got false.",
                   "t = " + num(h.m_T) + " (" + baryText + ") での交差を期待しましたが、false が返りました。");
    }

    const Real *w = h.m_Bary;
    const vec3 sum = combine(tri.m_Normals, w);
    const vec3 en = oracle::normalized(sum);
    const vec2 et = combine(tri.m_Texcoords, w);
    const vec3 pos = hitPoint(q.m_Ray, h.m_T);
    const bool checkNormal = len(sum) > 1e-3; // the vertex normals do not cancel here

    std::vector<std::string> problems;
    std::vector<std::string> hints;
    if (unset(got.m_ParamT) || !(std::fabs(got.m_ParamT - h.m_T) <= oracle::tolT(h.m_T)))
        problems.push_back(say("t should be " + num(h.m_T), "t は " + num(h.m_T) + " のはず"));
    if (unset(got.m_HitPos) || !finite(got.m_HitPos) || !(dist(got.m_HitPos, pos) <= posTol(q.m_Ray, h.m_T)))
        problems.push_back(say("the hit point should be " + str(pos), "交点は " + str(pos) + " のはず"));
    if (got.m_Material != tri.m_Material)
        problems.push_back(say("the material should be material " + std::to_string(tri.m_Material),
                               "マテリアルは マテリアル " + std::to_string(tri.m_Material) + " のはず"));
    if (!problems.empty())
        hints.push_back(say("Keep the framework's lines that set m_ParamT, m_HitPos and m_pMaterial as they are.",
                            "m_ParamT、m_HitPos、m_pMaterial を設定するフレームワークの行はそのままにしましょう。"));

    const vec3 gn = got.m_Normal;
    if (checkNormal && (unset(gn) || !finite(gn) || !(dist(gn, en) <= kNormalTol))) {
        problems.push_back(say("the normal should be " + str(en), "法線は " + str(en) + " のはず"));
        std::string hint;
        const Real gl = finite(gn) ? len(gn) : 0;
        for (int i = 0; i < 3 && hint.empty(); i++) {
            bool allSame = true;
            for (int k = 0; k < 3; k++)
                allSame = allSame && dist(tri.m_Normals[k], tri.m_Normals[i]) <= kNormalTol;
            if (!allSame && dist(gn, tri.m_Normals[i]) <= kNormalTol && w[i] < 1 - 1e-3)
                hint = say("The normal is m_Normals[" + std::to_string(i) + "], not interpolated: use eq. (6), "
                           "normalize(alpha * m_Normals[0] + beta * m_Normals[1] + gamma * m_Normals[2]).",
                           "法線が補間されずに m_Normals[" + std::to_string(i) + "] のままです。式 (6) "
                           "normalize(alpha * m_Normals[0] + beta * m_Normals[1] + gamma * m_Normals[2]) を使いましょう。");
        }
        if (hint.empty() && !unset(gn) && finite(gn) && std::fabs(gl - 1) > kNormalTol && gl > 0 &&
            dist(gn / gl, en) <= kNormalTol)
            hint = say("The direction is right but the length is " + num(gl) +
                           ": normalise the interpolated normal (eq. 6 divides by its length).",
                       "向きは正しいのですが長さが " + num(gl) + " です。補間した法線を正規化しましょう (式 6 "
                       "では長さで割っています)。");
        if (hint.empty() && dist(gn, -en) <= kNormalTol)
            hint = say("It points the opposite way: do not flip the interpolated normal.",
                       "向きが逆です。補間した法線を反転しないでください。");
        for (const int *perm : kWrongPerms) {
            if (!hint.empty())
                break;
            const Real pw[3] = {w[perm[0]], w[perm[1]], w[perm[2]]};
            const vec3 pn = oracle::normalized(combine(tri.m_Normals, pw));
            if (dist(pn, en) > 10 * kNormalTol && dist(gn, pn) <= kNormalTol)
                hint = say("The weights are in the wrong order: it seems you weighted " + permWords(perm) +
                               ". alpha belongs to v0 (m_Normals[0]), beta to v1 (m_Normals[1]), gamma to v2 "
                               "(m_Normals[2]).",
                           "重みの順番が違います。" + permWords(perm) +
                               " を掛けているようです。alpha は v0 (m_Normals[0])、beta は v1 (m_Normals[1])、gamma "
                               "は v2 (m_Normals[2]) の重みです。");
        }
        if (!hint.empty())
            hints.push_back(hint);
    }

    const vec2 gt = got.m_Texcoord;
    if (unset(gt) || !finite(gt) || !(dist(gt, et) <= kTexTol * std::max<Real>(1, std::sqrt(glm::dot(et, et))))) {
        problems.push_back(say("the texcoord should be " + str(et), "テクスチャ座標は " + str(et) + " のはず"));
        std::string hint;
        for (int i = 0; i < 3 && hint.empty(); i++)
            if (dist(gt, tri.m_Texcoords[i]) <= kTexTol && w[i] < 1 - 1e-3 &&
                dist(tri.m_Texcoords[i], et) > 10 * kTexTol)
                hint = say("The texcoord is m_Texcoords[" + std::to_string(i) + "], not interpolated: use "
                           "alpha * m_Texcoords[0] + beta * m_Texcoords[1] + gamma * m_Texcoords[2].",
                           "テクスチャ座標が補間されずに m_Texcoords[" + std::to_string(i) + "] のままです。"
                           "alpha * m_Texcoords[0] + beta * m_Texcoords[1] + gamma * m_Texcoords[2] を使いましょう。");
        for (const int *perm : kWrongPerms) {
            if (!hint.empty())
                break;
            const Real pw[3] = {w[perm[0]], w[perm[1]], w[perm[2]]};
            const vec2 pt = combine(tri.m_Texcoords, pw);
            if (dist(pt, et) > 10 * kTexTol && dist(gt, pt) <= kTexTol)
                hint = say("The texcoord weights are in the wrong order: alpha belongs to m_Texcoords[0], beta to "
                           "m_Texcoords[1], gamma to m_Texcoords[2].",
                           "テクスチャ座標の重みの順番が違います。alpha は m_Texcoords[0]、beta は m_Texcoords[1]、"
                           "gamma は m_Texcoords[2] の重みです。");
        }
        if (!hint.empty())
            hints.push_back(hint);
    }
    if (problems.empty())
        return "";
    return say("The hit point has barycentric coordinates " + baryText + ". Got " + str(got) + ", but " +
                   join(problems, "; ") + ". ",
               "交点の重心座標は " + baryText + " です。実際の結果は " + str(got) + " ですが、" +
                   join(problems, "、") + "です。") +
           join(hints, " ");
}

int checkTriangleHits(const TriangleSpec &tri, const std::vector<RayQuery> &queries, const std::string &what,
                      int maxReported)
{
    std::vector<HitAnswer> answers;
    if (!runTriangleHit(tri, queries, answers, what))
        return -1;
    std::vector<std::string> reports;
    int wrong = 0;
    for (size_t i = 0; i < queries.size(); i++) {
        const std::string problem = judgeTriangleHit(tri, queries[i], answers[i]);
        if (problem.empty())
            continue;
        if (wrong++ < maxReported)
            reports.push_back("  * " + str(queries[i]) + ":\n    " + problem);
    }
    if (wrong > 0) {
        std::string normals, texcoords;
        for (int k = 0; k < 3; k++) {
            normals += (k ? ", " : "") + str(tri.m_Normals[k]);
            texcoords += (k ? ", " : "") + str(tri.m_Texcoords[k]);
        }
        ADD_FAILURE() << say("Triangle::hit on " + what + ".\n  The triangle: m_Vertices " + str(tri) +
                                 ", m_Normals " + normals + ", m_Texcoords " + texcoords + ".\n",
                             "Triangle::hit: " + what + "。\n  三角形: m_Vertices " + str(tri) + "、m_Normals " +
                                 normals + "、m_Texcoords " + texcoords + "。\n")
                      << join(reports, "\n")
                      << tally(wrong, queries.size(), "rays were answered wrongly.", "本のレイのうち ",
                               " 本の結果が間違っています。");
    }
    return wrong;
}

RayQuery rayToBary(const TriangleSpec &tri, Real alpha, Real beta, Real gamma, const vec3 &offset)
{
    const vec3 p = alpha * tri.m_Vertices[0] + beta * tri.m_Vertices[1] + gamma * tri.m_Vertices[2];
    return query(p + offset, -offset);
}

} // namespace hidden
