// "Did you mean ...?" for misspelt names.
#pragma once

#include <string>
#include <vector>

// The candidate closest to word by edit distance (Damerau-Levenshtein, ASCII
// case-insensitive), or "" when none is close enough to be a plausible typo
// (distance at most max(1, word.size() / 3)).
std::string nearestName(const std::string &word, const std::vector<std::string> &candidates);

// "; did you mean 'x'?" or "" — ready to append to an error message.
std::string didYouMean(const std::string &word, const std::vector<std::string> &candidates);
