// The results of a grading that could not be done at all (the grader itself failed).
#pragma once

#include <string>

#include "results/ResultModel.h"

// Score 0, the reason as the output; the rubric's parts as tests scoring 0 when the
// rubric at rubricPath can be read (no tests when it cannot).
ResultModel failedGrading(const std::string &reason, Lang lang, const std::string &rubricPath);
