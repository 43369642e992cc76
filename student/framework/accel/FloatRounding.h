// A double rounded to a float that is surely at or above it, or at or below it: the
// BVH's boxes and its single-precision box test (BvhTraverse.h) round this way, so
// that a box never shrinks and a distance never moves inwards.
//
// The number is moved out by 2^-23 of itself (and 2^-126, for numbers near 0) before
// the rounding to float, which moves it back by at most 2^-24 of itself (or 2^-150
// among float's denormals). A number beyond float's range on the far side becomes
// float's largest (or infinity on the near side). No branches: the walk rounds each
// new nearest hit, and the build every triangle's box. floatAtOrAbove(+infinity) is
// +infinity, floatAtOrBelow(-infinity) is -infinity.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

inline float floatAtOrAbove(double x)
{
    const double largest = std::numeric_limits<float>::max();
    return static_cast<float>(std::max(x + std::fabs(x) * 0x1p-23 + 0x1p-126, -largest));
}
inline float floatAtOrBelow(double x)
{
    const double largest = std::numeric_limits<float>::max();
    return static_cast<float>(std::min(x - std::fabs(x) * 0x1p-23 - 0x1p-126, largest));
}
