// Mesh reader throughput: our readObj against tinyobjloader on the same OBJ files,
// and our readPly on binary PLY files.
#pragma once

#include <string>

// Whether tinyobjloader was found at build time (RAYLAB_HAVE_TINYOBJLOADER).
bool tinyObjAvailable();

// Times the readers on the shared models (when present) and on large files generated
// in the temporary folder; prints a table and "bench: loader ..." lines.
void benchLoaders(const std::string &sharedModelsDir, int trials);
