// Grading a whole class of students (gradeClass): every submission in its own grader
// process, several at once, and one gradebook.
#pragma once

#include <string>

#include "Grade.h"

// Grades every folder and archive directly inside classDir into
// options.m_OutDir/<name>/ with up to jobs graders at once (self: this program's
// path), then writes options.m_OutDir/gradebook.csv, the similarity of the class's code
// (raylab_similarity beside self, with pastDir's submissions as past terms' when not
// empty: similarity.csv and similarity.html, or a line saying why not) and class.html
// (ClassReport.h). One submission's failure never stops or changes the others. Returns 0
// when every submission was graded, else 1.
int gradeClass(const std::string &classDir, const GradeOptions &options, int jobs, const std::string &self,
               const std::string &pastDir = "");
