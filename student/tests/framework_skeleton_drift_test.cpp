// The skeleton files students edit (student/assignment/*.cpp) and the reference solution
// (solution/*.cpp) must be the same file outside the assignment regions
//
//   // BEGIN ASSIGNMENT <name>
//   ...                           <- only this may differ
//   // END ASSIGNMENT <name>
//
// so that what is graded with a student's file is exactly what the solution was tested
// with. These tests pass on every build; in a student handout, which has no solution/
// folder, the comparisons are skipped.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/Platform.h"

#ifndef RAYLAB_SOURCE_DIR
#define RAYLAB_SOURCE_DIR "."
#endif

namespace
{

const char *kBegin = "// BEGIN ASSIGNMENT ";
const char *kEnd = "// END ASSIGNMENT ";

// A file with the bodies of its assignment regions removed.
struct Stripped
{
    std::vector<std::string> m_Lines;   // the lines kept (marker lines included)
    std::vector<int> m_LineNumbers;     // the 1-based line number of each kept line
    std::vector<std::string> m_Regions; // the region names, in order
    std::string m_Error;                // what is wrong with the markers; empty if nothing
};

std::string trim(const std::string &s)
{
    const size_t first = s.find_first_not_of(" \t\r");
    if (first == std::string::npos)
        return "";
    const size_t last = s.find_last_not_of(" \t\r");
    return s.substr(first, last - first + 1);
}

// The region name after marker on line, or false when line has no such marker.
bool markerName(const std::string &line, const char *marker, std::string &name)
{
    const size_t at = line.find(marker);
    if (at == std::string::npos)
        return false;
    name = trim(line.substr(at + std::string(marker).size()));
    return true;
}

// Keeps every line outside the regions and both marker lines of each region, drops the
// lines between the markers. Lines are split at '\n' and compared byte for byte.
Stripped stripRegions(const std::string &text)
{
    Stripped out;
    std::vector<std::string> lines;
    {
        size_t start = 0;
        while (true) {
            const size_t nl = text.find('\n', start);
            if (nl == std::string::npos) {
                lines.push_back(text.substr(start));
                break;
            }
            lines.push_back(text.substr(start, nl - start));
            start = nl + 1;
        }
    }

    bool inside = false;
    std::string open;
    int openLine = 0;
    for (size_t i = 0; i < lines.size() && out.m_Error.empty(); i++) {
        const int lineNumber = static_cast<int>(i) + 1;
        const std::string &line = lines[i];
        std::string name;
        const bool keep = !inside;
        if (markerName(line, kBegin, name)) {
            if (inside) {
                out.m_Error = "line " + std::to_string(lineNumber) + ": BEGIN ASSIGNMENT " + name +
                              " inside region " + open + " (begun at line " +
                              std::to_string(openLine) + "); regions do not nest";
            } else if (name.empty()) {
                out.m_Error = "line " + std::to_string(lineNumber) + ": BEGIN ASSIGNMENT without a name";
            } else {
                inside = true;
                open = name;
                openLine = lineNumber;
                out.m_Regions.push_back(name);
            }
        } else if (markerName(line, kEnd, name)) {
            if (!inside) {
                out.m_Error = "line " + std::to_string(lineNumber) + ": END ASSIGNMENT " + name +
                              " without a BEGIN before it";
            } else if (name != open) {
                out.m_Error = "line " + std::to_string(lineNumber) + ": END ASSIGNMENT " + name +
                              " closes region " + open + " (begun at line " +
                              std::to_string(openLine) + ")";
            } else {
                inside = false;
                out.m_Lines.push_back(line);
                out.m_LineNumbers.push_back(lineNumber);
            }
            continue;
        }
        if (keep) {
            out.m_Lines.push_back(line);
            out.m_LineNumbers.push_back(lineNumber);
        }
    }
    if (out.m_Error.empty() && inside)
        out.m_Error = "BEGIN ASSIGNMENT " + open + " at line " + std::to_string(openLine) +
                      " has no END ASSIGNMENT " + open;
    return out;
}

bool readFile(const std::string &path, std::string &text)
{
    std::ifstream in(platform::pathFromUtf8(path), std::ios::binary);
    if (!in)
        return false;
    std::ostringstream s;
    s << in.rdbuf();
    text = s.str();
    return true;
}

std::string join(const std::vector<std::string> &names)
{
    std::string s = "[";
    for (size_t i = 0; i < names.size(); i++)
        s += (i ? ", " : "") + names[i];
    return s + "]";
}

// The comparison of student/assignment/<file> with solution/<file>.
void expectSameOutsideRegions(const std::string &file)
{
    const std::string root = RAYLAB_SOURCE_DIR;
    const std::string skeletonPath = root + "/student/assignment/" + file;
    const std::string solutionPath = root + "/solution/" + file;

    std::string skeletonText, solutionText;
    ASSERT_TRUE(readFile(skeletonPath, skeletonText))
        << "cannot read " << skeletonPath << " (RAYLAB_SOURCE_DIR is \"" << root << "\")";
    if (!readFile(solutionPath, solutionText)) {
        if (!std::filesystem::is_directory(platform::pathFromUtf8(root + "/solution")))
            GTEST_SKIP() << "no " << root << "/solution folder (a student handout): nothing to "
                         << "compare " << skeletonPath << " with";
        FAIL() << "cannot read " << solutionPath;
    }

    const Stripped skeleton = stripRegions(skeletonText);
    const Stripped solution = stripRegions(solutionText);
    ASSERT_TRUE(skeleton.m_Error.empty()) << skeletonPath << ": " << skeleton.m_Error;
    ASSERT_TRUE(solution.m_Error.empty()) << solutionPath << ": " << solution.m_Error;
    EXPECT_FALSE(skeleton.m_Regions.empty())
        << skeletonPath << " has no \"// BEGIN ASSIGNMENT <name>\" region";
    EXPECT_FALSE(solution.m_Regions.empty())
        << solutionPath << " has no \"// BEGIN ASSIGNMENT <name>\" region";
    EXPECT_EQ(skeleton.m_Regions, solution.m_Regions)
        << "the assignment regions differ: " << skeletonPath << " has " << join(skeleton.m_Regions)
        << ", " << solutionPath << " has " << join(solution.m_Regions);

    const size_t common = std::min(skeleton.m_Lines.size(), solution.m_Lines.size());
    for (size_t i = 0; i < common; i++) {
        if (skeleton.m_Lines[i] != solution.m_Lines[i]) {
            ADD_FAILURE() << file << " differs outside the assignment regions:\n  " << skeletonPath
                          << ":" << skeleton.m_LineNumbers[i] << ": " << skeleton.m_Lines[i] << "\n  "
                          << solutionPath << ":" << solution.m_LineNumbers[i] << ": "
                          << solution.m_Lines[i];
            return;
        }
    }
    if (skeleton.m_Lines.size() != solution.m_Lines.size()) {
        const bool skeletonLonger = skeleton.m_Lines.size() > solution.m_Lines.size();
        const Stripped &longer = skeletonLonger ? skeleton : solution;
        ADD_FAILURE() << file << " differs outside the assignment regions: "
                      << (skeletonLonger ? solutionPath : skeletonPath) << " ends where "
                      << (skeletonLonger ? skeletonPath : solutionPath) << " goes on with line "
                      << longer.m_LineNumbers[common] << ": " << longer.m_Lines[common];
    }
}

} // namespace

TEST(framework_skeleton_drift, TriangleMesh_cpp_matches_solution_outside_regions)
{
    expectSameOutsideRegions("TriangleMesh.cpp");
}

TEST(framework_skeleton_drift, MeshLoader_cpp_matches_solution_outside_regions)
{
    expectSameOutsideRegions("MeshLoader.cpp");
}

TEST(framework_skeleton_drift, Triangle_cpp_matches_solution_outside_regions)
{
    expectSameOutsideRegions("Triangle.cpp");
}

// The region stripping itself, on a small text: the marker lines stay, the bodies go,
// so two texts that differ only inside regions come out equal, and a change outside
// a region or a change of region name does not.
TEST(framework_skeleton_drift, stripping_keeps_markers_and_drops_bodies)
{
    const std::string skeleton = "a\n"
                                 "    // BEGIN ASSIGNMENT one\n"
                                 "    return false;\n"
                                 "    // END ASSIGNMENT one\n"
                                 "b\n"
                                 "// BEGIN ASSIGNMENT two\n"
                                 "// END ASSIGNMENT two\n";
    const std::string solution = "a\n"
                                 "    // BEGIN ASSIGNMENT one\n"
                                 "    x = 1;\n"
                                 "    return x > 0;\n"
                                 "    // END ASSIGNMENT one\n"
                                 "b\n"
                                 "// BEGIN ASSIGNMENT two\n"
                                 "y();\n"
                                 "// END ASSIGNMENT two\n";
    const Stripped a = stripRegions(skeleton);
    const Stripped b = stripRegions(solution);
    EXPECT_EQ(a.m_Error, "");
    EXPECT_EQ(b.m_Error, "");
    const std::vector<std::string> expected = {"a",
                                               "    // BEGIN ASSIGNMENT one",
                                               "    // END ASSIGNMENT one",
                                               "b",
                                               "// BEGIN ASSIGNMENT two",
                                               "// END ASSIGNMENT two",
                                               ""};
    EXPECT_EQ(a.m_Lines, expected);
    EXPECT_EQ(b.m_Lines, expected);
    EXPECT_EQ(a.m_Regions, (std::vector<std::string>{"one", "two"}));
    EXPECT_EQ(b.m_LineNumbers, (std::vector<int>{1, 2, 5, 6, 7, 9, 10}));

    // A change outside a region survives the stripping.
    EXPECT_NE(stripRegions("A\n" + skeleton.substr(2)).m_Lines, a.m_Lines);
}

TEST(framework_skeleton_drift, stripping_reports_unbalanced_markers)
{
    EXPECT_EQ(stripRegions("// BEGIN ASSIGNMENT x\nbody\n").m_Error,
              "BEGIN ASSIGNMENT x at line 1 has no END ASSIGNMENT x");
    EXPECT_EQ(stripRegions("a\n// END ASSIGNMENT x\n").m_Error,
              "line 2: END ASSIGNMENT x without a BEGIN before it");
    EXPECT_EQ(stripRegions("// BEGIN ASSIGNMENT x\n// END ASSIGNMENT y\n").m_Error,
              "line 2: END ASSIGNMENT y closes region x (begun at line 1)");
    EXPECT_EQ(stripRegions("// BEGIN ASSIGNMENT x\n// BEGIN ASSIGNMENT y\n").m_Error,
              "line 2: BEGIN ASSIGNMENT y inside region x (begun at line 1); regions do not nest");
    EXPECT_EQ(stripRegions("no regions\n").m_Regions.size(), 0u);
}
