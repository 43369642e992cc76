// The operating-system side of the lab (see Platform.h): Windows (MSVC or mingw-w64)
// under _WIN32, POSIX (Linux, macOS) otherwise. The only file that includes system
// headers.

#ifdef _WIN32
#ifndef _CRT_SECURE_NO_WARNINGS
#define _CRT_SECURE_NO_WARNINGS // _wgetenv: MSVC calls it unsafe; it is fine as used here
#endif
#ifndef WIN32_LEAN_AND_MEAN
#define WIN32_LEAN_AND_MEAN
#endif
#ifndef NOMINMAX
#define NOMINMAX // no min/max macros in the way of std::min and std::max
#endif
#endif

#include "core/Platform.h"

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>

#ifdef _WIN32
#include <windows.h>
#include <shellapi.h> // CommandLineToArgvW (shell32)
#include <fcntl.h>    // _O_WRONLY, ... for _wopen
#include <io.h>       // _isatty, _fileno, _wopen, _dup, _dup2
#include <process.h>  // _wspawnv, _getpid
#include <sys/stat.h> // _S_IREAD, _S_IWRITE
#else
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#if defined(__linux__)
#include <sys/mman.h>
#endif
extern char **environ; // the environment, handed on to programs that runProgram starts
#endif

namespace fs = std::filesystem;

namespace platform {

#ifdef _WIN32

namespace {

// UTF-8 to UTF-16; invalid bytes become U+FFFD.
std::wstring widen(const std::string &text)
{
    if (text.empty() || text.size() > static_cast<std::size_t>(INT_MAX))
        return std::wstring();
    const int length = static_cast<int>(text.size());
    const int wideLength = MultiByteToWideChar(CP_UTF8, 0, text.data(), length, nullptr, 0);
    if (wideLength <= 0)
        return std::wstring();
    std::wstring wide(static_cast<std::size_t>(wideLength), L'\0');
    MultiByteToWideChar(CP_UTF8, 0, text.data(), length, &wide[0], wideLength);
    return wide;
}

// UTF-16 to UTF-8; unpaired surrogates become U+FFFD.
std::string narrow(const std::wstring &wide)
{
    if (wide.empty() || wide.size() > static_cast<std::size_t>(INT_MAX))
        return std::string();
    const int length = static_cast<int>(wide.size());
    const int utf8Length = WideCharToMultiByte(CP_UTF8, 0, wide.data(), length, nullptr, 0, nullptr, nullptr);
    if (utf8Length <= 0)
        return std::string();
    std::string utf8(static_cast<std::size_t>(utf8Length), '\0');
    WideCharToMultiByte(CP_UTF8, 0, wide.data(), length, &utf8[0], utf8Length, nullptr, nullptr);
    return utf8;
}

// One argument as the C runtime's parser splits the command line again (the rules of
// CommandLineToArgvW): quoted when it holds a space, a tab or a quote, with the
// backslashes in front of a quote (or of the closing quote) doubled.
std::wstring quoteArgument(const std::wstring &argument)
{
    if (!argument.empty() && argument.find_first_of(L" \t\n\v\"") == std::wstring::npos)
        return argument;
    std::wstring quoted = L"\"";
    std::size_t backslashes = 0;
    for (const wchar_t c : argument) {
        if (c == L'\\') {
            ++backslashes;
            continue;
        }
        if (c == L'"')
            quoted.append(2 * backslashes + 1, L'\\');
        else
            quoted.append(backslashes, L'\\');
        backslashes = 0;
        quoted += c;
    }
    quoted.append(2 * backslashes, L'\\');
    quoted += L'"';
    return quoted;
}

} // namespace

bool stderrIsTerminal() { return _isatty(_fileno(stderr)) != 0; }

long processId() { return static_cast<long>(GetCurrentProcessId()); }

std::vector<std::string> utf8Arguments(int argc, char **argv)
{
    int count = 0;
    wchar_t **wide = CommandLineToArgvW(GetCommandLineW(), &count);
    if (wide == nullptr || count != argc) { // not what main was given: keep argv
        if (wide != nullptr)
            LocalFree(wide);
        return std::vector<std::string>(argv, argv + argc);
    }
    std::vector<std::string> arguments;
    arguments.reserve(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i)
        arguments.push_back(narrow(wide[i]));
    LocalFree(wide);
    return arguments;
}

namespace {

UINT g_ConsoleOutputCodePage = 0; // the console's own, put back at exit

void restoreConsoleOutputCodePage() { SetConsoleOutputCP(g_ConsoleOutputCodePage); }

} // namespace

void useUtf8Console()
{
    // The code page belongs to the console window, not to this program: the one it had
    // (932 on a Japanese Windows) is put back at exit, for the programs run after us.
    const UINT codePage = GetConsoleOutputCP(); // 0 without a console
    if (codePage == 0 || codePage == CP_UTF8 || g_ConsoleOutputCodePage != 0)
        return;
    if (SetConsoleOutputCP(CP_UTF8)) {
        g_ConsoleOutputCodePage = codePage;
        std::atexit(restoreConsoleOutputCodePage);
    }
}

std::optional<std::string> environmentVariable(const std::string &name)
{
    const wchar_t *value = _wgetenv(widen(name).c_str());
    if (value == nullptr)
        return std::nullopt;
    return narrow(value);
}

bool userInterfaceIsJapanese() { return PRIMARYLANGID(GetUserDefaultUILanguage()) == LANG_JAPANESE; }

bool setEnvironment(const std::string &name, const std::string *value)
{
    // An empty value removes the variable (so an empty one cannot be set on Windows).
    return _wputenv_s(widen(name).c_str(), value ? widen(*value).c_str() : L"") == 0;
}

int runProgram(const std::vector<std::string> &argv)
{
    if (argv.empty())
        return -1;
    std::vector<std::wstring> quoted;
    for (const std::string &argument : argv)
        quoted.push_back(quoteArgument(widen(argument)));
    std::vector<const wchar_t *> pointers;
    for (const std::wstring &argument : quoted)
        pointers.push_back(argument.c_str());
    pointers.push_back(nullptr);
    std::fflush(nullptr); // what we printed comes before what the program prints
    const intptr_t status = _wspawnv(_P_WAIT, widen(argv[0]).c_str(), pointers.data());
    // A crash ends the program with an exception code (0xC0000005, ...), not an exit status.
    if (status == -1 || (static_cast<std::uint32_t>(status) & 0xC0000000u) == 0xC0000000u)
        return -1;
    return static_cast<int>(status);
}

// The child inherits the C runtime's descriptors: stderr (2) points at the file while it
// starts, and back at our own after.
int runProgram(const std::vector<std::string> &argv, const fs::path &errorFile)
{
    const int file = _wopen(errorFile.c_str(), _O_WRONLY | _O_CREAT | _O_TRUNC | _O_BINARY, _S_IREAD | _S_IWRITE);
    if (file < 0)
        return -1;
    std::fflush(stderr);
    const int saved = _dup(2);
    _dup2(file, 2);
    _close(file);
    const int status = runProgram(argv);
    if (saved >= 0) {
        _dup2(saved, 2);
        _close(saved);
    }
    return status;
}

// The path's own UTF-16 name: no code page in between, and no exception for bytes
// that are not UTF-8 (std::filesystem::u8path would throw there).
fs::path pathFromUtf8(const std::string &utf8) { return fs::path(widen(utf8)); }

std::string pathToUtf8(const fs::path &path) { return narrow(path.generic_wstring()); }

std::FILE *openFile(const fs::path &path, const char *mode) { return _wfopen(path.c_str(), widen(mode).c_str()); }

std::string errorText(int errnoValue)
{
    char buffer[256];
    if (strerror_s(buffer, sizeof buffer, errnoValue) != 0)
        return "error " + std::to_string(errnoValue);
    return buffer;
}

bool fileSizeLimitAllows(std::uint64_t) { return true; }

void adviseHugePages(void *, std::size_t) {}

namespace {
int duplicateFd(int fd) { return _dup(fd); }
void moveFd(int from, int to) { _dup2(from, to); }
void closeFd(int fd) { _close(fd); }
int fdOf(std::FILE *f) { return _fileno(f); }
} // namespace

#else // POSIX

bool stderrIsTerminal() { return ::isatty(STDERR_FILENO) != 0; }

long processId() { return static_cast<long>(::getpid()); }

std::vector<std::string> utf8Arguments(int argc, char **argv) { return std::vector<std::string>(argv, argv + argc); }

void useUtf8Console() {}

std::optional<std::string> environmentVariable(const std::string &name)
{
    const char *value = std::getenv(name.c_str());
    if (value == nullptr)
        return std::nullopt;
    return std::string(value);
}

// Elsewhere the locale's variables say it (core/Language.cpp reads them).
bool userInterfaceIsJapanese() { return false; }

bool setEnvironment(const std::string &name, const std::string *value)
{
    return (value ? ::setenv(name.c_str(), value->c_str(), 1) : ::unsetenv(name.c_str())) == 0;
}

namespace {

// Starts argv (not empty) with the file actions given (nullptr: none) and waits for it.
int spawnAndWait(const std::vector<std::string> &argv, const posix_spawn_file_actions_t *actions)
{
    std::vector<char *> pointers;
    for (const std::string &argument : argv)
        pointers.push_back(const_cast<char *>(argument.c_str()));
    pointers.push_back(nullptr);
    std::fflush(nullptr); // what we printed comes before what the program prints
    pid_t pid = 0;
    if (posix_spawn(&pid, pointers[0], actions, nullptr, pointers.data(), environ) != 0)
        return -1;
    int status = 0;
    while (waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR)
            return -1;
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace

int runProgram(const std::vector<std::string> &argv) { return argv.empty() ? -1 : spawnAndWait(argv, nullptr); }

int runProgram(const std::vector<std::string> &argv, const fs::path &errorFile)
{
    if (argv.empty())
        return -1;
    // The child opens the file as its stderr before it runs (posix_spawn fails when it
    // cannot): nothing of ours changes.
    posix_spawn_file_actions_t actions;
    if (posix_spawn_file_actions_init(&actions) != 0)
        return -1;
    int status = -1;
    const int flags = O_WRONLY | O_CREAT | O_TRUNC;
    if (posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, errorFile.c_str(), flags, 0644) == 0)
        status = spawnAndWait(argv, &actions);
    posix_spawn_file_actions_destroy(&actions);
    return status;
}

// File names are bytes here (UTF-8 by convention, as on macOS and Linux): taken as they are.
fs::path pathFromUtf8(const std::string &utf8) { return fs::path(utf8); }

std::string pathToUtf8(const fs::path &path) { return path.generic_string(); }

std::FILE *openFile(const fs::path &path, const char *mode) { return std::fopen(path.c_str(), mode); }

std::string errorText(int errnoValue) { return std::strerror(errnoValue); }

bool fileSizeLimitAllows(std::uint64_t bytes)
{
    rlimit limit{};
    if (getrlimit(RLIMIT_FSIZE, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY)
        return true;
    return static_cast<std::uint64_t>(limit.rlim_cur) >= bytes;
}

void adviseHugePages(void *p, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, bytes, MADV_HUGEPAGE); // only a hint: ignoring a refusal is fine
#else
    (void)p;
    (void)bytes;
#endif
}

namespace {
int duplicateFd(int fd) { return ::dup(fd); }
void moveFd(int from, int to) { ::dup2(from, to); }
void closeFd(int fd) { ::close(fd); }
int fdOf(std::FILE *f) { return ::fileno(f); }
} // namespace

#endif

// --- The same everywhere ----------------------------------------------------------------

std::string errorText(const std::error_code &error)
{
    // On Windows std::filesystem reports system error codes (ERROR_ACCESS_DENIED, ...),
    // worded by the system in its own language; most have an errno equivalent.
    const std::error_condition condition = error.default_error_condition();
    if (condition.category() == std::generic_category())
        return errorText(condition.value());
    return error.message();
}

std::string capturedStdout(const std::function<void()> &run)
{
    // A file of this process's own in the temporary folder (std::tmpfile would put it
    // in the root of the drive on some Windows runtimes, where it may not write).
    static int count = 0;
    std::error_code error;
    const fs::path file = fs::temp_directory_path(error) /
                          pathFromUtf8("raylab-stdout-" + std::to_string(processId()) + "-" + std::to_string(++count));
    std::FILE *caught = error ? nullptr : openFile(file, "w+b");
    const int saved = caught ? duplicateFd(1) : -1;
    auto forget = [&] {
        std::fclose(caught);
        fs::remove(file, error);
    };
    if (saved < 0) {
        if (caught)
            forget();
        run();
        return "";
    }
    std::fflush(stdout);
    moveFd(fdOf(caught), 1);
    auto restore = [&] {
        std::fflush(stdout);
        moveFd(saved, 1);
        closeFd(saved);
    };
    try {
        run();
    } catch (...) {
        restore();
        forget();
        throw;
    }
    restore();
    std::rewind(caught);
    std::string text;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, caught)) > 0;)
        text.append(buffer, n);
    forget();
    return text;
}

} // namespace platform
