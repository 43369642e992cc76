// What a student wrote, cut out of the files they edit: the code that similarity compares.
//
// In each file, the bodies of its assignment regions (// BEGIN ASSIGNMENT <name> ...
// // END ASSIGNMENT <name>, tools/regions/Regions.h). Where a file has lost a marker (or
// its regions do not parse), the whole bodies of the file's assignment functions count
// instead: TriangleMesh::hit and TriangleMesh::shadowHit, MeshLoader::computeSmoothNormals,
// Triangle::hit.
//
// Each piece becomes a function of its own, `void region_<n>() { <body> }`, so that the
// similarity tool parses statements; the wrapper is the same in every submission and in
// the template (the skeleton's pieces), so it never counts.
#pragma once

#include <string>
#include <vector>

namespace similarity {

// One piece of a student's code.
struct Piece
{
    std::string m_File; // e.g. "TriangleMesh.cpp"
    std::string m_Name; // the region's name, or the function's where the markers are lost
    bool m_WholeFunction = false;
    std::string m_Body; // its lines, each with its '\n'
};

// The assignment functions of a file (by its name), as Class::function.
const std::vector<std::string> &assignmentFunctions(const std::string &fileName);

// The body (between its braces, without them) of the definition of function
// ("Class::name") in text, or "" when text has none. Comments, string and character
// literals are skipped when matching the braces.
std::string functionBody(const std::string &text, const std::string &function);

// The pieces of one file's text (fileName: e.g. "Triangle.cpp"; path: for nothing but
// the record). regionNames: the skeleton's regions of that file; when text lacks one of
// them or its markers are malformed, the file's assignment functions count whole.
std::vector<Piece> studentPieces(const std::string &fileName, const std::string &text,
                                 const std::vector<std::string> &regionNames);

// The file's assignment functions, whole.
std::vector<Piece> wholeFunctions(const std::string &fileName, const std::string &text);

// The pieces as one C++ file, each wrapped in a function of its own, with a comment line
// naming it ("// TriangleMesh.cpp: TriangleMesh::hit").
std::string piecesAsSource(const std::vector<Piece> &pieces);

} // namespace similarity
