#include "Similarity.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "ClassFolder.h"
#include "Regions.h"
#include "SimilarityReport.h"
#include "StudentCode.h"
#include "Submission.h"
#include "TrustedRun.h"
#include "mesh/ReadFile.h"
#include "WorkDir.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace similarity {

namespace {

// The skeleton: its region names per file, and its pieces (regions and whole functions),
// the template.
struct Skeleton
{
    fs::path m_Dir;
    std::vector<std::vector<std::string>> m_RegionNames; // per assignmentFiles()
    std::string m_Template;

    explicit Skeleton(const fs::path &dir) : m_Dir(dir)
    {
        std::vector<Piece> pieces;
        for (const std::string &file : assignmentFiles()) {
            const std::string text = readWholeFile((dir / file).string());
            m_RegionNames.push_back(regions::parseRegions(text, (dir / file).string()).names());
            for (const Piece &p : studentPieces(file, text, m_RegionNames.back()))
                pieces.push_back(p);
            for (const Piece &p : wholeFunctions(file, text))
                pieces.push_back(p);
        }
        m_Template = piecesAsSource(pieces);
    }
};

// One submission's pieces, its files collected as the grader does.
std::string submissionSource(const fs::path &path, const fs::path &work, const Skeleton &skeleton)
{
    const Submission sub =
        collectSubmission(path.string(), (work / "unpack").string(), (work / "src").string(), skeleton.m_Dir.string(),
                          Lang::En); // its notes are not shown
    std::vector<Piece> pieces;
    for (std::size_t i = 0; i < assignmentFiles().size(); i++) {
        const std::string &file = assignmentFiles()[i];
        for (const Piece &p :
             studentPieces(file, readWholeFile((work / "src" / file).string()), skeleton.m_RegionNames[i]))
            pieces.push_back(p);
    }
    return piecesAsSource(pieces);
}

void addFolder(const std::string &dir, const std::string &prefix, const fs::path &work, const Skeleton &skeleton,
               Outcome &outcome)
{
    for (const fs::path &sub : classSubmissions(dir)) {
        const std::string name = prefix + submissionName(sub.string());
        try {
            const fs::path at = work / ("s" + std::to_string(outcome.m_Entries.size()));
            outcome.m_Entries.push_back({name, submissionSource(sub, at, skeleton), {}});
        } catch (const std::exception &e) {
            outcome.m_NotCompared.push_back(name + ": " + e.what());
        }
    }
}

Pair pairFrom(const json &j)
{
    Pair p;
    p.m_First = j.at("left");
    p.m_Second = j.at("right");
    p.m_Similarity = j.at("similarity");
    p.m_Longest = j.at("longest");
    p.m_Overlap = j.at("overlap");
    p.m_FirstCovered = j.at("leftCovered");
    p.m_SecondCovered = j.at("rightCovered");
    p.m_FirstTotal = j.at("leftTotal");
    p.m_SecondTotal = j.at("rightTotal");
    for (const json &f : j.at("fragments"))
        p.m_Fragments.push_back({f.at(0), f.at(1), f.at(2), f.at(3)});
    return p;
}

// program's path from PATH, or "" when it is in none of its folders.
std::string onPath(const std::string &program)
{
    const char *path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "");
    for (std::string dir; std::getline(dirs, dir, ':');) {
        const fs::path candidate = fs::path(dir.empty() ? "." : dir) / program;
        std::error_code ignored;
        if (fs::is_regular_file(candidate, ignored) &&
            (fs::status(candidate, ignored).permissions() & fs::perms::others_exec) != fs::perms::none)
            return candidate.string();
    }
    return "";
}

bool isPast(const Entry &e) { return e.m_Name.rfind("past/", 0) == 0; }

// Runs the driver on the entries written into work; "" when done, else why not.
std::string runDolos(const Options &options, const fs::path &work, Outcome &outcome)
{
    if (!fs::is_directory(fs::path(options.m_NodeModules) / "@dodona" / "dolos-lib"))
        return "Dolos is not installed in " + options.m_NodeModules + " (sh tools/install-deps.sh similarity)";
    const std::string node = onPath("node");
    if (node.empty())
        return "Node.js (node) is not installed (sh tools/install-deps.sh similarity)";
    const fs::path templ = work / "template.cpp", out = work / "pairs.json";
    std::ofstream(templ, std::ios::binary) << outcome.m_Template;
    std::vector<std::string> argv = {
        node,
        (fs::path(options.m_SourceDir) / "grader" / "similarity" / "dolos_pairs.mjs").string(),
        options.m_NodeModules,
        templ.string(),
        out.string(),
        std::to_string(options.m_TopPairs)};
    for (std::size_t i = 0; i < outcome.m_Entries.size(); i++) {
        const fs::path file = work / ("e" + std::to_string(i) + ".cpp");
        std::ofstream(file, std::ios::binary) << outcome.m_Entries[i].m_Source;
        argv.push_back(file.string());
    }
    const TrustedResult r = runTrusted(argv, {}, 600);
    if (r.m_ExitCode != 0) {
        const std::string first = r.m_Output.substr(0, r.m_Output.find('\n'));
        return "Dolos " + r.describe() + (first.empty() ? "" : ": " + first);
    }
    try {
        std::ifstream in(out);
        const json all = json::parse(in);
        const json templateRows = all.value("template", json::object());
        for (const auto &[index, rows] : templateRows.items())
            if (std::stoul(index) < outcome.m_Entries.size())
                for (const json &r : rows)
                    outcome.m_Entries[std::stoul(index)].m_TemplateRows.emplace_back(r.at(0), r.at(1));
        for (const json &j : all.at("pairs")) {
            Pair p = pairFrom(j);
            if (p.m_First >= outcome.m_Entries.size() || p.m_Second >= outcome.m_Entries.size())
                return "Dolos named a file it was not given";
            if (!isPast(outcome.m_Entries[p.m_First]) || !isPast(outcome.m_Entries[p.m_Second]))
                outcome.m_Pairs.push_back(std::move(p));
        }
    } catch (const json::exception &e) {
        return std::string("cannot read Dolos's pairs: ") + e.what();
    }
    std::stable_sort(outcome.m_Pairs.begin(), outcome.m_Pairs.end(),
                     [](const Pair &a, const Pair &b) { return a.m_Similarity > b.m_Similarity; });
    return "";
}

} // namespace

Outcome compareClass(const Options &options)
{
    Outcome outcome;
    const fs::path out = options.m_OutDir;
    fs::create_directories(out);
    for (const char *name : {"similarity.csv", "similarity.html"})
        fs::remove(out / name);

    const Skeleton skeleton(fs::path(options.m_SourceDir) / "student" / "assignment");
    outcome.m_Template = skeleton.m_Template;
    const PrivateWorkDir work;
    addFolder(options.m_ClassDir, "", work.path(), skeleton, outcome);
    if (!options.m_PastDir.empty())
        addFolder(options.m_PastDir, "past/", work.path(), skeleton, outcome);

    std::string why;
    if (outcome.m_Entries.size() < 2)
        why = "fewer than two submissions to compare";
    else
        why = runDolos(options, work.path(), outcome);
    if (!why.empty()) {
        outcome.m_Pairs.clear();
        outcome.m_Line = "similarity: not computed: " + why;
        return outcome;
    }
    writeSimilarityCsv((out / "similarity.csv").string(), outcome);
    writeSimilarityHtml((out / "similarity.html").string(), outcome, options.m_TopPairs);
    outcome.m_Done = true;
    outcome.m_Line = "similarity: " + (out / "similarity.csv").string() + ", " + (out / "similarity.html").string() +
                     " (" + std::to_string(outcome.m_Entries.size()) + " submissions, " +
                     std::to_string(outcome.m_Pairs.size()) + " pairs)";
    return outcome;
}

} // namespace similarity
