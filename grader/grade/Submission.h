// Finding the student-edited files in what a student handed in.
#pragma once

#include <string>
#include <vector>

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
    std::vector<std::string> m_Notes; // things a student should know (ignored files, ...)
};

// Whether a file name is that of an archive the grader unpacks (.zip .tar.gz .tgz .tar).
bool isArchiveName(const std::string &fileName);

// The submission's name: its folder's name, or its archive's without the extension.
std::string submissionName(const std::string &path);

// Collects the assignment files from a folder, or from a .zip / .tar.gz / .tgz / .tar
// archive unpacked into workDir. Symbolic links and files over 1 MiB are ignored (with
// a note); a missing file counts as the skeleton's. Each file found is copied to
// srcDir/<name>; for the missing ones the skeleton's copy is put there.
// Throws std::runtime_error when the submission cannot be read at all.
Submission collectSubmission(const std::string &path, const std::string &workDir, const std::string &srcDir,
                             const std::string &skeletonDir);
