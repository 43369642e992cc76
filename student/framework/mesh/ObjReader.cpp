// Wavefront OBJ reader.
//
// Details beyond the header's summary:
// - 'v x y z [w]' (w and any vertex colours after it are ignored), 'vt u [v [w]]'
//   (v defaults to 0), 'vn x y z'. Every number used must be finite.
// - Face corners v, v/vt, v//vn, v/vt/vn; negative indices count back from the last
//   element defined so far. Positive indices may refer to elements defined later in
//   the file; they are checked once the whole file is read.
// - When some corners have a vt (or vn) and others do not, the missing ones get
//   texcoord (0,0) (normal (0,0,0)). When no corner has one, the corner array stays empty.
// - Statement names must be printable ASCII (others mean a binary or UTF-16 file).
// - '#' starts a comment at the beginning of a line or of a token. A backslash at
//   the end of a line joins the next line to it. Line ends: LF, CRLF or lone CR.
// - A face has at most kMaxFaceCorners (65536) corners.
// - A file without faces gives an empty mesh.
#include "mesh/ObjReader.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

#include "core/InputError.h"
#include "mesh/MeshText.h"
#include "mesh/ReadFile.h"

using meshtext::isBlank;
using meshtext::isLineEnd;

namespace {

constexpr uint32_t kNoIndex = std::numeric_limits<uint32_t>::max();

struct LineCol
{
    long m_Line = 0;
    long m_Column = 0;
};

// One face corner: 0-based indices, kNoIndex where the corner has no vt / vn.
struct Corner
{
    uint32_t m_V, m_Vt, m_Vn;
};

// One kind of element (v, vt or vn) as seen by face indices.
struct IndexKind
{
    IndexKind(Text name, const char *keyword) : m_Name(name), m_Keyword(keyword) {}

    Text m_Name;           // "vertex", "texture coordinate", "normal"
    const char *m_Keyword; // "v", "vt", "vn"
    // The largest index that was past the end when it was read, and where it was.
    bool m_AnyForward = false;
    uint32_t m_MaxForward = 0;
    LineCol m_MaxForwardPos;
};

class ObjParser
{
public:
    ObjParser(std::string_view text, const std::string &fileName)
        : m_P(text.data()), m_End(text.data() + text.size()), m_LineStart(m_P), m_File(fileName)
    {}

    MeshData parse();

private:
    const char *m_P;
    const char *m_End;
    const char *m_LineStart;
    long m_Line = 1;
    const std::string &m_File;

    MeshData m_Mesh;
    std::vector<vec2> m_Texcoords;
    std::vector<vec3> m_Normals;
    // Corner attributes exist from the first face that has a vt (vn) on; earlier corners get zeros.
    bool m_TrackVt = false, m_TrackVn = false;
    // Corners whose vt / vn was not yet defined when the face was read: filled in at the end.
    std::vector<std::pair<size_t, uint32_t>> m_PendingVt, m_PendingVn;
    std::vector<Corner> m_Face; // the face being read, reused
    IndexKind m_V{{"vertex", "頂点"}, "v"}, m_Vt{{"texture coordinate", "テクスチャ座標"}, "vt"},
        m_Vn{{"normal", "法線"}, "vn"};

    LineCol posOf(const char *p) const { return {m_Line, static_cast<long>(p - m_LineStart) + 1}; }
    [[noreturn]] void fail(LineCol pos, const Text &message, const WordedValues &values = {}) const
    {
        throw InputError(SourcePos{m_File, pos.m_Line, pos.m_Column}, message, values);
    }
    [[noreturn]] void fail(const char *p, const Text &message, const WordedValues &values = {}) const
    {
        fail(posOf(p), message, values);
    }

    bool isContinuation(const char *p) const { return *p == '\\' && (p + 1 == m_End || isLineEnd(p[1])); }
    bool atTokenEnd(const char *p) const
    {
        return p == m_End || isBlank(*p) || isLineEnd(*p) || *p == '#' || isContinuation(p);
    }
    bool atStatementEnd() const { return m_P == m_End || isLineEnd(*m_P) || *m_P == '#'; }
    std::string_view tokenAt(const char *p) const;
    // Fails: the corner of a face that starts at start is not v, v/vt, v//vn or v/vt/vn.
    [[noreturn]] void failOnCorner(const char *start) const;

    void consumeLineEnd();
    void skipBlanks();
    void skipComment();
    void skipRestOfStatement();

    double readNumber(const Text &component, const char *keyword);
    uint32_t readIndex(IndexKind &kind, size_t defined, const char *cornerStart);
    Corner readCorner();

    void parseStatement();
    void parseVertex();
    void parseTexcoord();
    void parseNormal();
    void parseFace(const char *keyword);
    void addFace();
    void pushCorner(const Corner &c);

    void reserveStorage();
    void checkForward(const IndexKind &kind, size_t defined) const;
    void fillPendingAttributes();
};

std::string_view ObjParser::tokenAt(const char *p) const
{
    const char *q = p;
    while (!atTokenEnd(q))
        ++q;
    return std::string_view(p, static_cast<size_t>(q - p));
}

void ObjParser::consumeLineEnd()
{
    if (m_P == m_End)
        return;
    // CRLF counts as one line end, a lone CR as one too.
    if (*m_P == '\r' && m_P + 1 != m_End && m_P[1] == '\n')
        ++m_P;
    ++m_P;
    ++m_Line;
    m_LineStart = m_P;
}

void ObjParser::skipBlanks()
{
    for (;;) {
        if (m_P == m_End)
            return;
        if (isBlank(*m_P)) {
            ++m_P;
        } else if (isContinuation(m_P)) {
            ++m_P; // the backslash; the line end follows
            consumeLineEnd();
        } else {
            return;
        }
    }
}

void ObjParser::skipComment()
{
    while (m_P != m_End && !isLineEnd(*m_P))
        ++m_P;
}

void ObjParser::skipRestOfStatement()
{
    while (m_P != m_End && !isLineEnd(*m_P)) {
        if (*m_P == '#') {
            skipComment();
        } else if (isContinuation(m_P)) {
            ++m_P;
            consumeLineEnd();
        } else {
            ++m_P;
        }
    }
    consumeLineEnd();
}

double ObjParser::readNumber(const Text &component, const char *keyword)
{
    skipBlanks();
    double value = 0;
    const char *next = atStatementEnd() ? nullptr : meshtext::parseReal(m_P, m_End, value);
    if (!next || !atTokenEnd(next) || !std::isfinite(value)) {
        const WordedValues values = {
            {"component", {component.m_En, component.m_Ja}},
            {"keyword", keyword},
            {"found", atStatementEnd() ? Worded("end of line", "行の終わり") : Worded(meshtext::quote(tokenAt(m_P)))}};
        if (atStatementEnd() || !next || !atTokenEnd(next))
            fail(m_P,
                 {"expected a number for the {component} of '{keyword}', found {found}",
                  "'{keyword}' の {component}には数値が必要ですが、{found}があります"},
                 values);
        fail(m_P,
             {"the {component} of '{keyword}' must be a finite number, found {found}",
              "'{keyword}' の {component}には有限の数値が必要ですが、{found}があります"},
             values);
    }
    m_P = next;
    return value;
}

MeshData ObjParser::parse()
{
    // A UTF-8 byte order mark is not part of the first statement.
    if (m_End - m_P >= 3 && m_P[0] == '\xEF' && m_P[1] == '\xBB' && m_P[2] == '\xBF') {
        m_P += 3;
        m_LineStart = m_P;
    }
    reserveStorage();
    while (m_P != m_End)
        parseStatement();

    checkForward(m_V, m_Mesh.m_Positions.size());
    checkForward(m_Vt, m_Texcoords.size());
    checkForward(m_Vn, m_Normals.size());
    fillPendingAttributes();
    return std::move(m_Mesh);
}

void ObjParser::parseStatement()
{
    skipBlanks();
    if (atStatementEnd()) {
        skipComment();
        consumeLineEnd();
        return;
    }
    const char *keyword = m_P;
    while (!atTokenEnd(m_P))
        ++m_P;
    const size_t length = static_cast<size_t>(m_P - keyword);
    // Unknown statements are skipped, but one whose name is not even printable ASCII
    // means the file is not OBJ text at all (binary, or UTF-16).
    for (const char *p = keyword; p != m_P; ++p)
        if (static_cast<unsigned char>(*p) < 0x21 || static_cast<unsigned char>(*p) > 0x7e)
            fail(keyword,
                 {"expected an OBJ statement (v, vt, vn, f, ...), found {found}; an OBJ file is text (is this one "
                  "binary, or saved as UTF-16?)",
                  "OBJ の文 (v, vt, vn, f, ...) が必要ですが、{found}があります。OBJ ファイルはテキストです "
                  "(このファイルはバイナリか、UTF-16 で保存されていませんか?)"},
                 {{"found", meshtext::quote(std::string_view(keyword, length))}});
    if (length == 1 && keyword[0] == 'v')
        parseVertex();
    else if (length == 1 && keyword[0] == 'f')
        parseFace(keyword);
    else if (length == 2 && keyword[0] == 'v' && keyword[1] == 't')
        parseTexcoord();
    else if (length == 2 && keyword[0] == 'v' && keyword[1] == 'n')
        parseNormal();
    else
        skipRestOfStatement(); // mtllib, usemtl, o, g, s, l, p, ...
}

void ObjParser::parseVertex()
{
    const double x = readNumber({"x coordinate", "x 座標"}, "v");
    const double y = readNumber({"y coordinate", "y 座標"}, "v");
    const double z = readNumber({"z coordinate", "z 座標"}, "v");
    m_Mesh.m_Positions.emplace_back(x, y, z);
    skipRestOfStatement(); // w, vertex colours
}

void ObjParser::parseTexcoord()
{
    const double u = readNumber({"u coordinate", "u 座標"}, "vt");
    skipBlanks();
    const double v = atStatementEnd() ? 0.0 : readNumber({"v coordinate", "v 座標"}, "vt");
    m_Texcoords.emplace_back(u, v);
    skipRestOfStatement(); // w
}

void ObjParser::parseNormal()
{
    const double x = readNumber({"x component", "x 成分"}, "vn");
    const double y = readNumber({"y component", "y 成分"}, "vn");
    const double z = readNumber({"z component", "z 成分"}, "vn");
    m_Normals.emplace_back(x, y, z);
    skipRestOfStatement();
}

uint32_t ObjParser::readIndex(IndexKind &kind, size_t defined, const char *cornerStart)
{
    const char *start = m_P;
    const bool negative = m_P != m_End && *m_P == '-';
    const char *digits = negative ? m_P + 1 : m_P;
    const char *p = digits;
    // Indices are below 2^32; more than 10 digits are too many in any case.
    uint64_t value = 0;
    while (p != m_End && *p >= '0' && *p <= '9' && p - digits <= 10)
        value = 10 * value + static_cast<uint64_t>(*p++ - '0');
    if (p == digits)
        failOnCorner(cornerStart);
    const Worded kindName(kind.m_Name.m_En, kind.m_Name.m_Ja);
    if ((p != m_End && *p >= '0' && *p <= '9') || value >= kNoIndex) {
        const std::string_view token = tokenAt(start);
        fail(start, {"{kind} index {index} is too large", "{kind}のインデックス {index} が大きすぎます"},
             {{"kind", kindName}, {"index", meshtext::quote(token.substr(0, token.find('/')))}});
    }
    if (value == 0)
        fail(start,
             {"{kind} index 0 is invalid: OBJ indices start at 1 (or count back from -1)",
              "{kind}のインデックス 0 は使えません: OBJ のインデックスは 1 から始まります (-1 から逆にも数えられます)"},
             {{"kind", kindName}});
    m_P = p;

    if (negative) {
        // Relative: -1 is the last element defined so far.
        if (value > defined)
            fail(start,
                 {"relative {kind} index -{index} reaches before the first '{keyword}': only {defined} are defined "
                  "so far",
                  "{kind}の相対インデックス -{index} は最初の '{keyword}' より前を指しています: "
                  "ここまでに定義されているのは {defined} 個だけです"},
                 {{"kind", kindName},
                  {"index", std::to_string(value)},
                  {"keyword", kind.m_Keyword},
                  {"defined", std::to_string(defined)}});
        return static_cast<uint32_t>(defined - value);
    }
    const uint32_t resolved = static_cast<uint32_t>(value - 1);
    if (resolved >= defined && (!kind.m_AnyForward || resolved > kind.m_MaxForward)) {
        kind.m_AnyForward = true;
        kind.m_MaxForward = resolved;
        kind.m_MaxForwardPos = posOf(start);
    }
    return resolved;
}

Corner ObjParser::readCorner()
{
    const char *start = m_P;
    Corner c{kNoIndex, kNoIndex, kNoIndex};
    c.m_V = readIndex(m_V, m_Mesh.m_Positions.size(), start);
    if (m_P != m_End && *m_P == '/') {
        ++m_P;
        if (m_P != m_End && *m_P != '/' && !atTokenEnd(m_P))
            c.m_Vt = readIndex(m_Vt, m_Texcoords.size(), start);
        if (m_P != m_End && *m_P == '/') {
            ++m_P;
            if (!atTokenEnd(m_P))
                c.m_Vn = readIndex(m_Vn, m_Normals.size(), start);
        }
    }
    if (!atTokenEnd(m_P))
        failOnCorner(start);
    return c;
}

void ObjParser::failOnCorner(const char *start) const
{
    fail(start,
         {"expected a vertex reference (v, v/vt, v//vn or v/vt/vn) in 'f', found {found}",
          "'f' には頂点の指定 (v, v/vt, v//vn, v/vt/vn のどれか) が必要ですが、{found}があります"},
         {{"found", meshtext::quote(tokenAt(start))}});
}

void ObjParser::parseFace(const char *keyword)
{
    const LineCol keywordPos = posOf(keyword);
    m_Face.clear();
    for (;;) {
        skipBlanks();
        if (atStatementEnd())
            break;
        if (m_Face.size() == kMaxFaceCorners)
            fail(m_P, {"a face ('f') may have at most {max} vertices", "面 ('f') の頂点は {max} 個までです"},
                 {{"max", std::to_string(kMaxFaceCorners)}});
        m_Face.push_back(readCorner());
    }
    if (m_Face.size() < 3)
        fail(keywordPos,
             {"a face ('f') needs at least 3 vertices, found {count}",
              "面 ('f') には 3 個以上の頂点が必要ですが、{count} 個しかありません"},
             {{"count", std::to_string(m_Face.size())}});
    addFace();
    skipRestOfStatement();
}

void ObjParser::addFace()
{
    // From the first corner with a vt (vn) on, every corner records one; earlier ones get none.
    for (const Corner &c : m_Face) {
        if (c.m_Vt != kNoIndex && !m_TrackVt) {
            m_TrackVt = true;
            m_Mesh.m_CornerTexcoords.assign(m_Mesh.m_Indices.size(), vec2(0.0));
        }
        if (c.m_Vn != kNoIndex && !m_TrackVn) {
            m_TrackVn = true;
            m_Mesh.m_CornerNormals.assign(m_Mesh.m_Indices.size(), vec3(0.0));
        }
    }
    // Fan: (0, i, i+1).
    for (size_t i = 1; i + 1 < m_Face.size(); ++i) {
        pushCorner(m_Face[0]);
        pushCorner(m_Face[i]);
        pushCorner(m_Face[i + 1]);
    }
}

void ObjParser::pushCorner(const Corner &c)
{
    m_Mesh.m_Indices.push_back(c.m_V);
    const size_t corner = m_Mesh.m_Indices.size() - 1;
    if (m_TrackVt) {
        if (c.m_Vt < m_Texcoords.size()) {
            m_Mesh.m_CornerTexcoords.push_back(m_Texcoords[c.m_Vt]);
        } else {
            m_Mesh.m_CornerTexcoords.emplace_back(0.0);
            if (c.m_Vt != kNoIndex)
                m_PendingVt.emplace_back(corner, c.m_Vt);
        }
    }
    if (m_TrackVn) {
        if (c.m_Vn < m_Normals.size()) {
            m_Mesh.m_CornerNormals.push_back(m_Normals[c.m_Vn]);
        } else {
            m_Mesh.m_CornerNormals.emplace_back(0.0);
            if (c.m_Vn != kNoIndex)
                m_PendingVn.emplace_back(corner, c.m_Vn);
        }
    }
}

// Counts the v, vt, vn and f lines in a quick first pass, so that the arrays are
// allocated once instead of growing (growing large arrays costs more than the pass).
void ObjParser::reserveStorage()
{
    size_t v = 0, vt = 0, vn = 0, f = 0;
    const char *p = m_P;
    while (p != m_End) {
        while (p != m_End && isBlank(*p))
            ++p;
        if (m_End - p >= 2 && isBlank(p[1])) {
            v += p[0] == 'v';
            f += p[0] == 'f';
        } else if (m_End - p >= 3 && p[0] == 'v' && isBlank(p[2])) {
            vt += p[1] == 't';
            vn += p[1] == 'n';
        }
        const void *eol = std::memchr(p, '\n', static_cast<size_t>(m_End - p));
        p = eol ? static_cast<const char *>(eol) + 1 : m_End;
    }
    m_Mesh.m_Positions.reserve(v);
    m_Texcoords.reserve(vt);
    m_Normals.reserve(vn);
    // Assumes triangles; polygons make the array grow.
    m_Mesh.m_Indices.reserve(3 * f);
    if (vt > 0)
        m_Mesh.m_CornerTexcoords.reserve(3 * f);
    if (vn > 0)
        m_Mesh.m_CornerNormals.reserve(3 * f);
}

void ObjParser::checkForward(const IndexKind &kind, size_t defined) const
{
    if (kind.m_AnyForward && kind.m_MaxForward >= defined)
        fail(kind.m_MaxForwardPos,
             {"{kind} index {index} is out of range: the file defines only {defined} '{keyword}'",
              "{kind}のインデックス {index} は範囲外です: このファイルの '{keyword}' は {defined} 個だけです"},
             {{"kind", Worded(kind.m_Name.m_En, kind.m_Name.m_Ja)},
              {"index", std::to_string(kind.m_MaxForward + 1ULL)},
              {"defined", std::to_string(defined)},
              {"keyword", kind.m_Keyword}});
}

// Runs after checkForward, so every pending index is in range.
void ObjParser::fillPendingAttributes()
{
    for (const auto &[corner, t] : m_PendingVt)
        m_Mesh.m_CornerTexcoords[corner] = m_Texcoords[t];
    for (const auto &[corner, n] : m_PendingVn)
        m_Mesh.m_CornerNormals[corner] = m_Normals[n];
}

} // namespace

MeshData parseObj(std::string_view text, const std::string &fileName) { return ObjParser(text, fileName).parse(); }

MeshData readObj(const std::string &path)
{
    const std::string text = readWholeFile(path);
    return parseObj(text, path);
}
