// The reference solution's own time for every job of a grading (Limits.h), measured
// on this machine by grading the solution once with generous limits, and cached in
// the build folder: <build>/grader-reference-times.json. The cache holds while the
// machine (CPU model, cores, memory) and what a grading runs (rubric, scenes, hidden
// tests, the framework's libraries, the solution) stay the same.
#pragma once

#include <string>

#include "Grade.h"
#include "Limits.h"

// The cached times, else measured now where the solution is present (the lab's tree;
// once, under a lock, so that graders started together measure once), else those a
// deployed grader carries in <source>/grader/reference-times.json (measured on another
// machine, said so in the report), else none (the profiles' typical times stand in).
// remeasure: measure again even when the cache holds.
ReferenceTimes referenceTimes(const GradeOptions &options, bool remeasure = false);

// Where the cache lies.
std::string referenceTimesPath();
