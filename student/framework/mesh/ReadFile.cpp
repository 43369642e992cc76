#include "mesh/ReadFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sys/stat.h>

#include "core/InputError.h"

namespace {

[[noreturn]] void failRead(const std::string &path, const char *what, int err)
{
    throw InputError(SourcePos{path, 0, 0}, std::string(what) + ": " + std::strerror(err));
}

// Closes the FILE on every way out of readWholeFile.
struct FileCloser
{
    std::FILE *f;
    ~FileCloser() { std::fclose(f); }
};

} // namespace

void checkInputFileSize(const std::string &path, std::uint64_t size)
{
    if (size > kMaxInputFileBytes)
        throw InputError(SourcePos{path, 0, 0}, "the file is too large: " + std::to_string(size) +
                                                    " bytes, more than the 2 GiB (" +
                                                    std::to_string(kMaxInputFileBytes) + " bytes) an input file may have");
}

std::string readWholeFile(const std::string &path)
{
    std::FILE *f = std::fopen(path.c_str(), "rb");
    if (!f)
        failRead(path, "cannot open the file", errno);
    FileCloser closer{f};

    // A folder opens too on Linux; only regular files (and pipes) are read.
    struct stat st;
    if (fstat(fileno(f), &st) != 0)
        failRead(path, "cannot read the file", errno);
    if (S_ISDIR(st.st_mode))
        failRead(path, "cannot read the file", EISDIR);

    // Read straight into the string when the size is known.
    std::string data;
    if (S_ISREG(st.st_mode))
        checkInputFileSize(path, static_cast<std::uint64_t>(st.st_size));
    if (S_ISREG(st.st_mode) && st.st_size > 0) {
        data.resize(static_cast<size_t>(st.st_size));
        data.resize(std::fread(&data[0], 1, data.size(), f));
    }
    // Whatever lies beyond that size (a file that grew, or one whose size is unknown).
    char buffer[1 << 16];
    size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) {
        data.append(buffer, n);
        checkInputFileSize(path, data.size());
    }
    if (std::ferror(f))
        failRead(path, "cannot read the file", errno != 0 ? errno : EIO);
    return data;
}
