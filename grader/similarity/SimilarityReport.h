// The files similarity writes for the instructor: similarity.csv (every pair) and
// similarity.html (the most similar pairs side by side).
#pragma once

#include <string>

#include "Similarity.h"

namespace similarity {

// first,second,similarity,longest_fragment,overlap,first_covered,second_covered,
// first_total,second_total: one row per pair, most similar first. similarity (0..1) is
// the share of both sides' k-grams (outside the template) that the other side shares;
// longest_fragment and overlap count k-grams (Dolos's "longest" and "overlap").
// Written atomically; throws std::runtime_error when it cannot be.
void writeSimilarityCsv(const std::string &path, const Outcome &outcome);

// The top pairs side by side: every line of both sides' code, the lines of a matching
// fragment highlighted, the template's lines greyed (they never count). Written
// atomically; throws std::runtime_error when it cannot be.
void writeSimilarityHtml(const std::string &path, const Outcome &outcome, int topPairs);

// The text of a pair's similarity, "0.873".
std::string similarityText(double similarity);

} // namespace similarity
