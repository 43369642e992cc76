// raylab_similarity: which submissions of a class share code (Similarity.h).
//
//   raylab_similarity --class DIR --out DIR [--past DIR] [--top N] [--node-modules DIR]
//
// Compares every pair of the folders and archives in --class (and in --past: past terms'
// submissions, compared with this term's, never with each other) over their assignment
// regions, the skeleton's code not counting. Writes OUT/similarity.csv and
// OUT/similarity.html (the N most similar pairs side by side, 20 unless told).
// Exit status: 0 written, 1 not computed (no Dolos, fewer than two submissions; the
// reason on stdout, no file written), 2 usage or an unwritable output.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "Similarity.h"
#include "core/Platform.h"

namespace {

int usage()
{
    std::fprintf(stderr,
                 "usage: raylab_similarity --class DIR --out DIR [--past DIR] [--top N] [--node-modules DIR]\n");
    return 2;
}

} // namespace

int main(int argc, char **argv)
{
    platform::useUtf8Console();
    const std::vector<std::string> args = platform::utf8Arguments(argc, argv);
    similarity::Options options;
    options.m_SourceDir = RAYLAB_SOURCE_DIR;
    options.m_NodeModules = RAYLAB_SIMILARITY_MODULES;
    for (std::size_t i = 1; i < args.size(); i += 2) {
        if (i + 1 >= args.size())
            return usage();
        const std::string &flag = args[i], &value = args[i + 1];
        if (flag == "--class")
            options.m_ClassDir = value;
        else if (flag == "--out")
            options.m_OutDir = value;
        else if (flag == "--past")
            options.m_PastDir = value;
        else if (flag == "--node-modules")
            options.m_NodeModules = value;
        else if (flag == "--top" && value.find_first_not_of("0123456789") == std::string::npos && value.size() < 6)
            options.m_TopPairs = std::stoi(value);
        else
            return usage();
    }
    if (options.m_ClassDir.empty() || options.m_OutDir.empty())
        return usage();
    try {
        const similarity::Outcome outcome = similarity::compareClass(options);
        std::printf("%s\n", outcome.m_Line.c_str());
        for (const std::string &n : outcome.m_NotCompared)
            std::printf("  not compared: %s\n", n.c_str());
        return outcome.m_Done ? 0 : 1;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "raylab_similarity: %s\n", e.what());
        return 2;
    }
}
