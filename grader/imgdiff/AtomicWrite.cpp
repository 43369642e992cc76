#include "AtomicWrite.h"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <random>
#include <system_error>

// Standard C++ only (this library is built without the framework's core/Platform):
// std::filesystem::u8path takes the UTF-8 names, and the file streams open them with
// their wide names on Windows.

namespace fs = std::filesystem;

namespace {

// The C library's words for an errno value, or for an error of std::filesystem (on
// Windows a system error code, which the system words in its own language; most have
// an errno equivalent).
std::string reasonOf(int errnoValue) { return std::strerror(errnoValue); }

std::string reasonOf(const std::error_code &error)
{
    const std::error_condition condition = error.default_error_condition();
    if (condition.category() == std::generic_category())
        return reasonOf(condition.value());
    return error.message();
}

// A number that differs between processes (in place of the process id, which standard
// C++ does not know): random where the system has a source, and the time of the call.
unsigned processTag()
{
    unsigned tag = static_cast<unsigned>(std::chrono::steady_clock::now().time_since_epoch().count());
    try {
        tag ^= std::random_device{}();
    } catch (const std::exception &) {
        // no random source: the time alone
    }
    return tag;
}

// A name beside path that no other writer uses: other processes differ in the tag,
// other threads of this one in the counter.
std::string temporaryPathBeside(const std::string &path)
{
    static const unsigned tag = processTag();
    static std::atomic<unsigned> counter{0};
    return path + ".tmp" + std::to_string(tag) + "_" + std::to_string(counter++);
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
            reason = errno != 0 ? reasonOf(errno) : "write failed";
        fs::remove(fs::u8path(tmp), ignored);
        error = "cannot write " + path + ": " + reason;
        return false;
    }
    // std::filesystem::rename replaces an existing file also on Windows (std::rename
    // does not there).
    std::error_code renameError;
    fs::rename(fs::u8path(tmp), fs::u8path(path), renameError);
    if (renameError) {
        fs::remove(fs::u8path(tmp), ignored);
        error = "cannot write " + path + ": " + reasonOf(renameError);
        return false;
    }
    return true;
}

bool writeBytesToFile(const std::string &path, const void *data, std::size_t size, std::string &error)
{
    errno = 0;
    std::ofstream out(fs::u8path(path), std::ios::binary | std::ios::trunc);
    if (!out) {
        error = errno != 0 ? reasonOf(errno) : "cannot create the file";
        return false;
    }
    out.write(static_cast<const char *>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) {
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
