#include "mesh/ReadFile.h"

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "core/InputError.h"
#include "core/Platform.h"

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string &path, const Text &message, const WordedValues &values = {})
{
    throw InputError(SourcePos{path, 0, 0}, message, values);
}

// What the lab's callers name the files they read, in Japanese too; any other name is
// shown as it is given.
Worded fileKindName(const std::string &what)
{
    static const Text kNames[] = {
        {"the file", "ファイル"},
        {"scene file", "シーンファイル"},
        {"texture image", "テクスチャ画像"},
    };
    for (const Text &name : kNames)
        if (what == name.m_En)
            return {name.m_En, name.m_Ja};
    return what;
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
        fail(path,
             {"the file is too large: {size} bytes, more than the 2 GiB ({limit} bytes) an input file may have",
              "ファイルが大きすぎます: {size} バイトあり、入力ファイルの上限 2 GiB ({limit} バイト) を超えています"},
             {{"size", std::to_string(size)}, {"limit", std::to_string(kMaxInputFileBytes)}});
}

std::string readWholeFile(const std::string &path, const std::string &whatEn)
{
    const fs::path file = platform::pathFromUtf8(path);
    const Worded what = fileKindName(whatEn);
    const Text cannotOpen = {"cannot open {what}: {reason}", "{what}を開けません: {reason}"};
    const Text cannotRead = {"cannot read {what}: {reason}", "{what}を読めません: {reason}"};

    // What the path names, asked of the file system rather than learnt from a failed
    // open: the systems word these cases differently (Windows refuses to open a
    // folder with "Permission denied"; Linux opens it and fails to read it).
    std::error_code error;
    const fs::file_status status = fs::status(file, error);
    if (status.type() == fs::file_type::not_found)
        fail(path, cannotOpen, {{"what", what}, {"reason", {"No such file or directory", "ファイルが見つかりません"}}});
    if (status.type() == fs::file_type::directory)
        fail(path, cannotOpen,
             {{"what", what}, {"reason", {"it is a folder, not a file", "ファイルではなくフォルダです"}}});
    std::uint64_t size = 0;
    const bool sizeKnown = status.type() == fs::file_type::regular;
    if (sizeKnown) {
        size = fs::file_size(file, error); // 64 bits on every system
        if (error)
            fail(path, cannotRead, {{"what", what}, {"reason", platform::errorText(error)}});
        checkInputFileSize(path, size);
    }

    errno = 0;
    std::FILE *f = platform::openFile(file, "rb");
    if (!f)
        fail(path, cannotOpen, {{"what", what}, {"reason", platform::errorText(errno != 0 ? errno : ENOENT)}});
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
        fail(path, cannotRead, {{"what", what}, {"reason", platform::errorText(errno != 0 ? errno : EIO)}});
    return data;
}
