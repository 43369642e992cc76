// Small helpers shared by the public tests.
#pragma once

#include <gtest/gtest.h>

#include "core/Real.h"

// Expects two vec3 to agree component by component within tol.
#define EXPECT_VEC3_NEAR(expected, actual, tol)                                                    \
    do {                                                                                           \
        const vec3 e_ = (expected), a_ = (actual);                                                 \
        EXPECT_NEAR(e_.x, a_.x, tol) << "x";                                                       \
        EXPECT_NEAR(e_.y, a_.y, tol) << "y";                                                       \
        EXPECT_NEAR(e_.z, a_.z, tol) << "z";                                                       \
    } while (0)
