// The submissions of a class: every folder and archive directly inside one folder.
#pragma once

#include <filesystem>
#include <vector>

// The submissions in classDir, sorted by name: its folders and the archives the grader
// reads (isSubmissionFileName), hidden entries (".x") left out.
std::vector<std::filesystem::path> classSubmissions(const std::filesystem::path &classDir);
