// Wavefront OBJ reader: v, vt, vn and f in every index form (v, v/vt, v//vn, v/vt/vn),
// negative (relative) indices, polygons (fan-triangulated), comments, CRLF line ends.
// Other statements (mtllib, usemtl, o, g, s, ...) are skipped.
// Corner texcoords (normals) are filled only when some face has a vt (vn); corners of
// other faces then get (0,0) ((0,0,0)). A file without faces gives an empty mesh.
#pragma once

#include <string>
#include <string_view>

#include "mesh/MeshData.h"

// Parses OBJ text. fileName is used only in error messages.
// Throws InputError ("file:line:column: error: ...") on malformed input.
MeshData parseObj(std::string_view text, const std::string &fileName);

// Reads and parses an OBJ file. Throws InputError (also when the file cannot be read).
MeshData readObj(const std::string &path);
