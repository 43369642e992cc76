// One writer per platform, each from the same ResultModel: Gradescope's results.json,
// PrairieLearn's results.json, Autolab's output (feedback, then the scores as its last
// line). All JSON is built with nlohmann::json, never pasted together as text.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

#include "results/ResultModel.h"

enum class ResultFormat { Gradescope, PrairieLearn, Autolab };

// "gradescope", "prairielearn" or "autolab"; false for any other name.
bool parseResultFormat(const std::string &name, ResultFormat &format);

// The file a format is written to in the results' folder: results.json (Gradescope,
// PrairieLearn) or autolab-output.txt (Autolab).
std::string resultFileName(ResultFormat format);

// The terminal's summary: the score, then a line per group (build, each suite, images).
std::string summaryText(const ResultModel &model);

// Gradescope's schema: score, max_score, execution_time, output, output_format,
// visibility, stdout_visibility, extra_data, tests[] with name, score, max_score, status,
// output, output_format, visibility.
nlohmann::json gradescopeResults(const ResultModel &model);

// PrairieLearn's results.json must stay under 1 MB.
constexpr std::size_t kPrairieLearnMaxBytes = 1000 * 1000;

// PrairieLearn's schema: gradable, score in 0..1, points, max_points, message, output,
// tests[] with name, points, max_points, message, output, and for each failing image test
// that students may see, images[] with label and a data:image/png;base64 URL of the
// reference, the submission's image and the difference (read from resultsDir). The whole
// dump (the file's size) stays under maxBytes: the images are scaled down by 2, 4, 8 or
// 16, and then scenes are left out from the last one, as far as needed; message says so.
// A build that failed is not gradable (as PrairieLearn's C grader reports a compile
// error), nor is a grading that failed; both score 0 and say why in message.
nlohmann::json prairieLearnResults(const ResultModel &model, const std::string &resultsDir,
                                   std::size_t maxBytes = kPrairieLearnMaxBytes);

// Autolab's: the feedback, then as the last line {"scores": {...}} with one entry per
// rubric suite and one, "images", for all images (points, not fractions).
std::string autolabOutput(const ResultModel &model);

// The text of the file a format writes (JSON dumps replace bytes that are not UTF-8).
std::string resultsText(const ResultModel &model, ResultFormat format, const std::string &resultsDir);

// Writes resultsDir/resultFileName(format) so that it appears complete or not at all.
// Throws std::runtime_error when it cannot.
void writeResults(const ResultModel &model, ResultFormat format, const std::string &resultsDir);
