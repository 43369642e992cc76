// Four floats that are added, multiplied, divided and compared lane by lane: the
// build's boxes, and a ray's numbers for the box test, are (x, y, z, unused) in one of
// these. With SSE2 (every x86-64 processor) each operation is one instruction;
// elsewhere it is a plain loop.
#pragma once

#if defined(__SSE2__) || defined(_M_X64)
#include <emmintrin.h>
#define RAYLAB_FLOAT4_SSE 1
#endif

struct Float4
{
#ifdef RAYLAB_FLOAT4_SSE
    __m128 m_V;

    Float4() : m_V(_mm_setzero_ps()) {}
    explicit Float4(float x) : m_V(_mm_set1_ps(x)) {}
    Float4(float x, float y, float z, float w) : m_V(_mm_setr_ps(x, y, z, w)) {}
    explicit Float4(__m128 v) : m_V(v) {}

    float operator[](int i) const
    {
        alignas(16) float f[4];
        _mm_store_ps(f, m_V);
        return f[i];
    }
    friend Float4 operator+(Float4 a, Float4 b) { return Float4(_mm_add_ps(a.m_V, b.m_V)); }
    friend Float4 operator-(Float4 a, Float4 b) { return Float4(_mm_sub_ps(a.m_V, b.m_V)); }
    friend Float4 operator*(Float4 a, Float4 b) { return Float4(_mm_mul_ps(a.m_V, b.m_V)); }
    friend Float4 operator/(Float4 a, Float4 b) { return Float4(_mm_div_ps(a.m_V, b.m_V)); }
    friend Float4 abs(Float4 a) { return Float4(_mm_andnot_ps(_mm_set1_ps(-0.0f), a.m_V)); }
    friend Float4 min(Float4 a, Float4 b) { return Float4(_mm_min_ps(a.m_V, b.m_V)); }
    friend Float4 max(Float4 a, Float4 b) { return Float4(_mm_max_ps(a.m_V, b.m_V)); }
    // Lanes truncated towards zero to int (the lanes must be in int's range).
    void toInt(int out[4]) const { _mm_storeu_si128(reinterpret_cast<__m128i *>(out), _mm_cvttps_epi32(m_V)); }
    void store(float out[4]) const { _mm_storeu_ps(out, m_V); }
#else
    float m_V[4];

    Float4() : m_V{0, 0, 0, 0} {}
    explicit Float4(float x) : m_V{x, x, x, x} {}
    Float4(float x, float y, float z, float w) : m_V{x, y, z, w} {}

    float operator[](int i) const { return m_V[i]; }
    template <class F>
    static Float4 lanes(Float4 a, Float4 b, F f)
    {
        return Float4(f(a.m_V[0], b.m_V[0]), f(a.m_V[1], b.m_V[1]), f(a.m_V[2], b.m_V[2]), f(a.m_V[3], b.m_V[3]));
    }
    friend Float4 operator+(Float4 a, Float4 b)
    {
        return lanes(a, b, [](float x, float y) { return x + y; });
    }
    friend Float4 operator-(Float4 a, Float4 b)
    {
        return lanes(a, b, [](float x, float y) { return x - y; });
    }
    friend Float4 operator*(Float4 a, Float4 b)
    {
        return lanes(a, b, [](float x, float y) { return x * y; });
    }
    friend Float4 operator/(Float4 a, Float4 b)
    {
        return lanes(a, b, [](float x, float y) { return x / y; });
    }
    friend Float4 abs(Float4 a)
    {
        return lanes(a, a, [](float x, float) { return x < 0 ? -x : x; });
    }
    friend Float4 min(Float4 a, Float4 b)
    {
        return lanes(a, b, [](float x, float y) { return y < x ? y : x; });
    }
    friend Float4 max(Float4 a, Float4 b)
    {
        return lanes(a, b, [](float x, float y) { return x < y ? y : x; });
    }
    void toInt(int out[4]) const
    {
        for (int i = 0; i < 4; i++)
            out[i] = static_cast<int>(m_V[i]);
    }
    void store(float out[4]) const
    {
        for (int i = 0; i < 4; i++)
            out[i] = m_V[i];
    }
#endif
};
