// Reading a whole input file into memory.
#pragma once

#include <string>

// The bytes of the file at path. Throws InputError (positioned at the file name)
// when the file cannot be opened or read.
std::string readWholeFile(const std::string &path);
