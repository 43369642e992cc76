#include "mesh/ReadFile.h"

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "core/InputError.h"
#include "core/Platform.h"

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string &path, const std::string &message)
{
    throw InputError(SourcePos{path, 0, 0}, message);
}

// Closes the FILE on every way out of readWholeFile.
struct FileCloser
{
    std::FILE *m_File;
    ~FileCloser() { std::fclose(m_File); }
};

} // namespace

void checkInputFileSize(const std::string &path, std::uint64_t size)
{
    if (size > kMaxInputFileBytes)
        throw InputError(SourcePos{path, 0, 0},
                         "the file is too large: " + std::to_string(size) + " bytes, more than the 2 GiB (" +
                             std::to_string(kMaxInputFileBytes) + " bytes) an input file may have");
}

std::string readWholeFile(const std::string &path, const std::string &what)
{
    const fs::path file = platform::pathFromUtf8(path);

    // What the path names, asked of the file system rather than learnt from a failed
    // open: the systems word these cases differently (Windows refuses to open a
    // folder with "Permission denied"; Linux opens it and fails to read it).
    std::error_code error;
    const fs::file_status status = fs::status(file, error);
    if (status.type() == fs::file_type::not_found)
        fail(path, "cannot open " + what + ": No such file or directory");
    if (status.type() == fs::file_type::directory)
        fail(path, "cannot open " + what + ": it is a folder, not a file");
    std::uint64_t size = 0;
    const bool sizeKnown = status.type() == fs::file_type::regular;
    if (sizeKnown) {
        size = fs::file_size(file, error); // 64 bits on every system
        if (error)
            fail(path, "cannot read " + what + ": " + platform::errorText(error));
        checkInputFileSize(path, size);
    }

    errno = 0;
    std::FILE *f = platform::openFile(file, "rb");
    if (!f)
        fail(path, "cannot open " + what + ": " + platform::errorText(errno != 0 ? errno : ENOENT));
    FileCloser closer{f};

    // Read straight into the string when the size is known.
    std::string data;
    if (sizeKnown && size > 0) {
        data.resize(static_cast<std::size_t>(size));
        data.resize(std::fread(&data[0], 1, data.size(), f));
    }
    // Whatever lies beyond that size (a file that grew, or one whose size is unknown).
    char buffer[1 << 16];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) {
        data.append(buffer, n);
        checkInputFileSize(path, data.size());
    }
    if (std::ferror(f))
        fail(path, "cannot read " + what + ": " + platform::errorText(errno != 0 ? errno : EIO));
    return data;
}
