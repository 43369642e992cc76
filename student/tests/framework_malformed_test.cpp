// Malformed input: the corpus in tests/malformed (each file with the exact message
// its reader must give, listed in tests/malformed/expected.txt) and the limits that
// keep hostile input from crashing the lab, hanging it or taking its memory.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <string>
#include <system_error>

#include "core/InputError.h"
#include "core/Platform.h"
#include "mesh/MeshData.h"
#include "mesh/ObjReader.h"
#include "mesh/PlyReader.h"
#include "mesh/ReadFile.h"
#include "scene/SceneBuilder.h"
#include "scene/SceneSyntax.h"

#ifndef RAYLAB_SOURCE_DIR
#define RAYLAB_SOURCE_DIR "."
#endif

namespace fs = std::filesystem;

namespace {

const std::string kCorpusDir = std::string(RAYLAB_SOURCE_DIR) + "/tests/malformed";

// Files of the folder that are not test inputs.
bool isCorpusFile(const std::string &name)
{
    return name != "expected.txt" && name != "make_binary.py" && name[0] != '.';
}

// expected.txt: "<file>\t<what()>" per line; '#' lines and empty lines are comments.
std::map<std::string, std::string> readExpected()
{
    std::map<std::string, std::string> expected;
    std::ifstream in(platform::pathFromUtf8(kCorpusDir + "/expected.txt"), std::ios::binary);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#')
            continue;
        const size_t tab = line.find('\t');
        if (tab == std::string::npos) {
            ADD_FAILURE() << "expected.txt: a line without a tab: " << line;
            continue;
        }
        const bool fresh = expected.emplace(line.substr(0, tab), line.substr(tab + 1)).second;
        EXPECT_TRUE(fresh) << "expected.txt lists " << line.substr(0, tab) << " twice";
    }
    return expected;
}

// Reads the file as the lab would and returns the InputError it throws, if any.
std::optional<InputError> inputErrorOf(const std::string &name)
{
    const std::string path = kCorpusDir + "/" + name;
    const std::string ext = fs::path(name).extension().string();
    try {
        if (ext == ".obj")
            readObj(path);
        else if (ext == ".ply")
            readPly(path);
        else
            buildScene(parseSceneFile(path));
    } catch (const InputError &e) {
        return e;
    }
    return std::nullopt;
}

// what() of the InputError that reading the file throws, with the corpus folder taken
// out of every path in it ("" when nothing was thrown).
std::string errorOf(const std::string &name)
{
    const std::optional<InputError> error = inputErrorOf(name);
    std::string what = error ? error->what() : "";
    const std::string prefix = kCorpusDir + "/";
    for (size_t at; (at = what.find(prefix)) != std::string::npos;)
        what.erase(at, prefix.size());
    return what;
}

// How many bytes of text are not ASCII (UTF-8 bytes of Japanese, say).
size_t nonAsciiBytes(const std::string &text)
{
    size_t n = 0;
    for (const char c : text)
        n += static_cast<unsigned char>(c) >= 0x80 ? 1 : 0;
    return n;
}

// The 'quoted' parts of a message (names, values, pieces of the file), in order.
std::vector<std::string> quotedParts(const std::string &message)
{
    static const std::regex quoted("'[^'\\s]*'");
    std::vector<std::string> parts;
    for (std::sregex_iterator it(message.begin(), message.end(), quoted), end; it != end; ++it)
        parts.push_back(it->str());
    return parts;
}

// what() of the InputError that f throws, or "" when it throws none.
template <class F>
std::string errorFrom(F f)
{
    try {
        f();
    } catch (const InputError &e) {
        return e.what();
    }
    return "";
}

} // namespace

// ---------------------------------------------------------------------------
// The corpus

TEST(framework_malformed, corpus_lists_every_file_and_has_at_least_40)
{
    ASSERT_TRUE(fs::is_directory(platform::pathFromUtf8(kCorpusDir)))
        << kCorpusDir << " (RAYLAB_SOURCE_DIR is " << RAYLAB_SOURCE_DIR << ")";
    const std::map<std::string, std::string> expected = readExpected();
    EXPECT_GE(expected.size(), 40u);

    std::set<std::string> files;
    for (const fs::directory_entry &entry : fs::directory_iterator(platform::pathFromUtf8(kCorpusDir)))
        if (isCorpusFile(platform::pathToUtf8(entry.path().filename())))
            files.insert(platform::pathToUtf8(entry.path().filename()));
    for (const std::string &file : files)
        EXPECT_EQ(expected.count(file), 1u) << file << " is not listed in expected.txt";
    for (const auto &entry : expected)
        EXPECT_EQ(files.count(entry.first), 1u) << "expected.txt lists " << entry.first << ", which does not exist";
}

TEST(framework_malformed, every_file_fails_with_its_exact_message)
{
    const std::map<std::string, std::string> expected = readExpected();
    ASSERT_FALSE(expected.empty());
    for (const auto &[file, what] : expected)
        EXPECT_EQ(errorOf(file), what) << file;
}

// Every corpus error (of a scene file, an OBJ file, a PLY file) reads in Japanese: more than the English's non-ASCII bytes
// (some of the files quote a Japanese or curly character), the position and "エラー" in
// front, every 'quoted' name and value of the English kept, and no {placeholder} left
// unfilled in either language. text(Lang::En) is what() (the tests compare that).
TEST(framework_malformed, every_error_reads_in_japanese_too)
{
    const std::map<std::string, std::string> expected = readExpected();
    static const std::regex placeholder("\\{\\^?[a-z_]+\\}");
    int checked = 0;
    for (const auto &entry : expected) {
        const std::string &file = entry.first;
        const std::optional<InputError> error = inputErrorOf(file);
        ASSERT_TRUE(error) << file;
        const std::string en = error->text(Lang::En), ja = error->text(Lang::Ja);
        EXPECT_EQ(en, error->what()) << file;
        const std::string prefix = error->pos().str() + ": エラー: ";
        ASSERT_EQ(ja.compare(0, prefix.size(), prefix), 0) << file << ": " << ja;
        const std::string jaMessage = ja.substr(prefix.size());
        EXPECT_GT(nonAsciiBytes(jaMessage), nonAsciiBytes(error->message())) << file << ": " << ja;
        for (const std::string &part : quotedParts(error->message()))
            EXPECT_NE(jaMessage.find(part), std::string::npos) << file << ": " << part << " is not in " << ja;
        EXPECT_FALSE(std::regex_search(en, placeholder)) << file << ": " << en;
        EXPECT_FALSE(std::regex_search(ja, placeholder)) << file << ": " << ja;
        ++checked;
    }
    EXPECT_GE(checked, 40); // as corpus_lists_every_file_and_has_at_least_40
}

// The message of SPEC section 4 in Japanese, word for word.
TEST(framework_malformed, unknown_key_in_japanese)
{
    const std::optional<InputError> error = inputErrorOf("cfg_unknown_key.cfg");
    ASSERT_TRUE(error);
    EXPECT_EQ(error->text(Lang::Ja), error->pos().str() +
                                         ": エラー: triangle_mesh に 'shadng_type' というキーはありません。"
                                         "'shading_type' の間違いではありませんか?");
}

// A mesh file that is not there: the reader's name of the file in Japanese too, and the
// reason in Japanese (not the C library's English).
TEST(framework_malformed, missing_file_in_japanese)
{
    const std::string path = kCorpusDir + "/no_such_mesh.obj";
    try {
        readObj(path);
        ADD_FAILURE() << "no error for " << path;
    } catch (const InputError &e) {
        EXPECT_EQ(e.what(), path + ": error: cannot open the file: No such file or directory");
        EXPECT_EQ(e.text(Lang::Ja), path + ": エラー: ファイルを開けません: ファイルが見つかりません");
    }
}

// ---------------------------------------------------------------------------
// Limits (the corpus has the small cases: a PLY header claiming 2^31 vertices, a
// list of 10^9 corners, 65 nested blocks, 'include')

TEST(framework_malformed, obj_face_with_more_than_65536_corners_is_refused_at_the_first_too_many)
{
    // Corner k (from 0) of "f 1 1 1 ..." starts at column 3 + 2k; corner 65536 is one too many.
    std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf";
    for (size_t k = 0; k <= kMaxFaceCorners; ++k)
        text += " 1";
    text += "\n";
    EXPECT_EQ(errorFrom([&] { parseObj(text, "big.obj"); }),
              "big.obj:4:" + std::to_string(3 + 2 * kMaxFaceCorners) +
                  ": error: a face ('f') may have at most 65536 vertices");
    // 65536 corners are fine: 65534 triangles.
    text.erase(text.size() - 3, 2);
    EXPECT_EQ(parseObj(text, "big.obj").numTriangles(), kMaxFaceCorners - 2);
}

TEST(framework_malformed, ply_face_with_more_than_65536_corners_is_refused)
{
    // 3 vertices, one face: a uint count of 65537 and as many uchar indices (all 0).
    std::string bytes = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                        "property float y\nproperty float z\nelement face 1\n"
                        "property list uint uchar vertex_indices\nend_header\n";
    const size_t countOffset = bytes.size() + 36;
    bytes += std::string(36, '\0');
    const uint32_t count = kMaxFaceCorners + 1;
    for (int i = 0; i < 4; ++i)
        bytes += static_cast<char>((count >> (8 * i)) & 0xff);
    bytes += std::string(count, '\0');
    EXPECT_EQ(errorFrom([&] { parsePly(bytes, "big.ply"); }),
              "big.ply: error: element 'face' #0 of 1: a face may have at most 65536 vertices, found 65537 "
              "(at byte offset " +
                  std::to_string(countOffset) + ")");
}

TEST(framework_malformed, file_of_5_gib_is_refused_from_its_size_before_reading)
{
    const uint64_t size = uint64_t(5) << 30;
    // Growing a file past the limit would end the process (SIGXFSZ).
    if (!platform::fileSizeLimitAllows(size))
        GTEST_SKIP() << "the file size limit (ulimit -f) is below 5 GiB";
    const fs::path dir = fs::temp_directory_path() / ("raylab-huge-" + std::to_string(platform::processId()));
    fs::create_directories(dir);
    // One file 5 GiB long without data, renamed for each reader: sparse where the file
    // system allows it (Linux, macOS); NTFS reserves the space, once, without writing it.
    fs::path file = dir / "huge.obj";
    std::error_code error;
    {
        std::ofstream create(file, std::ios::binary);
    }
    fs::resize_file(file, size, error);
    if (error) {
        std::error_code ignored;
        fs::remove_all(dir, ignored);
        GTEST_SKIP() << "cannot make a 5 GiB file in " << platform::pathToUtf8(dir) << " ("
                     << platform::errorText(error) << ")";
    }
    for (const char *name : {"huge.obj", "huge.ply", "huge.cfg"}) {
        const fs::path renamed = dir / name;
        if (renamed != file) {
            fs::rename(file, renamed, error);
            ASSERT_FALSE(error) << platform::errorText(error);
            file = renamed;
        }
        const std::string path = platform::pathToUtf8(file);
        const std::string expected = path + ": error: the file is too large: 5368709120 bytes, more than the 2 GiB "
                                            "(2147483648 bytes) an input file may have";
        const std::string ext = fs::path(name).extension().string();
        if (ext == ".obj")
            EXPECT_EQ(errorFrom([&] { readObj(path); }), expected);
        else if (ext == ".ply")
            EXPECT_EQ(errorFrom([&] { readPly(path); }), expected);
        else
            EXPECT_EQ(errorFrom([&] { parseSceneFile(path); }), expected);
    }
    fs::remove_all(dir, error);
}

TEST(framework_malformed, scene_nested_100000_deep_is_refused_at_depth_65)
{
    // Without the depth limit the recursive parser would overflow the stack.
    std::string text;
    for (int i = 0; i < 100000; ++i)
        text += "a{";
    EXPECT_EQ(errorFrom([&] { parseSceneText(text, "deep.cfg"); }),
              "deep.cfg:1:130: error: blocks nested too deeply (limit 64)");
}
