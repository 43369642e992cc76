// Finding the student-edited files in what a student handed in.
#pragma once

#include <string>
#include <vector>

#include "core/Language.h"

// The files a submission may replace, as the handout names them.
const std::vector<std::string> &assignmentFiles();

struct SubmittedFile
{
    std::string m_Name;   // e.g. "TriangleMesh.cpp"
    std::string m_Source; // the path it was taken from ("" = the skeleton's, not submitted)
    std::string m_Note;   // e.g. "2 copies found; took the one nearest the top"
};

struct Submission
{
    std::string m_Name; // the folder's or archive's name without extension
    std::vector<SubmittedFile> m_Files;
    std::vector<std::string> m_Notes; // things a student should know (skipped members, ...)
    std::string m_Unusable;           // why nothing of it can be graded (it scores 0); "" when it can
};

// Whether a file name is that of a submission handed in as one file: an archive
// (.zip .tar.gz .tgz .tar), one the grader refuses to read (.rar .7z), or an assignment file.
bool isSubmissionFileName(const std::string &fileName);

// The submission's name: its folder's name, or its archive's without the extension.
std::string submissionName(const std::string &path);

// Collects the assignment files from a folder, from one assignment file handed in alone,
// or from a .zip / .tar / .tar.gz / .tgz read member by member (Archive.h) into workDir.
// Symbolic links and files over 1 MiB are skipped (with a note); a missing file counts as
// the skeleton's. Where a file is found more than once, the one nearest the top is taken
// (then the first by path), with a note. Each file found is copied to srcDir/<name>; for
// the missing ones the skeleton's copy is put there. An archive that cannot be read, a
// .rar or .7z, and a submission without any assignment file give m_Unusable. Notes are
// in lang. Throws std::runtime_error when the path does not exist.
Submission collectSubmission(const std::string &path, const std::string &workDir, const std::string &srcDir,
                             const std::string &skeletonDir, Lang lang);
