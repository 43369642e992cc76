// The region parser (Regions.h) on small hand-written texts. Line and column numbers in
// the expected errors are counted by hand (columns in bytes from 1; the comments show
// where).

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "Regions.h"

namespace {

// A skeleton-like and a solution-like text: the same outside their regions.
const std::string kSkeleton = "a\n"
                              "    // BEGIN ASSIGNMENT one\n"
                              "    return false;\n"
                              "    // END ASSIGNMENT one\n"
                              "b\n"
                              "// BEGIN ASSIGNMENT two\n"
                              "// END ASSIGNMENT two\n";
const std::string kSolution = "a\n"
                              "    // BEGIN ASSIGNMENT one\n"
                              "    x = 1;\n"
                              "    return x > 0;\n"
                              "    // END ASSIGNMENT one\n"
                              "b\n"
                              "// BEGIN ASSIGNMENT two\n"
                              "y();\n"
                              "// END ASSIGNMENT two\n";

// what() of the InputError that parsing text as f.cpp throws, or "no error".
std::string errorOf(const std::string &text)
{
    try {
        regions::parseRegions(text, "f.cpp");
    } catch (const InputError &e) {
        return e.what();
    }
    return "no error";
}

std::string spliceError(const std::string &base, const std::string &bodies,
                        regions::Unchanged unchanged = regions::Unchanged::Allow)
{
    try {
        regions::splice(regions::parseRegions(base, "base.cpp"), regions::parseBodies(bodies, "b.regions"), unchanged);
    } catch (const InputError &e) {
        return e.what();
    }
    return "no error";
}

} // namespace

TEST(regions, bodies_names_and_lines)
{
    const regions::RegionFile f = regions::parseRegions(kSolution, "s.cpp");
    ASSERT_EQ(f.m_Regions.size(), 2u);
    EXPECT_EQ(f.names(), (std::vector<std::string>{"one", "two"}));
    EXPECT_EQ(f.m_Regions[0].m_BeginLine, 2);
    EXPECT_EQ(f.m_Regions[0].m_EndLine, 5);
    EXPECT_EQ(f.m_Regions[0].m_Body, "    x = 1;\n    return x > 0;\n");
    EXPECT_EQ(f.m_Regions[1].m_Body, "y();\n");
    EXPECT_EQ(regions::parseRegions(kSkeleton, "k.cpp").m_Regions[1].m_Body, "");
    EXPECT_EQ(regions::parseRegions("no regions\n", "n.cpp").m_Regions.size(), 0u);
}

// The marker lines stay, the bodies go: the two texts come out equal, and the kept
// lines carry their own numbers (the solution's END of one is its line 5).
TEST(regions, outside_keeps_markers_and_drops_bodies)
{
    const std::string expected = "a\n"
                                 "    // BEGIN ASSIGNMENT one\n"
                                 "    // END ASSIGNMENT one\n"
                                 "b\n"
                                 "// BEGIN ASSIGNMENT two\n"
                                 "// END ASSIGNMENT two\n";
    EXPECT_EQ(regions::outsideText(regions::parseRegions(kSkeleton, "k.cpp")), expected);
    EXPECT_EQ(regions::outsideText(regions::parseRegions(kSolution, "s.cpp")), expected);
    std::vector<int> numbers;
    for (const regions::NumberedLine &l : regions::outsideLines(regions::parseRegions(kSolution, "s.cpp")))
        numbers.push_back(l.m_Number);
    EXPECT_EQ(numbers, (std::vector<int>{1, 2, 5, 6, 7, 9, 10}));
    // A change outside a region survives.
    EXPECT_NE(regions::outsideText(regions::parseRegions("A" + kSkeleton.substr(1), "k.cpp")), expected);
}

TEST(regions, unbalanced_markers_are_errors_at_the_marker)
{
    EXPECT_EQ(errorOf("x\n  // BEGIN ASSIGNMENT a\nbody\n"), // BEGIN at line 2, column 3
              "f.cpp:2:3: error: BEGIN ASSIGNMENT a has no '// END ASSIGNMENT a' before the end of the file");
    EXPECT_EQ(errorOf("a\n// END ASSIGNMENT a\n"),
              "f.cpp:2:1: error: END ASSIGNMENT a without a '// BEGIN ASSIGNMENT a' before it");
    EXPECT_EQ(errorOf("// BEGIN ASSIGNMENT a\n    // END ASSIGNMENT b\n"),
              "f.cpp:2:5: error: END ASSIGNMENT b closes region a (begun at line 1): expected "
              "'// END ASSIGNMENT a'");
    EXPECT_EQ(errorOf("// BEGIN ASSIGNMENT a\n// BEGIN ASSIGNMENT b\n"),
              "f.cpp:2:1: error: BEGIN ASSIGNMENT b inside region a (begun at line 1): expected "
              "'// END ASSIGNMENT a' first; regions do not nest");
    EXPECT_EQ(errorOf("// BEGIN ASSIGNMENT a\n// END ASSIGNMENT a\n// BEGIN ASSIGNMENT a\n// END ASSIGNMENT a\n"),
              "f.cpp:3:1: error: region a appears twice (first at line 1); expected each name once");
}

// Lines that look like markers but are not: an error, never silently ordinary code.
TEST(regions, near_markers_are_errors)
{
    const std::string form = "(capitals, one space between the words)";
    EXPECT_EQ(errorOf("    // BEGIN ASSIGNMNT a\n"), "f.cpp:1:5: error: expected '// BEGIN ASSIGNMENT <name>' " + form);
    EXPECT_EQ(errorOf("// end assignment a\n"), "f.cpp:1:1: error: expected '// END ASSIGNMENT <name>' " + form);
    EXPECT_EQ(errorOf("//BEGIN ASSIGNMENT a\n"), "f.cpp:1:1: error: expected '// BEGIN ASSIGNMENT <name>' " + form);
    EXPECT_EQ(errorOf("// BEGIN  ASSIGNMENT a\n"), "f.cpp:1:1: error: expected '// BEGIN ASSIGNMENT <name>' " + form);
    EXPECT_EQ(errorOf("// BEGIN ASSIGNMENT  a\n"), "f.cpp:1:1: error: expected '// BEGIN ASSIGNMENT <name>' " + form);
    // "// BEGIN ASSIGNMENT" is 19 bytes: the name would start at column 20.
    EXPECT_EQ(errorOf("// BEGIN ASSIGNMENT\n"),
              "f.cpp:1:20: error: expected a region name after '// BEGIN ASSIGNMENT'");
    EXPECT_EQ(errorOf("// BEGIN ASSIGNMENT two words\n"),
              "f.cpp:1:21: error: expected a region name of one word, found 'two words'");
    EXPECT_EQ(errorOf("x = 1; // BEGIN ASSIGNMENT a\n"),
              "f.cpp:1:1: error: expected a region marker alone on its line, found code before it");
    // Not markers at all: other words, or a word far from ASSIGNMENT.
    EXPECT_EQ(errorOf("// BEGINNING ASSIGNMENT a\n// END OF FILE\n// begin the assignment\n"), "no error");
}

// Names and the rest of the line are taken byte for byte, '\r' of a CRLF file aside.
TEST(regions, crlf_and_trailing_blanks)
{
    const regions::RegionFile f =
        regions::parseRegions("// BEGIN ASSIGNMENT a \r\nx\r\n// END ASSIGNMENT a\r\n", "c.cpp");
    ASSERT_EQ(f.m_Regions.size(), 1u);
    EXPECT_EQ(f.m_Regions[0].m_Name, "a");
    EXPECT_EQ(f.m_Regions[0].m_Body, "x\r\n");
}

// splice: the base's markers and outside lines, the bodies file's bodies; regions the
// bodies file does not name keep the base's body.
TEST(regions, splice_replaces_only_the_named_bodies)
{
    const std::string bodies = "\n"
                               "  // BEGIN ASSIGNMENT one\n"
                               "    return true;\n"
                               "// END ASSIGNMENT one\n";
    const std::string expected = "a\n"
                                 "    // BEGIN ASSIGNMENT one\n"
                                 "    return true;\n"
                                 "    // END ASSIGNMENT one\n"
                                 "b\n"
                                 "// BEGIN ASSIGNMENT two\n"
                                 "y();\n"
                                 "// END ASSIGNMENT two\n";
    EXPECT_EQ(regions::splice(regions::parseRegions(kSolution, "s.cpp"), regions::parseBodies(bodies, "b.regions")),
              expected);
    // Splicing a file's own bodies into a file with the same outside gives that file back.
    EXPECT_EQ(regions::splice(regions::parseRegions(kSkeleton, "k.cpp"), regions::parseRegions(kSolution, "s.cpp")),
              kSolution);
}

TEST(regions, splice_errors_point_into_the_bodies_file)
{
    EXPECT_EQ(spliceError(kSolution, "// BEGIN ASSIGNMENT three\n// END ASSIGNMENT three\n"),
              "b.regions:1:1: error: region three is not in base.cpp (expected one of: one, two)");
    EXPECT_EQ(spliceError(kSolution, "\n\n  // BEGIN ASSIGNMENT two\ny();\n// END ASSIGNMENT two\n",
                          regions::Unchanged::Refuse),
              "b.regions:3:3: error: region two is the same as in base.cpp: expected only regions that differ");
    EXPECT_EQ(spliceError(kSolution, "// BEGIN ASSIGNMENT two\ny();\n// END ASSIGNMENT two\n"), "no error");
    // A bodies file holds regions and blank lines only (line 4 is "  stray();").
    EXPECT_EQ(spliceError(kSolution, "// BEGIN ASSIGNMENT two\nz();\n// END ASSIGNMENT two\n  stray();\n"),
              "b.regions:4:3: error: expected '// BEGIN ASSIGNMENT <name>' or a blank line: a bodies file holds "
              "only regions");
}

TEST(regions, unreadable_file)
{
    try {
        regions::readRegionFile("/no/such/dir/f.cpp");
        FAIL() << "expected an InputError";
    } catch (const InputError &e) {
        EXPECT_EQ(std::string(e.what()), "/no/such/dir/f.cpp: error: cannot read the file");
    }
}
