#include "mesh/ReadFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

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

std::string readWholeFile(const std::string &path)
{
    std::FILE *f = std::fopen(path.c_str(), "rb");
    if (!f)
        failRead(path, "cannot open the file", errno);
    FileCloser closer{f};

    // The size is only a hint for the first allocation; reading goes on to the real end.
    std::string data;
    if (std::fseek(f, 0, SEEK_END) == 0) {
        long size = std::ftell(f);
        if (size > 0)
            data.reserve(static_cast<size_t>(size));
        std::fseek(f, 0, SEEK_SET);
    }

    char buffer[1 << 16];
    size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0)
        data.append(buffer, n);
    if (std::ferror(f))
        failRead(path, "cannot read the file", errno != 0 ? errno : EIO);
    return data;
}
