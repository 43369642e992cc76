// The thresholds for comparing a render with its reference: used by the grader and by
// the students' self-check alike, so both judge an image the same way.
#pragma once

#include "ImageDiff.h"

inline DiffOptions renderThresholds()
{
    DiffOptions o;
    // A pixel fails when a channel differs by more than 2 of 255: rounding and a slightly
    // different t stay below; flat-vs-smooth and faceted-vs-smooth gradients do not
    // (measured on synthetic renders in imgdiff_test.cpp: at 10/255 a 32-facet sphere
    // passed for a smooth one).
    o.m_Fail = 0.01;
    o.m_FailPercent = 0.1;      // up to 0.1% of the pixels may still differ ...
    o.m_TolerateNeighbours = 1; // ... after forgiving isolated silhouette pixels (1 px away)
    // No hard fail: one pixel flipped at a silhouette may differ by up to 1.
    o.m_Warn = 0.004; // 1 of 255: any visible change is reported
    o.m_WarnPercent = 1;
    o.m_ZeroCreditPercent = 1; // partial credit falls to 0 at 1% of the pixels failing
    return o;
}
