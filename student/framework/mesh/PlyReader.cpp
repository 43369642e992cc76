// PLY reader.
//
// Details beyond the header's summary:
// - Records are numbered from 0 in messages ("element 'face' #12 of 400"), like the
//   vertex indices that faces use.
// - Every number the mesh uses (coordinates, normals, texcoords) must be finite.
// - Partial normals (nx without ny, ...) are ignored. Texcoord pairs are looked up in
//   the order s/t, u/v, texture_u/texture_v, texture_s/texture_t; the first complete
//   pair is used. A per-face "texcoord" list takes precedence over per-vertex texcoords.
// - Elements other than "vertex" and "face" (edge, material, tristrips, ...) are
//   skipped, so a file without a "face" element gives a mesh without triangles.
// - Before reading the body, every element's declared count is checked against the
//   bytes left in the file, so lying headers fail before any large allocation.
// - A face has at most kMaxFaceCorners (65536) corners.
// - Data after the last element is ignored.
#include "mesh/PlyReader.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "core/InputError.h"
#include "mesh/MeshText.h"
#include "mesh/PlyHeader.h"
#include "mesh/ReadFile.h"

namespace {

#if defined(__BYTE_ORDER__) && defined(__ORDER_BIG_ENDIAN__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
constexpr bool kHostBigEndian = true;
#else
constexpr bool kHostBigEndian = false;
#endif

// What the reader does with a property. X..V double as indices (minus 1) into
// the per-record value slots.
enum class Role : unsigned char { Skip, X, Y, Z, NX, NY, NZ, U, V, Indices, FaceTexcoords };

constexpr int kValueSlots = 8;

struct Layout
{
    int m_VertexElement = -1;
    int m_FaceElement = -1;
    std::vector<std::vector<Role>> m_Roles; // per element, per property
    bool m_HasNormals = false;
    bool m_HasTexcoords = false;
    bool m_HasFaceTexcoords = false;
};

// ---------------------------------------------------------------------------
// Header checks

[[noreturn]] void failHeader(const std::string &file, long line, long column, const Text &message,
                             const WordedValues &values = {})
{
    throw InputError(SourcePos{file, line, column}, message, values);
}

int findProperty(const PlyElement &element, const char *name)
{
    for (size_t i = 0; i < element.m_Properties.size(); ++i)
        if (element.m_Properties[i].m_Name == name)
            return static_cast<int>(i);
    return -1;
}

// Index of the scalar property called name, or -1. A list of that name is an error.
int findScalar(const PlyElement &element, const char *name, const std::string &file)
{
    const int i = findProperty(element, name);
    if (i >= 0 && element.m_Properties[i].m_IsList)
        failHeader(file, element.m_Properties[i].m_Line, element.m_Properties[i].m_NameColumn,
                   {"property '{property}' of element '{element}' must be a scalar, not a list",
                    "要素 '{element}' のプロパティ '{property}' はリストではなくスカラーにしてください"},
                   {{"property", name}, {"element", element.m_Name}});
    return i;
}

void assignVertexRoles(const PlyElement &element, std::vector<Role> &roles, Layout &layout, const std::string &file)
{
    const char *coordinates[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
        const int i = findScalar(element, coordinates[k], file);
        if (i < 0)
            failHeader(file, element.m_Line, element.m_NameColumn,
                       {"element 'vertex' has no property '{property}'",
                        "要素 'vertex' にプロパティ '{property}' がありません"},
                       {{"property", coordinates[k]}});
        roles[i] = static_cast<Role>(static_cast<int>(Role::X) + k);
    }

    const int nx = findScalar(element, "nx", file), ny = findScalar(element, "ny", file),
              nz = findScalar(element, "nz", file);
    if (nx >= 0 && ny >= 0 && nz >= 0) {
        roles[nx] = Role::NX;
        roles[ny] = Role::NY;
        roles[nz] = Role::NZ;
        layout.m_HasNormals = true;
    }

    const char *pairs[4][2] = {{"s", "t"}, {"u", "v"}, {"texture_u", "texture_v"}, {"texture_s", "texture_t"}};
    for (const auto &pair : pairs) {
        const int u = findScalar(element, pair[0], file), v = findScalar(element, pair[1], file);
        if (u >= 0 && v >= 0) {
            roles[u] = Role::U;
            roles[v] = Role::V;
            layout.m_HasTexcoords = true;
            break;
        }
    }
}

void assignFaceRoles(const PlyElement &element, std::vector<Role> &roles, Layout &layout, const std::string &file)
{
    int i = findProperty(element, "vertex_indices");
    if (i < 0)
        i = findProperty(element, "vertex_index");
    if (i < 0)
        failHeader(file, element.m_Line, element.m_NameColumn,
                   {"element 'face' has no list property 'vertex_indices' (or 'vertex_index')",
                    "要素 'face' にリストのプロパティ 'vertex_indices' (または 'vertex_index') がありません"});
    const PlyProperty &indices = element.m_Properties[i];
    if (!indices.m_IsList)
        failHeader(file, indices.m_Line, indices.m_NameColumn,
                   {"property '{property}' must be a list", "プロパティ '{property}' はリストにしてください"},
                   {{"property", indices.m_Name}});
    if (!plyTypeIsInteger(indices.m_Type))
        failHeader(file, indices.m_Line, indices.m_NameColumn,
                   {"the vertex indices must have an integer type, not '{type}'",
                    "頂点のインデックスは整数型にしてください ('{type}' ではなく)"},
                   {{"type", plyTypeName(indices.m_Type)}});
    roles[i] = Role::Indices;

    const int t = findProperty(element, "texcoord");
    if (t >= 0 && element.m_Properties[t].m_IsList) {
        roles[t] = Role::FaceTexcoords;
        layout.m_HasFaceTexcoords = true;
    }
}

Layout buildLayout(const PlyHeader &header, const std::string &file)
{
    Layout layout;
    for (size_t e = 0; e < header.m_Elements.size(); ++e) {
        const PlyElement &element = header.m_Elements[e];
        layout.m_Roles.emplace_back(element.m_Properties.size(), Role::Skip);
        if (element.m_Name == "vertex") {
            if (element.m_Count > std::numeric_limits<unsigned int>::max())
                failHeader(
                    file, element.m_Line, element.m_CountColumn,
                    {"too many vertices for one mesh: {count}", "1 つのメッシュとしては頂点が多すぎます: {count}"},
                    {{"count", std::to_string(element.m_Count)}});
            layout.m_VertexElement = static_cast<int>(e);
            assignVertexRoles(element, layout.m_Roles.back(), layout, file);
        } else if (element.m_Name == "face") {
            layout.m_FaceElement = static_cast<int>(e);
            assignFaceRoles(element, layout.m_Roles.back(), layout, file);
        }
    }
    return layout;
}

// The least a record of element can take up: bytes (binary) or numbers (ascii).
// Faces need at least 3 indices.
uint64_t minRecordUnits(const PlyElement &element, const std::vector<Role> &roles, bool binary)
{
    uint64_t units = 0;
    for (size_t i = 0; i < element.m_Properties.size(); ++i) {
        const PlyProperty &p = element.m_Properties[i];
        const uint64_t minItems = roles[i] == Role::Indices ? 3 : 0;
        if (binary)
            units += p.m_IsList ? plyTypeSize(p.m_CountType) + minItems * plyTypeSize(p.m_Type) : plyTypeSize(p.m_Type);
        else
            units += p.m_IsList ? 1 + minItems : 1;
    }
    return units;
}

// Fails: element's count of records, of at least units each, does not fit in the bodyBytes after
// the header once the elements before it have taken used.
[[noreturn]] void failOnCountsThatDoNotFit(const PlyElement &element, uint64_t units, uint64_t used, uint64_t bodyBytes,
                                           bool binary, const std::string &file)
{
    const std::string n = std::to_string(units);
    const std::string unit = binary ? n + " bytes" : n + " numbers (of at least 2 bytes)";
    const Worded entries(element.m_Count == 1 ? " entry of at least " + unit : " entries of at least " + unit + " each",
                         binary ? " (各 " + n + " バイト以上) "
                                : " (それぞれ数値 " + n + " 個以上、数値 1 個は 2 バイト以上) ");
    const std::string u = std::to_string(used);
    const Worded before = used == 0 ? Worded("")
                          : binary  ? Worded(" after the " + u + " bytes that the elements before it need",
                                             " (前の要素が " + u + " バイトを使います)")
                                    : Worded(" after the " + u + " numbers that the elements before it need",
                                             " (前の要素が数値 " + u + " 個を使います)");
    failHeader(file, element.m_Line, element.m_CountColumn,
               {"element '{element}' declares {count}{entries}, more than the {bytes} bytes after the header can "
                "hold{before}",
                "要素 '{element}' は {count} 個{entries}あるとしていますが、ヘッダーの後の {bytes} "
                "バイトには入りきりません{before}"},
               {{"element", element.m_Name},
                {"count", std::to_string(element.m_Count)},
                {"entries", entries},
                {"bytes", std::to_string(bodyBytes)},
                {"before", before}});
}

// Refuses headers whose counts cannot fit in the rest of the file, before anything is allocated.
void checkCountsAgainstSize(const PlyHeader &header, const Layout &layout, uint64_t bodyBytes, const std::string &file)
{
    const bool binary = header.m_Format != PlyFormat::Ascii;
    // An ascii number takes at least one character and one separator (except the last).
    const uint64_t budget = binary ? bodyBytes : (bodyBytes + 1) / 2;
    uint64_t used = 0;
    for (size_t e = 0; e < header.m_Elements.size(); ++e) {
        const PlyElement &element = header.m_Elements[e];
        const uint64_t units = minRecordUnits(element, layout.m_Roles[e], binary);
        if (units == 0 || element.m_Count == 0)
            continue;
        if (element.m_Count > (budget - used) / units)
            failOnCountsThatDoNotFit(element, units, used, bodyBytes, binary, file);
        used += element.m_Count * units;
    }
}

// ---------------------------------------------------------------------------
// Sources of values: one for ascii, one per byte order for binary. They share an
// interface so that the body reader below is written once.

// A position in the body, for messages.
struct Mark
{
    const char *m_Ptr = nullptr;
    long m_Line = 0;
    const char *m_LineStart = nullptr;
};

Worded recordName(const PlyElement *element, uint64_t record)
{
    const std::string number = "#" + std::to_string(record), count = std::to_string(element->m_Count);
    return {"element '" + element->m_Name + "' " + number + " of " + count,
            "要素 '" + element->m_Name + "' " + number + " (全 " + count + " 個)"};
}

// The values of a message about a record: its name and more.
WordedValues recordValues(const Worded &record, WordedValues more = {})
{
    more.emplace_back("record", record);
    return more;
}

const Text kNotFinite = {"{record}: property '{property}' is not a finite number ({value})",
                         "{record}: プロパティ '{property}' が有限の数値ではありません ({value})"};
const Text kFileEndsInside = {"file ends inside {record}", "{record} の途中でファイルが終わっています"};
const Text kNegativeCount = {"{record}: list '{list}' has a negative count {count}",
                             "{record}: リスト '{list}' の個数 {count} が負です"};

template <class T, bool Swap>
T load(const char *p)
{
    unsigned char b[sizeof(T)];
    std::memcpy(b, p, sizeof(T));
    if (Swap)
        for (size_t i = 0; i < sizeof(T) / 2; ++i)
            std::swap(b[i], b[sizeof(T) - 1 - i]);
    T value;
    std::memcpy(&value, b, sizeof(T));
    return value;
}

template <class R, bool Swap>
R loadAs(const char *p, PlyType type)
{
    switch (type) {
    case PlyType::Int8:
        return static_cast<R>(load<int8_t, Swap>(p));
    case PlyType::UInt8:
        return static_cast<R>(load<uint8_t, Swap>(p));
    case PlyType::Int16:
        return static_cast<R>(load<int16_t, Swap>(p));
    case PlyType::UInt16:
        return static_cast<R>(load<uint16_t, Swap>(p));
    case PlyType::Int32:
        return static_cast<R>(load<int32_t, Swap>(p));
    case PlyType::UInt32:
        return static_cast<R>(load<uint32_t, Swap>(p));
    case PlyType::Float32:
        return static_cast<R>(load<float, Swap>(p));
    case PlyType::Float64:
        return static_cast<R>(load<double, Swap>(p));
    }
    return R();
}

template <bool Swap>
class BinarySource
{
public:
    static constexpr bool kBinary = true;
    static constexpr bool kSwap = Swap;

    BinarySource(std::string_view bytes, size_t bodyOffset, const std::string &file)
        : m_Begin(bytes.data()), m_P(bytes.data() + bodyOffset), m_End(bytes.data() + bytes.size()), m_File(file)
    {}

    void beginRecord(const PlyElement &element, uint64_t record)
    {
        m_Element = &element;
        m_Record = record;
    }
    Worded recordName() const { return ::recordName(m_Element, m_Record); }

    double readReal(const PlyProperty &p) { return loadAs<double, Swap>(take(plyTypeSize(p.m_Type)), p.m_Type); }
    // Only called for integer types (checked in the header).
    int64_t readIndex(const PlyProperty &p) { return loadAs<int64_t, Swap>(take(plyTypeSize(p.m_Type)), p.m_Type); }
    void skipScalar(const PlyProperty &p) { take(plyTypeSize(p.m_Type)); }

    uint64_t readListCount(const PlyProperty &p)
    {
        const int64_t n = loadAs<int64_t, Swap>(take(plyTypeSize(p.m_CountType)), p.m_CountType);
        if (n < 0)
            failAt(lastMark(), kNegativeCount,
                   recordValues(recordName(), {{"list", p.m_Name}, {"count", std::to_string(n)}}));
        const size_t itemSize = plyTypeSize(p.m_Type);
        const size_t left = static_cast<size_t>(m_End - m_P);
        if (static_cast<uint64_t>(n) > left / itemSize)
            failAt(lastMark(),
                   {"{record}: list '{list}' claims {count} entries of {size} bytes, more than the {left} bytes left "
                    "in the file",
                    "{record}: リスト '{list}' は {size} バイトの要素が {count} 個あるとしていますが、"
                    "ファイルの残りは {left} バイトしかありません"},
                   recordValues(recordName(), {{"list", p.m_Name},
                                               {"count", std::to_string(n)},
                                               {"size", std::to_string(itemSize)},
                                               {"left", std::to_string(left)}}));
        return static_cast<uint64_t>(n);
    }
    void skipList(const PlyProperty &p)
    {
        const uint64_t n = readListCount(p);
        m_P += n * plyTypeSize(p.m_Type);
    }
    // The items of a list whose count readListCount has just checked.
    const char *takeListItems(uint64_t n, const PlyProperty &p)
    {
        const char *items = m_P;
        m_P += n * plyTypeSize(p.m_Type);
        return items;
    }

    // The start of all count records of element, each recordSize bytes (no lists);
    // the file must hold them all.
    const char *takeRecords(const PlyElement &element, size_t recordSize)
    {
        const size_t left = static_cast<size_t>(m_End - m_P);
        if (element.m_Count > left / recordSize) {
            beginRecord(element, left / recordSize);
            failAt(Mark{m_End, 0, nullptr}, kFileEndsInside, recordValues(recordName()));
        }
        const char *start = m_P;
        m_P += element.m_Count * recordSize;
        return start;
    }

    Mark lastMark() const { return Mark{m_Last, 0, nullptr}; }
    // Binary data has no lines: the message says where in the file it is.
    [[noreturn]] void failAt(const Mark &mark, const Text &message, const WordedValues &values) const
    {
        const std::string offset = std::to_string(mark.m_Ptr - m_Begin);
        throw InputError(SourcePos{m_File, 0, 0},
                         {"{message} (at byte offset {offset})", "{message} (バイト位置 {offset})"},
                         {{"message", Worded(say(message, Lang::En, valuesIn(Lang::En, values)),
                                             say(message, Lang::Ja, valuesIn(Lang::Ja, values)))},
                          {"offset", offset}});
    }

private:
    const char *m_Begin;
    const char *m_P;
    const char *m_End;
    const char *m_Last = nullptr; // start of the last value read
    const std::string &m_File;
    const PlyElement *m_Element = nullptr;
    uint64_t m_Record = 0;

    const char *take(size_t n)
    {
        if (static_cast<size_t>(m_End - m_P) < n)
            failAt(Mark{m_End, 0, nullptr}, kFileEndsInside, recordValues(recordName()));
        m_Last = m_P;
        m_P += n;
        return m_Last;
    }
};

// For a token of an ascii body that is no number: control characters (NUL above
// all) mean that the data is binary.
Worded binaryHint(std::string_view token)
{
    for (char c : token)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
            return {" (the header says 'format ascii', but the data looks binary)",
                    " (ヘッダーには 'format ascii' とありますが、データはバイナリのようです)"};
    return std::string();
}

class AsciiSource
{
public:
    static constexpr bool kBinary = false;

    AsciiSource(std::string_view bytes, size_t bodyOffset, long bodyLine, const std::string &file)
        : m_P(bytes.data() + bodyOffset), m_End(bytes.data() + bytes.size()), m_LineStart(m_P), m_Line(bodyLine),
          m_File(file)
    {}

    void beginRecord(const PlyElement &element, uint64_t record)
    {
        m_Element = &element;
        m_Record = record;
    }
    Worded recordName() const { return ::recordName(m_Element, m_Record); }

    double readReal(const PlyProperty &p)
    {
        const std::string_view t = token();
        double value = 0;
        if (meshtext::parseReal(t.data(), t.data() + t.size(), value) != t.data() + t.size())
            failAt(m_Last,
                   {"{record}: expected a number for property '{property}', found {found}{hint}",
                    "{record}: プロパティ '{property}' には数値が必要ですが、{found} があります{hint}"},
                   recordValues(recordName(),
                                {{"property", p.m_Name}, {"found", meshtext::quote(t)}, {"hint", binaryHint(t)}}));
        return value;
    }
    int64_t readIndex(const PlyProperty &p)
    {
        return readInteger(
            [&] { return Worded("an entry of list '" + p.m_Name + "'", "リスト '" + p.m_Name + "' の要素"); });
    }
    void skipScalar(const PlyProperty &) { token(); }

    uint64_t readListCount(const PlyProperty &p)
    {
        const int64_t n = readInteger(
            [&] { return Worded("the count of list '" + p.m_Name + "'", "リスト '" + p.m_Name + "' の個数"); });
        if (n < 0)
            failAt(m_Last, kNegativeCount,
                   recordValues(recordName(), {{"list", p.m_Name}, {"count", std::to_string(n)}}));
        // Each entry needs at least one character and a separator.
        const uint64_t left = static_cast<uint64_t>(m_End - m_P);
        if (static_cast<uint64_t>(n) > (left + 1) / 2)
            failAt(m_Last,
                   {"{record}: list '{list}' claims {count} entries, more than the {left} bytes left in the file can "
                    "hold",
                    "{record}: リスト '{list}' は要素が {count} 個あるとしていますが、"
                    "ファイルの残り {left} バイトには入りきりません"},
                   recordValues(recordName(),
                                {{"list", p.m_Name}, {"count", std::to_string(n)}, {"left", std::to_string(left)}}));
        return static_cast<uint64_t>(n);
    }
    void skipList(const PlyProperty &p)
    {
        const uint64_t n = readListCount(p);
        for (uint64_t i = 0; i < n; ++i)
            token();
    }

    Mark lastMark() const { return m_Last; }
    [[noreturn]] void failAt(const Mark &mark, const Text &message, const WordedValues &values) const
    {
        throw InputError(SourcePos{m_File, mark.m_Line, static_cast<long>(mark.m_Ptr - mark.m_LineStart) + 1}, message,
                         values);
    }

private:
    const char *m_P;
    const char *m_End;
    const char *m_LineStart;
    long m_Line;
    Mark m_Last;
    const std::string &m_File;
    const PlyElement *m_Element = nullptr;
    uint64_t m_Record = 0;

    // Next whitespace-separated token; records may span lines.
    std::string_view token()
    {
        for (; m_P != m_End && meshtext::isSpace(*m_P); ++m_P) {
            // CRLF is counted at its LF.
            if (*m_P == '\n' || (*m_P == '\r' && (m_P + 1 == m_End || m_P[1] != '\n'))) {
                ++m_Line;
                m_LineStart = m_P + 1;
            }
        }
        if (m_P == m_End)
            failAt(Mark{m_P, m_Line, m_LineStart}, kFileEndsInside, recordValues(recordName()));
        m_Last = Mark{m_P, m_Line, m_LineStart};
        const char *start = m_P;
        while (m_P != m_End && !meshtext::isSpace(*m_P))
            ++m_P;
        return std::string_view(start, static_cast<size_t>(m_P - start));
    }

    // what() names the value; it is called only for a message, so only an error pays for it.
    template <class What>
    int64_t readInteger(const What &what)
    {
        const std::string_view t = token();
        int64_t value = 0;
        std::from_chars_result r = std::from_chars(t.data(), t.data() + t.size(), value);
        if (r.ec != std::errc() || r.ptr != t.data() + t.size())
            failAt(
                m_Last,
                {"{record}: expected an integer for {what}, found {found}{hint}",
                 "{record}: {what}には整数が必要ですが、{found} があります{hint}"},
                recordValues(recordName(), {{"what", what()}, {"found", meshtext::quote(t)}, {"hint", binaryHint(t)}}));
        return value;
    }
};

// ---------------------------------------------------------------------------
// The body: reads every element in file order into a MeshData.

template <class Source>
class BodyReader
{
public:
    BodyReader(Source &source, const PlyHeader &header, const Layout &layout)
        : m_Src(source), m_Header(header), m_Layout(layout)
    {
        if (layout.m_VertexElement >= 0)
            m_VertexCount = header.m_Elements[layout.m_VertexElement].m_Count;
    }

    MeshData read()
    {
        for (size_t e = 0; e < m_Header.m_Elements.size(); ++e) {
            const PlyElement &element = m_Header.m_Elements[e];
            if (static_cast<int>(e) == m_Layout.m_VertexElement)
                readVertices(element, m_Layout.m_Roles[e]);
            else if (static_cast<int>(e) == m_Layout.m_FaceElement)
                readFaces(element, m_Layout.m_Roles[e]);
            else if (!element.m_Properties.empty())
                skipElement(element);
        }
        expandPerVertexAttributes();
        return std::move(m_Mesh);
    }

private:
    Source &m_Src;
    const PlyHeader &m_Header;
    const Layout &m_Layout;
    uint64_t m_VertexCount = 0;
    MeshData m_Mesh;
    std::vector<vec3> m_VertexNormals;
    std::vector<vec2> m_VertexTexcoords;
    std::vector<uint32_t> m_Polygon; // the face being read, reused
    std::vector<double> m_PolygonTexcoords;

    double readFinite(const PlyProperty &p)
    {
        const double value = m_Src.readReal(p);
        if (!std::isfinite(value))
            m_Src.failAt(m_Src.lastMark(), kNotFinite,
                         recordValues(m_Src.recordName(), {{"property", p.m_Name}, {"value", std::to_string(value)}}));
        return value;
    }

    void skip(const PlyProperty &p)
    {
        if (p.m_IsList)
            m_Src.skipList(p);
        else
            m_Src.skipScalar(p);
    }

    // Binary vertices without list properties: every record has the same layout, so
    // the used properties are read at fixed offsets and the rest is jumped over.
    void readFixedSizeVertices(const PlyElement &element, const std::vector<Role> &roles)
    {
        struct Field
        {
            size_t m_Offset;
            PlyType m_Type;
            int m_Slot;
            const std::string *m_Name;
        };
        std::vector<Field> fields;
        size_t recordSize = 0;
        for (size_t i = 0; i < element.m_Properties.size(); ++i) {
            const PlyProperty &p = element.m_Properties[i];
            if (roles[i] != Role::Skip)
                fields.push_back({recordSize, p.m_Type, static_cast<int>(roles[i]) - 1, &p.m_Name});
            recordSize += plyTypeSize(p.m_Type);
        }
        const char *data = m_Src.takeRecords(element, recordSize);
        for (uint64_t r = 0; r < element.m_Count; ++r) {
            const char *record = data + r * recordSize;
            double v[kValueSlots] = {};
            for (const Field &f : fields) {
                v[f.m_Slot] = loadAs<double, Source::kSwap>(record + f.m_Offset, f.m_Type);
                if (!std::isfinite(v[f.m_Slot]))
                    m_Src.failAt(Mark{record + f.m_Offset, 0, nullptr}, kNotFinite,
                                 recordValues(recordName(&element, r),
                                              {{"property", *f.m_Name}, {"value", std::to_string(v[f.m_Slot])}}));
            }
            addVertex(v);
        }
    }

    void addVertex(const double *v)
    {
        m_Mesh.m_Positions.emplace_back(v[0], v[1], v[2]);
        if (m_Layout.m_HasNormals)
            m_VertexNormals.emplace_back(v[3], v[4], v[5]);
        if (m_Layout.m_HasTexcoords)
            m_VertexTexcoords.emplace_back(v[6], v[7]);
    }

    static bool hasLists(const PlyElement &element)
    {
        for (const PlyProperty &p : element.m_Properties)
            if (p.m_IsList)
                return true;
        return false;
    }

    void readVertices(const PlyElement &element, const std::vector<Role> &roles)
    {
        // The count was checked against the file size, so these allocations are bounded.
        m_Mesh.m_Positions.reserve(element.m_Count);
        if (m_Layout.m_HasNormals)
            m_VertexNormals.reserve(element.m_Count);
        if (m_Layout.m_HasTexcoords)
            m_VertexTexcoords.reserve(element.m_Count);
        if constexpr (Source::kBinary) {
            if (!hasLists(element))
                return readFixedSizeVertices(element, roles);
        }

        const size_t n = element.m_Properties.size();
        for (uint64_t r = 0; r < element.m_Count; ++r) {
            m_Src.beginRecord(element, r);
            double v[kValueSlots] = {};
            for (size_t i = 0; i < n; ++i) {
                if (roles[i] == Role::Skip)
                    skip(element.m_Properties[i]);
                else
                    v[static_cast<int>(roles[i]) - 1] = readFinite(element.m_Properties[i]);
            }
            addVertex(v);
        }
    }

    void checkIndex(int64_t index, const Mark &mark) const
    {
        if (index < 0 || static_cast<uint64_t>(index) >= m_VertexCount)
            m_Src.failAt(
                mark,
                {"{record}: vertex index {index} is out of range: the file has {count} vertices{indices}",
                 "{record}: 頂点のインデックス {index} は範囲外です: このファイルの頂点は {count} 個です{indices}"},
                recordValues(
                    m_Src.recordName(),
                    {{"index", std::to_string(index)},
                     {"count", std::to_string(m_VertexCount)},
                     {"indices", m_VertexCount > 0
                                     ? Worded(" (indices 0 to " + std::to_string(m_VertexCount - 1) + ")",
                                              " (インデックスは 0 から " + std::to_string(m_VertexCount - 1) + ")")
                                     : Worded("")}}));
    }

    void readIndexList(const PlyProperty &p)
    {
        const uint64_t n = m_Src.readListCount(p);
        if (n < 3)
            m_Src.failAt(m_Src.lastMark(),
                         {"{record}: a face needs at least 3 vertices, found {count}",
                          "{record}: 面には 3 個以上の頂点が必要ですが、{count} 個しかありません"},
                         recordValues(m_Src.recordName(), {{"count", std::to_string(n)}}));
        if (n > kMaxFaceCorners)
            m_Src.failAt(m_Src.lastMark(),
                         {"{record}: a face may have at most {max} vertices, found {count}",
                          "{record}: 面の頂点は {max} 個までですが、{count} 個あります"},
                         recordValues(m_Src.recordName(),
                                      {{"max", std::to_string(kMaxFaceCorners)}, {"count", std::to_string(n)}}));
        if constexpr (Source::kBinary) {
            // The count check above guarantees that the items are in the file.
            const size_t size = plyTypeSize(p.m_Type);
            const char *items = m_Src.takeListItems(n, p);
            for (uint64_t k = 0; k < n; ++k) {
                const int64_t index = loadAs<int64_t, Source::kSwap>(items + k * size, p.m_Type);
                checkIndex(index, Mark{items + k * size, 0, nullptr});
                m_Polygon.push_back(static_cast<uint32_t>(index));
            }
        } else {
            for (uint64_t k = 0; k < n; ++k) {
                const int64_t index = m_Src.readIndex(p);
                checkIndex(index, m_Src.lastMark());
                m_Polygon.push_back(static_cast<uint32_t>(index));
            }
        }
    }

    void readTexcoordList(const PlyProperty &p, Mark &countMark)
    {
        const uint64_t n = m_Src.readListCount(p);
        countMark = m_Src.lastMark();
        for (uint64_t k = 0; k < n; ++k)
            m_PolygonTexcoords.push_back(readFinite(p));
    }

    void readFaces(const PlyElement &element, const std::vector<Role> &roles)
    {
        m_Mesh.m_Indices.reserve(3 * element.m_Count);
        if (m_Layout.m_HasFaceTexcoords)
            m_Mesh.m_CornerTexcoords.reserve(3 * element.m_Count);

        const size_t n = element.m_Properties.size();
        for (uint64_t r = 0; r < element.m_Count; ++r) {
            m_Src.beginRecord(element, r);
            m_Polygon.clear();
            m_PolygonTexcoords.clear();
            Mark texcoordMark;
            for (size_t i = 0; i < n; ++i) {
                if (roles[i] == Role::Indices)
                    readIndexList(element.m_Properties[i]);
                else if (roles[i] == Role::FaceTexcoords)
                    readTexcoordList(element.m_Properties[i], texcoordMark);
                else
                    skip(element.m_Properties[i]);
            }
            if (m_Layout.m_HasFaceTexcoords && m_PolygonTexcoords.size() != 2 * m_Polygon.size())
                m_Src.failAt(
                    texcoordMark,
                    {"{record}: list 'texcoord' has {count} values, expected {expected} (2 per corner)",
                     "{record}: リスト 'texcoord' の値は {expected} 個 (角ごとに 2 個) のはずですが、{count} 個です"},
                    recordValues(m_Src.recordName(), {{"count", std::to_string(m_PolygonTexcoords.size())},
                                                      {"expected", std::to_string(2 * m_Polygon.size())}}));
            addPolygon();
        }
    }

    void addCorner(size_t k)
    {
        m_Mesh.m_Indices.push_back(m_Polygon[k]);
        if (m_Layout.m_HasFaceTexcoords)
            m_Mesh.m_CornerTexcoords.emplace_back(m_PolygonTexcoords[2 * k], m_PolygonTexcoords[2 * k + 1]);
    }

    // Fan: (0, k, k+1); texcoords follow their corners.
    void addPolygon()
    {
        for (size_t k = 1; k + 1 < m_Polygon.size(); ++k) {
            addCorner(0);
            addCorner(k);
            addCorner(k + 1);
        }
    }

    void skipElement(const PlyElement &element)
    {
        for (uint64_t r = 0; r < element.m_Count; ++r) {
            m_Src.beginRecord(element, r);
            for (const PlyProperty &p : element.m_Properties)
                skip(p);
        }
    }

    void expandPerVertexAttributes()
    {
        const std::vector<unsigned int> &indices = m_Mesh.m_Indices;
        if (m_Layout.m_HasNormals) {
            m_Mesh.m_CornerNormals.reserve(indices.size());
            for (unsigned int i : indices)
                m_Mesh.m_CornerNormals.push_back(m_VertexNormals[i]);
        }
        if (m_Layout.m_HasTexcoords && !m_Layout.m_HasFaceTexcoords) {
            m_Mesh.m_CornerTexcoords.reserve(indices.size());
            for (unsigned int i : indices)
                m_Mesh.m_CornerTexcoords.push_back(m_VertexTexcoords[i]);
        }
    }
};

template <class Source>
MeshData readBody(Source source, const PlyHeader &header, const Layout &layout)
{
    return BodyReader<Source>(source, header, layout).read();
}

} // namespace

MeshData parsePly(std::string_view bytes, const std::string &fileName)
{
    const PlyHeader header = parsePlyHeader(bytes, fileName);
    const Layout layout = buildLayout(header, fileName);
    checkCountsAgainstSize(header, layout, bytes.size() - header.m_BodyOffset, fileName);
    switch (header.m_Format) {
    case PlyFormat::Ascii:
        return readBody(AsciiSource(bytes, header.m_BodyOffset, header.m_BodyLine, fileName), header, layout);
    case PlyFormat::BinaryLittleEndian:
        return readBody(BinarySource<kHostBigEndian>(bytes, header.m_BodyOffset, fileName), header, layout);
    case PlyFormat::BinaryBigEndian:
        return readBody(BinarySource<!kHostBigEndian>(bytes, header.m_BodyOffset, fileName), header, layout);
    }
    return MeshData();
}

MeshData readPly(const std::string &path)
{
    const std::string bytes = readWholeFile(path);
    return parsePly(bytes, path);
}
