// Tests of the PLY reader (student/framework/mesh/PlyReader.h).
// Inputs are built inline: the header as text, the body by a small writer that
// emits the same values as ascii text or as little/big-endian bytes. Every
// expected value is worked out by hand; the comment next to it says how.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "core/InputError.h"
#include "core/Platform.h"
#include "mesh/ObjReader.h"
#include "mesh/PlyReader.h"

// RAYLAB_SHARED_MODELS_DIR: the scanned meshes beside the lab (../shared/models). The
// lab's own build defines it; a packed lab (the handout) has no such folder and compiles
// the tests of those meshes out.

namespace {

enum class Enc { Ascii, Little, Big };

const Enc kAllEncodings[] = {Enc::Ascii, Enc::Little, Enc::Big};

const char *formatName(Enc enc)
{
    return enc == Enc::Ascii ? "ascii" : enc == Enc::Little ? "binary_little_endian" : "binary_big_endian";
}

// Builds a PLY file: header lines, then values in the chosen encoding.
class PlyWriter
{
public:
    explicit PlyWriter(Enc enc) : m_Enc(enc) { m_Header = std::string("ply\nformat ") + formatName(enc) + " 1.0\n"; }

    PlyWriter &line(const std::string &headerLine)
    {
        m_Header += headerLine + "\n";
        return *this;
    }

    // One value of C++ type T (which fixes its binary size).
    template <class T>
    PlyWriter &put(T value)
    {
        if (m_Enc == Enc::Ascii) {
            char text[64];
            if (std::is_floating_point<T>::value)
                std::snprintf(text, sizeof text, "%.17g ", static_cast<double>(value));
            else
                std::snprintf(text, sizeof text, "%lld ", static_cast<long long>(value));
            m_Body += text;
        } else {
            unsigned char b[sizeof(T)];
            std::memcpy(b, &value, sizeof(T));
            if (m_Enc == Enc::Big)
                for (size_t i = 0; i < sizeof(T) / 2; ++i)
                    std::swap(b[i], b[sizeof(T) - 1 - i]);
            m_Body.append(reinterpret_cast<const char *>(b), sizeof(T));
        }
        return *this;
    }

    // Ends a record (a line in ascii; nothing in binary).
    PlyWriter &end()
    {
        if (m_Enc == Enc::Ascii)
            m_Body += "\n";
        return *this;
    }

    std::string header() const { return m_Header + "end_header\n"; }
    std::string str() const { return header() + m_Body; }

private:
    Enc m_Enc;
    std::string m_Header;
    std::string m_Body;
};

MeshData ply(const std::string &bytes) { return parsePly(bytes, "test.ply"); }

// Parsing must fail with what() starting "test.ply<position>: error:" (position is
// ":line:column" for text, "" for binary data) and containing phrase.
void expectPlyError(const std::string &bytes, const std::string &position, const std::string &phrase)
{
    try {
        ply(bytes);
        ADD_FAILURE() << "no error";
    } catch (const InputError &e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind("test.ply" + position + ": error: ", 0), 0u) << what;
        EXPECT_NE(what.find(phrase), std::string::npos) << what;
    }
}

void expectSameMesh(const MeshData &a, const MeshData &b)
{
    EXPECT_EQ(a.m_Positions, b.m_Positions);
    EXPECT_EQ(a.m_Indices, b.m_Indices);
    EXPECT_EQ(a.m_CornerNormals, b.m_CornerNormals);
    EXPECT_EQ(a.m_CornerTexcoords, b.m_CornerTexcoords);
}

std::vector<unsigned int> indices(std::initializer_list<unsigned int> list) { return list; }

// The reference mesh: a unit square in z=0 (vertices 0..3) and an apex (vertex 4),
// one quad face 0 1 2 3 and one triangle 0 1 4.
const vec3 kVertices[5] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}};
// Fan of the quad: (0,1,2) (0,2,3); then the triangle.
const std::vector<unsigned int> kIndices = {0, 1, 2, 0, 2, 3, 0, 1, 4};

void putFaces(PlyWriter &w)
{
    w.put<uint8_t>(4).put<int32_t>(0).put<int32_t>(1).put<int32_t>(2).put<int32_t>(3).end();
    w.put<uint8_t>(3).put<int32_t>(0).put<int32_t>(1).put<int32_t>(4).end();
}

std::string referencePly(Enc enc)
{
    PlyWriter w(enc);
    w.line("comment the reference mesh").line("element vertex 5");
    w.line("property float x").line("property float y").line("property float z");
    w.line("element face 2").line("property list uchar int vertex_indices");
    for (const vec3 &v : kVertices)
        w.put<float>(static_cast<float>(v.x))
            .put<float>(static_cast<float>(v.y))
            .put<float>(static_cast<float>(v.z))
            .end();
    putFaces(w);
    return w.str();
}

void expectReferenceMesh(const MeshData &m)
{
    ASSERT_EQ(m.m_Positions.size(), 5u);
    for (int i = 0; i < 5; ++i)
        EXPECT_EQ(m.m_Positions[i], kVertices[i]) << "vertex " << i;
    EXPECT_EQ(m.m_Indices, kIndices);
    EXPECT_TRUE(m.m_CornerNormals.empty());
    EXPECT_TRUE(m.m_CornerTexcoords.empty());
}

} // namespace

// ---------------------------------------------------------------------------
// Encodings and types

TEST(framework_ply, ascii_reference_mesh)
{
    const std::string text = "ply\n"
                             "format ascii 1.0\n"
                             "element vertex 5\n"
                             "property float x\nproperty float y\nproperty float z\n"
                             "element face 2\n"
                             "property list uchar int vertex_indices\n"
                             "end_header\n"
                             "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n"
                             "4 0 1 2 3\n"
                             "3 0 1 4\n";
    expectReferenceMesh(ply(text));
}

TEST(framework_ply, all_three_encodings_give_the_same_mesh)
{
    for (Enc enc : kAllEncodings) {
        SCOPED_TRACE(formatName(enc));
        expectReferenceMesh(ply(referencePly(enc)));
    }
    expectSameMesh(ply(referencePly(Enc::Little)), ply(referencePly(Enc::Big)));
}

TEST(framework_ply, big_endian_matches_ascii_with_normals_and_texcoords)
{
    // Each vertex: position, normal (0,0,1) and texcoord (x, y) as doubles.
    MeshData meshes[3];
    for (Enc enc : kAllEncodings) {
        PlyWriter w(enc);
        w.line("element vertex 5");
        for (const char *name : {"x", "y", "z", "nx", "ny", "nz", "u", "v"})
            w.line(std::string("property double ") + name);
        w.line("element face 2").line("property list uchar int vertex_indices");
        for (const vec3 &p : kVertices)
            w.put(p.x).put(p.y).put(p.z).put(0.0).put(0.0).put(1.0).put(p.x).put(p.y).end();
        putFaces(w);
        meshes[static_cast<int>(enc)] = ply(w.str());
    }
    expectSameMesh(meshes[0], meshes[1]);
    expectSameMesh(meshes[0], meshes[2]);
    ASSERT_EQ(meshes[2].m_CornerTexcoords.size(), 9u);
    EXPECT_EQ(meshes[2].m_CornerTexcoords[4], vec2(1, 1)); // corner 4 is vertex 2 = (1,1,0)
    EXPECT_EQ(meshes[2].m_CornerNormals[8], vec3(0, 0, 1));
}

namespace {

struct TypeCase
{
    const char *shortName;
    const char *sizedName;
    int id;
};

const TypeCase kTypes[] = {{"char", "int8", 0},     {"uchar", "uint8", 1},   {"short", "int16", 2},
                           {"ushort", "uint16", 3}, {"int", "int32", 4},     {"uint", "uint32", 5},
                           {"float", "float32", 6}, {"double", "float64", 7}};

// Writes value as type id.
void putAs(PlyWriter &w, int id, double value)
{
    switch (id) {
    case 0:
        w.put(static_cast<int8_t>(value));
        break;
    case 1:
        w.put(static_cast<uint8_t>(value));
        break;
    case 2:
        w.put(static_cast<int16_t>(value));
        break;
    case 3:
        w.put(static_cast<uint16_t>(value));
        break;
    case 4:
        w.put(static_cast<int32_t>(value));
        break;
    case 5:
        w.put(static_cast<uint32_t>(value));
        break;
    case 6:
        w.put(static_cast<float>(value));
        break;
    default:
        w.put(value);
        break;
    }
}

} // namespace

TEST(framework_ply, every_type_in_both_spellings_and_encodings)
{
    // Coordinates 1..9 fit every type, so each vertex must read back exactly. The
    // same type is used for an ignored property, the list count and (for integer
    // types) the indices, so every size is read and skipped in every encoding.
    for (const TypeCase &t : kTypes) {
        for (const char *name : {t.shortName, t.sizedName}) {
            for (Enc enc : kAllEncodings) {
                SCOPED_TRACE(std::string(name) + " " + formatName(enc));
                const bool integer = t.id < 6;
                const std::string type = name;
                PlyWriter w(enc);
                w.line("element vertex 3");
                w.line("property " + type + " x").line("property " + type + " ignored");
                w.line("property " + type + " y").line("property " + type + " z");
                w.line("element face 1");
                w.line("property list " + std::string(integer ? type : "uchar") + " " + (integer ? type : "int") +
                       " vertex_indices");
                for (int v = 0; v < 3; ++v) {
                    putAs(w, t.id, 3 * v + 1);
                    putAs(w, t.id, 100);
                    putAs(w, t.id, 3 * v + 2);
                    putAs(w, t.id, 3 * v + 3);
                    w.end();
                }
                putAs(w, integer ? t.id : 1, 3);
                for (int i : {2, 0, 1})
                    putAs(w, integer ? t.id : 4, i);
                w.end();

                const MeshData m = ply(w.str());
                ASSERT_EQ(m.m_Positions.size(), 3u);
                EXPECT_EQ(m.m_Positions[0], vec3(1, 2, 3));
                EXPECT_EQ(m.m_Positions[2], vec3(7, 8, 9));
                EXPECT_EQ(m.m_Indices, indices({2, 0, 1}));
            }
        }
    }
}

TEST(framework_ply, negative_coordinates_of_signed_types)
{
    for (Enc enc : kAllEncodings) {
        SCOPED_TRACE(formatName(enc));
        PlyWriter w(enc);
        w.line("element vertex 1").line("property char x").line("property short y").line("property int z");
        w.put<int8_t>(-128).put<int16_t>(-32768).put<int32_t>(-7).end();
        EXPECT_EQ(ply(w.str()).m_Positions.at(0), vec3(-128, -32768, -7));
    }
}

// ---------------------------------------------------------------------------
// Structure: element order, extra data, spellings

TEST(framework_ply, face_element_before_vertex_element)
{
    for (Enc enc : kAllEncodings) {
        SCOPED_TRACE(formatName(enc));
        PlyWriter w(enc);
        w.line("element face 2").line("property list uchar int vertex_indices");
        w.line("element vertex 5").line("property float x").line("property float y").line("property float z");
        putFaces(w);
        for (const vec3 &v : kVertices)
            w.put<float>(static_cast<float>(v.x))
                .put<float>(static_cast<float>(v.y))
                .put<float>(static_cast<float>(v.z))
                .end();
        expectReferenceMesh(ply(w.str()));
    }
}

namespace {

// The reference mesh surrounded by data to skip: an ignored scalar and list in each
// vertex, a face flag and a second list, an "edge" element before and a "material"
// element with a list after.
std::string referencePlyWithExtras(Enc enc)
{
    PlyWriter w(enc);
    w.line("element edge 2").line("property int vertex1").line("property int vertex2");
    w.line("element vertex 5").line("property uchar red").line("property float x");
    w.line("property list ushort double weights").line("property float y").line("property float z");
    w.line("property double confidence");
    w.line("element face 2").line("property int flags").line("property list uchar int vertex_indices");
    w.line("property list int short other");
    w.line("element material 1").line("property list uchar uchar name").line("property float shininess");
    w.put<int32_t>(0).put<int32_t>(1).end().put<int32_t>(1).put<int32_t>(2).end();
    for (const vec3 &v : kVertices) {
        w.put<uint8_t>(255).put<float>(static_cast<float>(v.x));
        w.put<uint16_t>(2).put(0.25).put(0.75);
        w.put<float>(static_cast<float>(v.y)).put<float>(static_cast<float>(v.z)).put(0.5).end();
    }
    w.put<int32_t>(7).put<uint8_t>(4).put<int32_t>(0).put<int32_t>(1).put<int32_t>(2).put<int32_t>(3);
    w.put<int32_t>(1).put<int16_t>(-5).end();
    w.put<int32_t>(8).put<uint8_t>(3).put<int32_t>(0).put<int32_t>(1).put<int32_t>(4);
    w.put<int32_t>(0).end();
    w.put<uint8_t>(2).put<uint8_t>('h').put<uint8_t>('i').put<float>(10).end();
    return w.str();
}

} // namespace

TEST(framework_ply, extra_properties_and_elements_are_skipped)
{
    // The mesh must be exactly the reference mesh.
    for (Enc enc : kAllEncodings) {
        SCOPED_TRACE(formatName(enc));
        expectReferenceMesh(ply(referencePlyWithExtras(enc)));
    }
}

TEST(framework_ply, vertex_index_spelling)
{
    PlyWriter w(Enc::Little);
    w.line("element vertex 3").line("property float x").line("property float y").line("property float z");
    w.line("element face 1").line("property list uint8 uint32 vertex_index");
    for (int i = 0; i < 9; ++i)
        w.put<float>(static_cast<float>(i));
    w.put<uint8_t>(3).put<uint32_t>(0).put<uint32_t>(2).put<uint32_t>(1);
    const MeshData m = ply(w.str());
    EXPECT_EQ(m.m_Indices, indices({0, 2, 1}));
    EXPECT_EQ(m.m_Positions[2], vec3(6, 7, 8));
}

TEST(framework_ply, every_texcoord_spelling)
{
    const char *pairs[4][2] = {{"s", "t"}, {"u", "v"}, {"texture_u", "texture_v"}, {"texture_s", "texture_t"}};
    for (const auto &pair : pairs) {
        SCOPED_TRACE(pair[0]);
        PlyWriter w(Enc::Ascii);
        w.line("element vertex 3").line("property float x").line("property float y").line("property float z");
        w.line(std::string("property float ") + pair[0]).line(std::string("property float ") + pair[1]);
        w.line("element face 1").line("property list uchar int vertex_indices");
        // Vertex i has texcoord (i/4, 1 - i/4).
        for (int i = 0; i < 3; ++i)
            w.put<float>(static_cast<float>(i)).put<float>(0).put<float>(0).put(i / 4.0).put(1 - i / 4.0).end();
        w.put<uint8_t>(3).put<int32_t>(2).put<int32_t>(1).put<int32_t>(0).end();
        const MeshData m = ply(w.str());
        ASSERT_EQ(m.m_CornerTexcoords.size(), 3u);
        EXPECT_EQ(m.m_CornerTexcoords[0], vec2(0.5, 0.5)); // corner 0 is vertex 2
        EXPECT_EQ(m.m_CornerTexcoords[2], vec2(0, 1));     // corner 2 is vertex 0
        EXPECT_TRUE(m.m_CornerNormals.empty());
    }
}

TEST(framework_ply, per_vertex_normals_are_expanded_to_corners)
{
    PlyWriter w(Enc::Big);
    w.line("element vertex 4");
    for (const char *name : {"x", "y", "z", "nx", "ny", "nz"})
        w.line(std::string("property float ") + name);
    w.line("element face 1").line("property list uchar int vertex_indices");
    // Vertex i at (i,0,0) with normal (0, 0, i).
    for (int i = 0; i < 4; ++i)
        w.put<float>(static_cast<float>(i))
            .put<float>(0)
            .put<float>(0)
            .put<float>(0)
            .put<float>(0)
            .put<float>(static_cast<float>(i));
    w.put<uint8_t>(4).put<int32_t>(3).put<int32_t>(2).put<int32_t>(1).put<int32_t>(0);
    const MeshData m = ply(w.str());
    // Quad 3 2 1 0 fans to (3,2,1) (3,1,0).
    EXPECT_EQ(m.m_Indices, indices({3, 2, 1, 3, 1, 0}));
    ASSERT_EQ(m.m_CornerNormals.size(), 6u);
    const double expectedZ[6] = {3, 2, 1, 3, 1, 0};
    for (int c = 0; c < 6; ++c)
        EXPECT_EQ(m.m_CornerNormals[c], vec3(0, 0, expectedZ[c])) << "corner " << c;
}

TEST(framework_ply, partial_normals_are_ignored)
{
    PlyWriter w(Enc::Ascii);
    w.line("element vertex 3").line("property float x").line("property float y").line("property float z");
    w.line("property float nx").line("property float ny"); // no nz
    w.line("element face 1").line("property list uchar int vertex_indices");
    for (int i = 0; i < 3; ++i)
        w.put<float>(static_cast<float>(i)).put<float>(0).put<float>(0).put<float>(1).put<float>(0).end();
    w.put<uint8_t>(3).put<int32_t>(0).put<int32_t>(1).put<int32_t>(2).end();
    EXPECT_TRUE(ply(w.str()).m_CornerNormals.empty());
}

TEST(framework_ply, per_face_texcoord_lists_follow_their_corners)
{
    // A quad with corner texcoords (0,0) (1,0) (1,1) (0,1); fan (c0,c1,c2) (c0,c2,c3).
    // A per-vertex s/t is present too and must lose against the per-face list.
    for (Enc enc : kAllEncodings) {
        SCOPED_TRACE(formatName(enc));
        PlyWriter w(enc);
        w.line("element vertex 4").line("property float x").line("property float y").line("property float z");
        w.line("property float s").line("property float t");
        w.line("element face 1").line("property list uchar int vertex_indices");
        w.line("property list uchar float texcoord");
        for (int i = 0; i < 4; ++i)
            w.put<float>(static_cast<float>(i)).put<float>(0).put<float>(0).put<float>(9).put<float>(9).end();
        w.put<uint8_t>(4).put<int32_t>(0).put<int32_t>(1).put<int32_t>(2).put<int32_t>(3);
        w.put<uint8_t>(8);
        for (float f : {0.f, 0.f, 1.f, 0.f, 1.f, 1.f, 0.f, 1.f})
            w.put<float>(f);
        w.end();
        const MeshData m = ply(w.str());
        EXPECT_EQ(m.m_Indices, indices({0, 1, 2, 0, 2, 3}));
        const std::vector<vec2> expected = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
        EXPECT_EQ(m.m_CornerTexcoords, expected);
    }
}

TEST(framework_ply, texcoord_list_before_indices)
{
    // Property order within the face does not matter.
    PlyWriter w(Enc::Ascii);
    w.line("element vertex 3").line("property float x").line("property float y").line("property float z");
    w.line("element face 1").line("property list uchar float texcoord").line("property list uchar int vertex_indices");
    for (int i = 0; i < 9; ++i)
        w.put<float>(static_cast<float>(i));
    w.end();
    w.put<uint8_t>(6).put(0.5).put(0.25).put(1.0).put(0.0).put(0.0).put(1.0);
    w.put<uint8_t>(3).put<int32_t>(0).put<int32_t>(1).put<int32_t>(2).end();
    const MeshData m = ply(w.str());
    EXPECT_EQ(m.m_CornerTexcoords, (std::vector<vec2>{{0.5, 0.25}, {1, 0}, {0, 1}}));
}

TEST(framework_ply, no_face_element_is_a_point_cloud)
{
    PlyWriter w(Enc::Ascii);
    w.line("element vertex 2").line("property float x").line("property float y").line("property float z");
    w.put<float>(1).put<float>(2).put<float>(3).end().put<float>(4).put<float>(5).put<float>(6).end();
    const MeshData m = ply(w.str());
    EXPECT_EQ(m.m_Positions.size(), 2u);
    EXPECT_EQ(m.numTriangles(), 0u);
}

TEST(framework_ply, crlf_header_and_body_and_comments)
{
    const std::string text = "ply\r\n"
                             "format ascii 1.0\r\n"
                             "comment made by hand\r\n"
                             "obj_info anything at all\r\n"
                             "element vertex 3\r\n"
                             "property float32 x\r\nproperty float32 y\r\nproperty float32 z\r\n"
                             "element face 1\r\n"
                             "property list uint8 int32 vertex_indices\r\n"
                             "end_header\r\n"
                             "0 0 0\r\n1 0 0\r\n0 1 0\r\n"
                             "3 0 1 2\r\n";
    const MeshData m = ply(text);
    EXPECT_EQ(m.m_Indices, indices({0, 1, 2}));
    EXPECT_EQ(m.m_Positions[1], vec3(1, 0, 0));
}

TEST(framework_ply, trailing_data_is_ignored)
{
    expectReferenceMesh(ply(referencePly(Enc::Little) + "garbage after the last element"));
    expectReferenceMesh(ply(referencePly(Enc::Ascii) + "1 2 3\n"));
}

// ---------------------------------------------------------------------------
// Header errors: line:column

TEST(framework_ply, error_not_a_ply_file)
{
    expectPlyError("solid cube\n", ":1:1", "not a PLY file");
    expectPlyError("", ":1:1", "not a PLY file");
}

TEST(framework_ply, error_unknown_format)
{
    // "format binary 1.0": the format name starts at column 8.
    expectPlyError("ply\nformat binary 1.0\nend_header\n", ":2:8", "unknown format 'binary'");
}

TEST(framework_ply, error_unknown_type_names_the_choices)
{
    // "property flaot x" on line 4: the type is at column 10.
    expectPlyError("ply\nformat ascii 1.0\nelement vertex 1\nproperty flaot x\nend_header\n", ":4:10",
                   "unknown property type 'flaot': expected char, uchar");
}

TEST(framework_ply, error_header_structure)
{
    expectPlyError("ply\nformat ascii 1.0\nproperty float x\nend_header\n", ":3:1", "before any 'element'");
    expectPlyError("ply\nformat ascii 1.0\nelement vertex -3\nend_header\n", ":3:16", "must not be negative");
    expectPlyError("ply\nformat ascii 1.0\nelement vertex many\nend_header\n", ":3:16", "found 'many'");
    expectPlyError("ply\nformat ascii 1.0\nelement vertex 1\n", ":3:1", "no 'end_header'");
    expectPlyError("ply\nelement vertex 0\nend_header\n", ":3:1", "no 'format' line");
    expectPlyError("ply\nformat ascii 2.0\nend_header\n", ":2:14", "unsupported PLY version");
    expectPlyError("ply\nformat ascii 1.0\nCreated by a program\nend_header\n", ":3:1",
                   "unknown header keyword 'Created'");
    // "property list float int vertex_indices": the count type is at column 15.
    expectPlyError("ply\nformat ascii 1.0\nelement face 0\nproperty list float int vertex_indices\nend_header\n",
                   ":4:15", "list count type must be an integer type");
}

TEST(framework_ply, error_missing_or_wrong_properties)
{
    // The element name "vertex" is at column 9 of line 3.
    expectPlyError("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nend_header\n", ":3:9",
                   "no property 'z'");
    expectPlyError("ply\nformat ascii 1.0\nelement face 0\nproperty int flags\nend_header\n", ":3:9",
                   "no list property 'vertex_indices'");
    expectPlyError("ply\nformat ascii 1.0\nelement face 0\nproperty list uchar float vertex_indices\nend_header\n",
                   ":4:27", "integer type"); // at the property name
}

// ---------------------------------------------------------------------------
// Body errors: ascii gives line:column, binary the byte offset

TEST(framework_ply, error_truncated_binary)
{
    // The reference body is 5*12 vertex bytes, then faces of 1+4*4 and 1+3*4 bytes:
    // 90 bytes. Cutting the last byte leaves 89, still at least the 5*12 + 2*13 = 86
    // that the header promises at minimum. The count byte of face #1 (at body offset
    // 77) says 3 indices of 4 bytes, but only 11 bytes follow it.
    for (Enc enc : {Enc::Little, Enc::Big}) {
        std::string bytes = referencePly(enc);
        bytes.pop_back();
        const size_t countOffset = bytes.size() - 12;
        expectPlyError(bytes, "",
                       "element 'face' #1 of 2: list 'vertex_indices' claims 3 entries of 4 bytes, more than the 11 "
                       "bytes left in the file (at byte offset " +
                           std::to_string(countOffset) + ")");
    }
    // A cut in a scalar: 12 vertex bytes, then two faces of 1+4*4 index bytes and a
    // 4-byte flag (21 bytes each): 54 bytes; the header's minimum is 12 + 2*17 = 46.
    // Cut to 52, face #1's list (body bytes 33..49) is complete but its flag is not.
    PlyWriter w(Enc::Big);
    w.line("element vertex 4").line("property uchar x").line("property uchar y").line("property uchar z");
    w.line("element face 2").line("property list uchar int vertex_indices").line("property int flags");
    for (int i = 0; i < 12; ++i)
        w.put<uint8_t>(0);
    for (int f = 0; f < 2; ++f)
        w.put<uint8_t>(4).put<int32_t>(0).put<int32_t>(1).put<int32_t>(2).put<int32_t>(3).put<int32_t>(0);
    const std::string cut = w.str().substr(0, w.header().size() + 52);
    expectPlyError(cut, "",
                   "file ends inside element 'face' #1 of 2 (at byte offset " + std::to_string(cut.size()) + ")");

    // Cut inside the vertices (30 body bytes): the header check already sees that
    // 5 vertices of 12 bytes cannot fit; line 4 "element vertex 5", count at column 16.
    std::string bytes = referencePly(Enc::Little);
    bytes.resize(bytes.size() - 90 + 30);
    expectPlyError(bytes, ":4:16", "declares 5 entries of at least 12 bytes each, more than the 30 bytes");
}

TEST(framework_ply, error_ascii_counts_that_lie)
{
    // The header promises 3 faces, the body has 2 (lines 16-17): the file ends at
    // line 18 (after the final line end), column 1. The 59 body bytes could hold
    // (59+1)/2 = 30 numbers, more than the 5*3 + 3*4 = 27 declared, so the header
    // check passes and the shortfall is found while reading.
    std::string text = referencePly(Enc::Ascii);
    text.replace(text.find("element face 2"), 14, "element face 3");
    expectPlyError(text, ":18:1", "file ends inside element 'face' #2 of 3");
}

TEST(framework_ply, error_binary_counts_that_lie)
{
    // Two octagons (1 + 8*4 = 33 bytes each) after 8 vertices (96 bytes): 162 body
    // bytes. Declaring 3 faces needs at least 96 + 3*13 = 135, which fits, so the
    // missing face #2 is found at the end of the data.
    PlyWriter w(Enc::Little);
    w.line("element vertex 8").line("property float x").line("property float y").line("property float z");
    w.line("element face 3").line("property list uchar int vertex_indices");
    for (int i = 0; i < 24; ++i)
        w.put<float>(static_cast<float>(i));
    for (int f = 0; f < 2; ++f) {
        w.put<uint8_t>(8);
        for (int i = 0; i < 8; ++i)
            w.put<int32_t>(i);
    }
    const std::string bytes = w.str();
    expectPlyError(bytes, "",
                   "file ends inside element 'face' #2 of 3 (at byte offset " + std::to_string(bytes.size()) + ")");

    // The reference mesh claiming 3 faces needs 60 + 3*13 = 99 bytes but has 90:
    // refused at the count in the header (line 8 "element face 3", column 14).
    std::string reference = referencePly(Enc::Little);
    reference.replace(reference.find("element face 2"), 14, "element face 3");
    expectPlyError(reference, ":8:14", "declares 3 entries of at least 13 bytes each");
}

TEST(framework_ply, error_huge_counts_in_a_tiny_file_fail_fast)
{
    // 2^31 vertices of 12 bytes cannot follow in a few bytes; refused at the count
    // (line 3, column 16) before anything is allocated.
    const auto start = std::chrono::steady_clock::now();
    const std::string bin = "ply\nformat binary_little_endian 1.0\nelement vertex 2147483648\n"
                            "property float x\nproperty float y\nproperty float z\nend_header\n0123456789";
    expectPlyError(bin, ":3:16", "declares 2147483648 entries of at least 12 bytes");
    const std::string asc = "ply\nformat ascii 1.0\nelement vertex 4294967295\n"
                            "property float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n";
    expectPlyError(asc, ":3:16", "declares 4294967295 entries of at least 3 numbers");
    // More vertices than 32-bit indices can address is refused outright.
    std::string tooMany = asc;
    tooMany.replace(tooMany.find("4294967295"), 10, "18446744073709551615");
    expectPlyError(tooMany, ":3:16", "too many vertices");
    const std::string faces = "ply\nformat binary_big_endian 1.0\nelement vertex 0\nproperty float x\n"
                              "property float y\nproperty float z\nelement face 1000\n"
                              "property list uchar int vertex_indices\nend_header\n";
    expectPlyError(faces + std::string(12000, '\0'), ":7:14", "at least 13 bytes"); // 1 + 3*4 per face
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
}

TEST(framework_ply, error_list_count_beyond_the_end_of_the_file)
{
    // The first face claims 255 ints but only 16 bytes follow its count byte.
    PlyWriter w(Enc::Little);
    w.line("element vertex 3").line("property float x").line("property float y").line("property float z");
    w.line("element face 1").line("property list uchar int vertex_indices");
    for (int i = 0; i < 9; ++i)
        w.put<float>(0);
    w.put<uint8_t>(255).put<int32_t>(0).put<int32_t>(1).put<int32_t>(2).put<int32_t>(2);
    const size_t countOffset = w.header().size() + 36;
    expectPlyError(w.str(), "", "list 'vertex_indices' claims 255 entries of 4 bytes, more than the 16 bytes left");
    expectPlyError(w.str(), "", "(at byte offset " + std::to_string(countOffset) + ")");
}

TEST(framework_ply, error_negative_list_count)
{
    PlyWriter w(Enc::Big);
    w.line("element vertex 0").line("property float x").line("property float y").line("property float z");
    w.line("element face 1").line("property list int int vertex_indices");
    w.put<int32_t>(-1).put<int32_t>(0).put<int32_t>(0).put<int32_t>(0);
    expectPlyError(w.str(), "", "negative count -1");
}

TEST(framework_ply, error_face_with_two_vertices)
{
    // Line 13 is the face "2 0 1"; the count is at column 1. (The 42 body bytes can
    // hold the 3*3 + 4 numbers that the header asks for at least.)
    const std::string text = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                             "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                             "0.0 0.0 0.0\n1.0 0.0 0.0\n0.0 1.0 0.0\n2 0 1\n";
    expectPlyError(text, ":13:1", "a face needs at least 3 vertices, found 2");
}

TEST(framework_ply, error_index_out_of_range)
{
    // ascii: the reference mesh with the apex index 4 changed to 5. Lines 11-15 are
    // the vertices, 16-17 the faces; the 5 is at line 17 column 7.
    std::string text = referencePly(Enc::Ascii);
    text.replace(text.rfind("3 0 1 4"), 7, "3 0 1 5");
    expectPlyError(text, ":17:7", "vertex index 5 is out of range: the file has 5 vertices");

    // binary: the same index, the last 4 bytes of the file.
    for (Enc enc : {Enc::Little, Enc::Big}) {
        PlyWriter w(enc);
        w.line("element vertex 5").line("property float x").line("property float y").line("property float z");
        w.line("element face 1").line("property list uchar int vertex_indices");
        for (int i = 0; i < 15; ++i)
            w.put<float>(0);
        w.put<uint8_t>(3).put<int32_t>(0).put<int32_t>(1).put<int32_t>(5);
        const std::string bytes = w.str();
        expectPlyError(bytes, "", "vertex index 5 is out of range");
        expectPlyError(bytes, "", "(at byte offset " + std::to_string(bytes.size() - 4) + ")");
    }

    // Faces before vertices: the declared vertex count is the limit.
    PlyWriter w(Enc::Little);
    w.line("element face 1").line("property list uchar uint vertex_indices");
    w.line("element vertex 3").line("property float x").line("property float y").line("property float z");
    w.put<uint8_t>(3).put<uint32_t>(0).put<uint32_t>(1).put<uint32_t>(3);
    for (int i = 0; i < 9; ++i)
        w.put<float>(0);
    expectPlyError(w.str(), "", "vertex index 3 is out of range: the file has 3 vertices");
}

TEST(framework_ply, error_negative_index)
{
    std::string text = referencePly(Enc::Ascii);
    text.replace(text.rfind("3 0 1 4"), 7, "3 0 -1 4"); // line 17, the '-' at column 5
    expectPlyError(text, ":17:5", "vertex index -1 is out of range");
}

TEST(framework_ply, error_nan_and_infinite_values)
{
    // ascii: "nan" as the y of vertex #1 (line 9, column 3).
    const std::string head = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                             "property float z\nend_header\n";
    expectPlyError(head + "0 0 0\n0 nan 0\n", ":9:3", "element 'vertex' #1 of 2: property 'y' is not a finite number");
    expectPlyError(head + "0 0 0\n0 0 -inf\n", ":9:5", "not a finite number");

    // binary: an infinite z in vertex #0 at data offset 8.
    for (Enc enc : {Enc::Little, Enc::Big}) {
        PlyWriter w(enc);
        w.line("element vertex 1").line("property float x").line("property float y").line("property float z");
        w.put<float>(0).put<float>(0).put<float>(std::numeric_limits<float>::infinity());
        expectPlyError(w.str(), "", "property 'z' is not a finite number");
        expectPlyError(w.str(), "", "(at byte offset " + std::to_string(w.header().size() + 8) + ")");
    }
    // NaN in a normal is refused too.
    PlyWriter w(Enc::Little);
    w.line("element vertex 1");
    for (const char *name : {"x", "y", "z", "nx", "ny", "nz"})
        w.line(std::string("property double ") + name);
    w.put(0.0).put(0.0).put(0.0).put(std::nan("")).put(0.0).put(1.0);
    expectPlyError(w.str(), "", "property 'nx' is not a finite number");
}

TEST(framework_ply, error_ascii_non_numbers)
{
    std::string text = referencePly(Enc::Ascii);
    text.replace(text.rfind("3 0 1 4"), 7, "3 0 1.5 4"); // line 17, column 5
    expectPlyError(text, ":17:5", "expected an integer for an entry of list 'vertex_indices', found '1.5'");
    const std::string head = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                             "property float z\nend_header\n";
    expectPlyError(head + "0 zero 0\n", ":8:3", "expected a number for property 'y', found 'zero'");
}

TEST(framework_ply, error_texcoord_count_must_match_the_corners)
{
    // A triangle with 4 texcoord values instead of 6; reported at the count (line 12, column 9).
    const std::string text = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                             "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                             "property list uchar float texcoord\nend_header\n"
                             "0 0 0 1 0 0 0 1 0\n"
                             "3 0 1 2 4 0 0 1 1\n";
    expectPlyError(text, ":12:9", "list 'texcoord' has 4 values, expected 6 (2 per corner)");
}

TEST(framework_ply, error_file_that_cannot_be_read_names_the_path)
{
    try {
        readPly("/nonexistent/dir/mesh.ply");
        ADD_FAILURE() << "no error";
    } catch (const InputError &e) {
        EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/dir/mesh.ply: error: cannot open", 0), 0u) << e.what();
    }
}

TEST(framework_ply, every_truncation_fails_cleanly)
{
    // Cutting the file anywhere inside the header or body must throw InputError,
    // never crash or read past the end (the sanitizer build checks the latter).
    for (Enc enc : kAllEncodings) {
        for (const std::string &full : {referencePly(enc), referencePlyWithExtras(enc)}) {
            // An ascii file cut after the first digit of its last number still holds a
            // (shorter) number and stays valid; every earlier cut must fail.
            size_t complete = full.size();
            if (enc == Enc::Ascii)
                complete = full.find_last_of(" \n", full.find_last_not_of(" \n")) + 2;
            for (size_t n = 0; n < complete; ++n)
                EXPECT_THROW(ply(full.substr(0, n)), InputError) << formatName(enc) << " cut at " << n;
        }
    }
}

// ---------------------------------------------------------------------------
// Real files from ../shared/models (in the lab's own build; skipped when the folder is absent)
#ifdef RAYLAB_SHARED_MODELS_DIR

namespace {

bool skipWithoutModels(const std::filesystem::path &dir) { return !std::filesystem::is_directory(dir); }

bool allFinite(const MeshData &m)
{
    for (const vec3 &p : m.m_Positions)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            return false;
    return true;
}

} // namespace

TEST(framework_ply_real, every_shared_ply_loads_or_fails_with_a_position)
{
    const std::filesystem::path dir = platform::pathFromUtf8(RAYLAB_SHARED_MODELS_DIR);
    if (skipWithoutModels(dir))
        GTEST_SKIP() << "no shared models folder at " << dir << " (RAYLAB_SHARED_MODELS_DIR); nothing to check";
    int files = 0;
    for (const auto &entry : std::filesystem::recursive_directory_iterator(dir)) {
        if (!entry.is_regular_file() || entry.path().extension() != ".ply")
            continue;
        ++files;
        const std::string path = platform::pathToUtf8(entry.path());
        try {
            const MeshData m = readPly(path);
            EXPECT_TRUE(allFinite(m)) << path;
            for (unsigned int i : m.m_Indices)
                ASSERT_LT(i, m.m_Positions.size()) << path;
        } catch (const InputError &e) {
            // A refusal must say where: a line (text) or a byte offset (binary data).
            const std::string what = e.what();
            const bool hasLine = e.pos().m_Line > 0 && what.rfind(path + ":" + std::to_string(e.pos().m_Line), 0) == 0;
            EXPECT_TRUE(hasLine || what.find("(at byte offset ") != std::string::npos) << what;
        }
    }
    EXPECT_GT(files, 0) << "the folder " << dir << " has no .ply files";
}

TEST(framework_ply_real, stanford_bunny_loads)
{
    const std::filesystem::path dir = platform::pathFromUtf8(RAYLAB_SHARED_MODELS_DIR);
    if (skipWithoutModels(dir))
        GTEST_SKIP() << "no shared models folder at " << dir << " (RAYLAB_SHARED_MODELS_DIR); no bunny to load";
    int bunnies = 0;
    for (const auto &entry : std::filesystem::recursive_directory_iterator(dir)) {
        const std::string name = platform::pathToUtf8(entry.path().filename());
        const std::string ext = platform::pathToUtf8(entry.path().extension());
        if (!entry.is_regular_file() || name.find("bunny") == std::string::npos || (ext != ".ply" && ext != ".obj"))
            continue;
        ++bunnies;
        const MeshData m =
            ext == ".ply" ? readPly(platform::pathToUtf8(entry.path())) : readObj(platform::pathToUtf8(entry.path()));
        EXPECT_GT(m.numTriangles(), 0u) << name;
        EXPECT_TRUE(allFinite(m)) << name;
    }
    if (bunnies == 0)
        GTEST_SKIP() << "no file with 'bunny' in its name under " << dir;
}
#endif // RAYLAB_SHARED_MODELS_DIR
