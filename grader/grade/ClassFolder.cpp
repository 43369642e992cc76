#include "ClassFolder.h"

#include <algorithm>

#include "Submission.h"

namespace fs = std::filesystem;

std::vector<fs::path> classSubmissions(const fs::path &classDir)
{
    std::vector<fs::path> subs;
    for (const auto &e : fs::directory_iterator(classDir)) {
        const std::string name = e.path().filename().string();
        if (!name.empty() && name[0] != '.' &&
            (e.is_directory() || (e.is_regular_file() && isSubmissionFileName(name))))
            subs.push_back(e.path());
    }
    std::sort(subs.begin(), subs.end());
    return subs;
}
