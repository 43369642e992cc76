// Reading a whole input file into memory.
#pragma once

#include <cstdint>
#include <string>

// Input files larger than this (2 GiB) are refused before they are read: no scene or
// mesh the lab renders comes near it, and reading one would take the machine's memory.
constexpr std::uint64_t kMaxInputFileBytes = std::uint64_t(2) << 30;

// Throws InputError (positioned at the file name) when size is over kMaxInputFileBytes.
void checkInputFileSize(const std::string &path, std::uint64_t size);

// The bytes of the file at path (UTF-8, any characters, '/' or the system's separator).
// Throws InputError (positioned at the file name) when the file cannot be opened or
// read, or is larger than kMaxInputFileBytes (checked from its size before anything is
// read). The messages name the file as `what` and are worded alike on every system:
//   "cannot open <what>: No such file or directory"
//   "cannot open <what>: it is a folder, not a file"
//   "cannot open <what>: <the C library's reason>"   (for example "Permission denied")
//   "cannot read <what>: <the C library's reason>"
// In Japanese the lab's names of files ("the file", "scene file", "texture image") are
// Japanese too; the C library's reason stays as the system words it.
std::string readWholeFile(const std::string &path, const std::string &what = "the file");
