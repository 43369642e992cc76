// What differs between operating systems, in one place. Platform.cpp is the only file
// of the lab that includes an operating system's headers (<windows.h>, <unistd.h>, ...);
// everything else uses standard C++17 and these functions.
//
// Text is UTF-8 everywhere: file names, command-line arguments and environment
// variables come in and go out as UTF-8 std::string, also on Windows, where the
// system itself speaks UTF-16 (so 日本語/うさぎ.obj opens whatever the code page).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

namespace platform {

// --- The program and its surroundings ---------------------------------------------------

// Whether stderr is a terminal (a console window), where progress may be shown.
bool stderrIsTerminal();

// This process's id (for names of temporary files that no other process uses).
long processId();

// The command-line arguments as UTF-8 (on Windows from the UTF-16 command line, since
// argv there is in the ANSI code page); argv[0] first.
std::vector<std::string> utf8Arguments(int argc, char **argv);

// Makes the console show UTF-8 output correctly (Windows: its output code page is
// UTF-8 until the program exits); does nothing elsewhere.
void useUtf8Console();

// The value of an environment variable as UTF-8, or nothing when it is not set.
std::optional<std::string> environmentVariable(const std::string &name);

// Whether the user's display language is Japanese, where the system says so apart from the
// locale's environment variables (Windows); false elsewhere.
bool userInterfaceIsJapanese();

// Sets an environment variable of this process (value != nullptr) or removes it
// (value == nullptr). Returns false when that failed.
bool setEnvironment(const std::string &name, const std::string *value);

// Runs a program (argv[0] is its path; the PATH is not searched), waits for it and
// returns its exit status; -1 when it could not be started or did not exit normally
// (killed by a signal, crashed).
int runProgram(const std::vector<std::string> &argv);

// The same, with the program's stderr written to the file errorFile (created or
// truncated) instead of this process's: for a message to be shown elsewhere. -1 also
// when errorFile cannot be created.
int runProgram(const std::vector<std::string> &argv, const std::filesystem::path &errorFile);

// --- Files --------------------------------------------------------------------------

// A path from UTF-8 text (std::filesystem::path(std::string) would read the text in
// the ANSI code page on Windows). Never throws: on Windows bytes that are not UTF-8
// become U+FFFD (and then name no file); elsewhere names are bytes, taken as they are.
std::filesystem::path pathFromUtf8(const std::string &utf8);

// A path as UTF-8 text, with '/' between folders on every platform (so that messages
// show paths one way).
std::string pathToUtf8(const std::filesystem::path &path);

// std::fopen for any path, whatever characters its name holds (_wfopen on Windows).
// Returns nullptr and sets errno on failure, as std::fopen does.
std::FILE *openFile(const std::filesystem::path &path, const char *mode);

// The C library's text for an errno value ("No such file or directory").
std::string errorText(int errnoValue);

// The text for an error from std::filesystem: the C library's text when the error has
// an errno equivalent (the same words on every platform), else the system's own.
std::string errorText(const std::error_code &error);

// Whether this process may create a file of the given size: false only where a limit
// on file sizes (POSIX RLIMIT_FSIZE, `ulimit -f`) is lower; true where there is no
// such limit (Windows).
bool fileSizeLimitAllows(std::uint64_t bytes);

// Runs run() with this process's standard output (file descriptor 1, where printf,
// std::cout and libraries alike write) going to a temporary file, and returns what was
// written there (the file is then removed). Output of other threads meanwhile is
// caught too. If no temporary file can be made, run() writes to the standard output
// as usual and "" comes back.
std::string capturedStdout(const std::function<void()> &run);

// --- Memory ---------------------------------------------------------------------------

// Offers [p, p + bytes) to the system as huge pages where it takes such a hint (Linux
// madvise); only a hint, so nothing happens elsewhere or when it is refused.
void adviseHugePages(void *p, std::size_t bytes);

} // namespace platform
