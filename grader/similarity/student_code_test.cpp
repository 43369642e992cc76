// What similarity compares of a file: its regions, or its assignment functions whole
// where the markers are lost (StudentCode.h). The texts are small hand-written files.
#include <gtest/gtest.h>

#include "StudentCode.h"

using namespace similarity;

namespace {

const char *kWithMarkers = "#include \"geometry/TriangleMesh.h\"\n"
                           "bool TriangleMesh::hit(const Ray &r, Real tmin, Real tmax, HitRecord &record) const\n"
                           "{\n"
                           "    // BEGIN ASSIGNMENT TriangleMesh::hit\n"
                           "    return a(r);\n"
                           "    // END ASSIGNMENT TriangleMesh::hit\n"
                           "}\n"
                           "bool TriangleMesh::shadowHit(const Ray &r, Real tmin, Real tmax) const\n"
                           "{\n"
                           "    // BEGIN ASSIGNMENT TriangleMesh::shadowHit\n"
                           "    return b(r);\n"
                           "    // END ASSIGNMENT TriangleMesh::shadowHit\n"
                           "}\n";

const std::vector<std::string> kMeshRegions = {"TriangleMesh::hit", "TriangleMesh::shadowHit"};

} // namespace

TEST(StudentCode, functionBodyIsBetweenTheDefinitionsBraces)
{
    // A declaration and a call come first; braces in a comment, a string and a character
    // literal do not count.
    const std::string text = "bool Triangle::hit(int);\n"
                             "int x = Triangle::hit(3);\n"
                             "bool Triangle::hit(const Ray &r) const\n"
                             "{\n"
                             "    if (a) { f(\"}\", '}'); } // }\n"
                             "    /* { */ return g;\n"
                             "}\n"
                             "int after() { return 1; }\n";
    EXPECT_EQ(functionBody(text, "Triangle::hit"), "\n    if (a) { f(\"}\", '}'); } // }\n    /* { */ return g;\n");
    EXPECT_EQ(functionBody(text, "Triangle::shadowHit"), "");
    // A longer name that ends with the one asked for is another function.
    EXPECT_EQ(functionBody("bool MyTriangle::hit() { return 1; }", "Triangle::hit"), "");
}

TEST(StudentCode, regionsWhereTheMarkersAre)
{
    const std::vector<Piece> pieces = studentPieces("TriangleMesh.cpp", kWithMarkers, kMeshRegions);
    ASSERT_EQ(pieces.size(), 2u);
    EXPECT_EQ(pieces[0].m_Name, "TriangleMesh::hit");
    EXPECT_FALSE(pieces[0].m_WholeFunction);
    EXPECT_EQ(pieces[0].m_Body, "    return a(r);\n");
    EXPECT_EQ(pieces[1].m_Body, "    return b(r);\n");
}

TEST(StudentCode, wholeFunctionsWhereAMarkerIsLost)
{
    // The END of shadowHit's region deleted: both functions of the file count whole.
    std::string text = kWithMarkers;
    const std::string end = "    // END ASSIGNMENT TriangleMesh::shadowHit\n";
    text.erase(text.find(end), end.size());
    const std::vector<Piece> pieces = studentPieces("TriangleMesh.cpp", text, kMeshRegions);
    ASSERT_EQ(pieces.size(), 2u);
    EXPECT_TRUE(pieces[0].m_WholeFunction);
    EXPECT_EQ(pieces[0].m_Body, "\n    // BEGIN ASSIGNMENT TriangleMesh::hit\n    return a(r);\n"
                                "    // END ASSIGNMENT TriangleMesh::hit\n");
    EXPECT_EQ(pieces[1].m_Name, "TriangleMesh::shadowHit");
    EXPECT_EQ(pieces[1].m_Body, "\n    // BEGIN ASSIGNMENT TriangleMesh::shadowHit\n    return b(r);\n");

    // Both markers of a region gone (no error to find, only a missing name): the same.
    const std::vector<Piece> renamed = studentPieces("TriangleMesh.cpp", kWithMarkers, {"TriangleMesh::other"});
    ASSERT_EQ(renamed.size(), 2u);
    EXPECT_TRUE(renamed[0].m_WholeFunction);
}

TEST(StudentCode, piecesAsSourceWrapsEachInAFunction)
{
    const std::vector<Piece> pieces = {{"Triangle.cpp", "Triangle::hit", false, "    x = 1;\n"},
                                       {"MeshLoader.cpp", "MeshLoader::computeSmoothNormals", true, "y = 2;"}};
    EXPECT_EQ(piecesAsSource(pieces), "// Triangle.cpp: Triangle::hit\nvoid piece()\n{\n    x = 1;\n}\n"
                                      "// MeshLoader.cpp: MeshLoader::computeSmoothNormals (whole function)\n"
                                      "void piece()\n{\ny = 2;\n}\n");
}
