#include "mesh/PlyHeader.h"

#include <charconv>

#include "core/InputError.h"
#include "mesh/MeshText.h"

namespace {

struct TypeName
{
    const char *m_Name;
    PlyType m_Type;
};

const TypeName kTypeNames[] = {
    {"char", PlyType::Int8},       {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},
    {"uint8", PlyType::UInt8},     {"short", PlyType::Int16},     {"int16", PlyType::Int16},
    {"ushort", PlyType::UInt16},   {"uint16", PlyType::UInt16},   {"int", PlyType::Int32},
    {"int32", PlyType::Int32},     {"uint", PlyType::UInt32},     {"uint32", PlyType::UInt32},
    {"float", PlyType::Float32},   {"float32", PlyType::Float32}, {"double", PlyType::Float64},
    {"float64", PlyType::Float64},
};

struct Token
{
    std::string_view m_Text;
    long m_Column;
};

class HeaderParser
{
public:
    HeaderParser(std::string_view bytes, const std::string &fileName) : m_Bytes(bytes), m_File(fileName) {}

    PlyHeader parse();

private:
    std::string_view m_Bytes;
    const std::string &m_File;
    size_t m_Pos = 0; // start of the next line
    long m_Line = 0;
    std::vector<Token> m_Tokens; // of the current line
    long m_LineEndColumn = 1;
    PlyHeader m_Header;
    bool m_HaveFormat = false;

    [[noreturn]] void fail(long column, const Text &message, const WordedValues &values = {}) const
    {
        throw InputError(SourcePos{m_File, m_Line, column}, message, values);
    }
    // Column of token i, or of the line end when the line has fewer tokens.
    long columnOf(size_t i) const { return i < m_Tokens.size() ? m_Tokens[i].m_Column : m_LineEndColumn; }
    Worded found(size_t i) const
    {
        return i < m_Tokens.size() ? Worded(meshtext::quote(m_Tokens[i].m_Text)) : Worded("end of line", "行の終わり");
    }
    // The number of elements named by token 1 (on an 'element' line) is token 2: it must be a count.
    [[noreturn]] void failOnCount(const Text &message) const
    {
        fail(m_Tokens[2].m_Column, message, {{"element", std::string(m_Tokens[1].m_Text)}, {"found", found(2)}});
    }

    bool nextLine();
    void expectTokenCount(size_t n, const Text &what) const;
    void parseFormat();
    void parseElement();
    void parseProperty();
    PlyType parseType(size_t i) const;
};

bool HeaderParser::nextLine()
{
    if (m_Pos >= m_Bytes.size())
        return false;
    ++m_Line;
    size_t end = m_Pos;
    while (end < m_Bytes.size() && !meshtext::isLineEnd(m_Bytes[end]))
        ++end;

    m_Tokens.clear();
    size_t i = m_Pos;
    while (i < end) {
        if (meshtext::isBlank(m_Bytes[i])) {
            ++i;
            continue;
        }
        const size_t start = i;
        while (i < end && !meshtext::isBlank(m_Bytes[i]))
            ++i;
        m_Tokens.push_back({m_Bytes.substr(start, i - start), static_cast<long>(start - m_Pos) + 1});
    }
    m_LineEndColumn = static_cast<long>(end - m_Pos) + 1;

    // LF, CRLF or a lone CR ends the line.
    if (end < m_Bytes.size() && m_Bytes[end] == '\r' && end + 1 < m_Bytes.size() && m_Bytes[end + 1] == '\n')
        ++end;
    m_Pos = end < m_Bytes.size() ? end + 1 : end;
    return true;
}

void HeaderParser::expectTokenCount(size_t n, const Text &what) const
{
    const Worded whatWorded(what.m_En, what.m_Ja);
    if (m_Tokens.size() < n)
        fail(columnOf(m_Tokens.size()),
             {"expected {what}, found end of line", "{what}が必要ですが、行が終わっています"}, {{"what", whatWorded}});
    if (m_Tokens.size() > n)
        fail(columnOf(n), {"unexpected {found} after {what}", "{what}の後に余分な {found} があります"},
             {{"what", whatWorded}, {"found", found(n)}});
}

PlyHeader HeaderParser::parse()
{
    if (!nextLine() || m_Tokens.size() != 1 || m_Tokens[0].m_Text != "ply") {
        m_Line = 1; // also for an empty file
        fail(1,
             {"not a PLY file: the first line must be 'ply'", "PLY ファイルではありません: 1 行目は 'ply' のはずです"});
    }

    for (;;) {
        if (!nextLine())
            fail(1, {"the header has no 'end_header' line (the file ends in the header)",
                     "ヘッダーに 'end_header' の行がありません (ヘッダーの途中でファイルが終わっています)"});
        if (m_Tokens.empty())
            continue;
        const std::string_view keyword = m_Tokens[0].m_Text;
        if (keyword == "format") {
            parseFormat();
        } else if (keyword == "comment" || keyword == "obj_info") {
            continue;
        } else if (keyword == "element") {
            parseElement();
        } else if (keyword == "property") {
            parseProperty();
        } else if (keyword == "end_header") {
            expectTokenCount(1, {"'end_header'", "'end_header'"});
            break;
        } else {
            fail(m_Tokens[0].m_Column,
                 {"unknown header keyword {found}: expected format, comment, obj_info, element, property or end_header",
                  "ヘッダーのキーワード {found} は使えません: format, comment, obj_info, element, property, "
                  "end_header のどれかを書いてください"},
                 {{"found", found(0)}});
        }
    }
    if (!m_HaveFormat)
        fail(1, {"the header has no 'format' line", "ヘッダーに 'format' の行がありません"});
    m_Header.m_BodyOffset = m_Pos;
    m_Header.m_BodyLine = m_Line + 1;
    return std::move(m_Header);
}

void HeaderParser::parseFormat()
{
    if (m_HaveFormat)
        fail(m_Tokens[0].m_Column, {"a second 'format' line", "'format' の行が 2 つあります"});
    if (m_Tokens.size() < 2)
        fail(columnOf(1), {"expected ascii, binary_little_endian or binary_big_endian after 'format'",
                           "'format' の後には ascii, binary_little_endian, binary_big_endian のどれかが必要です"});
    const std::string_view name = m_Tokens[1].m_Text;
    if (name == "ascii")
        m_Header.m_Format = PlyFormat::Ascii;
    else if (name == "binary_little_endian")
        m_Header.m_Format = PlyFormat::BinaryLittleEndian;
    else if (name == "binary_big_endian")
        m_Header.m_Format = PlyFormat::BinaryBigEndian;
    else
        fail(m_Tokens[1].m_Column,
             {"unknown format {found}: expected ascii, binary_little_endian or binary_big_endian",
              "形式 {found} は読めません: ascii, binary_little_endian, binary_big_endian のどれかを書いてください"},
             {{"found", found(1)}});
    if (m_Tokens.size() < 3)
        fail(columnOf(2), {"expected a version number (1.0) after the format name",
                           "形式の名前の後にはバージョン番号 (1.0) が必要です"});
    if (m_Tokens[2].m_Text != "1.0" && m_Tokens[2].m_Text != "1")
        fail(m_Tokens[2].m_Column,
             {"unsupported PLY version {found}: expected 1.0",
              "PLY のバージョン {found} には対応していません: 1.0 のはずです"},
             {{"found", found(2)}});
    expectTokenCount(3, {"the version number", "バージョン番号"});
    m_HaveFormat = true;
}

void HeaderParser::parseElement()
{
    if (m_Tokens.size() < 2)
        fail(columnOf(1), {"expected an element name after 'element'", "'element' の後には要素の名前が必要です"});
    if (m_Tokens.size() < 3)
        fail(columnOf(2), {"expected the number of '{element}' elements", "'{element}' 要素の数が必要です"},
             {{"element", std::string(m_Tokens[1].m_Text)}});
    PlyElement element;
    element.m_Name = std::string(m_Tokens[1].m_Text);
    element.m_Line = m_Line;
    element.m_NameColumn = m_Tokens[1].m_Column;
    element.m_CountColumn = m_Tokens[2].m_Column;

    const std::string_view count = m_Tokens[2].m_Text;
    if (!count.empty() && count[0] == '-')
        failOnCount({"the number of '{element}' elements must not be negative, found {found}",
                     "'{element}' 要素の数は負にできませんが、{found}があります"});
    std::from_chars_result r = std::from_chars(count.data(), count.data() + count.size(), element.m_Count);
    if (r.ec == std::errc::result_out_of_range)
        failOnCount({"the number of '{element}' elements is too large: {found}",
                     "'{element}' 要素の数が大きすぎます: {found}"});
    if (r.ec != std::errc() || r.ptr != count.data() + count.size())
        failOnCount({"expected the number of '{element}' elements, found {found}",
                     "'{element}' 要素の数が必要ですが、{found}があります"});
    expectTokenCount(3, {"the element count", "要素の数"});

    for (const PlyElement &other : m_Header.m_Elements)
        if (other.m_Name == element.m_Name)
            fail(m_Tokens[1].m_Column, {"a second element named '{element}'", "'{element}' という要素が 2 つあります"},
                 {{"element", element.m_Name}});
    m_Header.m_Elements.push_back(std::move(element));
}

PlyType HeaderParser::parseType(size_t i) const
{
    if (i >= m_Tokens.size())
        fail(columnOf(i),
             {"expected a property type, found end of line", "プロパティの型が必要ですが、行が終わっています"});
    for (const TypeName &t : kTypeNames)
        if (m_Tokens[i].m_Text == t.m_Name)
            return t.m_Type;
    fail(m_Tokens[i].m_Column,
         {"unknown property type {found}: expected char, uchar, short, ushort, int, uint, float, double, int8, uint8, "
          "int16, uint16, int32, uint32, float32 or float64",
          "プロパティの型 {found} はありません: char, uchar, short, ushort, int, uint, float, double, int8, uint8, "
          "int16, uint16, int32, uint32, float32, float64 のどれかを書いてください"},
         {{"found", found(i)}});
}

void HeaderParser::parseProperty()
{
    if (m_Header.m_Elements.empty())
        fail(m_Tokens[0].m_Column,
             {"a 'property' line before any 'element' line", "'element' の行より前に 'property' の行があります"});
    PlyProperty property;
    property.m_Line = m_Line;
    size_t nameIndex = 2;
    if (m_Tokens.size() >= 2 && m_Tokens[1].m_Text == "list") {
        property.m_IsList = true;
        property.m_CountType = parseType(2);
        if (!plyTypeIsInteger(property.m_CountType))
            fail(m_Tokens[2].m_Column,
                 {"a list count type must be an integer type, found {found}",
                  "リストの個数の型は整数型でなければなりませんが、{found}があります"},
                 {{"found", found(2)}});
        property.m_Type = parseType(3);
        nameIndex = 4;
    } else {
        property.m_Type = parseType(1);
    }
    if (nameIndex >= m_Tokens.size())
        fail(columnOf(nameIndex),
             {"expected a property name, found end of line", "プロパティの名前が必要ですが、行が終わっています"});
    property.m_Name = std::string(m_Tokens[nameIndex].m_Text);
    property.m_NameColumn = m_Tokens[nameIndex].m_Column;
    expectTokenCount(nameIndex + 1, {"the property name", "プロパティの名前"});
    m_Header.m_Elements.back().m_Properties.push_back(std::move(property));
}

} // namespace

const char *plyTypeName(PlyType type)
{
    for (const TypeName &t : kTypeNames)
        if (t.m_Type == type)
            return t.m_Name;
    return "?";
}

PlyHeader parsePlyHeader(std::string_view bytes, const std::string &fileName)
{
    return HeaderParser(bytes, fileName).parse();
}
