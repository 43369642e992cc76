// The BVH's AVX2 kernel: a leaf's four triangles in one pass, a node's eight boxes in
// one (with FMA, BvhTraverse.h). Only the code after the target switch below uses AVX2
// and FMA (GCC and clang: a target attribute on each function, not a flag for the
// whole program; MSVC needs neither), so the program still runs on any x86-64
// processor, and this code runs only where bvhAvx2Available() said yes.
#include "accel/BvhAvx2.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "accel/Bits.h"
#include "geometry/TriangleIntersection.h"

// x86-64 with SSE2 (always there, unless a build leaves it out to run as an arm64
// Mac would: then only the plain C++ kernel).
#if (defined(__x86_64__) && defined(__SSE2__)) || defined(_M_X64)
#define RAYLAB_BVH_AVX2 1
#include <immintrin.h>
#if defined(_MSC_VER) && !defined(__clang__)
#include <intrin.h> // __cpuid, _xgetbv
#endif
#endif

#ifndef RAYLAB_BVH_AVX2

bool bvhAvx2Available() { return false; }
bool bvhAvx2NearestHit(const BvhMesh &, const Ray &, Real, Real, MeshHit &) { return false; }
bool bvhAvx2ShadowHit(const BvhMesh &, const Ray &, Real, Real) { return false; }

#else

bool bvhAvx2Available()
{
#if defined(_MSC_VER) && !defined(__clang__)
    static const bool available = [] {
        int info[4];
        __cpuid(info, 0);
        if (info[0] < 7)
            return false;
        __cpuid(info, 1);
        const bool osSavesAvx = (info[2] & (1 << 27)) != 0 && (_xgetbv(0) & 6) == 6; // OSXSAVE, XMM and YMM state
        const bool avx = (info[2] & (1 << 28)) != 0;
        const bool fma = (info[2] & (1 << 12)) != 0;
        __cpuidex(info, 7, 0);
        return osSavesAvx && avx && fma && (info[1] & (1 << 5)) != 0; // AVX2
    }();
#else
    static const bool available = [] {
        __builtin_cpu_init(); // in case this runs before the program's own constructors
        return __builtin_cpu_supports("avx2") != 0 && __builtin_cpu_supports("fma") != 0;
    }();
#endif
    return available;
}

// From here on, every function may use AVX2 and FMA (which every processor with AVX2
// has; both are asked for above). The triangle test has no FMA in it all the same:
// the build turns contraction off (-ffp-contract=off), and only the box test asks
// for a fused operation by name.
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2,fma"))), apply_to = function)
#elif defined(__GNUC__)
#pragma GCC push_options
#pragma GCC target("avx2,fma")
#endif

#include "accel/BvhTraverse.h"

namespace {

// Four doubles per register.
struct Avx2Pack
{
    using V = __m256d;
    static constexpr int kLanes = 4;

    static V load(const Real *p) { return _mm256_load_pd(p); }
    // Four floats, widened to double (exactly).
    static V loadFloats(const float *p) { return _mm256_cvtps_pd(_mm_load_ps(p)); }
    static void store(Real *p, V v) { _mm256_storeu_pd(p, v); }
    static V set1(Real x) { return _mm256_set1_pd(x); }
    static V add(V a, V b) { return _mm256_add_pd(a, b); }
    static V sub(V a, V b) { return _mm256_sub_pd(a, b); }
    static V mul(V a, V b) { return _mm256_mul_pd(a, b); }
    static V div(V a, V b) { return _mm256_div_pd(a, b); }
    static V min(V a, V b) { return _mm256_min_pd(a, b); }
    static V max(V a, V b) { return _mm256_max_pd(a, b); }
    static V andv(V a, V b) { return _mm256_and_pd(a, b); }
    // The comparisons of Sse2Pack (Bvh.cpp): ordered where the scalar code's
    // comparison is false for NaN, unordered where it is negated.
    static V notEqual(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_NEQ_UQ); }
    static V less(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
    static V lessEqual(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_LE_OQ); }
    static V greater(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
    static V notLess(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_NLT_UQ); }
    static V notGreater(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_NGT_UQ); }
    static V finite(V x)
    {
        return _mm256_cmp_pd(_mm256_andnot_pd(_mm256_set1_pd(-0.0), x),
                             _mm256_set1_pd(std::numeric_limits<Real>::infinity()), _CMP_LT_OQ);
    }
    static int mask(V v) { return _mm256_movemask_pd(v); }
};

// Eight floats per register, for the box test: a node's eight boxes in one pass.
struct Avx2Floats
{
    using V = __m256;
    static constexpr int kLanes = 8;
    static constexpr bool kFused = true;

    static V load(const float *p) { return _mm256_load_ps(p); }
    // a * b - c, rounded once
    static V mulSub(V a, V b, V c) { return _mm256_fmsub_ps(a, b, c); }
    static void store(float *p, V v) { _mm256_storeu_ps(p, v); }
    static V set1(float x) { return _mm256_set1_ps(x); }
    static V add(V a, V b) { return _mm256_add_ps(a, b); }
    static V sub(V a, V b) { return _mm256_sub_ps(a, b); }
    static V mul(V a, V b) { return _mm256_mul_ps(a, b); }
    static V min(V a, V b) { return _mm256_min_ps(a, b); }
    static V max(V a, V b) { return _mm256_max_ps(a, b); }
    static V lessEqual(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_LE_OQ); }
    static int mask(V v) { return _mm256_movemask_ps(v); }
};

using Avx2Kernel = PackKernel<Avx2Pack, Avx2Floats>;

} // namespace

bool bvhAvx2NearestHit(const BvhMesh &mesh, const Ray &r, Real tmin, Real tmax, MeshHit &hit)
{
    return nearestHitWith<Avx2Kernel>(mesh, r, tmin, tmax, hit);
}

bool bvhAvx2ShadowHit(const BvhMesh &mesh, const Ray &r, Real tmin, Real tmax)
{
    return shadowHitWith<Avx2Kernel>(mesh, r, tmin, tmax);
}

#if defined(__clang__)
#pragma clang attribute pop
#elif defined(__GNUC__)
#pragma GCC pop_options
#endif

#endif
