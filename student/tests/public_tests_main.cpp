// The public tests' main: GoogleTest's own (GTest::gtest_main) but for one step first.
// On Windows the console shows a program's output in its own code page (932 on a
// Japanese Windows); the tests' messages are UTF-8 and hold Japanese, so the console
// is switched to UTF-8 first, as the raytracer and raylab_check do.

#include <gtest/gtest.h>

#include "core/Platform.h"

int main(int argc, char **argv)
{
    platform::useUtf8Console();
    testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
