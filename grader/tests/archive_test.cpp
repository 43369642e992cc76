// What the grader takes from an archive (grader/grade/Archive.h, Submission.h): archives
// written here, with libarchive's writer, the way students' own tools write their members
// and names, and the odd and hostile ones, each built at test time. Each case states what
// is taken and which notes appear.
#include <gtest/gtest.h>

#include <archive.h>
#include <archive_entry.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "Archive.h"
#include "Submission.h"

namespace fs = std::filesystem;

namespace {

struct Member
{
    std::string m_Path;         // the bytes the archive holds as its name
    std::string m_Data;         // a regular file's contents
    unsigned m_Type = AE_IFREG; // AE_IFREG, AE_IFDIR, AE_IFLNK, AE_IFIFO
    std::string m_Link;         // a symbolic link's target
    std::uintmax_t m_Zeros = 0; // instead of m_Data: this many zero bytes, written in pieces
};

Member file(const std::string &path, const std::string &data) { return {path, data, AE_IFREG, "", 0}; }
Member folder(const std::string &path) { return {path, "", AE_IFDIR, "", 0}; }
Member fifo(const std::string &path) { return {path, "", AE_IFIFO, "", 0}; }
Member symlink(const std::string &path, const std::string &target) { return {path, "", AE_IFLNK, target}; }
Member zeros(const std::string &path, std::uintmax_t count) { return {path, "", AE_IFREG, "", count}; }

enum class Kind { Zip, Tar, TarGz };

void writeMember(archive *a, const Member &m, bool utf8Names)
{
    archive_entry *e = archive_entry_new();
    if (utf8Names)
        archive_entry_set_pathname_utf8(e, m.m_Path.c_str());
    else
        archive_entry_set_pathname(e, m.m_Path.c_str());
    archive_entry_set_filetype(e, m.m_Type);
    archive_entry_set_perm(e, m.m_Type == AE_IFDIR ? 0755 : 0644);
    archive_entry_set_mtime(e, 1700000000, 0);
    if (m.m_Type == AE_IFLNK)
        archive_entry_set_symlink(e, m.m_Link.c_str());
    const std::uintmax_t size = m.m_Type != AE_IFREG ? 0 : m.m_Zeros ? m.m_Zeros : m.m_Data.size();
    archive_entry_set_size(e, la_int64_t(size));
    ASSERT_EQ(archive_write_header(a, e), ARCHIVE_OK) << archive_error_string(a);
    if (m.m_Zeros) {
        const std::string piece(1 << 20, '\0');
        for (std::uintmax_t left = m.m_Zeros; left > 0;) {
            const size_t n = size_t(std::min<std::uintmax_t>(left, piece.size()));
            ASSERT_EQ(archive_write_data(a, piece.data(), n), la_ssize_t(n));
            left -= n;
        }
    } else if (!m.m_Data.empty()) {
        ASSERT_EQ(archive_write_data(a, m.m_Data.data(), m.m_Data.size()), la_ssize_t(m.m_Data.size()));
    }
    archive_entry_free(e);
}

// Names are written as the bytes given, without the zip's UTF-8 flag (this process runs
// in the C locale), as Windows' own zip writers do; with utf8Names, in UTF-8 with the flag.
void writeArchive(const fs::path &path, Kind kind, const std::vector<Member> &members, bool utf8Names = false)
{
    archive *a = archive_write_new();
    if (kind == Kind::Zip) {
        archive_write_set_format_zip(a);
        archive_write_set_options(a, "zip:compression-level=1"); // 200 MB of zeros deflate quickly
        if (utf8Names) {
            ASSERT_EQ(archive_write_set_options(a, "zip:hdrcharset=UTF-8"), ARCHIVE_OK) << archive_error_string(a);
        }
    } else {
        archive_write_set_format_pax_restricted(a);
        if (kind == Kind::TarGz)
            archive_write_add_filter_gzip(a);
    }
    ASSERT_EQ(archive_write_open_filename(a, path.c_str()), ARCHIVE_OK) << archive_error_string(a);
    for (const Member &m : members)
        writeMember(a, m, utf8Names);
    ASSERT_EQ(archive_write_close(a), ARCHIVE_OK) << archive_error_string(a);
    archive_write_free(a);
}

std::string readFile(const fs::path &path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

bool isAssignmentName(const std::string &name)
{
    return name == "TriangleMesh.cpp" || name == "MeshLoader.cpp" || name == "Triangle.cpp";
}

std::string joinedNotes(const std::vector<std::string> &notes)
{
    std::string s;
    for (const std::string &n : notes)
        s += "  " + n + "\n";
    return s;
}

// The contents of the three files, each telling which copy it is.
const std::string kMesh = "// the student's TriangleMesh.cpp\n";
const std::string kLoader = "// the student's MeshLoader.cpp\n";
const std::string kTriangle = "// the student's Triangle.cpp\n";

class ArchiveTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_Dir = fs::temp_directory_path() / ("raylab-archive-test-" + std::to_string(getpid()) + "-" + info->name());
        fs::remove_all(m_Dir);
        fs::create_directories(m_Dir / "in");
    }
    void TearDown() override { fs::remove_all(m_Dir); }

    // The archive at in/<name>, read into out/ with the grader's choice of names.
    ArchiveContents read(const std::string &name, Kind kind, const std::vector<Member> &members,
                         const ArchiveLimits &limits = {})
    {
        writeArchive(m_Dir / "in" / name, kind, members);
        return readArchive((m_Dir / "in" / name).string(), (m_Dir / "out").string(), isAssignmentName, Lang::En,
                           limits);
    }

    // The submission at path collected as the grader does.
    Submission collect(const fs::path &path, Lang lang = Lang::En)
    {
        return collectSubmission(path.string(), (m_Dir / "work").string(), (m_Dir / "src").string(),
                                 RAYLAB_SKELETON_DIR, lang);
    }

    fs::path m_Dir;
};

// The paths of the members written out, in the archive's order.
std::vector<std::string> paths(const ArchiveContents &c)
{
    std::vector<std::string> p;
    for (const ArchiveFile &f : c.m_Files)
        p.push_back(f.m_Path);
    return p;
}

using Paths = std::vector<std::string>;

// Windows Explorer's "Send to > Compressed (zipped) folder" on the project folder: one top
// folder, '/' between folders, names in the system's OEM code page (CP932 on Japanese
// Windows) without the UTF-8 flag, as Windows' built-in zip has long written them (the
// CP932 case is NamesThatAreNotUtf8PrintValidly). Written here without folder members:
// whether a tool writes them does not matter, they are skipped silently (the 7-Zip case).
// The whole handout folder, built by
// Visual Studio: its 200 MB IntelliSense database in .vs/ (zeros here: they deflate to
// about 200 KB), build/, and the framework's own Triangle.cpp deeper down.
TEST_F(ArchiveTest, WindowsExplorerProjectZipGivesTheAssignmentFolder)
{
    writeArchive(m_Dir / "in" / "alice.zip", Kind::Zip,
                 {file("raylab-handout/CMakeLists.txt", "project(raylab)\n"),
                  zeros("raylab-handout/.vs/raylab-handout/v17/Browse.VC.db", 200u << 20),
                  file("raylab-handout/build/release/CMakeCache.txt", "CMAKE_BUILD_TYPE:STRING=Release\n"),
                  file("raylab-handout/student/framework/geometry/Triangle.cpp", "// the framework's\n"),
                  file("raylab-handout/student/assignment/TriangleMesh.cpp", kMesh),
                  file("raylab-handout/student/assignment/MeshLoader.cpp", kLoader),
                  file("raylab-handout/student/assignment/Triangle.cpp", kTriangle)});
    const Submission sub = collect(m_Dir / "in" / "alice.zip");
    EXPECT_EQ(sub.m_Unusable, "");
    EXPECT_EQ(sub.m_Name, "alice");
    ASSERT_EQ(sub.m_Files.size(), 3u);
    EXPECT_EQ(sub.m_Files[0].m_Source, "raylab-handout/student/assignment/TriangleMesh.cpp");
    EXPECT_EQ(sub.m_Files[1].m_Source, "raylab-handout/student/assignment/MeshLoader.cpp");
    EXPECT_EQ(sub.m_Files[2].m_Source, "raylab-handout/student/assignment/Triangle.cpp");
    // The shallower of the two Triangle.cpp wins, as for a folder.
    EXPECT_EQ(sub.m_Files[2].m_Note, "2 copies found; took raylab-handout/student/assignment/Triangle.cpp");
    EXPECT_EQ(readFile(m_Dir / "src" / "TriangleMesh.cpp"), kMesh);
    EXPECT_EQ(readFile(m_Dir / "src" / "MeshLoader.cpp"), kLoader);
    EXPECT_EQ(readFile(m_Dir / "src" / "Triangle.cpp"), kTriangle);
    const std::vector<std::string> expected = {
        "skipped raylab-handout/CMakeLists.txt: not an assignment file",
        "skipped raylab-handout/.vs/raylab-handout/v17/Browse.VC.db: not an assignment file",
        "skipped raylab-handout/build/release/CMakeCache.txt: not an assignment file"};
    EXPECT_EQ(sub.m_Notes, expected);
}

// The same notes in Japanese.
TEST_F(ArchiveTest, NotesAreInTheGradingsLanguage)
{
    writeArchive(m_Dir / "in" / "a.zip", Kind::Zip, {file("p/TriangleMesh.cpp", kMesh), file("p/memo.txt", "x")});
    const Submission sub = collect(m_Dir / "in" / "a.zip", Lang::Ja);
    EXPECT_EQ(sub.m_Notes, std::vector<std::string>{"p/memo.txt は読み飛ばしました: 課題のファイルではありません"});
    EXPECT_EQ(sub.m_Files[1].m_Note, "提出なし: 配布版の MeshLoader.cpp を使いました");
}

// PowerShell 5.1's Compress-Archive (.NET Framework's ZipArchive): '\' between folders.
TEST_F(ArchiveTest, PowerShellBackslashNamesAreFolders)
{
    const ArchiveContents c =
        read("ps.zip", Kind::Zip,
             {file("proj\\assignment\\TriangleMesh.cpp", kMesh), file("proj\\assignment\\MeshLoader.cpp", kLoader),
              file("proj\\.vs\\slnx.sqlite", "SQLite format 3")});
    EXPECT_EQ(paths(c), (Paths{"proj/assignment/TriangleMesh.cpp", "proj/assignment/MeshLoader.cpp"}));
    // libarchive's zip reader turns them to '/' itself; tar's '\' the grader reads so (below).
    EXPECT_EQ(c.m_Notes, std::vector<std::string>{"skipped proj/.vs/slnx.sqlite: not an assignment file"});
    EXPECT_EQ(readFile(c.m_Files[0].m_Written), kMesh);
    EXPECT_EQ(fs::path(c.m_Files[0].m_Written).filename(), "TriangleMesh.cpp");
}

// macOS Finder's "Compress": folder members, .DS_Store, and for each file an AppleDouble
// "._name" under __MACOSX/ (its resource fork and attributes; magic 00 05 16 07).
TEST_F(ArchiveTest, MacFinderMetadataIsSkipped)
{
    const std::string appleDouble("\x00\x05\x16\x07\x00\x02\x00\x00", 8);
    const ArchiveContents c =
        read("mac.zip", Kind::Zip,
             {folder("proj/"), file("proj/TriangleMesh.cpp", kMesh), file("proj/.DS_Store", "Bud1"),
              folder("__MACOSX/"), folder("__MACOSX/proj/"), file("__MACOSX/proj/._TriangleMesh.cpp", appleDouble)});
    EXPECT_EQ(paths(c), Paths{"proj/TriangleMesh.cpp"});
    EXPECT_EQ(c.m_Notes, (std::vector<std::string>{
                             "skipped proj/.DS_Store: not an assignment file",
                             "skipped __MACOSX/proj/._TriangleMesh.cpp: macOS metadata, not an assignment file"}));
    EXPECT_EQ(c.m_Members, 6u);
}

// 7-Zip: a member for every folder, then the files.
TEST_F(ArchiveTest, SevenZipFolderMembersAreSilent)
{
    const ArchiveContents c = read("7z.zip", Kind::Zip,
                                   {folder("kadai/"), folder("kadai/src/"), file("kadai/src/Triangle.cpp", kTriangle),
                                    file("kadai/src/MeshLoader.cpp", kLoader)});
    EXPECT_EQ(paths(c), (Paths{"kadai/src/Triangle.cpp", "kadai/src/MeshLoader.cpp"}));
    EXPECT_TRUE(c.m_Notes.empty()) << joinedNotes(c.m_Notes);
}

// 7-Zip and Info-ZIP write names that are not ASCII in UTF-8 with the zip's UTF-8 flag:
// they are shown as they are (read in the grader's C locale, libarchive would give them
// back empty: Archive.cpp reads in C.UTF-8).
TEST_F(ArchiveTest, Utf8FlaggedNamesStayAsTheyAre)
{
    writeArchive(m_Dir / "in" / "jp.zip", Kind::Zip, {file("課題/TriangleMesh.cpp", kMesh), file("課題/メモ.txt", "")},
                 true);
    const ArchiveContents c =
        readArchive((m_Dir / "in" / "jp.zip").string(), (m_Dir / "out").string(), isAssignmentName, Lang::En);
    EXPECT_EQ(paths(c), Paths{"課題/TriangleMesh.cpp"});
    EXPECT_EQ(c.m_Notes, std::vector<std::string>{"skipped 課題/メモ.txt: not an assignment file"});
}

// Copies in hidden folders (a .git checkout, an editor's backup) are not the student's
// hand-in, as in a folder submission.
TEST_F(ArchiveTest, CopiesInHiddenFoldersAreSkipped)
{
    const ArchiveContents c = read("hidden.zip", Kind::Zip,
                                   {file("proj/.git/TriangleMesh.cpp", "old"), file(".backup/Triangle.cpp", "old"),
                                    file("proj/Triangle.cpp", kTriangle)});
    EXPECT_EQ(paths(c), Paths{"proj/Triangle.cpp"});
    EXPECT_EQ(c.m_Notes, (std::vector<std::string>{"skipped proj/.git/TriangleMesh.cpp: in a hidden folder",
                                                   "skipped .backup/Triangle.cpp: in a hidden folder"}));
}

// Skipping a member of a compressed tar means inflating it: past the budget of bytes read
// the rest is not read. Here 1 MiB: a 2 MiB member, then the assignment file.
TEST_F(ArchiveTest, ReadBudgetStopsACompressedTar)
{
    ArchiveLimits limits;
    limits.m_MaxReadBytes = 1 << 20;
    const ArchiveContents c =
        read("zeros.tgz", Kind::TarGz, {zeros("proj/build/app.pdb", 2u << 20), file("proj/TriangleMesh.cpp", kMesh)},
             limits);
    EXPECT_TRUE(c.m_Files.empty());
    EXPECT_EQ(c.m_Notes, (std::vector<std::string>{"skipped proj/build/app.pdb: not an assignment file",
                                                   "read 1 MiB of the archive: the rest was not read"}));
}

// `tar czf proj.tgz .` names every member from "./". A tar keeps a '\' in a name as it is
// (bsdtar on Windows can write one): it separates folders too.
TEST_F(ArchiveTest, TarDotSlashPrefixIsDropped)
{
    const ArchiveContents c = read("proj.tgz", Kind::TarGz,
                                   {folder("./"), folder("./proj/"), file("./proj/TriangleMesh.cpp", kMesh),
                                    file("./proj/Triangle.cpp", kTriangle), file(".\\proj\\MeshLoader.cpp", kLoader),
                                    file("..\\MeshLoader.cpp", kLoader)});
    EXPECT_EQ(paths(c), (Paths{"proj/TriangleMesh.cpp", "proj/Triangle.cpp", "proj/MeshLoader.cpp"}));
    EXPECT_EQ(c.m_Notes, std::vector<std::string>{"skipped ..\\MeshLoader.cpp: outside the archive"});
    EXPECT_EQ(readFile(c.m_Files[1].m_Written), kTriangle);
}

// A Japanese Windows zip: a folder named 課題 in CP932 (89 DB 91 E8) without the UTF-8
// flag. The note shows the bytes that are not UTF-8 as \xNN: 89 alone is not UTF-8; DB 91
// happens to be a valid two-byte sequence (U+06D1) and stays; E8 would start a three-byte
// sequence, but '/' follows.
TEST_F(ArchiveTest, NamesThatAreNotUtf8PrintValidly)
{
    const ArchiveContents c = read(
        "jp.zip", Kind::Zip, {file("\x89\xDB\x91\xE8/TriangleMesh.cpp", kMesh), file("\x89\xDB\x91\xE8/a.txt", "")});
    EXPECT_EQ(paths(c), Paths{"\\x89\xDB\x91\\xE8/TriangleMesh.cpp"});
    EXPECT_EQ(c.m_Notes, std::vector<std::string>{"skipped \\x89\xDB\x91\\xE8/a.txt: not an assignment file"});
}

TEST_F(ArchiveTest, PrintableNameEscapesWhatIsNotUtf8)
{
    EXPECT_EQ(printableName("a\xFF"
                            "b"),
              "a\\xFFb");
    EXPECT_EQ(printableName("課題/TriangleMesh.cpp"), "課題/TriangleMesh.cpp"); // valid UTF-8 stays
    EXPECT_EQ(printableName("\x1B[2J"), "\\x1B[2J");                            // a terminal's escape
    EXPECT_EQ(printableName("\xC0\xAF"), "\\xC0\\xAF");                         // an overlong '/'
    EXPECT_EQ(printableName("\xED\xA0\x80"), "\\xED\\xA0\\x80");                // a UTF-16 surrogate
    EXPECT_EQ(printableName("\xE8\xAA"), "\\xE8\\xAA");                         // cut short
}

// Paths that leave the archive's folder, or start at the root, are never written, and
// nothing lands outside out/.
TEST_F(ArchiveTest, PathsOutsideTheArchiveAreSkipped)
{
    const ArchiveContents c = read("evil.zip", Kind::Zip,
                                   {file("../../TriangleMesh.cpp", kMesh), file("proj/../../Triangle.cpp", kTriangle),
                                    file("/tmp/TriangleMesh.cpp", kMesh), file("C:\\Users\\a\\Triangle.cpp", kTriangle),
                                    file("proj/MeshLoader.cpp", kLoader)});
    EXPECT_EQ(paths(c), Paths{"proj/MeshLoader.cpp"});
    EXPECT_EQ(c.m_Notes, (std::vector<std::string>{"skipped ../../TriangleMesh.cpp: outside the archive",
                                                   "skipped proj/../../Triangle.cpp: outside the archive",
                                                   "skipped /tmp/TriangleMesh.cpp: an absolute path",
                                                   "skipped C:/Users/a/Triangle.cpp: an absolute path"}));
    EXPECT_FALSE(fs::exists(m_Dir / "TriangleMesh.cpp"));
    EXPECT_FALSE(fs::exists(m_Dir.parent_path() / "Triangle.cpp"));
}

// A tar that makes a link to a folder outside and then a member through it (the classic
// way out of `tar x`): neither is taken, nothing is written, and nothing is left to grade.
TEST_F(ArchiveTest, LinkAndMemberThroughItAreSkipped)
{
    const fs::path outside = m_Dir / "outside";
    writeArchive(m_Dir / "in" / "link.tar", Kind::Tar,
                 {symlink("proj", outside.string()), file("proj/TriangleMesh.cpp", kMesh),
                  symlink("Triangle.cpp", "/etc/passwd"), fifo("MeshLoader.cpp")});
    const Submission sub = collect(m_Dir / "in" / "link.tar");
    EXPECT_EQ(sub.m_Notes, (std::vector<std::string>{"skipped proj: a link, not a file",
                                                     "skipped proj/TriangleMesh.cpp: written through the link proj",
                                                     "skipped Triangle.cpp: a link, not a file",
                                                     "skipped MeshLoader.cpp: not a regular file (a device or FIFO)"}));
    EXPECT_EQ(sub.m_Unusable, "no assignment file in link.tar: hand in TriangleMesh.cpp, MeshLoader.cpp and "
                              "Triangle.cpp");
    EXPECT_TRUE(sub.m_Files.empty());
    EXPECT_FALSE(fs::exists(outside));
}

// A member over 1 MiB by its header is not read at all.
TEST_F(ArchiveTest, MemberLargerThan1MiBIsSkipped)
{
    const ArchiveContents c =
        read("big.zip", Kind::Zip, {zeros("p/TriangleMesh.cpp", (1u << 20) + 1), file("p/Triangle.cpp", kTriangle)});
    EXPECT_EQ(paths(c), Paths{"p/Triangle.cpp"});
    EXPECT_EQ(c.m_Notes, std::vector<std::string>{"skipped p/TriangleMesh.cpp: larger than 1 MiB"});
}

// A zip bomb: the member says it holds 100 bytes (in its local header, its data descriptor
// and the central directory) and inflates to 8 MiB. The bytes are counted as they are read:
// reading stops one byte past 1 MiB and nothing is written.
TEST_F(ArchiveTest, ZipBombIsCutAtTheMemberCap)
{
    const fs::path bomb = m_Dir / "in" / "bomb.zip";
    writeArchive(bomb, Kind::Zip, {zeros("TriangleMesh.cpp", 8u << 20), file("Triangle.cpp", kTriangle)});
    std::string bytes = readFile(bomb);
    const std::string size(std::string("\x00\x00\x80\x00", 4)), small(std::string("\x64\x00\x00\x00", 4));
    int patched = 0;
    for (size_t at = 0; (at = bytes.find(size, at)) != std::string::npos; at += 4, patched++)
        bytes.replace(at, 4, small);
    ASSERT_GE(patched, 2) << "the writer's size fields were not found";
    std::ofstream(bomb, std::ios::binary) << bytes;
    const ArchiveContents c = readArchive(bomb.string(), (m_Dir / "out").string(), isAssignmentName, Lang::En);
    EXPECT_EQ(paths(c), Paths{"Triangle.cpp"});
    EXPECT_EQ(c.m_Notes, std::vector<std::string>{"skipped TriangleMesh.cpp: larger than 1 MiB"});
    EXPECT_FALSE(fs::exists(m_Dir / "out" / "0" / "TriangleMesh.cpp"));
}

// 20 copies of 1,000,000 bytes: 16 fit in the 16 MiB (16,777,216 bytes) written; the
// other 4 are skipped with a note each.
TEST_F(ArchiveTest, WrittenBudgetKeepsWhatFits)
{
    std::vector<Member> members;
    for (int i = 0; i < 20; i++)
        members.push_back(file("copy" + std::to_string(100 + i) + "/TriangleMesh.cpp", std::string(1000000, 'x')));
    const ArchiveContents c = read("copies.zip", Kind::Zip, members);
    ASSERT_EQ(c.m_Files.size(), 16u);
    EXPECT_EQ(c.m_Files.back().m_Path, "copy115/TriangleMesh.cpp");
    ASSERT_EQ(c.m_Notes.size(), 4u);
    EXPECT_EQ(c.m_Notes[0], "skipped copy116/TriangleMesh.cpp: the archive's budget of 16 MiB written is used up");
}

// Past the count of members listed, the rest of the archive is not read; past the count
// of skipped members named, one note counts the others.
TEST_F(ArchiveTest, ListingAndNotesStopAtTheirCounts)
{
    std::vector<Member> members;
    for (int i = 0; i < 8; i++)
        members.push_back(file("junk" + std::to_string(i) + ".o", "obj"));
    members.push_back(file("TriangleMesh.cpp", kMesh)); // the 9th: past a listing of 5
    ArchiveLimits limits;
    limits.m_MaxMembers = 5;
    limits.m_MaxSkipNotes = 2;
    const ArchiveContents c = read("many.tar", Kind::Tar, members, limits);
    EXPECT_TRUE(c.m_Files.empty());
    EXPECT_EQ(c.m_Notes, (std::vector<std::string>{"skipped junk0.o: not an assignment file",
                                                   "skipped junk1.o: not an assignment file",
                                                   "listed 5 members: the rest of the archive was not read",
                                                   "... and 3 more members skipped"}));
}

// A gzip stream cut short after the first member: that member counts, the damage is a note.
TEST_F(ArchiveTest, DamagedArchiveKeepsTheMembersBeforeTheDamage)
{
    const fs::path tgz = m_Dir / "in" / "cut.tar.gz";
    std::string noise; // letters from a linear congruential generator: gzip cannot shrink them much
    for (unsigned x = 1, i = 0; i < 300000; i++)
        noise += char('a' + ((x = x * 1103515245u + 12345u) >> 16) % 26);
    writeArchive(tgz, Kind::TarGz, {file("TriangleMesh.cpp", kMesh), file("notes.txt", noise)});
    const std::string bytes = readFile(tgz);
    std::ofstream(tgz, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    const ArchiveContents c = readArchive(tgz.string(), (m_Dir / "out").string(), isAssignmentName, Lang::En);
    EXPECT_EQ(paths(c), Paths{"TriangleMesh.cpp"});
    ASSERT_FALSE(c.m_Notes.empty());
    EXPECT_EQ(c.m_Notes.back().rfind("the archive is damaged after 2 members (", 0), 0u) << joinedNotes(c.m_Notes);
}

// What cannot be graded at all says why, and nothing is taken.
TEST_F(ArchiveTest, UnreadableArchiveIsUnusable)
{
    std::ofstream(m_Dir / "in" / "bob.zip", std::ios::binary) << "PK\x03\x04 this is not a zip at all";
    const Submission sub = collect(m_Dir / "in" / "bob.zip");
    EXPECT_EQ(sub.m_Unusable.rfind("bob.zip cannot be read as a .zip or .tar archive (", 0), 0u) << sub.m_Unusable;
    EXPECT_NE(sub.m_Unusable.find("): hand in a .zip"), std::string::npos) << sub.m_Unusable;
    EXPECT_TRUE(sub.m_Files.empty());
    const Submission ja = collect(m_Dir / "in" / "bob.zip", Lang::Ja);
    EXPECT_EQ(ja.m_Unusable.rfind("bob.zip は .zip や .tar のアーカイブとして読めません (", 0), 0u) << ja.m_Unusable;
}

TEST_F(ArchiveTest, RarIsNotASupportedArchive)
{
    std::ofstream(m_Dir / "in" / "carol.rar", std::ios::binary) << std::string("Rar!\x1A\x07\x01\x00", 8);
    EXPECT_EQ(collect(m_Dir / "in" / "carol.rar").m_Unusable, "carol.rar is not a supported archive: hand in a .zip");
    EXPECT_EQ(collect(m_Dir / "in" / "carol.rar", Lang::Ja).m_Unusable,
              "carol.rar は対応していない形式のアーカイブです: .zip で提出してください");
}

TEST_F(ArchiveTest, EmptyArchiveHasNoAssignmentFile)
{
    writeArchive(m_Dir / "in" / "empty.zip", Kind::Zip, {});
    const Submission sub = collect(m_Dir / "in" / "empty.zip");
    EXPECT_EQ(sub.m_Unusable,
              "no assignment file in empty.zip: hand in TriangleMesh.cpp, MeshLoader.cpp and Triangle.cpp");
    EXPECT_TRUE(sub.m_Notes.empty());
}

TEST_F(ArchiveTest, ArchiveWithoutAssignmentFileIsUnusable)
{
    writeArchive(m_Dir / "in" / "dave.zip", Kind::Zip, {file("dave/report.pdf", "%PDF-1.4")});
    const Submission sub = collect(m_Dir / "in" / "dave.zip");
    EXPECT_EQ(sub.m_Unusable,
              "no assignment file in dave.zip: hand in TriangleMesh.cpp, MeshLoader.cpp and Triangle.cpp");
    EXPECT_EQ(sub.m_Notes, std::vector<std::string>{"skipped dave/report.pdf: not an assignment file"});
}

// One .cpp handed in alone is that file; the other two are the skeleton's.
TEST_F(ArchiveTest, SingleFileHandedInAlone)
{
    std::ofstream(m_Dir / "in" / "TriangleMesh.cpp", std::ios::binary) << kMesh;
    const Submission sub = collect(m_Dir / "in" / "TriangleMesh.cpp");
    EXPECT_EQ(sub.m_Unusable, "");
    ASSERT_EQ(sub.m_Files.size(), 3u);
    EXPECT_EQ(sub.m_Files[0].m_Source, "TriangleMesh.cpp");
    EXPECT_EQ(sub.m_Files[1].m_Source, "");
    EXPECT_EQ(sub.m_Files[1].m_Note, "not submitted: the skeleton's MeshLoader.cpp was used");
    EXPECT_EQ(readFile(m_Dir / "src" / "TriangleMesh.cpp"), kMesh);
    EXPECT_EQ(readFile(m_Dir / "src" / "MeshLoader.cpp"), readFile(fs::path(RAYLAB_SKELETON_DIR) / "MeshLoader.cpp"));
}

TEST_F(ArchiveTest, SubmissionFileNames)
{
    for (const char *name : {"a.zip", "a.tar", "a.tar.gz", "a.tgz", "a.rar", "a.7z", "Triangle.cpp"})
        EXPECT_TRUE(isSubmissionFileName(name)) << name;
    for (const char *name : {"gradebook.csv", "notes.txt", "main.cpp", ".zip"})
        EXPECT_FALSE(isSubmissionFileName(name)) << name;
    EXPECT_EQ(submissionName("class/carol.rar"), "carol");
    EXPECT_EQ(submissionName("class/bob.tar.gz"), "bob");
}

} // namespace
