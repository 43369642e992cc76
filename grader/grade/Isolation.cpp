#include "Isolation.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sandbox/Sandbox.h"

namespace fs = std::filesystem;

namespace {

bool mustClose() { return sandboxChangesUser() && !bubblewrapAvailable(); }

int openLock(const std::string &path) { return open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600); }

} // namespace

std::string checkIsolation(bool unsafe)
{
    if (bubblewrapAvailable() || sandboxChangesUser())
        return "";
    const std::string why =
        "the submission cannot be isolated here: bubblewrap does not work (" + bubblewrapUnavailableReason() +
        ") and the grader does not run as root, so the submission's code would run as your own user and could "
        "read the reference images, the hidden tests and the solution";
    if (!unsafe)
        throw IsolationRefused("refusing to grade: " + why +
                               ". Run the grader as root (the submission then gets a throwaway user id and the "
                               "grader data is closed to it), make bubblewrap work (unprivileged user namespaces), "
                               "or pass --unsafe-no-isolation to grade all the same (the results say so).");
    return "UNSAFE (--unsafe-no-isolation): " + why + ". Do not trust this score.";
}

namespace {

void takeOthersAway(const std::string &folder)
{
    struct stat st
    {};
    if (stat(folder.c_str(), &st) == 0 && (st.st_mode & S_IRWXO))
        chmod(folder.c_str(), st.st_mode & 07770);
}

} // namespace

void closeOutputFolder(const std::string &folder)
{
    if (sandboxChangesUser())
        takeOthersAway(folder);
}

GraderDataClosed::GraderDataClosed(const std::vector<std::string> &folders, const std::string &lockDir)
{
    if (!mustClose())
        return;
    m_State = (fs::path(lockDir) / "grader-data-closed.modes").string();
    m_Mutex = openLock((fs::path(lockDir) / "grader-data-closed.lock").string());
    m_Users = openLock((fs::path(lockDir) / "grader-data-closed.users").string());
    if (m_Mutex < 0 || m_Users < 0)
        throw std::runtime_error("cannot make the lock files in " + lockDir);
    flock(m_Mutex, LOCK_EX);
    // The first grader records the modes and closes the folders; the others find them
    // closed (a grader that died leaves them closed, which is safe).
    if (!fs::exists(m_State)) {
        std::ostringstream modes;
        for (const std::string &folder : folders) {
            struct stat st
            {};
            if (stat(folder.c_str(), &st) == 0)
                modes << std::oct << (st.st_mode & 07777) << " " << folder << "\n";
        }
        std::ofstream(m_State) << modes.str();
        for (const std::string &folder : folders)
            takeOthersAway(folder);
    }
    flock(m_Users, LOCK_SH);
    flock(m_Mutex, LOCK_UN);
    m_Description = "grader data closed to other users while grading:";
    for (const std::string &folder : folders)
        m_Description += " " + folder;
}

GraderDataClosed::~GraderDataClosed()
{
    if (m_Mutex < 0)
        return;
    flock(m_Mutex, LOCK_EX);
    flock(m_Users, LOCK_UN);
    // The last grader out gives the folders their modes back.
    if (flock(m_Users, LOCK_EX | LOCK_NB) == 0) {
        std::ifstream in(m_State);
        unsigned mode = 0;
        for (std::string folder; in >> std::oct >> mode && std::getline(in >> std::ws, folder);)
            chmod(folder.c_str(), mode);
        in.close();
        fs::remove(m_State);
        flock(m_Users, LOCK_UN);
    }
    close(m_Users);
    flock(m_Mutex, LOCK_UN);
    close(m_Mutex);
}
