#include "AtomicWrite.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <unistd.h>

namespace {

// A name beside path that no other writer uses: other processes differ in pid, other
// threads of this one in the counter.
std::string temporaryPathBeside(const std::string &path)
{
    static std::atomic<unsigned> counter{0};
    return path + ".tmp" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
}

} // namespace

bool writeFileAtomically(const std::string &path,
                         const std::function<bool(const std::string &tmpPath, std::string &error)> &write,
                         std::string &error)
{
    const std::string tmp = temporaryPathBeside(path);
    std::string reason;
    errno = 0;
    if (!write(tmp, reason)) {
        if (reason.empty())
            reason = errno != 0 ? std::strerror(errno) : "write failed";
        std::remove(tmp.c_str());
        error = "cannot write " + path + ": " + reason;
        return false;
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        reason = std::strerror(errno);
        std::remove(tmp.c_str());
        error = "cannot write " + path + ": " + reason;
        return false;
    }
    return true;
}

bool writeTextFileAtomically(const std::string &path, const std::string &text, std::string &error)
{
    return writeFileAtomically(
        path,
        [&text](const std::string &tmp, std::string &reason) {
            std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
            if (!out) {
                reason = std::strerror(errno);
                return false;
            }
            out.write(text.data(), static_cast<std::streamsize>(text.size()));
            out.close();
            if (!out) {
                reason = "write failed (disk full?)";
                return false;
            }
            return true;
        },
        error);
}
