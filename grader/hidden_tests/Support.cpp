#include "Support.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <map>

#include "Messages.h"

namespace hidden {

namespace {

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

std::string text(const Value &v) { return written(v, feedback::lang()); }

// One failure per check: the heading, the first few wrong answers, and how many of how
// many were wrong.
void reportWrong(const Diagnosis &heading, const std::vector<std::string> &reports, Kind tally, int wrong, size_t total)
{
    if (wrong > 0)
        ADD_FAILURE() << text(heading) << join(reports, "\n")
                      << text(Diagnosis(tally).with("wrong", wrong).with("total", int(total)));
}

Kind failureKind(ProbeFailure::Kind kind)
{
    switch (kind) {
    case ProbeFailure::Kind::NotBuilt:
        return Kind::NotBuilt;
    case ProbeFailure::Kind::Crashed:
        return Kind::Crashed;
    case ProbeFailure::Kind::TimedOut:
        return Kind::TimedOut;
    case ProbeFailure::Kind::MemoryLimit:
        return Kind::MemoryLimit;
    case ProbeFailure::Kind::BadAnswer:
        return Kind::BadAnswer;
    }
    return Kind::BadAnswer;
}

// Timeouts cost the probe's whole time limit each, so after one in a test the rest of
// that test is not run, and after kMaxTimeouts of one function it is not called again.
constexpr int kMaxTimeouts = 3;

struct TimeoutBook
{
    std::string m_Test; // the test the count below belongs to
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
        const Kind skipped = book.m_TimedOutInTest ? Kind::SkippedAfterTimeoutInTest : Kind::SkippedAfterTimeouts;
        ADD_FAILURE() << text(Diagnosis(skipped).with("function", function).with("what", what));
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
        ADD_FAILURE() << text(Diagnosis(Kind::CouldNotTest)
                                  .with("function", function)
                                  .with("what", what)
                                  .with("details", std::string(e.what()))
                                  .part(Diagnosis(failureKind(e.kind()))));
    } catch (const std::exception &e) {
        ADD_FAILURE() << text(Diagnosis(Kind::CouldNotTestError)
                                  .with("function", function)
                                  .with("what", what)
                                  .with("error", std::string(e.what())));
    }
    return false;
}

template <class T>
bool sizeOk(const char *function, const std::vector<T> &got, size_t want, const std::string &what)
{
    if (got.size() == want)
        return true;
    ADD_FAILURE() << text(Diagnosis(Kind::AnswerCount)
                              .with("function", function)
                              .with("what", what)
                              .expected(int(want))
                              .got(int(got.size())));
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

TriangleRef refOf(const TriInfo &t) { return {t.m_Spec->m_Material, t.m_Pos}; }
TriangleAt atOf(const TriInfo &t) { return {refOf(t), t.m_Plane.m_T}; }

vec3 hitPoint(const Ray &r, Real t) { return r.m_Origin + t * r.m_Direction; }

Real posTol(const Ray &r, Real t)
{
    return 1e-5 * std::max<Real>(1, len(r.m_Origin) + std::fabs(t) * len(r.m_Direction));
}

// The complete record of a hit on triangle t.
TriangleHit hitOn(const TriInfo &t, const Ray &r)
{
    return {refOf(t), t.m_Plane.m_T, hitPoint(r, t.m_Plane.m_T), t.m_Spec->m_Normals[0], t.m_Spec->m_Texcoords[0]};
}

MeshExpectation expectationOf(const std::vector<const TriInfo *> &wanted, bool missOk, const Ray &r)
{
    MeshExpectation e;
    e.m_MissOk = missOk;
    for (const TriInfo *t : wanted)
        e.m_Hits.push_back(hitOn(*t, r));
    return e;
}

Diagnosis fieldUnset(const char *field) { return Diagnosis(Kind::FieldUnset).with("field", std::string(field)); }

// What is wrong in the record `a`, taken as the hit of triangle t.
std::vector<Diagnosis> fieldProblems(const TriInfo &t, const Ray &r, const HitAnswer &a)
{
    std::vector<Diagnosis> p;
    const TriangleHit want = hitOn(t, r);
    const Real tTol = oracle::tolT(want.m_T) * (t.m_Plane.m_Cos < oracle::kGrazingCos ? 100 : 1);
    if (unset(a.m_ParamT))
        p.push_back(fieldUnset("m_ParamT"));
    else if (!(std::fabs(a.m_ParamT - want.m_T) <= tTol))
        p.push_back(Diagnosis(Kind::WrongT).expected(want.m_T).got(a.m_ParamT));
    if (unset(a.m_HitPos))
        p.push_back(fieldUnset("m_HitPos"));
    else if (!finite(a.m_HitPos) || !(dist(a.m_HitPos, want.m_Point) <= posTol(r, want.m_T)))
        p.push_back(Diagnosis(Kind::WrongHitPoint).expected(want.m_Point).got(a.m_HitPos));
    // The normal's sign is not judged here: a Triangle::hit that flips normals towards
    // the ray is a mistake in Triangle.cpp, which the interpolation tests catch; these
    // tests grade TriangleMesh.cpp.
    const vec3 n = want.m_Normal;
    if (unset(a.m_Normal))
        p.push_back(fieldUnset("m_Normal"));
    else if (!finite(a.m_Normal) || !(dist(a.m_Normal, n) <= kNormalTol || dist(a.m_Normal, -n) <= kNormalTol))
        p.push_back(Diagnosis(Kind::WrongNormal).expected(n).got(a.m_Normal));
    if (unset(a.m_Texcoord))
        p.push_back(fieldUnset("m_Texcoord"));
    else if (!finite(a.m_Texcoord) || !(dist(a.m_Texcoord, want.m_Texcoord) <= kTexTol))
        p.push_back(Diagnosis(Kind::WrongTexcoord).expected(want.m_Texcoord).got(a.m_Texcoord));
    if (a.m_Material == HitAnswer::kUnsetMaterial)
        p.push_back(fieldUnset("m_pMaterial"));
    else if (a.m_Material != t.m_Spec->m_Material)
        p.push_back(Diagnosis(Kind::WrongMaterial).expected(t.m_Spec->m_Material).got(Material{a.m_Material}));
    return p;
}

// Why triangle t does not count for q (its verdict is Miss). shadow: worded for shadowHit.
Diagnosis whyNotCounted(const TriInfo &t, const RayQuery &q, bool shadow = false)
{
    const PlaneHit &h = t.m_Plane;
    if (!h.m_Valid)
        return Diagnosis(Kind::NoArea).with("triangle", refOf(t));
    if (h.minBary() < -oracle::kEdgeMargin)
        return Diagnosis(Kind::PassesOutside).with("triangle", refOf(t));
    if (h.m_T <= q.m_Tmin && h.m_T < 0 && q.m_Tmin >= 0)
        return Diagnosis(Kind::BehindOrigin).with("triangle", refOf(t)).with("t", h.m_T);
    if (h.m_T <= q.m_Tmin)
        return Diagnosis(shadow ? Kind::ShadowNotAfterTmin : Kind::NotAfterTmin)
            .with("triangle", refOf(t))
            .with("t", h.m_T)
            .with("tmin", q.m_Tmin);
    return Diagnosis(shadow ? Kind::ShadowNotBeforeTmax : Kind::NotBeforeTmax)
        .with("triangle", refOf(t))
        .with("t", h.m_T)
        .with("tmax", q.m_Tmax);
}

bool contains(const std::vector<int> &ids, int id) { return std::find(ids.begin(), ids.end(), id) != ids.end(); }

// When t lies just inside one end of (tmin, tmax) (within 1 % of |t|, beyond rounding):
// the hint that an epsilon of the submission's own shrinks the interval; else nothing.
Diagnosis boundEpsilonHint(Real t, const RayQuery &q)
{
    const Real near = 1e-2 * std::max(Real(1e-300), std::fabs(t));
    const bool afterTmin = t - q.m_Tmin > oracle::tolT(t) && t - q.m_Tmin < near;
    const bool beforeTmax = q.m_Tmax - t > oracle::tolT(t) && q.m_Tmax - t < near;
    if (afterTmin)
        return Diagnosis(Kind::HitJustAfterTmin).with("gap", t - q.m_Tmin);
    if (beforeTmax)
        return Diagnosis(Kind::HitJustBeforeTmax).with("gap", q.m_Tmax - t);
    return Diagnosis();
}

// A field of the record taken from another triangle than t: the record mixes two.
Diagnosis mixedRecordHint(const std::vector<TriInfo> &info, const TriInfo &t, const HitAnswer &got)
{
    for (const TriInfo &other : info) {
        if (&other == &t || other.m_Verdict == Verdict::Miss)
            continue;
        const bool tFromOther = std::fabs(got.m_ParamT - other.m_Plane.m_T) <= oracle::tolT(other.m_Plane.m_T) &&
                                std::fabs(got.m_ParamT - t.m_Plane.m_T) > oracle::tolT(t.m_Plane.m_T);
        const bool nFromOther = dist(got.m_Normal, other.m_Spec->m_Normals[0]) <= kNormalTol &&
                                dist(got.m_Normal, t.m_Spec->m_Normals[0]) > kNormalTol;
        if (tFromOther || nFromOther)
            return Diagnosis(Kind::MixedRecord).with("other", refOf(other));
    }
    return Diagnosis();
}

// The record names an acceptable triangle t: are all its fields t's?
Diagnosis judgeFields(Diagnosis d, const std::vector<TriInfo> &info, const TriInfo &t, const Ray &r,
                      const HitAnswer &got)
{
    d.m_Parts = fieldProblems(t, r, got);
    if (d.m_Parts.empty())
        return Diagnosis();
    d.m_Kind = Kind::MeshWrongFields;
    return d.with("triangle", refOf(t)).hint(mixedRecordHint(info, t, got));
}

// The record comes from g, which the ray really hits, but not from the nearest hit.
Diagnosis judgeNotNearest(Diagnosis d, const std::vector<TriInfo> &info, const TriInfo &g, const TriInfo *nearest,
                          const RayQuery &q, const HitAnswer &got)
{
    int firstHit = -1, lastHit = -1;
    for (const TriInfo &t : info) {
        if (t.m_Verdict == Verdict::Miss)
            continue;
        if (firstHit < 0)
            firstHit = t.m_Pos;
        lastHit = t.m_Pos;
    }
    d.with("triangle", refOf(g)).with("t", g.m_Plane.m_T).with("nearest", nearest ? Value(atOf(*nearest)) : Value());
    const Diagnosis nearBound = nearest ? boundEpsilonHint(nearest->m_Plane.m_T, q) : Diagnosis();
    if (nearest && !nearBound.correct() && got.m_ParamT > nearest->m_Plane.m_T) {
        d.m_Kind = Kind::FartherThanNearest;
        return d.hint(nearBound);
    }
    if (nearest && std::fabs(got.m_ParamT - nearest->m_Plane.m_T) <= oracle::tolT(nearest->m_Plane.m_T))
        d.m_Kind = Kind::OnlyTFromNearest;
    else if (g.m_Pos == lastHit && g.m_Pos != firstHit)
        d.m_Kind = Kind::LastHitOverwrites;
    else if (g.m_Pos == firstHit)
        d.m_Kind = Kind::StopsAtFirstHit;
    else
        d.m_Kind = Kind::NotTheNearest;
    return d;
}

} // namespace

// ---------------------------------------------------------------------------

std::string text(const Diagnosis &d) { return messageText(d, feedback::lang()); }

namespace {

// One client for the whole process: the probe it starts answers every call of the test.
const ProbeClient &probe()
{
    static const ProbeClient client;
    return client;
}

} // namespace

bool runMeshHit(const std::vector<TriangleSpec> &mesh, const std::vector<RayQuery> &queries,
                std::vector<HitAnswer> &answers, const std::string &what)
{
    return guarded("TriangleMesh::hit", what, [&] { answers = probe().meshHit(mesh, queries); }) &&
           sizeOk("TriangleMesh::hit", answers, queries.size(), what);
}

bool runShadowHit(const std::vector<TriangleSpec> &mesh, const std::vector<RayQuery> &queries,
                  std::vector<bool> &answers, const std::string &what)
{
    return guarded("TriangleMesh::shadowHit", what, [&] { answers = probe().meshShadowHit(mesh, queries); }) &&
           sizeOk("TriangleMesh::shadowHit", answers, queries.size(), what);
}

bool runTriangleHit(const TriangleSpec &triangle, const std::vector<RayQuery> &queries, std::vector<HitAnswer> &answers,
                    const std::string &what)
{
    return guarded("Triangle::hit", what, [&] { answers = probe().triangleHit(triangle, queries); }) &&
           sizeOk("Triangle::hit", answers, queries.size(), what);
}

bool runSmoothNormals(const std::vector<vec3> &verts, const std::vector<unsigned int> &tris, std::vector<vec3> &normals,
                      const std::string &what)
{
    return guarded("MeshLoader::computeSmoothNormals", what, [&] { normals = probe().smoothNormals(verts, tris); }) &&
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

TriangleSpec horizontalTri(Real z, int id, bool down)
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
        s += " " + text(Diagnosis(Kind::AndMore).with("count", int(mesh.size() - max)));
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

Diagnosis judgeMeshHit(const std::vector<TriangleSpec> &mesh, const RayQuery &q, const HitAnswer &got,
                       const Acceptable &want)
{
    const std::vector<TriInfo> info = analyse(mesh, q);
    std::vector<const TriInfo *> wanted;
    for (int id : want.m_Ids)
        if (const TriInfo *t = byId(info, id))
            wanted.push_back(t);
    Diagnosis d;
    d.expected(expectationOf(wanted, want.m_MissOk, q.m_Ray)).got(got);
    if (!got.m_Hit && want.m_MissOk)
        return Diagnosis();
    if (!got.m_Hit) {
        d.m_Kind = Kind::MeshMissedHit;
        d.with("triangle", refOf(*wanted[0])).with("t", wanted[0]->m_Plane.m_T);
        return d.hint(boundEpsilonHint(wanted[0]->m_Plane.m_T, q));
    }
    if (contains(want.m_Ids, got.m_Material))
        return judgeFields(d, info, *byId(info, got.m_Material), q.m_Ray, got);
    const TriInfo *g = byId(info, got.m_Material);
    if (g == nullptr) { // the material names no triangle
        d.m_Kind = Kind::MeshUnknownMaterial;
        d.with("material", Material{got.m_Material});
        return wanted.empty() ? d.hint(Diagnosis(Kind::NothingToHit)) : d;
    }
    if (g->m_Verdict == Verdict::Miss) {
        d.m_Kind = Kind::MeshNotCounted;
        return d.with("triangle", refOf(*g)).hint(whyNotCounted(*g, q));
    }
    return judgeNotNearest(d, info, *g, wanted.empty() ? nullptr : wanted[0], q, got);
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
            ADD_FAILURE() << "grader self-check: for " << what << ", query " << i << " (" << text(queries[i])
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
        const Diagnosis d = judgeMeshHit(mesh, queries[i], answers[i], wants[i]);
        if (!d.correct() && wrong++ < maxReported)
            reports.push_back("  * " + text(queries[i]) + ":\n    " + text(d));
    }
    reportWrong(Diagnosis(Kind::MeshHitHeading).with("what", what), reports, Kind::RaysWrong, wrong, queries.size());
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

Diagnosis judgeShadowHit(const std::vector<TriangleSpec> &mesh, const RayQuery &q, int want, bool got,
                         const std::string &why)
{
    if (want < 0 || bool(want) == got)
        return Diagnosis();
    const std::vector<TriInfo> info = analyse(mesh, q);
    Diagnosis reason = Diagnosis(Kind::Verbatim).with("text", why);
    if (want == 1) {
        const auto blocker =
            std::find_if(info.begin(), info.end(), [](const TriInfo &t) { return t.m_Verdict == Verdict::Hit; });
        if (why.empty() && blocker != info.end())
            reason = Diagnosis(Kind::BlocksAt).with("triangle", refOf(*blocker)).with("t", blocker->m_Plane.m_T);
        return Diagnosis(Kind::ShadowMissedBlocker).part(reason);
    }
    // The (at most 2) triangles on the ray's line nearest to the interval, and why they
    // do not count.
    std::vector<std::pair<Real, const TriInfo *>> onLine;
    for (const TriInfo &t : info) {
        const Real tt = t.m_Plane.m_T;
        if (t.m_Plane.m_Valid && t.m_Plane.minBary() >= -oracle::kEdgeMargin)
            onLine.emplace_back(tt < q.m_Tmin ? q.m_Tmin - tt : tt - q.m_Tmax, &t);
    }
    std::sort(onLine.begin(), onLine.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
    Diagnosis d = Diagnosis(Kind::ShadowFalseBlocker).part(why.empty() ? Diagnosis(Kind::NothingOnTheRay) : reason);
    for (size_t k = 0; k < onLine.size() && k < 2; k++)
        d.hint(whyNotCounted(*onLine[k].second, q, true));
    return d;
}

int checkShadowHits(const std::vector<TriangleSpec> &mesh, const std::vector<RayQuery> &queries,
                    const std::vector<int> &wants, const std::vector<std::string> &why, const std::string &what,
                    int maxReported)
{
    for (size_t i = 0; i < queries.size(); i++) {
        const int o = oracleBlocked(mesh, queries[i]);
        if (wants[i] >= 0 && o != wants[i]) {
            ADD_FAILURE() << "grader self-check: for " << what << ", query " << i << " (" << text(queries[i])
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
        if (wants[i] < 0 || bool(wants[i]) == answers[i] || wrong++ >= maxReported)
            continue; // right, or wrong beyond those reported
        const Diagnosis d = judgeShadowHit(mesh, queries[i], wants[i], answers[i], i < why.size() ? why[i] : "");
        reports.push_back("  * " + text(queries[i]) + ":\n    " + text(d));
    }
    reportWrong(Diagnosis(Kind::ShadowHitHeading).with("what", what), reports, Kind::ShadowRaysWrong, wrong,
                queries.size());
    return wrong;
}

// ---------------------------------------------------------------------------
// computeSmoothNormals

namespace {

// The triangles that use vertex v, and the first few of them as the messages quote them.
std::vector<size_t> usersOf(const std::vector<unsigned int> &tris, size_t v, VertexUsers &quoted)
{
    std::vector<size_t> users;
    for (size_t i = 0; i + 2 < tris.size(); i += 3) {
        if (tris[i] != v && tris[i + 1] != v && tris[i + 2] != v)
            continue;
        users.push_back(i / 3);
        if (quoted.m_First.size() < 4)
            quoted.m_First.push_back({unsigned(i / 3), tris[i], tris[i + 1], tris[i + 2]});
    }
    quoted.m_Count = users.size();
    return users;
}

// The known mistake that a wrong normal g (expected e) of vertex v looks like.
Diagnosis normalHint(const std::vector<vec3> &verts, const std::vector<unsigned int> &tris, const NormalFacts &facts,
                     size_t v, const std::vector<size_t> &users, const vec3 &g, const vec3 &e)
{
    const Real gl = finite(g) ? len(g) : 0;
    if (!finite(g))
        return Diagnosis(Kind::NormalNotANumber);
    if (facts.m_LengthOfSum[v] == 0)
        return Diagnosis(Kind::NormalMustStayZero);
    if (gl == 0)
        return Diagnosis(Kind::NormalNotWritten);
    if (dist(g, -e) <= kNormalTol)
        return Diagnosis(Kind::NormalReversed);
    if (std::fabs(gl - 1) > kNormalTol && dist(g / gl, e) <= kNormalTol)
        return Diagnosis(Kind::SumNotNormalised).with("length", gl);
    if (std::fabs(gl - 1) > kNormalTol)
        return Diagnosis(Kind::NormalWrongLengthAndDirection).with("length", gl);
    if (dist(g, facts.m_Plain[v]) <= kNormalTol && dist(facts.m_Plain[v], e) > kNormalTol)
        return Diagnosis(Kind::UnweightedAverage);
    for (size_t i : users) {
        const vec3 face = oracle::unitFaceNormal(verts[tris[3 * i]], verts[tris[3 * i + 1]], verts[tris[3 * i + 2]]);
        if (users.size() > 1 && dist(g, face) <= kNormalTol && dist(face, e) > kNormalTol)
            return Diagnosis(Kind::NormalOfOneTriangle).with("index", int(i));
    }
    return Diagnosis(Kind::CheckTriangleVertices);
}

} // namespace

NormalFacts normalFacts(const std::vector<vec3> &verts, const std::vector<unsigned int> &tris)
{
    NormalFacts f;
    f.m_Expected = oracle::smoothNormals(verts, tris, &f.m_LengthOfSum, &f.m_SumOfLengths);
    f.m_Plain = oracle::plainAverageNormals(verts, tris);
    return f;
}

bool normalAccepted(const NormalFacts &facts, size_t v, const vec3 &got, const vec3 &expected)
{
    const bool zero = facts.m_LengthOfSum[v] == 0;
    // Where the face normals largely cancel, the direction is ill-conditioned (float
    // rounding in the sum is magnified by sumOfLengths / lengthOfSum): any finite
    // answer of length 0 or 1 is accepted there.
    const bool cancels = !zero && facts.m_LengthOfSum[v] < 1e-2 * facts.m_SumOfLengths[v];
    if (!finite(got))
        return false;
    if (zero)
        return len(got) <= 1e-9;
    if (cancels)
        return len(got) <= 1e-9 || std::fabs(len(got) - 1) <= kNormalTol;
    return dist(got, expected) <= kNormalTol;
}

Diagnosis judgeVertexNormal(const std::vector<vec3> &verts, const std::vector<unsigned int> &tris,
                            const NormalFacts &facts, size_t v, const vec3 &got, const vec3 &expected)
{
    if (normalAccepted(facts, v, got, expected))
        return Diagnosis();
    VertexUsers quoted;
    const std::vector<size_t> users = usersOf(tris, v, quoted);
    return Diagnosis(Kind::WrongVertexNormal)
        .with("vertex", int(v))
        .with("position", verts[v])
        .with("users", quoted)
        .expected(expected)
        .got(got)
        .hint(normalHint(verts, tris, facts, v, users, got, expected));
}

int checkNormals(const std::vector<vec3> &verts, const std::vector<unsigned int> &tris, const std::vector<vec3> &got,
                 const std::vector<vec3> &handExpected, const std::string &what, int maxReported)
{
    const NormalFacts facts = normalFacts(verts, tris);
    for (size_t v = 0; v < verts.size() && !handExpected.empty(); v++) {
        if (!(dist(handExpected[v], facts.m_Expected[v]) <= 1e-9)) {
            ADD_FAILURE() << "grader self-check: the hand-worked normal of vertex " << v << " is "
                          << str(handExpected[v]) << " but the oracle computes " << str(facts.m_Expected[v])
                          << " (a mistake in the hidden test, not in the submission)";
            return -1;
        }
    }
    const std::vector<vec3> &expected = handExpected.empty() ? facts.m_Expected : handExpected;
    std::vector<std::string> reports;
    int wrong = 0;
    for (size_t v = 0; v < verts.size(); v++) {
        if (normalAccepted(facts, v, got[v], expected[v]) || wrong++ >= maxReported)
            continue; // right, or wrong beyond those reported
        reports.push_back("  * " + text(judgeVertexNormal(verts, tris, facts, v, got[v], expected[v])));
    }
    reportWrong(Diagnosis(Kind::NormalsHeading)
                    .with("what", what)
                    .with("vertices", int(verts.size()))
                    .with("triangles", int(tris.size() / 3)),
                reports, Kind::NormalsWrong, wrong, verts.size());
    return wrong;
}

// ---------------------------------------------------------------------------
// Triangle::hit

namespace {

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

// The wrong order of the weights w (a row of kWrongPerms) whose weighted(...) is got, or
// nullptr (expected: weighted(w); tol: how close).
template <class V, class F>
const int *wrongOrder(const Real w[3], const V &expected, const V &got, Real tol, F weighted)
{
    for (const int *perm : kWrongPerms) {
        const Real pw[3] = {w[perm[0]], w[perm[1]], w[perm[2]]};
        const V p = weighted(pw);
        if (dist(p, expected) > 10 * tol && dist(got, p) <= tol)
            return perm;
    }
    return nullptr;
}

WeightOrder orderOf(const int *perm) { return WeightOrder{{perm[0], perm[1], perm[2]}}; }

// The framework's own lines of Triangle::hit: t, hit point and material.
void judgeFrameworkFields(Diagnosis &d, const TriangleSpec &tri, const RayQuery &q, const PlaneHit &h,
                          const HitAnswer &got)
{
    const vec3 pos = hitPoint(q.m_Ray, h.m_T);
    const size_t before = d.m_Parts.size();
    if (unset(got.m_ParamT) || !(std::fabs(got.m_ParamT - h.m_T) <= oracle::tolT(h.m_T)))
        d.part(Diagnosis(Kind::TShouldBe).expected(h.m_T));
    if (unset(got.m_HitPos) || !finite(got.m_HitPos) || !(dist(got.m_HitPos, pos) <= posTol(q.m_Ray, h.m_T)))
        d.part(Diagnosis(Kind::HitPointShouldBe).expected(pos));
    if (got.m_Material != tri.m_Material)
        d.part(Diagnosis(Kind::MaterialShouldBe).expected(tri.m_Material));
    if (d.m_Parts.size() > before)
        d.hint(Diagnosis(Kind::KeepFrameworkLines));
}

// The mistake that an interpolated normal gn (expected en) looks like.
Diagnosis interpolatedNormalHint(const TriangleSpec &tri, const Real w[3], const vec3 &en, const vec3 &gn)
{
    for (int i = 0; i < 3; i++) {
        bool allSame = true;
        for (int k = 0; k < 3; k++)
            allSame = allSame && dist(tri.m_Normals[k], tri.m_Normals[i]) <= kNormalTol;
        if (!allSame && dist(gn, tri.m_Normals[i]) <= kNormalTol && w[i] < 1 - 1e-3)
            return Diagnosis(Kind::NormalNotInterpolated).with("index", i);
    }
    const Real gl = finite(gn) ? len(gn) : 0;
    if (!unset(gn) && finite(gn) && std::fabs(gl - 1) > kNormalTol && gl > 0 && dist(gn / gl, en) <= kNormalTol)
        return Diagnosis(Kind::InterpolatedNotNormalised).with("length", gl);
    if (dist(gn, -en) <= kNormalTol)
        return Diagnosis(Kind::InterpolatedReversed);
    const auto weighted = [&](const Real pw[3]) { return oracle::normalized(combine(tri.m_Normals, pw)); };
    if (const int *perm = wrongOrder(w, en, gn, kNormalTol, weighted))
        return Diagnosis(Kind::NormalWeightsOrder).with("order", orderOf(perm));
    return Diagnosis();
}

void judgeInterpolatedNormal(Diagnosis &d, const TriangleSpec &tri, const Real w[3], const HitAnswer &got)
{
    const vec3 sum = combine(tri.m_Normals, w);
    const vec3 en = oracle::normalized(sum);
    const vec3 gn = got.m_Normal;
    if (!(len(sum) > 1e-3)) // the vertex normals cancel here: any normal is right
        return;
    if (unset(gn) || !finite(gn) || !(dist(gn, en) <= kNormalTol))
        d.part(Diagnosis(Kind::NormalShouldBe).expected(en)).hint(interpolatedNormalHint(tri, w, en, gn));
}

void judgeInterpolatedTexcoord(Diagnosis &d, const TriangleSpec &tri, const Real w[3], const HitAnswer &got)
{
    const vec2 et = combine(tri.m_Texcoords, w);
    const vec2 gt = got.m_Texcoord;
    if (!unset(gt) && finite(gt) && dist(gt, et) <= kTexTol * std::max<Real>(1, std::sqrt(glm::dot(et, et))))
        return;
    d.part(Diagnosis(Kind::TexcoordShouldBe).expected(et));
    for (int i = 0; i < 3; i++)
        if (dist(gt, tri.m_Texcoords[i]) <= kTexTol && w[i] < 1 - 1e-3 && dist(tri.m_Texcoords[i], et) > 10 * kTexTol) {
            d.hint(Diagnosis(Kind::TexcoordNotInterpolated).with("index", i));
            return;
        }
    const auto weighted = [&](const Real pw[3]) { return combine(tri.m_Texcoords, pw); };
    if (wrongOrder(w, et, gt, kTexTol, weighted))
        d.hint(Diagnosis(Kind::TexcoordWeightsOrder));
}

} // namespace

Diagnosis judgeTriangleHit(const TriangleSpec &tri, const RayQuery &q, const HitAnswer &got)
{
    const PlaneHit h = oracle::planeHit(q.m_Ray, tri.m_Vertices[0], tri.m_Vertices[1], tri.m_Vertices[2]);
    const Verdict v = oracle::classify(h, q.m_Tmin, q.m_Tmax);
    const Weights weights{{h.m_Bary[0], h.m_Bary[1], h.m_Bary[2]}};
    if (v == Verdict::Miss)
        return got.m_Hit ? Diagnosis(Kind::TriangleUnexpectedHit).with("t", h.m_T).with("weights", weights).got(got)
                         : Diagnosis();
    if (!got.m_Hit)
        return v == Verdict::EitherWay ? Diagnosis()
                                       : Diagnosis(Kind::TriangleMissedHit).with("t", h.m_T).with("weights", weights);
    Diagnosis d(Kind::TriangleWrongFields);
    d.with("weights", weights).got(got);
    judgeFrameworkFields(d, tri, q, h, got);
    judgeInterpolatedNormal(d, tri, h.m_Bary, got);
    judgeInterpolatedTexcoord(d, tri, h.m_Bary, got);
    return d.m_Parts.empty() ? Diagnosis() : d;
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
        const Diagnosis d = judgeTriangleHit(tri, queries[i], answers[i]);
        if (!d.correct() && wrong++ < maxReported)
            reports.push_back("  * " + text(queries[i]) + ":\n    " + text(d));
    }
    std::vector<std::string> normals, texcoords;
    for (int k = 0; k < 3; k++) {
        normals.push_back(str(tri.m_Normals[k]));
        texcoords.push_back(str(tri.m_Texcoords[k]));
    }
    reportWrong(Diagnosis(Kind::TriangleHitHeading)
                    .with("what", what)
                    .with("vertices", str(tri))
                    .with("normals", join(normals, ", "))
                    .with("texcoords", join(texcoords, ", ")),
                reports, Kind::RaysWrong, wrong, queries.size());
    return wrong;
}

RayQuery rayToBary(const TriangleSpec &tri, Real alpha, Real beta, Real gamma, const vec3 &offset)
{
    const vec3 p = alpha * tri.m_Vertices[0] + beta * tri.m_Vertices[1] + gamma * tri.m_Vertices[2];
    return query(p + offset, -offset);
}

} // namespace hidden
