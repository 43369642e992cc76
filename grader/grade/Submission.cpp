#include "Submission.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "Archive.h"

namespace fs = std::filesystem;

const std::vector<std::string> &assignmentFiles()
{
    static const std::vector<std::string> files = {"TriangleMesh.cpp", "MeshLoader.cpp", "Triangle.cpp"};
    return files;
}

namespace {

constexpr std::uintmax_t kMaxFileBytes = 1 << 20;

bool endsWith(const std::string &s, const std::string &suffix)
{
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool isAssignmentFile(const std::string &baseName)
{
    const auto &names = assignmentFiles();
    return std::find(names.begin(), names.end(), baseName) != names.end();
}

const std::vector<std::string> kArchiveExtensions = {".tar.gz", ".tgz", ".tar", ".zip"};
// Archives that libarchive might read, but that the course does not ask for: the grader
// reads zip and tar only (grader/README.md, "What a submission may be").
const std::vector<std::string> kRefusedExtensions = {".rar", ".7z"};

bool hasExtension(const std::string &fileName, const std::vector<std::string> &extensions)
{
    return std::any_of(extensions.begin(), extensions.end(),
                       [&](const std::string &ext) { return fileName.size() > ext.size() && endsWith(fileName, ext); });
}

// Every regular file named like an assignment file under root, but none in a hidden
// folder or __MACOSX; the path shown is relative to root.
std::vector<ArchiveFile> findFiles(const fs::path &root, Lang lang, std::vector<std::string> &notes)
{
    std::vector<ArchiveFile> found;
    for (auto it = fs::recursive_directory_iterator(root, fs::directory_options::none);
         it != fs::recursive_directory_iterator(); ++it) {
        const fs::path &p = it->path();
        const std::string name = p.filename().string();
        const std::string shown = printableName(p.lexically_relative(root).generic_string());
        if (it->is_symlink()) { // never followed: it could point at the solution
            if (isAssignmentFile(name))
                notes.push_back(skippedNote(MemberSkip::Link, shown, lang));
            continue;
        }
        if (it->is_directory()) {
            if (name == "__MACOSX" || (!name.empty() && name[0] == '.'))
                it.disable_recursion_pending();
            continue;
        }
        if (!isAssignmentFile(name) || !it->is_regular_file())
            continue;
        if (it->file_size() > kMaxFileBytes) {
            notes.push_back(skippedNote(MemberSkip::TooLarge, shown, lang));
            continue;
        }
        found.push_back({shown, p.string()});
    }
    return found;
}

// The files found, by name, each name's nearest the top first (then by path).
std::map<std::string, std::vector<ArchiveFile>> byName(const std::vector<ArchiveFile> &files)
{
    std::map<std::string, std::vector<ArchiveFile>> found;
    for (const ArchiveFile &f : files)
        found[fs::path(f.m_Written).filename().string()].push_back(f);
    const auto depth = [](const ArchiveFile &f) { return std::count(f.m_Path.begin(), f.m_Path.end(), '/'); };
    for (auto &entry : found)
        std::stable_sort(entry.second.begin(), entry.second.end(), [&](const ArchiveFile &a, const ArchiveFile &b) {
            return depth(a) != depth(b) ? depth(a) < depth(b) : a.m_Path < b.m_Path;
        });
    return found;
}

// The assignment files in a submission handed in as one file: itself, or the archive's.
// Sets sub.m_Unusable where it is neither.
std::vector<ArchiveFile> filesOfOneFile(const fs::path &path, const std::string &workDir, Lang lang, Submission &sub)
{
    const std::string name = path.filename().string();
    if (isAssignmentFile(name)) {
        if (fs::file_size(path) <= kMaxFileBytes)
            return {{name, path.string()}};
        sub.m_Notes.push_back(skippedNote(MemberSkip::TooLarge, name, lang));
        return {};
    }
    if (hasExtension(name, kRefusedExtensions)) {
        sub.m_Unusable = say({"{file} is not a supported archive: hand in a .zip",
                              "{file} は対応していない形式のアーカイブです: .zip で提出してください"},
                             lang, {{"file", printableName(name)}});
        return {};
    }
    try {
        ArchiveContents contents =
            readArchive(path.string(), (fs::path(workDir) / "members").string(), isAssignmentFile, lang);
        sub.m_Notes.insert(sub.m_Notes.end(), contents.m_Notes.begin(), contents.m_Notes.end());
        return contents.m_Files;
    } catch (const ArchiveUnreadable &e) {
        sub.m_Unusable = e.what();
        return {};
    }
}

} // namespace

bool isSubmissionFileName(const std::string &fileName)
{
    return hasExtension(fileName, kArchiveExtensions) || hasExtension(fileName, kRefusedExtensions) ||
           isAssignmentFile(fileName);
}

std::string submissionName(const std::string &path)
{
    const std::string name = fs::path(path).filename().string();
    for (const auto *list : {&kArchiveExtensions, &kRefusedExtensions})
        for (const std::string &ext : *list)
            if (name.size() > ext.size() && endsWith(name, ext))
                return name.substr(0, name.size() - ext.size());
    return name;
}

Submission collectSubmission(const std::string &path, const std::string &workDir, const std::string &srcDir,
                             const std::string &skeletonDir, Lang lang)
{
    Submission sub;
    const std::string name = submissionName(path);
    sub.m_Name = name.empty() ? "submission" : name;
    std::vector<ArchiveFile> files;
    if (fs::is_regular_file(path))
        files = filesOfOneFile(path, workDir, lang, sub);
    else if (fs::is_directory(path))
        files = findFiles(path, lang, sub.m_Notes);
    else
        throw std::runtime_error("submission not found: " + path);
    if (files.empty() && sub.m_Unusable.empty())
        sub.m_Unusable = say({"no assignment file in {file}: hand in TriangleMesh.cpp, MeshLoader.cpp and Triangle.cpp",
                              "{file} に課題のファイルがありません: TriangleMesh.cpp, MeshLoader.cpp, Triangle.cpp "
                              "を提出してください"},
                             lang, {{"file", printableName(fs::path(path).filename().string())}});
    if (!sub.m_Unusable.empty())
        return sub;

    const auto found = byName(files);
    fs::create_directories(srcDir);
    for (const std::string &file : assignmentFiles()) {
        SubmittedFile f;
        f.m_Name = file;
        const fs::path dest = fs::path(srcDir) / file;
        const auto it = found.find(file);
        if (it == found.end()) {
            fs::copy_file(fs::path(skeletonDir) / file, dest, fs::copy_options::overwrite_existing);
            f.m_Note = say({"not submitted: the skeleton's {file} was used", "提出なし: 配布版の {file} を使いました"},
                           lang, {{"file", file}});
        } else {
            fs::copy_file(it->second.front().m_Written, dest, fs::copy_options::overwrite_existing);
            f.m_Source = it->second.front().m_Path;
            if (it->second.size() > 1)
                f.m_Note = say({"{count} copies found; took {path}", "{count} 個見つかりました: {path} を使いました"},
                               lang, {{"count", std::to_string(it->second.size())}, {"path", f.m_Source}});
        }
        sub.m_Files.push_back(f);
    }
    return sub;
}
