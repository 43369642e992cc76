// Tests of what differs between operating systems (core/Platform.h) that the other
// tests do not reach on their way: catching what the process writes to its standard
// output.
#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "core/Platform.h"

namespace {

TEST(framework_Platform, CapturedStdoutHoldsWhatWasWrittenThere)
{
    // printf and fwrite both go through file descriptor 1; so would a library's own
    // writes (the benchmark catches Embree's report this way).
    const std::string caught = platform::capturedStdout([] {
        std::printf("line %d\n", 1);
        std::fwrite("two\n", 1, 4, stdout);
    });
    EXPECT_EQ(caught, "line 1\ntwo\n");
}

TEST(framework_Platform, StdoutComesBackAfterACaptureEvenWhenItThrows)
{
    const auto throwing = [] {
        std::printf("lost\n");
        throw std::runtime_error("inside");
    };
    EXPECT_THROW(platform::capturedStdout(throwing), std::runtime_error);
    // A second capture sees only its own output: the first one's file is gone and the
    // standard output was put back in between.
    EXPECT_EQ(platform::capturedStdout([] { std::printf("again\n"); }), "again\n");
}

} // namespace
