// Two processor instructions that standard C++17 has no words for, behind one small
// switch of compilers (GCC and clang, MSVC, anything else): the lowest set bit of a
// mask, and a hint to fetch memory before it is needed.
#pragma once

#if defined(_MSC_VER) && !defined(__clang__)
#include <intrin.h> // _BitScanForward
#if defined(_M_X64) || defined(_M_IX86)
#include <xmmintrin.h> // _mm_prefetch
#endif
#endif

// The index (0 = least significant) of the lowest set bit of mask, which is not 0.
inline int lowestSetBit(unsigned mask)
{
#if defined(__GNUC__) || defined(__clang__)
    return __builtin_ctz(mask);
#elif defined(_MSC_VER)
    unsigned long index = 0;
    _BitScanForward(&index, mask);
    return static_cast<int>(index);
#else
    int index = 0;
    for (; (mask & 1u) == 0; mask >>= 1)
        ++index;
    return index;
#endif
}

// Asks the compiler to inline a function into every caller (where it knows how to be
// asked): for the small steps of a loop whose cost is in the call itself.
#if defined(__GNUC__) || defined(__clang__)
#define RAYLAB_ALWAYS_INLINE inline __attribute__((always_inline))
#elif defined(_MSC_VER)
#define RAYLAB_ALWAYS_INLINE __forceinline
#else
#define RAYLAB_ALWAYS_INLINE inline
#endif

// Asks for the memory at p to be brought into the cache, to be read soon. Only a hint:
// it does nothing where the compiler has no way to say it.
inline void prefetchForRead(const void *p)
{
#if defined(__GNUC__) || defined(__clang__)
    __builtin_prefetch(p);
#elif defined(_MSC_VER) && (defined(_M_X64) || defined(_M_IX86))
    _mm_prefetch(static_cast<const char *>(p), _MM_HINT_T0);
#else
    (void)p;
#endif
}
