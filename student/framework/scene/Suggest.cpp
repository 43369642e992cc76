// "Did you mean ...?" suggestions, by edit distance.

#include "scene/Suggest.h"

#include <algorithm>
#include <cstddef>

namespace {

char lowerAscii(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

// Optimal string alignment distance (Damerau-Levenshtein where no substring is
// edited twice): the fewest insertions, deletions, substitutions and swaps of
// two neighbouring characters that turn a into b. ASCII case is ignored.
std::size_t editDistance(const std::string &a, const std::string &b)
{
    // d[i][j] = distance between the first i characters of a and the first j of b,
    // stored row by row.
    const std::size_t columns = b.size() + 1;
    std::vector<std::size_t> d((a.size() + 1) * columns);
    const auto at = [&](std::size_t i, std::size_t j) -> std::size_t & { return d[i * columns + j]; };
    for (std::size_t i = 0; i <= a.size(); ++i)
        at(i, 0) = i;
    for (std::size_t j = 0; j <= b.size(); ++j)
        at(0, j) = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const bool same = lowerAscii(a[i - 1]) == lowerAscii(b[j - 1]);
            at(i, j) = std::min({at(i - 1, j) + 1,                    // delete a[i-1]
                                 at(i, j - 1) + 1,                    // insert b[j-1]
                                 at(i - 1, j - 1) + (same ? 0 : 1)}); // keep or substitute
            const bool swapped = i > 1 && j > 1 && lowerAscii(a[i - 1]) == lowerAscii(b[j - 2]) &&
                                 lowerAscii(a[i - 2]) == lowerAscii(b[j - 1]);
            if (swapped)
                at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
        }
    }
    return at(a.size(), b.size());
}

} // namespace

std::string nearestName(const std::string &word, const std::vector<std::string> &candidates)
{
    // Short words get at least one edit; longer ones one edit per three characters.
    const std::size_t limit = std::max<std::size_t>(1, word.size() / 3);
    const std::string *best = nullptr;
    std::size_t bestDistance = limit + 1;
    for (const std::string &candidate : candidates) {
        const std::size_t distance = editDistance(word, candidate);
        if (distance < bestDistance) { // strictly less: ties keep the earlier candidate
            best = &candidate;
            bestDistance = distance;
        }
    }
    return best != nullptr ? *best : std::string();
}

Worded didYouMean(const std::string &word, const std::vector<std::string> &candidates)
{
    const std::string nearest = nearestName(word, candidates);
    if (nearest.empty())
        return Worded("");
    return Worded("; did you mean '" + nearest + "'?", "。'" + nearest + "' の間違いではありませんか?");
}
