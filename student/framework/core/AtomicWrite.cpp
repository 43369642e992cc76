#include "core/AtomicWrite.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "core/Platform.h"

namespace fs = std::filesystem;

namespace {

// A name beside path that no other writer uses: other processes differ in the id,
// other threads of this one in the counter.
std::string temporaryPathBeside(const std::string &path)
{
    static std::atomic<unsigned> counter{0};
    return path + ".tmp" + std::to_string(platform::processId()) + "_" + std::to_string(counter++);
}

} // namespace

bool writeFileAtomically(const std::string &path,
                         const std::function<bool(const std::string &tmpPath, std::string &error)> &write,
                         std::string &error)
{
    const std::string tmp = temporaryPathBeside(path);
    std::string reason;
    std::error_code ignored;
    errno = 0;
    if (!write(tmp, reason)) {
        if (reason.empty())
            reason = errno != 0 ? platform::errorText(errno) : "write failed";
        fs::remove(platform::pathFromUtf8(tmp), ignored);
        error = "cannot write " + path + ": " + reason;
        return false;
    }
    // std::filesystem::rename replaces an existing file also on Windows (std::rename
    // does not there).
    std::error_code renameError;
    fs::rename(platform::pathFromUtf8(tmp), platform::pathFromUtf8(path), renameError);
    if (renameError) {
        fs::remove(platform::pathFromUtf8(tmp), ignored);
        error = "cannot write " + path + ": " + platform::errorText(renameError);
        return false;
    }
    return true;
}

bool writeBytesToFile(const std::string &path, const void *data, std::size_t size, std::string &error)
{
    errno = 0;
    std::FILE *f = platform::openFile(platform::pathFromUtf8(path), "wb");
    if (!f) {
        error = errno != 0 ? platform::errorText(errno) : "cannot create the file";
        return false;
    }
    const bool written = std::fwrite(data, 1, size, f) == size;
    const bool closed = std::fclose(f) == 0;
    if (!written || !closed) {
        error = "write failed (disk full?)";
        return false;
    }
    return true;
}

bool writeTextFileAtomically(const std::string &path, const std::string &text, std::string &error)
{
    return writeFileAtomically(
        path,
        [&text](const std::string &tmp, std::string &reason) {
            return writeBytesToFile(tmp, text.data(), text.size(), reason);
        },
        error);
}
