// What keeps a submission away from grader data (reference images, the hidden scenes,
// the rubric, the hidden tests, the solution), and whether grading may go on at all.
//
//  - bubblewrap: the submission's processes see only /usr and what each run needs.
//  - rlimits only, as root: they run as a throwaway user id whose group is this
//    grading's own (Sandbox.h); what a run needs is staged into a work folder open to
//    that group only, and while any grading runs, the lab's tree and build folder are
//    closed to other users (mode o-rwx), the throwaway user being one: GraderDataClosed.
//  - as root, in either mode, the output folder is closed to other users for good.
//  - rlimits only, not root: the submission would run as the grader's own user and
//    could read everything the grader can. Grading is refused unless the caller accepts
//    that (--unsafe-no-isolation), and the results say so.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

// Thrown when grading must not go on here; what() says why and what to do.
class IsolationRefused : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

// Throws IsolationRefused when neither bubblewrap nor a throwaway user id is available
// and unsafe is false. Returns "" when the isolation holds, else the warning that must
// go into the results (unsafe given).
std::string checkIsolation(bool unsafe);

// While it lives (and while any other grader's lives), the given folders are closed to
// other users, when this grader is root and bubblewrap is unavailable; the last one to
// end gives them their modes back. Several graders at once agree through a lock in
// lockDir. Nothing happens otherwise.
class GraderDataClosed
{
public:
    GraderDataClosed(const std::vector<std::string> &folders, const std::string &lockDir);
    ~GraderDataClosed();
    GraderDataClosed(const GraderDataClosed &) = delete;
    GraderDataClosed &operator=(const GraderDataClosed &) = delete;

    // "" when nothing was closed; else which folders, for the report.
    const std::string &description() const { return m_Description; }

private:
    int m_Mutex = -1;    // flock: one grader at a time changes the modes
    int m_Users = -1;    // flock LOCK_SH while this grader runs
    std::string m_State; // the folders' modes before they were closed
    std::string m_Description;
};

// As root: takes others' permissions off the output folder for good (it holds copies of
// the references and the feedback), so that no later run of anyone's code, isolated
// or not, can read them. Nothing otherwise.
void closeOutputFolder(const std::string &folder);
