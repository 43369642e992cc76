// Tests of the Wavefront OBJ reader (student/framework/mesh/ObjReader.h).
// Every expected value is worked out by hand from the inline input; the comment
// next to it says how.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/InputError.h"
#include "core/Platform.h"
#include "mesh/ObjReader.h"

// RAYLAB_SHARED_MODELS_DIR: the scanned meshes beside the lab (../shared/models). The
// lab's own build defines it; a packed lab (the handout) has no such folder and compiles
// the tests of those meshes out.

namespace {

MeshData obj(const std::string &text) { return parseObj(text, "test.obj"); }

std::vector<unsigned int> indices(std::initializer_list<unsigned int> list) { return list; }

// Parsing text must fail with what() starting "test.obj:<lineColumn>: error:" and
// the message containing phrase.
void expectObjError(const std::string &text, const std::string &lineColumn, const std::string &phrase)
{
    try {
        obj(text);
        ADD_FAILURE() << "no error for:\n" << text;
    } catch (const InputError &e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind("test.obj:" + lineColumn + ": error: ", 0), 0u) << what;
        EXPECT_NE(what.find(phrase), std::string::npos) << what;
    }
}

const std::string kTriangle = "v 0 0 0\n"
                              "v 1 0 0\n"
                              "v 0 1 0\n";

} // namespace

// ---------------------------------------------------------------------------
// Index forms

TEST(framework_obj, index_form_v)
{
    const MeshData m = obj(kTriangle + "f 1 2 3\n");
    ASSERT_EQ(m.m_Positions.size(), 3u);
    EXPECT_EQ(m.m_Positions[1], vec3(1, 0, 0));
    EXPECT_EQ(m.m_Indices, indices({0, 1, 2})); // 1-based in the file, 0-based here
    EXPECT_TRUE(m.m_CornerNormals.empty());     // no vn anywhere
    EXPECT_TRUE(m.m_CornerTexcoords.empty());   // no vt anywhere
}

TEST(framework_obj, index_form_v_vt)
{
    const MeshData m = obj(kTriangle + "vt 0.25 0.5\nvt 0.75 1\nf 1/2 2/1 3/2\n");
    EXPECT_EQ(m.m_Indices, indices({0, 1, 2}));
    ASSERT_EQ(m.m_CornerTexcoords.size(), 3u);
    EXPECT_EQ(m.m_CornerTexcoords[0], vec2(0.75, 1));   // corner 0 uses vt 2
    EXPECT_EQ(m.m_CornerTexcoords[1], vec2(0.25, 0.5)); // corner 1 uses vt 1
    EXPECT_EQ(m.m_CornerTexcoords[2], vec2(0.75, 1));
    EXPECT_TRUE(m.m_CornerNormals.empty());
}

TEST(framework_obj, index_form_v_vn)
{
    const MeshData m = obj(kTriangle + "vn 0 0 1\nvn 0 1 0\nf 1//1 2//2 3//1\n");
    EXPECT_EQ(m.m_Indices, indices({0, 1, 2}));
    ASSERT_EQ(m.m_CornerNormals.size(), 3u);
    EXPECT_EQ(m.m_CornerNormals[0], vec3(0, 0, 1));
    EXPECT_EQ(m.m_CornerNormals[1], vec3(0, 1, 0));
    EXPECT_EQ(m.m_CornerNormals[2], vec3(0, 0, 1));
    EXPECT_TRUE(m.m_CornerTexcoords.empty());
}

TEST(framework_obj, index_form_v_vt_vn)
{
    const MeshData m = obj(kTriangle + "vt 0 0\nvt 1 0\nvt 0 1\nvn 1 0 0\nvn 0 0 1\n"
                                       "f 3/1/2 1/2/2 2/3/1\n");
    EXPECT_EQ(m.m_Indices, indices({2, 0, 1}));
    ASSERT_EQ(m.m_CornerTexcoords.size(), 3u);
    ASSERT_EQ(m.m_CornerNormals.size(), 3u);
    EXPECT_EQ(m.m_CornerTexcoords[0], vec2(0, 0));  // vt 1
    EXPECT_EQ(m.m_CornerTexcoords[1], vec2(1, 0));  // vt 2
    EXPECT_EQ(m.m_CornerTexcoords[2], vec2(0, 1));  // vt 3
    EXPECT_EQ(m.m_CornerNormals[0], vec3(0, 0, 1)); // vn 2
    EXPECT_EQ(m.m_CornerNormals[2], vec3(1, 0, 0)); // vn 1
}

TEST(framework_obj, negative_indices_count_back_from_the_last_definition)
{
    // -1 is the newest element at the point of the face: for the first face the
    // vertices are 1..3, so -3 -2 -1 = 1 2 3; after a fourth v, -1 is vertex 4.
    const MeshData m = obj(kTriangle + "vt 0.5 0.5\nvn 0 0 1\n"
                                       "f -3/-1/-1 -2/-1/-1 -1/-1/-1\n"
                                       "v 1 1 0\n"
                                       "f -3 -2 -1\n");
    EXPECT_EQ(m.m_Indices, indices({0, 1, 2, 1, 2, 3}));
    ASSERT_EQ(m.m_CornerTexcoords.size(), 6u);
    EXPECT_EQ(m.m_CornerTexcoords[0], vec2(0.5, 0.5));
    EXPECT_EQ(m.m_CornerTexcoords[5], vec2(0, 0)); // second face has no vt
    EXPECT_EQ(m.m_CornerNormals[2], vec3(0, 0, 1));
    EXPECT_EQ(m.m_CornerNormals[3], vec3(0, 0, 0)); // second face has no vn
}

TEST(framework_obj, positive_indices_may_refer_forward)
{
    // The face comes before its vertices; the indices are checked at the end.
    const MeshData m = obj("f 1 2 3\n" + kTriangle);
    EXPECT_EQ(m.m_Indices, indices({0, 1, 2}));
    EXPECT_EQ(m.m_Positions.size(), 3u);

    // Texcoords and normals defined after the face are filled in too: vt 2 = (0.5, 1),
    // vn 1 = (0, 0, 1).
    const MeshData t = obj(kTriangle + "vt 0 0\nf 1/1/1 2/2/1 3/1/1\nvt 0.5 1\nvn 0 0 1\n");
    EXPECT_EQ(t.m_CornerTexcoords, (std::vector<vec2>{{0, 0}, {0.5, 1}, {0, 0}}));
    EXPECT_EQ(t.m_CornerNormals, (std::vector<vec3>{{0, 0, 1}, {0, 0, 1}, {0, 0, 1}}));
}

TEST(framework_obj, error_forward_reference_that_never_gets_defined)
{
    // The largest missing index is reported where it was read: "f 1 5 9" on line 1,
    // the 9 at column 7; the file defines only 3 vertices.
    expectObjError("f 1 5 9\n" + kTriangle, "1:7", "vertex index 9 is out of range: the file defines only 3 'v'");
}

// ---------------------------------------------------------------------------
// Polygons

TEST(framework_obj, quad_is_fan_triangulated)
{
    // Fan from the first corner: (0,1,2), (0,2,3).
    const MeshData m = obj(kTriangle + "v 1 1 0\nf 1 2 4 3\n");
    EXPECT_EQ(m.m_Indices, indices({0, 1, 3, 0, 3, 2}));
}

TEST(framework_obj, pentagon_is_fan_triangulated_and_attributes_follow_corners)
{
    // Corners c0..c4 = vertices 5 4 3 2 1 with vt 1..5; fan (c0,c1,c2) (c0,c2,c3) (c0,c3,c4).
    std::string text;
    for (int i = 0; i < 5; ++i)
        text += "v " + std::to_string(i) + " 0 0\nvt " + std::to_string(i) + " 0\n";
    const MeshData m = obj(text + "f 5/1 4/2 3/3 2/4 1/5\n");
    EXPECT_EQ(m.m_Indices, indices({4, 3, 2, 4, 2, 1, 4, 1, 0}));
    ASSERT_EQ(m.m_CornerTexcoords.size(), 9u);
    const double expectedU[9] = {0, 1, 2, 0, 2, 3, 0, 3, 4}; // vt k has u = k-1
    for (int c = 0; c < 9; ++c)
        EXPECT_EQ(m.m_CornerTexcoords[c], vec2(expectedU[c], 0)) << "corner " << c;
}

// ---------------------------------------------------------------------------
// Attributes present on some faces only

TEST(framework_obj, missing_texcoords_and_normals_are_zero_when_other_faces_have_them)
{
    // Face 1 has neither, face 2 has vt and vn, face 3 has only vn.
    const MeshData m = obj(kTriangle + "vt 0.5 0.25\nvn 0 0 1\n"
                                       "f 1 2 3\n"
                                       "f 1/1/1 2/1/1 3/1/1\n"
                                       "f 1//1 2//1 3//1\n");
    ASSERT_EQ(m.m_CornerTexcoords.size(), 9u);
    ASSERT_EQ(m.m_CornerNormals.size(), 9u);
    EXPECT_EQ(m.m_CornerTexcoords[0], vec2(0, 0));
    EXPECT_EQ(m.m_CornerTexcoords[4], vec2(0.5, 0.25));
    EXPECT_EQ(m.m_CornerTexcoords[8], vec2(0, 0));
    EXPECT_EQ(m.m_CornerNormals[2], vec3(0, 0, 0));
    EXPECT_EQ(m.m_CornerNormals[3], vec3(0, 0, 1));
    EXPECT_EQ(m.m_CornerNormals[8], vec3(0, 0, 1));
}

TEST(framework_obj, vertex_w_and_colours_and_texcoord_w_are_ignored)
{
    const MeshData m = obj("v 1 2 3 0.5\n"           // w
                           "v 4 5 6 0.1 0.2 0.3\n"   // colour
                           "v 7 8 9 1 0.1 0.2 0.3\n" // w and colour
                           "vt 0.5\n"                // v defaults to 0
                           "vt 0.25 0.75 1\n"        // w ignored
                           "f 1/1 2/2 3/2\n");
    EXPECT_EQ(m.m_Positions[0], vec3(1, 2, 3));
    EXPECT_EQ(m.m_Positions[1], vec3(4, 5, 6));
    EXPECT_EQ(m.m_Positions[2], vec3(7, 8, 9));
    EXPECT_EQ(m.m_CornerTexcoords[0], vec2(0.5, 0));
    EXPECT_EQ(m.m_CornerTexcoords[1], vec2(0.25, 0.75));
}

TEST(framework_obj, number_forms)
{
    // Leading dot, leading '+', exponents with leading zeros, negative zero.
    const MeshData m = obj("v .5 +1.5 -2e-01\nv 1E+002 -0 3.\n");
    EXPECT_EQ(m.m_Positions[0], vec3(0.5, 1.5, -0.2));
    EXPECT_EQ(m.m_Positions[1], vec3(100, 0, 3));
}

// ---------------------------------------------------------------------------
// Layout of the text

TEST(framework_obj, crlf_and_lone_cr_line_ends_give_the_same_mesh)
{
    const std::string lf = kTriangle + "v 1 1 0\nf 1 2 3 4\n";
    std::string crlf, cr;
    for (char c : lf) {
        crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
        cr += c == '\n' ? '\r' : c;
    }
    const MeshData a = obj(lf), b = obj(crlf), c = obj(cr);
    EXPECT_EQ(a.m_Positions, b.m_Positions);
    EXPECT_EQ(a.m_Positions, c.m_Positions);
    EXPECT_EQ(a.m_Indices, indices({0, 1, 2, 0, 2, 3}));
    EXPECT_EQ(b.m_Indices, a.m_Indices);
    EXPECT_EQ(c.m_Indices, a.m_Indices);
}

TEST(framework_obj, crlf_and_lone_cr_count_one_line_each_in_errors)
{
    // Line 1 ends in CRLF, line 2 in a lone CR; the bad token is on line 3, column 5.
    expectObjError("v 0 0 0\r\nv 1 0 0\rv 0 x 0\r\n", "3:5", "y coordinate");
}

TEST(framework_obj, comments_blank_lines_tabs_and_trailing_whitespace)
{
    const MeshData m = obj("# a comment\n"
                           "\n"
                           "   \t \n"
                           "\tv\t0 0 0   \n"
                           "v 1 0 0 # trailing comment\n"
                           "  v 0 1 0\t\t\n"
                           "#f 9 9 9\n"
                           "f 1 2 3# comment right after a token\n");
    EXPECT_EQ(m.m_Positions.size(), 3u);
    EXPECT_EQ(m.m_Positions[2], vec3(0, 1, 0));
    EXPECT_EQ(m.m_Indices, indices({0, 1, 2}));
}

TEST(framework_obj, unknown_statements_are_skipped)
{
    const MeshData m = obj("mtllib my materials.mtl\n"
                           "o object name\n"
                           "g group1 group2\n"
                           "s off\n"
                           "usemtl red\n" +
                           kTriangle +
                           "vp 0.5 0.5\n"
                           "l 1 2\n" // a line, not a face
                           "p 3\n"   // a point
                           "curv 0 1 1 2\n"
                           "cstype bspline\n"
                           "f 1 2 3\n");
    EXPECT_EQ(m.m_Positions.size(), 3u);
    EXPECT_EQ(m.m_Indices, indices({0, 1, 2}));
}

TEST(framework_obj, backslash_continues_a_line)
{
    // The face's third corner is on the next line; the error position after it
    // counts the joined line.
    const MeshData m = obj(kTriangle + "f 1 2 \\\n 3\n");
    EXPECT_EQ(m.m_Indices, indices({0, 1, 2}));
    expectObjError(kTriangle + "f 1 2 \\\n 3 x\n", "5:4", "expected a vertex reference");
}

TEST(framework_obj, utf8_byte_order_mark_is_skipped)
{
    const MeshData m = obj("\xEF\xBB\xBF" + kTriangle + "f 1 2 3\n");
    EXPECT_EQ(m.m_Indices, indices({0, 1, 2}));
}

TEST(framework_obj, no_faces_is_an_empty_mesh_not_an_error)
{
    const MeshData m = obj(kTriangle);
    EXPECT_EQ(m.m_Positions.size(), 3u);
    EXPECT_EQ(m.numTriangles(), 0u);
    EXPECT_EQ(obj("").numTriangles(), 0u);
    EXPECT_EQ(obj("# only a comment").numTriangles(), 0u);
}

TEST(framework_obj, last_line_without_line_end)
{
    const MeshData m = obj(kTriangle + "f 1 2 3");
    EXPECT_EQ(m.m_Indices, indices({0, 1, 2}));
}

// ---------------------------------------------------------------------------
// Errors: exact line:column and the key phrase

TEST(framework_obj, error_index_zero)
{
    // "f 1 0 3": the 0 is at column 5.
    expectObjError(kTriangle + "f 1 0 3\n", "4:5", "index 0 is invalid");
}

TEST(framework_obj, error_vertex_index_out_of_range)
{
    // Only 3 vertices exist; the 4 is at line 4 column 7.
    expectObjError(kTriangle + "f 1 2 4\n", "4:7", "vertex index 4 is out of range: the file defines only 3 'v'");
}

TEST(framework_obj, error_texcoord_and_normal_index_out_of_range)
{
    // One vt: in "f 1/1 2/5 3/1" the 5 is at column 9. One vn: in "f 1//1 2//1 3//7" the 7 is at column 16.
    expectObjError(kTriangle + "vt 0 0\nf 1/1 2/5 3/1\n", "5:9", "texture coordinate index 5 is out of range");
    expectObjError(kTriangle + "vn 0 0 1\nf 1//1 2//1 3//7\n", "5:16", "normal index 7 is out of range");
}

TEST(framework_obj, error_relative_index_before_the_first_vertex)
{
    // At this face only 3 vertices exist, so -4 reaches before the first one.
    expectObjError(kTriangle + "f -1 -2 -4\n", "4:9", "relative vertex index -4");
}

TEST(framework_obj, error_face_with_fewer_than_three_vertices)
{
    // Reported at the 'f' keyword (column 3 after two blanks).
    expectObjError(kTriangle + "  f 1 2\n", "4:3", "at least 3 vertices, found 2");
    expectObjError(kTriangle + "f\n", "4:1", "found 0");
}

TEST(framework_obj, error_non_numeric_coordinate)
{
    expectObjError("v 1 abc 3\n", "1:5", "expected a number for the y coordinate of 'v', found 'abc'");
    expectObjError("v 1.5x 0 0\n", "1:3", "found '1.5x'");
    // Tabs count as one column each: v,\t,1,\t then q at column 5.
    expectObjError("v\t1\tq\t0\n", "1:5", "found 'q'");
    expectObjError("vt x\n", "1:4", "u coordinate of 'vt'");
    expectObjError("vn 0 0 zz\n", "1:8", "z component of 'vn'");
}

TEST(framework_obj, error_missing_coordinate_points_at_the_line_end)
{
    // "v 1 2" ends at column 6.
    expectObjError("v 1 2\nv 0 0 0\n", "1:6", "z coordinate of 'v', found end of line");
}

TEST(framework_obj, error_nan_and_infinite_coordinates)
{
    expectObjError("v nan 0 0\n", "1:3", "finite");
    expectObjError("v 0 0 inf\n", "1:7", "finite");
    expectObjError("v 0 -inf 0\n", "1:5", "finite");
    expectObjError("v 0 0 1e999\n", "1:7", "finite"); // overflows double
    expectObjError("vn nan 0 0\n", "1:4", "finite");
}

TEST(framework_obj, error_malformed_corner)
{
    expectObjError(kTriangle + "f 1/x 2 3\n", "4:3",
                   "expected a vertex reference (v, v/vt, v//vn or v/vt/vn) in 'f', found '1/x'");
    expectObjError(kTriangle + "f 1 2 3/1/1/1\n", "4:7", "found '3/1/1/1'");
    expectObjError(kTriangle + "f 1 2 a\n", "4:7", "found 'a'");
    expectObjError(kTriangle + "f 1 2 99999999999999999999\n", "4:7", "too large");
}

TEST(framework_obj, error_file_that_cannot_be_read_names_the_path)
{
    try {
        readObj("/nonexistent/dir/mesh.obj");
        ADD_FAILURE() << "no error";
    } catch (const InputError &e) {
        EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/dir/mesh.obj: error: cannot open", 0), 0u) << e.what();
    }
}

TEST(framework_obj, read_obj_from_a_file_names_the_path_in_errors)
{
    const std::filesystem::path path = std::filesystem::temp_directory_path() / "raylab_framework_obj_test.obj";
    {
        std::ofstream out(path, std::ios::binary);
        out << kTriangle << "f 1 2 3\nf 1 2\n";
    }
    try {
        readObj(platform::pathToUtf8(path));
        ADD_FAILURE() << "no error";
    } catch (const InputError &e) {
        EXPECT_EQ(std::string(e.what()).rfind(platform::pathToUtf8(path) + ":5:1: error:", 0), 0u) << e.what();
    }
    std::filesystem::remove(path);
}

// ---------------------------------------------------------------------------
// Real files from ../shared/models (in the lab's own build; skipped when the folder is absent)
#ifdef RAYLAB_SHARED_MODELS_DIR

TEST(framework_obj_real, every_shared_obj_loads_or_fails_with_a_position)
{
    const std::filesystem::path dir = platform::pathFromUtf8(RAYLAB_SHARED_MODELS_DIR);
    if (!std::filesystem::is_directory(dir))
        GTEST_SKIP() << "no shared models folder at " << dir << " (RAYLAB_SHARED_MODELS_DIR); nothing to check";
    int files = 0;
    for (const auto &entry : std::filesystem::recursive_directory_iterator(dir)) {
        if (!entry.is_regular_file() || entry.path().extension() != ".obj")
            continue;
        ++files;
        const std::string path = platform::pathToUtf8(entry.path());
        try {
            const MeshData m = readObj(path);
            for (unsigned int i : m.m_Indices)
                ASSERT_LT(i, m.m_Positions.size()) << path;
            EXPECT_TRUE(m.m_CornerNormals.empty() || m.m_CornerNormals.size() == m.m_Indices.size()) << path;
            EXPECT_TRUE(m.m_CornerTexcoords.empty() || m.m_CornerTexcoords.size() == m.m_Indices.size()) << path;
        } catch (const InputError &e) {
            // A refusal must say where: "path:line:column: error: ...".
            EXPECT_GT(e.pos().m_Line, 0) << e.what();
            EXPECT_EQ(std::string(e.what()).rfind(path + ":" + std::to_string(e.pos().m_Line), 0), 0u) << e.what();
        }
    }
    EXPECT_GT(files, 0) << "the folder " << dir << " has no .obj files";
}
#endif // RAYLAB_SHARED_MODELS_DIR
