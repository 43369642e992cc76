// Writing a file so that it appears complete or not at all.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

// Calls write(tmpPath) to produce the content in a temporary file beside path, then renames
// it over path (replacing a file there, also on Windows). write returns false (and may set
// error) when it could not write the file. On any failure the temporary file is removed,
// path is left as it was, error says why, and the result is false. Paths are UTF-8; open
// tmpPath with writeBytesToFile (or platform::openFile), never with a narrow fopen.
bool writeFileAtomically(const std::string &path,
                         const std::function<bool(const std::string &tmpPath, std::string &error)> &write,
                         std::string &error);

// Writes bytes to a new file at path (UTF-8) with no temporary file; false with the
// reason in error when it cannot.
bool writeBytesToFile(const std::string &path, const void *data, std::size_t size, std::string &error);

// Writes text to path atomically (see writeFileAtomically).
bool writeTextFileAtomically(const std::string &path, const std::string &text, std::string &error);
