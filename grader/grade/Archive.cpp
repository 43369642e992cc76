#include "Archive.h"

#include <archive.h>
#include <archive_entry.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <locale.h>
#include <memory>
#include <set>

namespace fs = std::filesystem;

namespace {

using Skip = MemberSkip;

const MessageRow<Skip> kSkipTexts[] = {
    {Skip::Absolute, {"skipped {path}: an absolute path", "{path} は読み飛ばしました: 絶対パスです"}},
    {Skip::Outside, {"skipped {path}: outside the archive", "{path} は読み飛ばしました: アーカイブの外を指すパスです"}},
    {Skip::Link, {"skipped {path}: a link, not a file", "{path} は読み飛ばしました: ファイルではなくリンクです"}},
    {Skip::ThroughLink,
     {"skipped {path}: written through the link {link}",
      "{path} は読み飛ばしました: リンク {link} の先に書くものです"}},
    {Skip::Special,
     {"skipped {path}: not a regular file (a device or FIFO)",
      "{path} は読み飛ばしました: 通常のファイルではありません (デバイスや FIFO)"}},
    {Skip::MacMetadata,
     {"skipped {path}: macOS metadata, not an assignment file",
      "{path} は読み飛ばしました: macOS の付加情報で、課題のファイルではありません"}},
    {Skip::Hidden, {"skipped {path}: in a hidden folder", "{path} は読み飛ばしました: 隠しフォルダの中にあります"}},
    {Skip::NotAssignment,
     {"skipped {path}: not an assignment file", "{path} は読み飛ばしました: 課題のファイルではありません"}},
    {Skip::TooLarge, {"skipped {path}: larger than 1 MiB", "{path} は読み飛ばしました: 1 MiB を超えています"}},
};

// A member's path split at '/' and '\' (Windows tools write both), without "" and ".".
struct MemberPath
{
    std::vector<std::string> m_Parts;
    bool m_Absolute = false; // "/x", "C:x", "C:\x"
    bool m_Climbs = false;   // a ".." anywhere
};

MemberPath splitMemberPath(const std::string &raw)
{
    MemberPath p;
    p.m_Absolute = (!raw.empty() && (raw[0] == '/' || raw[0] == '\\')) ||
                   (raw.size() >= 2 && raw[1] == ':' && std::isalpha(static_cast<unsigned char>(raw[0])));
    std::string part;
    for (size_t i = 0; i <= raw.size(); i++) {
        if (i < raw.size() && raw[i] != '/' && raw[i] != '\\') {
            part += raw[i];
            continue;
        }
        if (part == "..")
            p.m_Climbs = true;
        else if (!part.empty() && part != ".")
            p.m_Parts.push_back(part);
        part.clear();
    }
    return p;
}

std::string joined(const std::vector<std::string> &parts, size_t count)
{
    std::string s;
    for (size_t i = 0; i < count && i < parts.size(); i++)
        s += (i ? "/" : "") + parts[i];
    return s;
}

// The length of the UTF-8 sequence at s[i], or 0 where it is not valid UTF-8.
size_t utf8Length(const std::string &s, size_t i)
{
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (n == 0 || i + n > s.size())
        return 0;
    unsigned long code = n == 1 ? c : c & (0x7F >> n);
    for (size_t k = 1; k < n; k++) {
        const unsigned char d = static_cast<unsigned char>(s[i + k]);
        if ((d & 0xC0) != 0x80)
            return 0;
        code = (code << 6) | (d & 0x3F);
    }
    static const unsigned long kMin[] = {0, 0, 0x80, 0x800, 0x10000};
    const bool surrogate = code >= 0xD800 && code <= 0xDFFF;
    return code < kMin[n] || code > 0x10FFFF || surrogate ? 0 : n;
}

[[noreturn]] void unreadable(archive *a, const std::string &path, Lang lang)
{
    const char *why = archive_error_string(a);
    throw ArchiveUnreadable(
        say({"{file} cannot be read as a .zip or .tar archive ({why}): hand in a .zip",
             "{file} は .zip や .tar のアーカイブとして読めません ({why}): .zip で提出してください"},
            lang, {{"file", printableName(fs::path(path).filename().string())}, {"why", why ? why : "?"}}));
}

using ArchivePtr = std::unique_ptr<archive, int (*)(archive *)>;

// Opens a zip or tar, plain or compressed by gzip, bzip2 or xz. No other format and no
// filter that runs an external program (libarchive's lrzip, lzop, grzip).
ArchivePtr openArchive(const std::string &path, Lang lang)
{
    ArchivePtr a(archive_read_new(), archive_read_free);
    archive_read_support_filter_gzip(a.get());
    archive_read_support_filter_bzip2(a.get());
    archive_read_support_filter_xz(a.get());
    archive_read_support_format_zip(a.get());
    archive_read_support_format_tar(a.get());
    if (archive_read_open_filename(a.get(), path.c_str(), 1 << 16) != ARCHIVE_OK)
        unreadable(a.get(), path, lang);
    return a;
}

// libarchive converts a zip's names flagged UTF-8 to the locale's character set, and the
// grader runs in the C locale, where Japanese names cannot be written: they would come back
// empty. While it lives, this thread's locale is C.UTF-8, in which they are kept as they are,
// as are the bytes of names without the flag (where C.UTF-8 is missing, nothing changes).
class Utf8Names
{
public:
    Utf8Names() : m_Locale(newlocale(LC_CTYPE_MASK, "C.UTF-8", locale_t(0)))
    {
        if (m_Locale != locale_t(0))
            m_Previous = uselocale(m_Locale);
    }
    ~Utf8Names()
    {
        if (m_Locale != locale_t(0)) {
            uselocale(m_Previous);
            freelocale(m_Locale);
        }
    }
    Utf8Names(const Utf8Names &) = delete;
    Utf8Names &operator=(const Utf8Names &) = delete;

private:
    locale_t m_Locale;
    locale_t m_Previous = locale_t(0);
};

class Reader
{
public:
    Reader(const std::string &path, const std::string &outDir, const WantedName &wanted, Lang lang,
           const ArchiveLimits &limits)
        : m_A(openArchive(path, lang)), m_Path(path), m_OutDir(outDir), m_Wanted(wanted), m_Lang(lang), m_Limits(limits)
    {}

    ArchiveContents read()
    {
        archive_entry *entry = nullptr;
        for (;;) {
            const int status = archive_read_next_header(m_A.get(), &entry);
            if (status == ARCHIVE_EOF)
                break;
            if (status < ARCHIVE_WARN && m_Out.m_Members == 0)
                unreadable(m_A.get(), m_Path, m_Lang); // not even one member: no archive of ours
            if (status < ARCHIVE_WARN) {
                damaged();
                break;
            }
            if (++m_Out.m_Members > m_Limits.m_MaxMembers) {
                note({"listed {count} members: the rest of the archive was not read",
                      "{count} 個のメンバーまで読みました: アーカイブの残りは読んでいません"},
                     {{"count", std::to_string(m_Limits.m_MaxMembers)}});
                break;
            }
            // What was read (decompressed) to reach this member, the members skipped included.
            if (std::uintmax_t(archive_filter_bytes(m_A.get(), 0)) > m_Limits.m_MaxReadBytes) {
                note({"read {mib} MiB of the archive: the rest was not read",
                      "アーカイブを {mib} MiB まで読みました: 残りは読んでいません"},
                     {{"mib", std::to_string(m_Limits.m_MaxReadBytes >> 20)}});
                break;
            }
            if (!member(entry))
                break;
        }
        if (m_MoreSkips > 0)
            note({"... and {count} more members skipped", "... ほか {count} 個のメンバーを読み飛ばしました"},
                 {{"count", std::to_string(m_MoreSkips)}});
        return std::move(m_Out);
    }

private:
    void note(const Text &text, const MessageValues &values) { m_Out.m_Notes.push_back(say(text, m_Lang, values)); }

    void damaged()
    {
        const char *why = archive_error_string(m_A.get());
        note({"the archive is damaged after {count} members ({why}): the rest was not read",
              "アーカイブが {count} 個目のメンバーの後で壊れています ({why}): 残りは読んでいません"},
             {{"count", std::to_string(m_Out.m_Members)}, {"why", why ? why : "?"}});
    }

    void skipped(Skip why, const std::string &path, const std::string &link = "")
    {
        if (why == Skip::Folder)
            return;
        if (m_SkipNotes++ >= m_Limits.m_MaxSkipNotes) {
            m_MoreSkips++;
            return;
        }
        m_Out.m_Notes.push_back(skippedNote(why, path, m_Lang, link));
    }

    Skip classify(archive_entry *entry, const MemberPath &p, std::string &link) const
    {
        const mode_t type = archive_entry_filetype(entry);
        if (p.m_Absolute)
            return Skip::Absolute;
        if (p.m_Climbs)
            return Skip::Outside;
        for (size_t n = 1; n < p.m_Parts.size(); n++)
            if (m_Links.count(joined(p.m_Parts, n))) {
                link = printableName(joined(p.m_Parts, n));
                return Skip::ThroughLink;
            }
        if (type == AE_IFLNK || archive_entry_hardlink(entry) != nullptr)
            return Skip::Link;
        if (type == AE_IFDIR)
            return Skip::Folder;
        if (type != AE_IFREG)
            return Skip::Special;
        if (p.m_Parts.empty())
            return Skip::NotAssignment;
        for (const std::string &part : p.m_Parts)
            if (part == "__MACOSX" || part.rfind("._", 0) == 0)
                return Skip::MacMetadata;
        if (!m_Wanted(p.m_Parts.back()))
            return Skip::NotAssignment;
        for (size_t n = 0; n + 1 < p.m_Parts.size(); n++)
            if (p.m_Parts[n][0] == '.')
                return Skip::Hidden;
        if (archive_entry_size_is_set(entry) && std::uintmax_t(archive_entry_size(entry)) > m_Limits.m_MaxMemberBytes)
            return Skip::TooLarge;
        return Skip::None;
    }

    // One member: skipped with a note or written out. False where the archive cannot be
    // read further.
    bool member(archive_entry *entry)
    {
        const char *raw = archive_entry_pathname(entry);
        if (raw == nullptr)
            raw = archive_entry_pathname_utf8(entry);
        const std::string rawPath = raw ? raw : "";
        const std::string shown = printableName(rawPath);
        const MemberPath p = splitMemberPath(rawPath);
        std::string link;
        const Skip why = classify(entry, p, link);
        if (archive_entry_filetype(entry) == AE_IFLNK || archive_entry_hardlink(entry) != nullptr)
            m_Links.insert(joined(p.m_Parts, p.m_Parts.size()));
        if (why != Skip::None) {
            skipped(why, shown, link);
            return true;
        }
        std::string data;
        const int status = readData(data);
        if (status <= ARCHIVE_FATAL) {
            damaged();
            return false;
        }
        if (status != ARCHIVE_OK) {
            const char *error = archive_error_string(m_A.get());
            note({"skipped {path}: it cannot be read ({why})", "{path} は読み飛ばしました: 読めません ({why})"},
                 {{"path", shown}, {"why", error ? error : "?"}});
            return true;
        }
        if (data.size() > m_Limits.m_MaxMemberBytes) {
            skipped(Skip::TooLarge, shown);
            return true;
        }
        if (m_Written + data.size() > m_Limits.m_MaxWrittenBytes) {
            note({"skipped {path}: the archive's budget of {mib} MiB written is used up",
                  "{path} は読み飛ばしました: 書き出す量の上限 {mib} MiB に達しました"},
                 {{"path", shown}, {"mib", std::to_string(m_Limits.m_MaxWrittenBytes >> 20)}});
            return true;
        }
        write(data, printableName(joined(p.m_Parts, p.m_Parts.size())), p.m_Parts.back());
        return true;
    }

    // The member's data, at most one byte past the per-member cap (so that a member larger
    // than its header says is seen to be). ARCHIVE_OK, or libarchive's status where it
    // cannot be read: ARCHIVE_FATAL where the archive cannot be read any further.
    int readData(std::string &data)
    {
        char buffer[1 << 16];
        for (;;) {
            const la_ssize_t n = archive_read_data(m_A.get(), buffer, sizeof buffer);
            if (n < 0)
                return int(n);
            if (n == 0)
                return ARCHIVE_OK;
            data.append(buffer, size_t(n));
            if (data.size() > m_Limits.m_MaxMemberBytes)
                return ARCHIVE_OK;
        }
    }

    void write(const std::string &data, const std::string &path, const std::string &baseName)
    {
        const fs::path dir = fs::path(m_OutDir) / std::to_string(m_Out.m_Files.size());
        fs::create_directories(dir);
        const fs::path file = dir / baseName;
        std::ofstream out(file, std::ios::binary);
        out.write(data.data(), std::streamsize(data.size()));
        out.close();
        if (!out)
            throw std::runtime_error("cannot write " + file.string());
        m_Written += data.size();
        m_Out.m_Files.push_back({path, file.string()});
    }

    ArchivePtr m_A;
    std::string m_Path;
    std::string m_OutDir;
    const WantedName &m_Wanted;
    Lang m_Lang;
    ArchiveLimits m_Limits;
    ArchiveContents m_Out;
    std::set<std::string> m_Links; // the links listed so far, by path
    std::uintmax_t m_Written = 0;
    std::size_t m_SkipNotes = 0, m_MoreSkips = 0;
};

} // namespace

std::string skippedNote(MemberSkip why, const std::string &path, Lang lang, const std::string &link)
{
    const MessageRow<Skip> *row = rowOf(kSkipTexts, why);
    return row ? say(row->m_Text, lang, {{"path", path}, {"link", link}}) : "";
}

std::string printableName(const std::string &bytes)
{
    std::string out;
    for (size_t i = 0; i < bytes.size();) {
        const unsigned char c = static_cast<unsigned char>(bytes[i]);
        const size_t n = utf8Length(bytes, i);
        if (n == 0 || c < 0x20 || c == 0x7F) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02X", c);
            out += hex;
            i++;
        } else {
            out.append(bytes, i, n);
            i += n;
        }
    }
    return out;
}

ArchiveContents readArchive(const std::string &archivePath, const std::string &outDir, const WantedName &wanted,
                            Lang lang, const ArchiveLimits &limits)
{
    const Utf8Names utf8;
    Reader reader(archivePath, outDir, wanted, lang, limits);
    return reader.read();
}
