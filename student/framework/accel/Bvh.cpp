// Traversing the BVH: the plain C++ and SSE2 kernels (the walk itself is in
// BvhTraverse.h, AVX2 in BvhAvx2.cpp, the build in BvhBuild.cpp), and the choice
// between them.
#include "accel/Bvh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "accel/Bits.h"
#include "accel/BvhAvx2.h"
#include "geometry/TriangleIntersection.h"

#if defined(__SSE2__) || defined(_M_X64)
#include <emmintrin.h>
#define RAYLAB_BVH_SSE2 1 // two doubles per instruction; every x86-64 processor has it
#endif

#include "accel/BvhTraverse.h"

namespace {

// The exact box test one child at a time, as DoubleBoxes (BvhTraverse.h) does it.
struct ScalarBoxes
{
    using Dist = Real;

    struct Ray
    {
        vec3 m_Origin, m_InvDir;
        bool m_Negative[3];

        explicit Ray(const ::Ray &r) : m_Origin(r.m_Origin)
        {
            for (int a = 0; a < 3; a++) {
                m_InvDir[a] = exactInverse(r.m_Direction[a]);
                m_Negative[a] = std::signbit(r.m_Direction[a]);
            }
        }
    };

    static bool fits(const ::Ray &, Real, const BvhMesh &) { return true; }
    static Real down(Real t) { return t; }
    static Real up(Real t) { return t; }

    static int enter(const BvhNode &n, const Ray &ray, Real tmin, Real tmax, Real entry[BvhNode::kWidth])
    {
        int mask = 0;
        for (int c = 0; c < BvhNode::kWidth; c++) {
            Real tNear = tmin, tFar = tmax;
            for (int a = 0; a < 3; a++) {
                const Real lo = (Real(n.m_Lo[a][c]) - ray.m_Origin[a]) * ray.m_InvDir[a];
                const Real hi = (Real(n.m_Hi[a][c]) - ray.m_Origin[a]) * ray.m_InvDir[a];
                tNear = std::max(tNear, ray.m_Negative[a] ? hi : lo);
                tFar = std::min(tFar, ray.m_Negative[a] ? lo : hi);
            }
            entry[c] = tNear;
            if (tNear <= tFar)
                mask |= 1 << c;
        }
        return mask;
    }
};

// Plain C++: intersectTriangleEdges itself on each triangle, the exact box test.
struct ScalarKernel
{
    using FastBoxes = ScalarBoxes;
    using ExactBoxes = ScalarBoxes;

    static int hits(const BvhLeafBlock &b, unsigned count, const ::Ray &ray, Real tmin, Real tmax,
                    Real t[BvhLeafBlock::kLanes])
    {
        int mask = 0;
        for (unsigned l = 0; l < count; l++) {
            const vec3 v0(b.m_V0[0][l], b.m_V0[1][l], b.m_V0[2][l]);
            const vec3 e1(b.m_E1[0][l], b.m_E1[1][l], b.m_E1[2][l]);
            const vec3 e2(b.m_E2[0][l], b.m_E2[1][l], b.m_E2[2][l]);
            TriangleIntersection hit;
            if (intersectTriangleEdges(ray, v0, e1, e2, tmin, tmax, hit)) {
                t[l] = hit.m_ParamT;
                mask |= 1 << l;
            }
        }
        return mask;
    }
};

#ifdef RAYLAB_BVH_SSE2
// Two doubles per register.
struct Sse2Pack
{
    using V = __m128d;
    static constexpr int kLanes = 2;

    static V load(const Real *p) { return _mm_load_pd(p); }
    // Two floats, widened to double (exactly).
    static V loadFloats(const float *p)
    {
        return _mm_cvtps_pd(_mm_castpd_ps(_mm_load_sd(reinterpret_cast<const double *>(p))));
    }
    static void store(Real *p, V v) { _mm_storeu_pd(p, v); }
    static V set1(Real x) { return _mm_set1_pd(x); }
    static V add(V a, V b) { return _mm_add_pd(a, b); }
    static V sub(V a, V b) { return _mm_sub_pd(a, b); }
    static V mul(V a, V b) { return _mm_mul_pd(a, b); }
    static V div(V a, V b) { return _mm_div_pd(a, b); }
    static V min(V a, V b) { return _mm_min_pd(a, b); }
    static V max(V a, V b) { return _mm_max_pd(a, b); }
    static V andv(V a, V b) { return _mm_and_pd(a, b); }
    // Comparisons as the scalar code writes them: "not less" is true for NaN.
    static V notEqual(V a, V b) { return _mm_cmpneq_pd(a, b); }
    static V less(V a, V b) { return _mm_cmplt_pd(a, b); }
    static V lessEqual(V a, V b) { return _mm_cmple_pd(a, b); }
    static V greater(V a, V b) { return _mm_cmpgt_pd(a, b); }
    static V notLess(V a, V b) { return _mm_cmpnlt_pd(a, b); }
    static V notGreater(V a, V b) { return _mm_cmpngt_pd(a, b); }
    // |x| < infinity: false for infinities and NaN.
    static V finite(V x)
    {
        return _mm_cmplt_pd(_mm_andnot_pd(_mm_set1_pd(-0.0), x), _mm_set1_pd(std::numeric_limits<Real>::infinity()));
    }
    static int mask(V v) { return _mm_movemask_pd(v); }
};

// Four floats per register, for the box test.
struct Sse2Floats
{
    using V = __m128;
    static constexpr int kLanes = 4;
    static constexpr bool kFused = false; // no fused multiply-subtract in SSE2

    static V load(const float *p) { return _mm_load_ps(p); }
    static void store(float *p, V v) { _mm_storeu_ps(p, v); }
    static V set1(float x) { return _mm_set1_ps(x); }
    static V add(V a, V b) { return _mm_add_ps(a, b); }
    static V sub(V a, V b) { return _mm_sub_ps(a, b); }
    static V mul(V a, V b) { return _mm_mul_ps(a, b); }
    static V min(V a, V b) { return _mm_min_ps(a, b); }
    static V max(V a, V b) { return _mm_max_ps(a, b); }
    static V lessEqual(V a, V b) { return _mm_cmple_ps(a, b); }
    static int mask(V v) { return _mm_movemask_ps(v); }
};

using Sse2Kernel = PackKernel<Sse2Pack, Sse2Floats>;
#endif

} // namespace

std::vector<BvhKernel> BvhMesh::availableKernels()
{
    std::vector<BvhKernel> kernels{BvhKernel::Scalar};
#ifdef RAYLAB_BVH_SSE2
    kernels.push_back(BvhKernel::Sse2);
#endif
    if (bvhAvx2Available())
        kernels.push_back(BvhKernel::Avx2);
    return kernels;
}

const char *BvhMesh::kernelName(BvhKernel kernel)
{
    switch (kernel) {
    case BvhKernel::Scalar:
        return "scalar";
    case BvhKernel::Sse2:
        return "sse2";
    case BvhKernel::Avx2:
        return "avx2";
    }
    return "?";
}

void BvhMesh::useKernel(BvhKernel kernel)
{
    const std::vector<BvhKernel> kernels = availableKernels();
    if (std::find(kernels.begin(), kernels.end(), kernel) == kernels.end())
        throw std::invalid_argument(std::string("BvhMesh: this processor has no ") + kernelName(kernel) + " kernel");
    m_Kernel = kernel;
}

bool BvhMesh::nearestHit(const Ray &r, Real tmin, Real tmax, MeshHit &hit) const
{
    switch (m_Kernel) {
    case BvhKernel::Avx2:
        return bvhAvx2NearestHit(*this, r, tmin, tmax, hit);
#ifdef RAYLAB_BVH_SSE2
    case BvhKernel::Sse2:
        return nearestHitWith<Sse2Kernel>(*this, r, tmin, tmax, hit);
#endif
    default:
        return nearestHitWith<ScalarKernel>(*this, r, tmin, tmax, hit);
    }
}

bool BvhMesh::shadowHit(const Ray &r, Real tmin, Real tmax) const
{
    switch (m_Kernel) {
    case BvhKernel::Avx2:
        return bvhAvx2ShadowHit(*this, r, tmin, tmax);
#ifdef RAYLAB_BVH_SSE2
    case BvhKernel::Sse2:
        return shadowHitWith<Sse2Kernel>(*this, r, tmin, tmax);
#endif
    default:
        return shadowHitWith<ScalarKernel>(*this, r, tmin, tmax);
    }
}
