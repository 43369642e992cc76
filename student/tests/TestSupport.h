// Small helpers shared by the public tests.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "core/Platform.h"
#include "core/Real.h"

#ifndef RAYLAB_SOURCE_DIR
#define RAYLAB_SOURCE_DIR "."
#endif

// Expects two vec3 to agree component by component within tol.
#define EXPECT_VEC3_NEAR(expected, actual, tol)                                                                        \
    do {                                                                                                               \
        const vec3 e_ = (expected), a_ = (actual);                                                                     \
        EXPECT_NEAR(e_.x, a_.x, tol) << "x";                                                                           \
        EXPECT_NEAR(e_.y, a_.y, tol) << "y";                                                                           \
        EXPECT_NEAR(e_.z, a_.z, tol) << "z";                                                                           \
    } while (0)

// ---- The handout's scene block ---------------------------------------------------------
//
// The handout's `mesh test.cfg` block, as SPEC section 4 prints it, is the file
// scenes/mesh_test.cfg (followed by the newline that ends the file); the tests read it
// from there. What they count on, line by line (hand-counted; each line starts so):
constexpr const char *kHandoutBlockLines[] = {
    "triangle_mesh",                 //  1
    "{",                             //  2
    "pseudo_normal_color_material;", //  3 ... a Japanese comment
    "/*",                            //  4
    "phong_material {",              //  5
    "ambient = (0,0,0);",            //  6
    "diffuse = (0.5,1,0.5);",        //  7
    "specular = (0,1,0);",           //  8
    "shininess = 32;",               //  9
    "};",                            // 10
    "*/",                            // 11
    "// ",                           // 12 a Japanese comment
    "shading_type = flat;",          // 13 (kShadingLine)
    "// shading_type = smooth;",     // 14
    "filename = \"bunny_409.obj\";", // 15 ... a Japanese comment
    "}",                             // 16
};

// The handout's last step has the student switch line 13 to `shading_type = smooth;`
// (and maybe line 14 to `// shading_type = flat;`): in a student's tree that is still
// the handout's block, with the other shading type. The lab's own tree holds the block
// as printed.
constexpr std::size_t kShadingLine = 13;

// The block as scenes/mesh_test.cfg holds it, and the shading type its line 13 gives.
struct HandoutBlock
{
    std::string m_Text;
    std::string m_Shading; // "flat" or "smooth"

    // Line 13 without its newline: "shading_type = flat;" or "shading_type = smooth;".
    std::string shadingStatement() const { return "shading_type = " + m_Shading + ";"; }
};

// The tree whose scenes/ the tests read: RAYLAB_TEST_TREE where it is set (a copy of the
// lab as a student has it, made by tools/test_make_check.sh), else the source tree the
// tests were built from.
inline std::string testTree()
{
    const std::optional<std::string> copy = platform::environmentVariable("RAYLAB_TEST_TREE");
    return copy && !copy->empty() ? *copy : std::string(RAYLAB_SOURCE_DIR);
}

// Whether the tests read the lab's own tree (RAYLAB_LAB_TREE), not a student's.
inline bool inLabTree()
{
#ifdef RAYLAB_LAB_TREE
    return testTree() == RAYLAB_SOURCE_DIR;
#else
    return false;
#endif
}

// Why line (1-based number) of the block is not the handout's; empty when it is.
inline std::string handoutLineMismatch(std::size_t number, const std::string &line)
{
    const std::string printed = kHandoutBlockLines[number - 1];
    if (!inLabTree() && (number == kShadingLine || number == kShadingLine + 1)) {
        const std::string prefix = number == kShadingLine ? "shading_type = " : "// shading_type = ";
        return line == prefix + "flat;" || line == prefix + "smooth;" ? ""
                                                                      : prefix + "flat;' or '" + prefix + "smooth;";
    }
    return line.rfind(printed, 0) == 0 ? "" : printed;
}

// Reads the block into block and returns true. Where scenes/mesh_test.cfg is not the
// block as above, returns false and skips the test, saying why: students may change
// that file otherwise, and these framework tests must not then fail. In the lab's own
// tree (RAYLAB_LAB_TREE) the file must be the block: the test fails instead. Use as:
// if (!readHandoutBlock(block)) return;
inline bool readHandoutBlock(HandoutBlock &block)
{
    const std::string path = testTree() + "/scenes/mesh_test.cfg";
    std::ifstream in(platform::pathFromUtf8(path), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    block.m_Text = text.str();
    const std::string &all = block.m_Text;
    std::string why;
    if (!in)
        why = "cannot read " + path;
    std::size_t lineStart = 0;
    const std::size_t count = sizeof(kHandoutBlockLines) / sizeof(kHandoutBlockLines[0]);
    for (std::size_t i = 0; i < count && why.empty(); i++) {
        const std::size_t end = lineStart > all.size() ? std::string::npos : all.find('\n', lineStart);
        const std::string line =
            lineStart > all.size() ? "" : all.substr(lineStart, end == std::string::npos ? end : end - lineStart);
        const std::string expected = handoutLineMismatch(i + 1, line);
        if (!expected.empty())
            why = path + ":" + std::to_string(i + 1) + " reads '" + line + "', the handout's block '" + expected + "'";
        if (i + 1 == kShadingLine)
            block.m_Shading = line == "shading_type = smooth;" ? "smooth" : "flat";
        lineStart = end == std::string::npos ? all.size() + 1 : end + 1;
    }
    if (why.empty() && lineStart != all.size())
        why = path + " goes on after line " + std::to_string(count) + " (the handout's block ends there)";
    if (why.empty())
        return true;
    if (inLabTree())
        ADD_FAILURE() << why;
    else
        [&why] {
            GTEST_SKIP() << "scenes/mesh_test.cfg is no longer the handout's block (" << why
                         << "): the tests of that block are skipped. / scenes/mesh_test.cfg がレジュメのブロックと"
                            "異なるため、そのブロックのテストは実行しません。";
        }();
    return false;
}

// The same for tests that need only the text.
inline bool readHandoutBlock(std::string &text)
{
    HandoutBlock block;
    const bool ok = readHandoutBlock(block);
    text = block.m_Text;
    return ok;
}
