// Small helpers shared by the public tests.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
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
    "shading_type = flat;",          // 13
    "// shading_type = smooth;",     // 14
    "filename = \"bunny_409.obj\";", // 15 ... a Japanese comment
    "}",                             // 16
};

// Reads the block into block and returns true. Where scenes/mesh_test.cfg is not the
// block as above, returns false and skips the test, saying why: students change that
// file (the handout's last step switches it to smooth), and these framework tests must
// not then fail. In the lab's own tree (RAYLAB_LAB_TREE) the file must be the block:
// the test fails instead. Use as: if (!readHandoutBlock(block)) return;
inline bool readHandoutBlock(std::string &block)
{
    const std::string path = std::string(RAYLAB_SOURCE_DIR) + "/scenes/mesh_test.cfg";
    std::ifstream in(platform::pathFromUtf8(path), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    block = text.str();
    std::string why;
    if (!in)
        why = "cannot read " + path;
    std::size_t lineStart = 0;
    const std::size_t count = sizeof(kHandoutBlockLines) / sizeof(kHandoutBlockLines[0]);
    for (std::size_t i = 0; i < count && why.empty(); i++) {
        const std::size_t end = lineStart > block.size() ? std::string::npos : block.find('\n', lineStart);
        const std::string line =
            lineStart > block.size() ? "" : block.substr(lineStart, end == std::string::npos ? end : end - lineStart);
        if (line.rfind(kHandoutBlockLines[i], 0) != 0)
            why = path + ":" + std::to_string(i + 1) + " reads '" + line + "', the handout's block '" +
                  kHandoutBlockLines[i] + "'";
        lineStart = end == std::string::npos ? block.size() + 1 : end + 1;
    }
    if (why.empty() && lineStart != block.size())
        why = path + " goes on after line " + std::to_string(count) + " (the handout's block ends there)";
    if (why.empty())
        return true;
#ifdef RAYLAB_LAB_TREE
    ADD_FAILURE() << why;
#else
    [&why] {
        GTEST_SKIP() << "scenes/mesh_test.cfg is no longer the handout's block (" << why
                     << "): the tests of that block are skipped. / scenes/mesh_test.cfg がレジュメのブロックと"
                        "異なるため、そのブロックのテストは実行しません。";
    }();
#endif
    return false;
}
