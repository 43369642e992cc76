// The hidden tests' own geometry, written independently of the framework and of the
// solution: the expected answers are computed here, never by the code under test.
//
//  - ray/triangle: the ray meets the triangle's plane n.(x - v0) = 0 at
//    t = n.(v0 - o) / n.d, and the barycentric coordinates of that point are ratios of
//    signed areas (not Moller-Trumbore, the framework's arrangement), all in long double;
//  - smooth normals: the unnormalised face normals are summed straight into their
//    vertices (no per-vertex face lists), in long double;
//  - a small deterministic random generator (SplitMix64) and Fisher-Yates shuffle, so
//    that every run and every machine sees the same "random" scenes.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "core/Ray.h"

namespace oracle {

using LD = long double;

struct LVec
{
    LD x = 0, y = 0, z = 0;
    LVec() = default;
    LVec(LD x_, LD y_, LD z_) : x(x_), y(y_), z(z_) {}
    explicit LVec(const vec3 &v) : x(v.x), y(v.y), z(v.z) {}
    vec3 toVec3() const { return vec3(Real(x), Real(y), Real(z)); }
};

inline LVec operator+(const LVec &a, const LVec &b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline LVec operator-(const LVec &a, const LVec &b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline LVec operator*(LD s, const LVec &a) { return {s * a.x, s * a.y, s * a.z}; }
inline LD dot(const LVec &a, const LVec &b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline LVec cross(const LVec &a, const LVec &b)
{
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline LD length(const LVec &a) { return std::sqrt(dot(a, a)); }

// (v1 - v0) x (v2 - v0): twice the area, pointing to the side from which v0, v1, v2
// are counter-clockwise.
inline vec3 faceCross(const vec3 &v0, const vec3 &v1, const vec3 &v2)
{
    return cross(LVec(v1) - LVec(v0), LVec(v2) - LVec(v0)).toVec3();
}

// The unit face normal, (0,0,0) for a triangle without area.
inline vec3 unitFaceNormal(const vec3 &v0, const vec3 &v1, const vec3 &v2)
{
    const LVec n = cross(LVec(v1) - LVec(v0), LVec(v2) - LVec(v0));
    const LD len = length(n);
    if (!(len > 0))
        return vec3(0);
    return ((1 / len) * n).toVec3();
}

inline vec3 normalized(const vec3 &v)
{
    const LVec l(v);
    const LD len = length(l);
    if (!(len > 0))
        return vec3(0);
    return ((1 / len) * l).toVec3();
}

// Where the ray's line meets the plane of (v0, v1, v2).
struct PlaneHit
{
    bool m_Valid = false;       // false: parallel to the plane, or the triangle has no area
    Real m_T = 0;               // ray parameter of the meeting point
    Real m_Bary[3] = {0, 0, 0}; // its barycentric coordinates (alpha, beta, gamma); all >= 0: inside
    Real m_Cos = 0;             // |cos| of the angle between the ray and the plane's normal

    Real minBary() const { return std::min(m_Bary[0], std::min(m_Bary[1], m_Bary[2])); }
};

inline PlaneHit planeHit(const Ray &r, const vec3 &v0, const vec3 &v1, const vec3 &v2)
{
    PlaneHit h;
    const LVec a(v0), b(v1), c(v2), o(r.m_Origin), d(r.m_Direction);
    const LVec n = cross(b - a, c - a);
    const LD nn = dot(n, n);
    const LD denom = dot(n, d);
    if (!(nn > 0) || denom == 0 || !std::isfinite(static_cast<double>(nn)))
        return h;
    const LD t = dot(n, a - o) / denom;
    const LVec p = o + t * d;
    // Each weight is the signed area of the sub-triangle opposite its vertex over the
    // whole area (figure 3 of the handout).
    const LD alpha = dot(n, cross(c - b, p - b)) / nn;
    const LD beta = dot(n, cross(a - c, p - c)) / nn;
    const LD gamma = dot(n, cross(b - a, p - a)) / nn;
    h.m_Valid = true;
    h.m_T = Real(t);
    h.m_Bary[0] = Real(alpha);
    h.m_Bary[1] = Real(beta);
    h.m_Bary[2] = Real(gamma);
    h.m_Cos = Real(std::fabs(denom) / (std::sqrt(nn) * length(d)));
    return h;
}

// The tolerance on a ray parameter t (see the file comments of Support.h).
inline Real tolT(Real t) { return 1e-5 * std::max<Real>(1, std::fabs(t)); }

// How close to tmin or tmax a hit may be before either answer is right: relative
// 1e-5, and at least 1e-7 (about what float rounding gives for t near 0 in a scene of
// size 1). So a hit at t = 0 (a ray starting on a surface) is clearly before
// tmin = 1e-6.
inline Real tolBound(Real bound) { return 1e-5 * std::fabs(bound) + 1e-7; }

// What a correct implementation must say about one triangle for one query.
enum class Verdict {
    Hit,      // clearly hit inside (tmin, tmax): must count
    Miss,     // clearly not hit inside (tmin, tmax): must not count
    EitherWay // within the tolerance of an edge, of tmin/tmax, or grazing: both are right
};

// Barycentric margin around the edges and the grazing angle below which a correct
// implementation (in float, or with another algorithm) may decide either way.
constexpr Real kEdgeMargin = 1e-5;
constexpr Real kGrazingCos = 0.02;

inline Verdict classify(const PlaneHit &h, Real tmin, Real tmax)
{
    if (!h.m_Valid)
        return Verdict::Miss;
    const Real minB = h.minBary();
    if (minB < -kEdgeMargin)
        return Verdict::Miss;
    // Exactly at a bound is excluded: the open interval (tests that put a bound exactly
    // on a hit use geometry that every correct implementation computes exactly).
    if (h.m_T <= tmin - tolBound(tmin) || h.m_T >= tmax + tolBound(tmax) || h.m_T == tmin || h.m_T == tmax)
        return Verdict::Miss;
    if (minB > kEdgeMargin && h.m_T > tmin + tolBound(tmin) && h.m_T < tmax - tolBound(tmax) && h.m_Cos >= kGrazingCos)
        return Verdict::Hit;
    return Verdict::EitherWay;
}

// Area-weighted vertex normals (eq. 5 of the handout): every triangle adds its
// unnormalised face normal to its three vertices; each sum is normalised, and a vertex
// whose sum is zero (unused, or only on zero-area triangles) gets (0,0,0).
// lengthOfSum (optional) receives |sum| and sumOfLengths the sum of the face normals'
// lengths, to tell a clear answer from one where the faces cancel.
inline std::vector<vec3> smoothNormals(const std::vector<vec3> &verts, const std::vector<unsigned int> &tris,
                                       std::vector<Real> *lengthOfSum = nullptr,
                                       std::vector<Real> *sumOfLengths = nullptr)
{
    std::vector<LVec> sum(verts.size());
    std::vector<LD> lengths(verts.size(), 0);
    for (size_t i = 0; i + 2 < tris.size(); i += 3) {
        const unsigned int a = tris[i], b = tris[i + 1], c = tris[i + 2];
        const LVec n = cross(LVec(verts[b]) - LVec(verts[a]), LVec(verts[c]) - LVec(verts[a]));
        for (unsigned int v : {a, b, c}) {
            sum[v] = sum[v] + n;
            lengths[v] += length(n);
        }
    }
    std::vector<vec3> out(verts.size());
    if (lengthOfSum)
        lengthOfSum->assign(verts.size(), 0);
    if (sumOfLengths)
        sumOfLengths->assign(verts.size(), 0);
    for (size_t v = 0; v < verts.size(); v++) {
        const LD len = length(sum[v]);
        out[v] = len > 0 ? ((1 / len) * sum[v]).toVec3() : vec3(0);
        if (lengthOfSum)
            (*lengthOfSum)[v] = Real(len);
        if (sumOfLengths)
            (*sumOfLengths)[v] = Real(lengths[v]);
    }
    return out;
}

// The plain (unweighted) average of the unit face normals: what a student who
// normalises each face normal before summing gets. Used only to word a hint.
inline std::vector<vec3> plainAverageNormals(const std::vector<vec3> &verts, const std::vector<unsigned int> &tris)
{
    std::vector<LVec> sum(verts.size());
    for (size_t i = 0; i + 2 < tris.size(); i += 3) {
        const vec3 n = unitFaceNormal(verts[tris[i]], verts[tris[i + 1]], verts[tris[i + 2]]);
        for (size_t k = 0; k < 3; k++)
            sum[tris[i + k]] = sum[tris[i + k]] + LVec(n);
    }
    std::vector<vec3> out(verts.size());
    for (size_t v = 0; v < verts.size(); v++)
        out[v] = normalized(sum[v].toVec3());
    return out;
}

// SplitMix64: a tiny generator whose sequence is fixed by its seed on every platform.
class Rng
{
public:
    explicit Rng(uint64_t seed) : m_State(seed) {}

    uint64_t next()
    {
        uint64_t z = (m_State += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    // Uniform in [0, 1).
    Real unit() { return Real(next() >> 11) * (1.0 / 9007199254740992.0); }
    Real uniform(Real lo, Real hi) { return lo + (hi - lo) * unit(); }
    // Uniform in [0, n).
    size_t below(size_t n) { return size_t(next() % n); }
    vec3 inBox(Real h) { return vec3(uniform(-h, h), uniform(-h, h), uniform(-h, h)); }
    // Uniform on the unit sphere.
    vec3 direction()
    {
        for (;;) {
            const vec3 v = inBox(1);
            const Real l2 = v.x * v.x + v.y * v.y + v.z * v.z;
            if (l2 > 1e-4 && l2 <= 1)
                return v / std::sqrt(l2);
        }
    }

private:
    uint64_t m_State;
};

template <class T>
void shuffle(std::vector<T> &items, Rng &rng)
{
    for (size_t i = items.size(); i > 1; i--)
        std::swap(items[i - 1], items[rng.below(i)]);
}

} // namespace oracle
