// check_corpus: judges one graded corpus submission (see README.md in this folder).
//
//   check_corpus --name NAME --kind full|mutant|skeleton [--expect expect.txt] RESULTS.json
//
// RESULTS.json is the grader's output in Gradescope's schema. A test's suite is the part
// of its name before the first '/' ("hidden_mesh_hit/nearest_of_many" -> "hidden_mesh_hit",
// "image/phong_shadow" -> "image"). The submission's score is the top-level "score", or
// the sum of the tests' scores when there is none.
//
//   full      (the solution, every valid alternative): the score must be 100;
//   skeleton  (student/assignment as handed out):      the score must be at most 10;
//   mutant    (a known-wrong submission):              the score must be below 100, and
//             every suite listed in expect.txt (one per line; '#' lines are comments)
//             must be in RESULTS.json and must have lost points.
//
// Prints one row of the score table, then one "VIOLATION:" line per broken rule.
// Exit status: 0 all rules hold, 1 a rule is broken, 2 bad arguments or unreadable input.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

const double kFull = 100;
const double kSkeletonMax = 10;
const double kEps = 1e-6;

std::string trim(const std::string &s)
{
    const size_t first = s.find_first_not_of(" \t\r\n");
    if (first == std::string::npos)
        return "";
    const size_t last = s.find_last_not_of(" \t\r\n");
    return s.substr(first, last - first + 1);
}

double number(const nlohmann::json &j, const char *key, double fallback)
{
    const auto it = j.find(key);
    return it != j.end() && it->is_number() ? it->get<double>() : fallback;
}

std::string fmt(double x)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", x);
    return buf;
}

// A row without a score, and the violation: for input that cannot be judged.
int unusable(const std::string &name, const std::string &kind, const std::string &why)
{
    std::printf("%-28s %-8s %7s   %s\n", name.c_str(), kind.c_str(), "-", "(no usable results)");
    std::printf("  VIOLATION: %s: %s\n", name.c_str(), why.c_str());
    return 2;
}

int usage()
{
    std::cerr << "usage: check_corpus --name NAME --kind full|mutant|skeleton "
                 "[--expect expect.txt] RESULTS.json\n";
    return 2;
}

} // namespace

int main(int argc, char **argv)
{
    std::string name, kind, expectPath, resultsPath;
    for (int i = 1; i < argc; i++) {
        const std::string a = argv[i];
        if ((a == "--name" || a == "--kind" || a == "--expect") && i + 1 < argc) {
            (a == "--name" ? name : a == "--kind" ? kind : expectPath) = argv[++i];
        } else if (!a.empty() && a[0] != '-' && resultsPath.empty()) {
            resultsPath = a;
        } else {
            return usage();
        }
    }
    if (name.empty() || resultsPath.empty() || (kind != "full" && kind != "mutant" && kind != "skeleton"))
        return usage();

    // The suites the mutant must lose points in.
    std::vector<std::string> expected;
    if (kind == "mutant") {
        std::ifstream in(expectPath);
        if (!in)
            return unusable(name, kind, "cannot read " + expectPath);
        for (std::string line; std::getline(in, line);) {
            line = trim(line);
            if (!line.empty() && line[0] != '#')
                expected.push_back(line);
        }
        if (expected.empty())
            return unusable(name, kind, expectPath + " lists no suite");
    }

    nlohmann::json results;
    {
        std::ifstream in(resultsPath);
        if (!in)
            return unusable(name, kind, "the grader wrote no " + resultsPath);
        try {
            in >> results;
        } catch (const std::exception &e) {
            return unusable(name, kind, resultsPath + " is not valid JSON: " + e.what());
        }
    }
    if (!results.is_object())
        return unusable(name, kind, resultsPath + " is not a JSON object");

    // Points lost per suite, in the order the suites first appear.
    std::vector<std::string> suites;
    std::map<std::string, double> lost;
    double sum = 0;
    const auto tests = results.find("tests");
    if (tests != results.end() && tests->is_array()) {
        for (const auto &t : *tests) {
            if (!t.is_object())
                continue;
            const std::string testName = t.value("name", std::string());
            const std::string suite = testName.substr(0, testName.find('/'));
            const double score = number(t, "score", 0);
            const double max = number(t, "max_score", 0);
            sum += score;
            if (!lost.count(suite))
                suites.push_back(suite);
            lost[suite] += max - score;
        }
    }
    const double score = number(results, "score", sum);

    // The row: NAME  KIND  SCORE  suites that lost points.
    std::string lostText;
    for (const std::string &s : suites)
        if (lost[s] > kEps)
            lostText += (lostText.empty() ? "" : ", ") + s + " -" + fmt(lost[s]);
    std::printf("%-28s %-8s %7s   %s\n", name.c_str(), kind.c_str(), fmt(score).c_str(),
                lostText.empty() ? "-" : lostText.c_str());

    std::vector<std::string> violations;
    if (kind == "full" && score < kFull - kEps)
        violations.push_back("scores " + fmt(score) + ", must score " + fmt(kFull));
    if (kind == "skeleton" && score > kSkeletonMax + kEps)
        violations.push_back("the skeleton scores " + fmt(score) + ", must score at most " + fmt(kSkeletonMax));
    if (kind == "mutant") {
        if (score >= kFull - kEps)
            violations.push_back("mutant scores " + fmt(score) + ", must score below " + fmt(kFull));
        for (const std::string &s : expected) {
            if (!lost.count(s))
                violations.push_back("no test of suite " + s + " in " + resultsPath);
            else if (lost[s] <= kEps)
                violations.push_back("loses no points in " + s);
        }
    }
    for (const std::string &v : violations)
        std::printf("  VIOLATION: %s: %s\n", name.c_str(), v.c_str());
    return violations.empty() ? 0 : 1;
}
