// "Did you mean ...?" for misspelt names.
#pragma once

#include <string>
#include <vector>

#include "core/InputError.h"

// The candidate closest to word by edit distance (Damerau-Levenshtein, ASCII
// case-insensitive), or "" when none is close enough to be a plausible typo
// (distance at most max(1, word.size() / 3)).
std::string nearestName(const std::string &word, const std::vector<std::string> &candidates);

// "; did you mean 'x'?" (in Japanese "。'x' の間違いではありませんか?") or "" in both:
// ready to append to an error message, as its {suggestion}.
Worded didYouMean(const std::string &word, const std::vector<std::string> &candidates);
