// Writing a file so that it appears complete or not at all.
#pragma once

#include <functional>
#include <string>

// Calls write(tmpPath) to produce the content in a temporary file beside path, then renames
// it over path. write returns false (and may set error) when it could not write the file.
// On any failure the temporary file is removed, path is left as it was, error says why,
// and the result is false.
bool writeFileAtomically(const std::string &path,
                         const std::function<bool(const std::string &tmpPath, std::string &error)> &write,
                         std::string &error);

// Writes text to path atomically (see writeFileAtomically).
bool writeTextFileAtomically(const std::string &path, const std::string &text, std::string &error);
