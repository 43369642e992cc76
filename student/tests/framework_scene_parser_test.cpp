// Tests of the scene file syntax (SceneParser.cpp) and of name suggestions (Suggest.cpp).
//
// Positions in the expected errors are counted by hand from the text of each
// test; the comments next to them show the count.

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <system_error>
#include <vector>

#include "core/Platform.h"
#include "scene/SceneSyntax.h"
#include "scene/Suggest.h"

namespace {

using Kind = SceneStatement::Kind;
using ValueKind = SceneValue::Kind;

const std::string kFile = "test.cfg";

SceneSyntax parse(const std::string &text) { return parseSceneText(text, kFile); }

// what() of the InputError that parsing text throws ("file:line:column: error: message"),
// or "no error" when it parses.
std::string errorOf(const std::string &text)
{
    try {
        parse(text);
    } catch (const InputError &e) {
        return e.what();
    }
    return "no error";
}

// The system's folder for temporary files, in UTF-8 and with a '/' at the end.
std::string tempFolder() { return platform::pathToUtf8(std::filesystem::temp_directory_path()) + "/"; }

std::string replaceAll(std::string text, const std::string &from, const std::string &to)
{
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    return text;
}

std::string replaceOnce(std::string text, const std::string &from, const std::string &to)
{
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "test text lacks: " << from;
    if (at != std::string::npos)
        text.replace(at, from.size(), to);
    return text;
}

std::string repeat(const std::string &piece, int times)
{
    std::string text;
    for (int i = 0; i < times; ++i)
        text += piece;
    return text;
}

void expectPos(const SourcePos &pos, long line, long column)
{
    EXPECT_EQ(pos.m_File, kFile);
    EXPECT_EQ(pos.m_Line, line);
    EXPECT_EQ(pos.m_Column, column);
}

// The handout block must give exactly one top-level block with three children.
// lineOf maps a line number of the block as printed (kHandoutBlockLines, TestSupport.h)
// to the line expected in the variant being checked (the identity, except for the
// blank-line variant); shadingType is the block's shading type ("flat" as printed).
void expectHandoutTree(const SceneSyntax &syntax, const std::string &shadingType,
                       const std::function<long(long)> &lineOf)
{
    EXPECT_EQ(syntax.m_File, kFile);
    ASSERT_EQ(syntax.m_Statements.size(), 1u);
    const SceneStatement &mesh = syntax.m_Statements[0];
    EXPECT_EQ(mesh.m_Kind, Kind::Block);
    EXPECT_EQ(mesh.m_Name, "triangle_mesh");
    expectPos(mesh.m_Pos, lineOf(1), 1);
    ASSERT_EQ(mesh.m_Children.size(), 3u); // the phong_material block is inside /* */

    const SceneStatement &material = mesh.m_Children[0];
    EXPECT_EQ(material.m_Kind, Kind::Bare);
    EXPECT_EQ(material.m_Name, "pseudo_normal_color_material");
    EXPECT_TRUE(material.m_Children.empty());
    expectPos(material.m_Pos, lineOf(3), 1);

    const SceneStatement &shading = mesh.m_Children[1];
    EXPECT_EQ(shading.m_Kind, Kind::Assignment);
    EXPECT_EQ(shading.m_Name, "shading_type");
    expectPos(shading.m_Pos, lineOf(13), 1);
    EXPECT_EQ(shading.m_Value.m_Kind, ValueKind::Identifier);
    EXPECT_EQ(shading.m_Value.m_Text, shadingType);
    expectPos(shading.m_Value.m_Pos, lineOf(13), 16); // "shading_type = " is 15 characters

    const SceneStatement &file = mesh.m_Children[2];
    EXPECT_EQ(file.m_Kind, Kind::Assignment);
    EXPECT_EQ(file.m_Name, "filename");
    expectPos(file.m_Pos, lineOf(15), 1);
    EXPECT_EQ(file.m_Value.m_Kind, ValueKind::String);
    EXPECT_EQ(file.m_Value.m_Text, "bunny_409.obj"); // without the quotes
    expectPos(file.m_Value.m_Pos, lineOf(15), 12);   // "filename = " is 11 characters
}

long sameLine(long line) { return line; }

} // namespace

// ---------------------------------------------------------------------------
// The handout's block

TEST(framework_scene_parser, handout_block)
{
    HandoutBlock block;
    if (!readHandoutBlock(block))
        return;
    expectHandoutTree(parse(block.m_Text), block.m_Shading, sameLine);
}

// Windows line ends must not change the tree or any line number, and columns
// must not count the '\r'.
TEST(framework_scene_parser, handout_block_crlf)
{
    HandoutBlock block;
    if (!readHandoutBlock(block))
        return;
    const std::string crlf = replaceAll(block.m_Text, "\n", "\r\n");
    ASSERT_NE(crlf, block.m_Text);
    expectHandoutTree(parse(crlf), block.m_Shading, sameLine);
}

// Old Mac line ends (a lone CR) are line ends too.
TEST(framework_scene_parser, handout_block_cr)
{
    HandoutBlock block;
    if (!readHandoutBlock(block))
        return;
    expectHandoutTree(parse(replaceAll(block.m_Text, "\n", "\r")), block.m_Shading, sameLine);
}

// The handout's text file shows the block with a blank line after every line:
// line L of the block becomes line 2L-1.
TEST(framework_scene_parser, handout_block_with_blank_lines)
{
    HandoutBlock block;
    if (!readHandoutBlock(block))
        return;
    const std::string spaced = replaceAll(block.m_Text, "\n", "\n\n");
    expectHandoutTree(parse(spaced), block.m_Shading, [](long line) { return 2 * line - 1; });
}

// An editor may save the file with a UTF-8 byte order mark; it is skipped and
// does not count as a column.
TEST(framework_scene_parser, handout_block_with_bom)
{
    HandoutBlock block;
    if (!readHandoutBlock(block))
        return;
    expectHandoutTree(parse("\xEF\xBB\xBF" + block.m_Text), block.m_Shading, sameLine);
}

TEST(framework_scene_parser, parse_scene_file_reads_binary_and_names_the_file)
{
    std::string block;
    if (!readHandoutBlock(block))
        return;
    const std::string path = tempFolder() + "framework_scene_parser_test.cfg";
    {
        std::ofstream out(platform::pathFromUtf8(path), std::ios::binary);
        out << replaceAll(block, "\n", "\r\n"); // binary: the CRs reach the parser
    }
    const SceneSyntax syntax = parseSceneFile(path);
    std::error_code ignored;
    std::filesystem::remove(platform::pathFromUtf8(path), ignored);
    EXPECT_EQ(syntax.m_File, path);
    ASSERT_EQ(syntax.m_Statements.size(), 1u);
    EXPECT_EQ(syntax.m_Statements[0].m_Pos.m_File, path);
    ASSERT_EQ(syntax.m_Statements[0].m_Children.size(), 3u);
    EXPECT_EQ(syntax.m_Statements[0].m_Children[2].m_Pos.m_Line, 15);
}

// A missing file: the error names only the file (no line) and says why.
TEST(framework_scene_parser, parse_scene_file_missing)
{
    const std::string path = tempFolder() + "no_such_dir/missing.cfg";
    try {
        parseSceneFile(path);
        FAIL() << "expected an InputError";
    } catch (const InputError &e) {
        EXPECT_EQ(e.pos().m_File, path);
        EXPECT_EQ(e.pos().m_Line, 0);
        EXPECT_EQ(e.message(), "cannot open scene file: No such file or directory");
        EXPECT_EQ(std::string(e.what()), path + ": error: cannot open scene file: No such file or directory");
    }
}

// A folder: its own message, the same on every system (Linux would open it and fail to
// read it, "Is a directory"; Windows would refuse to open it, "Permission denied").
TEST(framework_scene_parser, parse_scene_file_directory)
{
    for (const std::string &path : {tempFolder(), tempFolder() + "."}) {
        try {
            parseSceneFile(path);
            ADD_FAILURE() << "expected an InputError for " << path;
        } catch (const InputError &e) {
            EXPECT_EQ(e.pos().m_File, path);
            EXPECT_EQ(e.message(), "cannot open scene file: it is a folder, not a file");
        }
    }
}

// ---------------------------------------------------------------------------
// Statements

TEST(framework_scene_parser, empty_and_comment_only_files)
{
    EXPECT_TRUE(parse("").m_Statements.empty());
    EXPECT_TRUE(parse("  \n\t\r\n").m_Statements.empty());
    EXPECT_TRUE(parse("// only a comment, no newline").m_Statements.empty());
    EXPECT_TRUE(parse("/* a */ /* b\n c */\n").m_Statements.empty());
}

// Nested blocks may end with ';' or not; `light { }` is an empty block.
TEST(framework_scene_parser, nested_blocks_with_and_without_semicolon)
{
    const SceneSyntax syntax = parse("scene {\n"                             // line 1
                                     "  camera { fov = 40; };\n"             // line 2: ';' after '}'
                                     "  light { }\n"                         // line 3: no ';'
                                     "  group { inner { x = 1; }; more; }\n" // line 4
                                     "};\n"                                  // line 5: top level with ';'
                                     "after;\n");                            // line 6
    ASSERT_EQ(syntax.m_Statements.size(), 2u);
    const SceneStatement &scene = syntax.m_Statements[0];
    EXPECT_EQ(scene.m_Kind, Kind::Block);
    ASSERT_EQ(scene.m_Children.size(), 3u);

    const SceneStatement &camera = scene.m_Children[0];
    EXPECT_EQ(camera.m_Kind, Kind::Block);
    EXPECT_EQ(camera.m_Name, "camera");
    expectPos(camera.m_Pos, 2, 3); // two spaces of indent
    ASSERT_EQ(camera.m_Children.size(), 1u);
    EXPECT_EQ(camera.m_Children[0].m_Name, "fov");
    EXPECT_EQ(camera.m_Children[0].m_Value.m_Number, 40);

    const SceneStatement &light = scene.m_Children[1];
    EXPECT_EQ(light.m_Kind, Kind::Block);
    EXPECT_TRUE(light.m_Children.empty());
    expectPos(light.m_Pos, 3, 3);

    const SceneStatement &group = scene.m_Children[2];
    ASSERT_EQ(group.m_Children.size(), 2u);
    EXPECT_EQ(group.m_Children[0].m_Kind, Kind::Block);
    EXPECT_EQ(group.m_Children[0].m_Name, "inner");
    expectPos(group.m_Children[0].m_Pos, 4, 11); // "  group { " is 10 characters
    ASSERT_EQ(group.m_Children[0].m_Children.size(), 1u);
    EXPECT_EQ(group.m_Children[1].m_Kind, Kind::Bare);
    EXPECT_EQ(group.m_Children[1].m_Name, "more");

    EXPECT_EQ(syntax.m_Statements[1].m_Kind, Kind::Bare);
    expectPos(syntax.m_Statements[1].m_Pos, 6, 1);
}

// Comments may stand wherever whitespace may, including where none is needed.
TEST(framework_scene_parser, comments_between_every_token)
{
    const SceneSyntax syntax = parse("a/*1*/=/*2*/1/*3*/;//4\n"
                                     "b/**/{/*}*/c//}\n"
                                     ";}/* ; */");
    ASSERT_EQ(syntax.m_Statements.size(), 2u);
    EXPECT_EQ(syntax.m_Statements[0].m_Value.m_Number, 1);
    expectPos(syntax.m_Statements[0].m_Value.m_Pos, 1, 13); // "a/*1*/=/*2*/" is 12 characters
    const SceneStatement &b = syntax.m_Statements[1];
    EXPECT_EQ(b.m_Kind, Kind::Block);
    ASSERT_EQ(b.m_Children.size(), 1u); // the '}' inside comments do not count
    EXPECT_EQ(b.m_Children[0].m_Kind, Kind::Bare);
    expectPos(b.m_Children[0].m_Pos, 2, 12); // "b/**/{/*}*/" is 11 characters
}

// A tab is one column, like any other character.
TEST(framework_scene_parser, tab_counts_as_one_column)
{
    const SceneSyntax syntax = parse("\tname\t=\t1;");
    expectPos(syntax.m_Statements[0].m_Pos, 1, 2);
    expectPos(syntax.m_Statements[0].m_Value.m_Pos, 1, 9); // tab n a m e tab = tab: 8 before
}

// LF, CRLF and CR may even be mixed; each is one line end.
TEST(framework_scene_parser, mixed_line_ends)
{
    const SceneSyntax syntax = parse("a;\r\nb;\rc;\nd;\n\r\ne;");
    ASSERT_EQ(syntax.m_Statements.size(), 5u);
    // "\n\r\n" is two line ends (LF, then CRLF), so e is on line 6.
    const long lines[] = {1, 2, 3, 4, 6};
    for (std::size_t i = 0; i < 5; ++i)
        expectPos(syntax.m_Statements[i].m_Pos, lines[i], 1);
}

// ---------------------------------------------------------------------------
// Values

TEST(framework_scene_parser, number_values)
{
    const SceneSyntax syntax = parse("a = 42; b = -1; c = .5; d = 1e-3; e = +2;\n"
                                     "f = 2.5E+2; g = -.25; h = 0.125; i = 7.; j = 1e3;");
    // The conversion (fast_float) rounds correctly, so each value equals the C++ literal exactly.
    const double expected[] = {42, -1, 0.5, 1e-3, 2, 250, -0.25, 0.125, 7, 1000};
    ASSERT_EQ(syntax.m_Statements.size(), 10u);
    for (std::size_t i = 0; i < 10; ++i) {
        const SceneValue &value = syntax.m_Statements[i].m_Value;
        EXPECT_EQ(value.m_Kind, ValueKind::Number) << i;
        EXPECT_EQ(value.m_Number, expected[i]) << i;
        EXPECT_TRUE(value.m_Text.empty()) << i;
    }
    expectPos(syntax.m_Statements[1].m_Value.m_Pos, 1, 13); // the sign is part of the value
    expectPos(syntax.m_Statements[5].m_Value.m_Pos, 2, 5);
}

// Only \" and \\ are escapes; any other backslash is itself (\n is a backslash and an n).
TEST(framework_scene_parser, string_values_and_escapes)
{
    const SceneSyntax syntax = parse(R"(a = "bunny_409.obj";)"
                                     "\n"
                                     R"(b = "q\"b\\s\nn\tt";)"
                                     "\n"
                                     R"(c = "";)"
                                     "\n"
                                     R"(d = "モデル/ウサギ.obj";)"
                                     "\n"
                                     R"(e = "// not a comment /* nor this */";)");
    ASSERT_EQ(syntax.m_Statements.size(), 5u);
    for (const SceneStatement &s : syntax.m_Statements)
        EXPECT_EQ(s.m_Value.m_Kind, ValueKind::String) << s.m_Name;
    EXPECT_EQ(syntax.m_Statements[0].m_Value.m_Text, "bunny_409.obj");
    EXPECT_EQ(syntax.m_Statements[1].m_Value.m_Text, R"(q"b\s\nn\tt)");
    EXPECT_EQ(syntax.m_Statements[2].m_Value.m_Text, "");
    EXPECT_EQ(syntax.m_Statements[3].m_Value.m_Text, "モデル/ウサギ.obj"); // UTF-8 kept as is
    EXPECT_EQ(syntax.m_Statements[4].m_Value.m_Text, "// not a comment /* nor this */");
    expectPos(syntax.m_Statements[1].m_Value.m_Pos, 2, 5); // at the opening quote
}

TEST(framework_scene_parser, identifier_values)
{
    const SceneSyntax syntax = parse("a = flat; b = smooth; c = true; d = _x9;");
    const char *expected[] = {"flat", "smooth", "true", "_x9"};
    ASSERT_EQ(syntax.m_Statements.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(syntax.m_Statements[i].m_Value.m_Kind, ValueKind::Identifier);
        EXPECT_EQ(syntax.m_Statements[i].m_Value.m_Text, expected[i]);
    }
}

TEST(framework_scene_parser, tuple_values)
{
    const SceneSyntax syntax = parse("a = (0,0,0);\n"
                                     "b = ( 0.5 , 1 , -0.5 );\n"
                                     "c = (1e2);\n"
                                     "d = (\n"
                                     "  1,\n"
                                     "  2 /* two */,\n"
                                     "  3 // three\n"
                                     ");\n");
    ASSERT_EQ(syntax.m_Statements.size(), 4u);
    for (const SceneStatement &s : syntax.m_Statements)
        EXPECT_EQ(s.m_Value.m_Kind, ValueKind::Tuple) << s.m_Name;
    EXPECT_EQ(syntax.m_Statements[0].m_Value.m_Tuple, (std::vector<double>{0, 0, 0}));
    EXPECT_EQ(syntax.m_Statements[1].m_Value.m_Tuple, (std::vector<double>{0.5, 1, -0.5}));
    EXPECT_EQ(syntax.m_Statements[2].m_Value.m_Tuple, (std::vector<double>{100})); // one element
    EXPECT_EQ(syntax.m_Statements[3].m_Value.m_Tuple, (std::vector<double>{1, 2, 3}));
    expectPos(syntax.m_Statements[3].m_Value.m_Pos, 4, 5); // at the '('
}

// Columns count characters, not bytes: each Japanese character is 3 bytes in
// UTF-8 but one column.
TEST(framework_scene_parser, utf8_columns)
{
    // '/'1 '*'2 ' '3 '日'4 '本'5 '語'6 ' '7 '*'8 '/'9 ' '10 'a'11
    SceneSyntax syntax = parse("/* 日本語 */ a = 1;");
    expectPos(syntax.m_Statements[0].m_Pos, 1, 11);

    // 'f'1 ' '2 '='3 ' '4 '"'5 '日'6 '本'7 '.'8 'o'9 'b'10 'j'11 '"'12 ';'13 ' '14 'g'15
    syntax = parse("f = \"日本.obj\"; g = 1;");
    expectPos(syntax.m_Statements[1].m_Pos, 1, 15);

    // '…' (U+2026) is 3 bytes, '𝑥' (U+1D465) 4 bytes: one column each.
    // '/'1 '*'2 '…'3 '𝑥'4 '*'5 '/'6 'b'7
    syntax = parse("/*…𝑥*/b;");
    expectPos(syntax.m_Statements[0].m_Pos, 1, 7);
}

// Comments need not be UTF-8 (a file saved as Shift_JIS still parses).
TEST(framework_scene_parser, non_utf8_bytes_in_comments_are_ignored)
{
    // "日本" in Shift_JIS is 93 FA 96 7B.
    const SceneSyntax syntax = parse("// \x93\xFA\x96\x7B\na = 1; /* \x93\xFA */");
    ASSERT_EQ(syntax.m_Statements.size(), 1u);
    expectPos(syntax.m_Statements[0].m_Pos, 2, 1);
}

// 64 nested blocks are allowed.
TEST(framework_scene_parser, depth_limit_allows_64)
{
    const SceneSyntax syntax = parse(repeat("b {\n", 64) + repeat("}\n", 64));
    int depth = 0;
    for (const std::vector<SceneStatement> *level = &syntax.m_Statements; !level->empty();
         level = &(*level)[0].m_Children)
        ++depth;
    EXPECT_EQ(depth, 64);
}

// ---------------------------------------------------------------------------
// Errors. Each expected string is "test.cfg:line:column: error: message".

// The value is followed by the next statement: the ';' belongs right after
// `flat` (or `smooth`). Line 13 is "shading_type = flat", the value starts at column
// 16, so column 20 is just after its 't' (22 after the 'h' of smooth).
TEST(framework_scene_parser, error_missing_semicolon_after_value)
{
    HandoutBlock block;
    if (!readHandoutBlock(block))
        return;
    const std::string statement = block.shadingStatement();
    const std::string text = replaceOnce(block.m_Text, statement, statement.substr(0, statement.size() - 1));
    const std::string column = block.m_Shading == "flat" ? "20" : "22";
    EXPECT_EQ(errorOf(text),
              "test.cfg:13:" + column + ": error: expected ';' after the value of 'shading_type', found 'filename'");
}

// After a tuple the ';' belongs after the ')': line 2 is " 2)", the ')' is
// column 3, so column 4.
TEST(framework_scene_parser, error_missing_semicolon_after_tuple)
{
    EXPECT_EQ(errorOf("t = (1,\n 2)\nx = 1;"), "test.cfg:2:4: error: expected ';' after the value of 't', found 'x'");
}

// "a = 1" is 5 characters; the ';' belongs at column 6.
TEST(framework_scene_parser, error_missing_semicolon_at_end_of_file)
{
    EXPECT_EQ(errorOf("a = 1"), "test.cfg:1:6: error: expected ';' after the value of 'a', found end of file");
}

// The '=' at column 1 is where a name should be.
TEST(framework_scene_parser, error_statement_without_name)
{
    EXPECT_EQ(errorOf("= 3;"), "test.cfg:1:1: error: expected a name at the start of a statement, found '='");
    // A second ';' after a statement is an empty statement: "a;" is 2 characters.
    EXPECT_EQ(errorOf("a;;"), "test.cfg:1:3: error: expected a name at the start of a statement, found ';'");
    EXPECT_EQ(errorOf("42;"), "test.cfg:1:1: error: expected a name at the start of a statement, found '42'");
}

// "a = " is 4 characters; the ';' at column 5 is where the value should be.
TEST(framework_scene_parser, error_missing_value)
{
    EXPECT_EQ(errorOf("a = ;"), "test.cfg:1:5: error: expected a value after '=' for 'a' "
                                "(a number, \"string\", identifier or (tuple)), found ';'");
}

// A name followed by something that starts no statement. The '{', '=' or ';'
// belongs right after the name: "shading_type" is 12 characters, so column 13.
TEST(framework_scene_parser, error_name_without_statement)
{
    EXPECT_EQ(errorOf("shading_type flat;"),
              "test.cfg:1:13: error: expected '{', '=' or ';' after 'shading_type', found 'flat'");
    // A bare statement missing its ';': the position stays on line 1.
    EXPECT_EQ(errorOf("pseudo_normal_color_material\nshading_type = flat;"),
              "test.cfg:1:29: error: expected '{', '=' or ';' after 'pseudo_normal_color_material', "
              "found 'shading_type'");
}

// "t = (1, 2," is 10 characters, so the ')' is at column 11.
TEST(framework_scene_parser, error_tuple_trailing_comma)
{
    EXPECT_EQ(errorOf("t = (1, 2,);"), "test.cfg:1:11: error: expected a number in tuple, found ')'");
}

TEST(framework_scene_parser, error_tuple_other)
{
    // "t = (" is 5 characters: the ')' of the empty tuple is column 6.
    EXPECT_EQ(errorOf("t = ();"), "test.cfg:1:6: error: expected a number in tuple, found ')'");
    // "t = (1 " is 7 characters: the '2' is column 8.
    EXPECT_EQ(errorOf("t = (1 2);"), "test.cfg:1:8: error: expected ',' or ')' in tuple, found '2'");
    // Only numbers: the identifier at column 6.
    EXPECT_EQ(errorOf("t = (x);"), "test.cfg:1:6: error: expected a number in tuple, found 'x'");
    // End of file inside a tuple: "t = (1," is 7 characters, the end is column 8.
    EXPECT_EQ(errorOf("t = (1,"), "test.cfg:1:8: error: expected a number in tuple, found end of file");
}

// The '}' is the first character of line 2.
TEST(framework_scene_parser, error_unmatched_closing_brace)
{
    EXPECT_EQ(errorOf("a = 1;\n}"), "test.cfg:2:1: error: unexpected '}' with no block open");
    // One '}' too many after a block: "b { }" is 5 characters, then " " and the '}' at 7.
    EXPECT_EQ(errorOf("b { } }"), "test.cfg:1:7: error: unexpected '}' with no block open");
}

// Without its closing '}', the handout block ends in the newline after line 15,
// so the end of the file is line 16, column 1. The block's '{' is on line 2.
TEST(framework_scene_parser, error_unclosed_block)
{
    std::string block;
    if (!readHandoutBlock(block))
        return;
    std::string text = block;
    ASSERT_EQ(text.substr(text.size() - 2), "}\n");
    text.erase(text.size() - 2);
    EXPECT_EQ(errorOf(text), "test.cfg:16:1: error: expected '}' to close block 'triangle_mesh' "
                             "opened at line 2, found end of file");
    // The innermost open block is named: "a { b {" is 7 characters, the end is column 8.
    EXPECT_EQ(errorOf("a { b {"),
              "test.cfg:1:8: error: expected '}' to close block 'b' opened at line 1, found end of file");
}

// A string must close on its own line; the error points at the opening quote:
// "filename = " is 11 characters, so column 12.
TEST(framework_scene_parser, error_unterminated_string)
{
    const std::string message = "unterminated string: missing closing '\"' before the end of the line";
    EXPECT_EQ(errorOf("filename = \"bunny.obj;\nx = 1;"), "test.cfg:1:12: error: " + message);
    EXPECT_EQ(errorOf("filename = \"bunny.obj;\r\nx = 1;"), "test.cfg:1:12: error: " + message);
    EXPECT_EQ(errorOf("filename = \"bunny.obj"), "test.cfg:1:12: error: " + message);
    EXPECT_EQ(errorOf("filename = \"bunny.obj\\"), "test.cfg:1:12: error: " + message);
}

// Windows paths as students paste them: a backslash before anything but '"' and '\'
// is an ordinary character, and "\\" is one backslash.
TEST(framework_scene_parser, backslashes_in_windows_paths)
{
    const SceneSyntax syntax = parse(R"(a = "C:\models\bunny.obj";)"
                                     "\n"
                                     R"(b = "C:\\models\\bunny.obj";)"
                                     "\n"
                                     R"(c = "\\\\server\share\new\table.obj";)"
                                     "\n"
                                     R"(d = "say \"C:\\\" \\ then \\n";)"
                                     "\n"
                                     R"(e = "\x\0\u3042\日本";)");
    ASSERT_EQ(syntax.m_Statements.size(), 5u);
    EXPECT_EQ(syntax.m_Statements[0].m_Value.m_Text, R"(C:\models\bunny.obj)");
    EXPECT_EQ(syntax.m_Statements[1].m_Value.m_Text, R"(C:\models\bunny.obj)");
    EXPECT_EQ(syntax.m_Statements[2].m_Value.m_Text, R"(\\server\share\new\table.obj)");
    EXPECT_EQ(syntax.m_Statements[3].m_Value.m_Text, R"(say "C:\" \ then \n)");
    EXPECT_EQ(syntax.m_Statements[4].m_Value.m_Text, R"(\x\0\u3042\日本)");
    // Columns after such a string count every character: the string with its quotes is
    // columns 5 to 25 (19 characters inside), so the missing ';' belongs at column 26.
    EXPECT_EQ(errorOf(R"(a = "C:\models\bunny.obj" b;)"),
              "test.cfg:1:26: error: expected ';' after the value of 'a', found 'b'");
}

// "C:\models\" ends in \", which is an escaped quote: the string runs on to the end of
// the line, and the message says how to write the backslash. Column 5: the opening quote.
TEST(framework_scene_parser, error_backslash_before_the_closing_quote)
{
    EXPECT_EQ(errorOf(R"(f = "C:\models\";)"),
              "test.cfg:1:5: error: unterminated string: missing closing '\"' before the end of the line "
              "(\\\" is a quote inside the string; write a backslash just before the closing quote as \\\\)");
}

// The error points at the "/*" that is never closed: line 2, after two spaces.
TEST(framework_scene_parser, error_unterminated_block_comment)
{
    EXPECT_EQ(errorOf("a = 1;\n  /* never closed\nb = 2;"),
              "test.cfg:2:3: error: unterminated comment: '/*' has no matching '*/'");
    // Block comments do not nest: the first "*/" ends the comment, 'y' (column 12)
    // is read as a name, and the second "*/" is at column 14:
    // '/'1 '*'2 ' '3 '/'4 '*'5 ' '6 'x'7 ' '8 '*'9 '/'10 ' '11 'y'12 ' '13 '*'14
    EXPECT_EQ(errorOf("/* /* x */ y */"), "test.cfg:1:14: error: unexpected '*/' with no comment open");
}

TEST(framework_scene_parser, error_depth_limit)
{
    // The 65th "b {" is line 65; its '{' is column 3.
    EXPECT_EQ(errorOf(repeat("b {\n", 65) + repeat("}\n", 65)),
              "test.cfg:65:3: error: blocks nested too deeply (limit 64)");
    // Far deeper input stops at the same place without exhausting the stack:
    // each "b{" is 2 columns, so the 65th '{' is column 130.
    EXPECT_EQ(errorOf(repeat("b{", 100000)), "test.cfg:1:130: error: blocks nested too deeply (limit 64)");
}

TEST(framework_scene_parser, error_malformed_numbers)
{
    // Each value starts at column 5, after "a = ".
    EXPECT_EQ(errorOf("a = 1.2.3;"), "test.cfg:1:5: error: malformed number '1.2.3'");
    EXPECT_EQ(errorOf("a = 1e;"), "test.cfg:1:5: error: malformed number '1e'");
    EXPECT_EQ(errorOf("a = 1e+;"), "test.cfg:1:5: error: malformed number '1e+'");
    EXPECT_EQ(errorOf("a = 12abc;"), "test.cfg:1:5: error: malformed number '12abc'");
    EXPECT_EQ(errorOf("a = 1e999;"), "test.cfg:1:5: error: number '1e999' is out of range");
    // A sign alone is no number.
    EXPECT_EQ(errorOf("a = - 1;"), "test.cfg:1:5: error: unexpected character '-'");
}

TEST(framework_scene_parser, error_unexpected_ascii_characters)
{
    EXPECT_EQ(errorOf("a = 1; @"), "test.cfg:1:8: error: unexpected character '@'");
    EXPECT_EQ(errorOf("a = 'x';"),
              "test.cfg:1:5: error: unexpected character '''; strings are written in double quotes \"...\"");
    EXPECT_EQ(errorOf("a\x01;"), "test.cfg:1:2: error: unexpected control character U+0001");
    EXPECT_EQ(errorOf("a; */"), "test.cfg:1:4: error: unexpected '*/' with no comment open");
    EXPECT_EQ(errorOf("a / b;"), "test.cfg:1:3: error: unexpected character '/'");
}

// Outside comments and strings, a non-ASCII character is an error that shows
// the character and its code point. Full-width letters and symbols (typed with a
// Japanese input method left on) get a hint naming the ASCII character meant.
TEST(framework_scene_parser, error_full_width_characters)
{
    // "shading_type " is 13 characters: the full-width '＝' is column 14.
    EXPECT_EQ(errorOf("shading_type ＝ flat;"),
              "test.cfg:1:14: error: unexpected full-width character '＝' (U+FF1D); use ASCII '='");
    // '/'1 '*'2 ' '3 '三'4 '角'5 '形'6 ' '7 '*'8 '/'9 ' '10 'ｆ'11
    EXPECT_EQ(errorOf("/* 三角形 */ ｆ = 1;"),
              "test.cfg:1:11: error: unexpected full-width character 'ｆ' (U+FF46); use ASCII 'f'");
    // Full-width 'Ｘ' in the middle of a name: "shading" is 7 characters.
    EXPECT_EQ(errorOf("shadingＸ = 1;"),
              "test.cfg:1:8: error: unexpected full-width character 'Ｘ' (U+FF38); use ASCII 'X'");
    // The ideographic space U+3000 right after "a".
    EXPECT_EQ(errorOf("a　= 1;"),
              "test.cfg:1:2: error: unexpected full-width character '　' (U+3000); use an ASCII space");
    // Full-width ';' on line 2 after "b = 2".
    EXPECT_EQ(errorOf("a;\nb = 2；"),
              "test.cfg:2:6: error: unexpected full-width character '；' (U+FF1B); use ASCII ';'");
}

TEST(framework_scene_parser, error_other_non_ascii_characters)
{
    // Curly quotes pasted from a document: the '“' is column 5.
    EXPECT_EQ(errorOf("f = “a.obj”;"), "test.cfg:1:5: error: unexpected character '“' (U+201C); use ASCII '\"'");
    // A letter with no ASCII look-alike.
    EXPECT_EQ(errorOf("é = 1;"), "test.cfg:1:1: error: unexpected character 'é' (U+00E9); "
                                 "only ASCII is allowed outside comments and strings");
    // A byte that does not start a UTF-8 character (Shift_JIS outside a comment).
    EXPECT_EQ(errorOf("a = \x93\xFA;"), "test.cfg:1:5: error: unexpected byte 0x93, "
                                        "which is not valid UTF-8 (save the scene file as UTF-8)");
    // A byte order mark anywhere but the start is not skipped.
    EXPECT_EQ(errorOf("a;\xEF\xBB\xBF"), "test.cfg:1:3: error: unexpected character '\xEF\xBB\xBF' (U+FEFF); "
                                         "only ASCII is allowed outside comments and strings");
}

// The position and message are also available separately.
TEST(framework_scene_parser, error_parts)
{
    try {
        parse("a = ;");
        FAIL() << "expected an InputError";
    } catch (const InputError &e) {
        EXPECT_EQ(e.pos().m_File, kFile);
        EXPECT_EQ(e.pos().m_Line, 1);
        EXPECT_EQ(e.pos().m_Column, 5);
        EXPECT_EQ(e.message().rfind("expected a value after '='", 0), 0u);
    }
}

// ---------------------------------------------------------------------------
// Suggestions

namespace {
const std::vector<std::string> kMeshKeys = {"shading_type", "filename", "transform", "material"};
}

// One letter missing: distance 1, within max(1, 11 / 3) = 3.
TEST(framework_suggest, typo)
{
    EXPECT_EQ(nearestName("shadng_type", kMeshKeys), "shading_type");
    EXPECT_EQ(nearestName("filenme", kMeshKeys), "filename");
    EXPECT_EQ(nearestName("shading_tpye_x", kMeshKeys), "shading_type"); // a swap and 2 extra: 3, limit 14 / 3 = 4
}

// Swapping two neighbours is one edit. "ofv" has a limit of max(1, 3 / 3) = 1, so
// it is only suggested because the swap counts once (plain Levenshtein says 2).
TEST(framework_suggest, transposition)
{
    EXPECT_EQ(nearestName("ofv", {"fov", "position"}), "fov");
    EXPECT_EQ(nearestName("fielname", kMeshKeys), "filename");
    EXPECT_EQ(nearestName("shadnig_type", kMeshKeys), "shading_type");
}

// ASCII case does not count as a difference.
TEST(framework_suggest, case_insensitive)
{
    EXPECT_EQ(nearestName("Shading_Type", kMeshKeys), "shading_type");
    EXPECT_EQ(nearestName("FILENAME", kMeshKeys), "filename");
    EXPECT_EQ(nearestName("FOV", {"fov"}), "fov"); // distance 0, even for a short word
}

TEST(framework_suggest, nothing_close)
{
    EXPECT_EQ(nearestName("colour", kMeshKeys), "");
    EXPECT_EQ(nearestName("xyz", {"fov"}), ""); // 3 edits, limit 1
    EXPECT_EQ(nearestName("shading_type", {}), "");
    EXPECT_EQ(nearestName("", kMeshKeys), ""); // every key needs more than 1 insertion
}

// The limit is max(1, size / 3): 2 for a 6-letter word.
TEST(framework_suggest, limit)
{
    EXPECT_EQ(nearestName("abcdef", {"abcdxy"}), "abcdxy"); // 2 substitutions
    EXPECT_EQ(nearestName("abcdef", {"abcxyz"}), "");       // 3 substitutions
    EXPECT_EQ(nearestName("ab", {"xb"}), "xb");             // size 2: limit 1, not 0
    EXPECT_EQ(nearestName("ab", {"xy"}), "");
}

// The closest candidate wins; between equally close ones, the first listed.
TEST(framework_suggest, closest_then_first)
{
    EXPECT_EQ(nearestName("cat", {"bat", "cab"}), "bat");
    EXPECT_EQ(nearestName("cat", {"cab", "bat"}), "cab");
    EXPECT_EQ(nearestName("shading_typ", {"shading_types", "shading_type"}), "shading_type"); // 2 vs 1
}

TEST(framework_suggest, did_you_mean)
{
    EXPECT_EQ(didYouMean("shadng_type", kMeshKeys).m_En, "; did you mean 'shading_type'?");
    EXPECT_EQ(didYouMean("shadng_type", kMeshKeys).m_Ja, "。'shading_type' の間違いではありませんか?");
    EXPECT_EQ(didYouMean("colour", kMeshKeys).m_En, "");
    EXPECT_EQ(didYouMean("colour", kMeshKeys).m_Ja, "");
    // The message of SPEC section 4.
    EXPECT_EQ("unknown key 'shadng_type' in triangle_mesh" + didYouMean("shadng_type", kMeshKeys).m_En,
              "unknown key 'shadng_type' in triangle_mesh; did you mean 'shading_type'?");
}
