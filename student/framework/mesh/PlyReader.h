// PLY reader: ascii, binary_little_endian and binary_big_endian; every scalar type
// in both spellings (char/int8, uchar/uint8, short/int16, ushort/uint16, int/int32,
// uint/uint32, float/float32, double/float64); elements in any order, unknown
// elements and properties skipped; faces as "vertex_indices" or "vertex_index"
// lists (polygons fan-triangulated); per-vertex normals (nx ny nz) and texcoords
// (s t | u v | texture_u texture_v); per-face texcoord lists ("texcoord", 2 values
// per corner, as in MeshLab/VCG files).
#pragma once

#include <string>
#include <string_view>

#include "mesh/MeshData.h"

// Parses PLY bytes. fileName is used only in error messages.
// Throws InputError on malformed input: header errors and errors in ascii data carry
// line:column; errors in binary data have no line and give the byte offset in the
// message ("... (at byte offset 1234)"). Records are numbered from 0 in messages.
MeshData parsePly(std::string_view bytes, const std::string &fileName);

// Reads and parses a PLY file. Throws InputError (also when the file cannot be read).
MeshData readPly(const std::string &path);
