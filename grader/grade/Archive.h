// Reading a student's archive member by member (libarchive), in the grader's own process:
// each member's type, path and size come from the archive's headers, and only the members
// that can be assignment files are written out, each to a file of the grader's naming, so
// that no member's path decides where anything lands.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/Language.h"

struct ArchiveLimits
{
    std::uintmax_t m_MaxMemberBytes = 1 << 20;               // an assignment file is never larger
    std::uintmax_t m_MaxWrittenBytes = 16 << 20;             // all the members written out together
    std::uintmax_t m_MaxReadBytes = std::uintmax_t(1) << 30; // decompressed bytes read, skipped members' too
    std::size_t m_MaxMembers = 100000;                       // members listed
    std::size_t m_MaxSkipNotes = 40;                         // skipped members named one by one; then a count
};

// One member written out: its path in the archive (printable, '/' between folders) and
// the file it was written to.
struct ArchiveFile
{
    std::string m_Path;
    std::string m_Written;
};

struct ArchiveContents
{
    std::vector<ArchiveFile> m_Files;
    std::vector<std::string> m_Notes; // skipped members, budgets reached, damage, in the reader's language
    std::size_t m_Members = 0;        // members listed (folders included)
};

// The archive cannot be read at all; what() says why, in the language asked for.
class ArchiveUnreadable : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

// Why a member is not written out.
enum class MemberSkip {
    None,
    Folder, // silently: folders are only where files are
    Absolute,
    Outside, // a ".." in its path
    Link,
    ThroughLink, // under a path that a link of the archive names
    Special,     // a device, FIFO or socket
    MacMetadata, // "__MACOSX/", "._X"
    Hidden,      // in a folder whose name starts with '.'
    NotAssignment,
    TooLarge
};

// The note for a member skipped: "skipped {path}: why" in lang (link: ThroughLink's link).
std::string skippedNote(MemberSkip why, const std::string &path, Lang lang, const std::string &link = "");

// Whether a member's file name (the part after the last '/' or '\') is one to write out.
using WantedName = std::function<bool(const std::string &baseName)>;

// Reads a .zip or a .tar (plain, gzip, bzip2 or xz) and writes the regular members whose
// name is wanted and whose path stays inside the archive into outDir, at most
// limits.m_MaxMemberBytes each (counted while reading, whatever the header says). Skipped:
// folders (silently), absolute paths, paths with "..", links and members written through
// them, devices, FIFOs, members in hidden folders (".vs/", ".git/") and macOS's metadata
// ("__MACOSX/", "._X"); each with a note. Past a budget the rest is skipped, with a note.
// A member damaged part-way ends the reading with a note; the members before it count.
// Throws ArchiveUnreadable where the file is no such archive.
ArchiveContents readArchive(const std::string &archivePath, const std::string &outDir, const WantedName &wanted,
                            Lang lang, const ArchiveLimits &limits = {});

// bytes as text that prints as valid UTF-8: valid UTF-8 sequences kept, every other byte
// and every control character written as \xNN.
std::string printableName(const std::string &bytes);
