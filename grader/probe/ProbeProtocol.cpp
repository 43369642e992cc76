#include "probe/ProbeProtocol.h"

#include <cstring>
#include <set>

namespace {

const char kRequestMagic[4] = {'R', 'L', 'P', 'Q'};
const char kAnswerMagic[4] = {'R', 'L', 'P', 'A'};

// Encoded sizes, for the size checks.
constexpr size_t kTriangleBytes = 24 * 8 + 4;
constexpr size_t kQueryBytes = 8 * 8;
constexpr size_t kHitItemBytes = 1 + 9 * 8 + 4;
constexpr size_t kShadowItemBytes = 1;
constexpr size_t kNormalItemBytes = 3 * 8;
constexpr size_t kAnswerHeaderBytes = 4 + 3 * 4; // magic, version, kind, count

class Writer
{
public:
    void bytes(const char *data, size_t size) { m_Out.append(data, size); }
    void u8(uint8_t value) { m_Out.push_back(char(value)); }
    void u32(uint32_t value)
    {
        for (int i = 0; i < 4; i++)
            m_Out.push_back(char((value >> (8 * i)) & 0xff));
    }
    void i32(int32_t value) { u32(uint32_t(value)); }
    void f64(double value)
    {
        uint64_t bits;
        std::memcpy(&bits, &value, sizeof bits);
        for (int i = 0; i < 8; i++)
            m_Out.push_back(char((bits >> (8 * i)) & 0xff));
    }
    void vec(const vec2 &v)
    {
        f64(v.x);
        f64(v.y);
    }
    void vec(const vec3 &v)
    {
        f64(v.x);
        f64(v.y);
        f64(v.z);
    }
    void count(size_t n)
    {
        if (n > UINT32_MAX)
            throw ProbeProtocolError("too many items for one request: " + std::to_string(n));
        u32(uint32_t(n));
    }

    std::string &text() { return m_Out; }

private:
    std::string m_Out;
};

class Reader
{
public:
    explicit Reader(const std::string &in) : m_In(in) {}

    void need(size_t size, const char *what) const
    {
        if (m_In.size() - m_Pos < size)
            throw ProbeProtocolError(std::string("cut short in ") + what + " (" + std::to_string(m_In.size()) +
                                     " bytes)");
    }
    const unsigned char *take(size_t size, const char *what)
    {
        need(size, what);
        const auto *data = reinterpret_cast<const unsigned char *>(m_In.data() + m_Pos);
        m_Pos += size;
        return data;
    }
    uint8_t u8(const char *what) { return *take(1, what); }
    uint32_t u32(const char *what)
    {
        const unsigned char *b = take(4, what);
        return uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24;
    }
    int32_t i32(const char *what) { return int32_t(u32(what)); }
    double f64(const char *what)
    {
        const unsigned char *b = take(8, what);
        uint64_t bits = 0;
        for (int i = 7; i >= 0; i--)
            bits = bits << 8 | b[i];
        double value;
        std::memcpy(&value, &bits, sizeof value);
        return value;
    }
    vec2 vec2At(const char *what)
    {
        const double x = f64(what);
        return vec2(x, f64(what));
    }
    vec3 vec3At(const char *what)
    {
        const double x = f64(what);
        const double y = f64(what);
        return vec3(x, y, f64(what));
    }
    // A count of items of itemBytes each, checked against what is left.
    size_t count(size_t itemBytes, const char *what)
    {
        const size_t n = u32(what);
        need(n * itemBytes, what);
        return n;
    }
    void expectMagic(const char (&magic)[4], const char *what)
    {
        if (std::memcmp(take(4, what), magic, 4) != 0)
            throw ProbeProtocolError(std::string("not ") + what + " (wrong magic bytes)");
    }
    void expectEnd(const char *what) const
    {
        if (m_Pos != m_In.size())
            throw ProbeProtocolError(std::string(what) + " has " + std::to_string(m_In.size() - m_Pos) +
                                     " bytes too many");
    }

private:
    const std::string &m_In;
    size_t m_Pos = 0;
};

bool isHitKind(ProbeQueryKind kind) { return kind != ProbeQueryKind::SmoothNormals; }

ProbeQueryKind readKind(Reader &in, const char *what)
{
    const uint32_t kind = in.u32(what);
    if (kind < uint32_t(ProbeQueryKind::MeshHit) || kind > uint32_t(ProbeQueryKind::SmoothNormals))
        throw ProbeProtocolError(std::string(what) + ": unknown kind " + std::to_string(kind));
    return ProbeQueryKind(kind);
}

void writeHeader(Writer &out, const char (&magic)[4], ProbeQueryKind kind)
{
    out.bytes(magic, 4);
    out.u32(kProbeProtocolVersion);
    out.u32(uint32_t(kind));
}

ProbeQueryKind readHeader(Reader &in, const char (&magic)[4], const char *what)
{
    in.expectMagic(magic, what);
    const uint32_t version = in.u32(what);
    if (version != kProbeProtocolVersion)
        throw ProbeProtocolError(std::string(what) + ": version " + std::to_string(version) + ", expected " +
                                 std::to_string(kProbeProtocolVersion));
    return readKind(in, what);
}

void writeTriangle(Writer &out, const TriangleSpec &t)
{
    for (const vec3 &v : t.m_Vertices)
        out.vec(v);
    for (const vec3 &n : t.m_Normals)
        out.vec(n);
    for (const vec2 &uv : t.m_Texcoords)
        out.vec(uv);
    out.i32(t.m_Material);
}

TriangleSpec readTriangle(Reader &in)
{
    TriangleSpec t;
    for (vec3 &v : t.m_Vertices)
        v = in.vec3At("a triangle");
    for (vec3 &n : t.m_Normals)
        n = in.vec3At("a triangle");
    for (vec2 &uv : t.m_Texcoords)
        uv = in.vec2At("a triangle");
    t.m_Material = in.i32("a triangle");
    if (t.m_Material < HitAnswer::kNullMaterial)
        throw ProbeProtocolError("a triangle has material id " + std::to_string(t.m_Material) +
                                 "; ids are >= 0, or -1 for none");
    return t;
}

void writeQuery(Writer &out, const RayQuery &q)
{
    out.vec(q.m_Ray.m_Origin);
    out.vec(q.m_Ray.m_Direction);
    out.f64(q.m_Tmin);
    out.f64(q.m_Tmax);
}

RayQuery readQuery(Reader &in)
{
    RayQuery q;
    q.m_Ray.m_Origin = in.vec3At("a ray");
    q.m_Ray.m_Direction = in.vec3At("a ray");
    q.m_Tmin = in.f64("a ray");
    q.m_Tmax = in.f64("a ray");
    return q;
}

void writeHit(Writer &out, const HitAnswer &hit)
{
    out.u8(hit.m_Hit ? 1 : 0);
    out.f64(hit.m_ParamT);
    out.vec(hit.m_HitPos);
    out.vec(hit.m_Normal);
    out.vec(hit.m_Texcoord);
    out.i32(hit.m_Material);
}

uint8_t readFlag(Reader &in, const char *what)
{
    const uint8_t flag = in.u8(what);
    if (flag > 1)
        throw ProbeProtocolError(std::string(what) + ": flag " + std::to_string(flag) + " is neither 0 nor 1");
    return flag;
}

HitAnswer readHit(Reader &in, const std::set<int> &materials)
{
    HitAnswer hit;
    hit.m_Hit = readFlag(in, "a hit") != 0;
    hit.m_ParamT = in.f64("a hit");
    hit.m_HitPos = in.vec3At("a hit");
    hit.m_Normal = in.vec3At("a hit");
    hit.m_Texcoord = in.vec2At("a hit");
    hit.m_Material = in.i32("a hit");
    if (!materials.count(hit.m_Material))
        throw ProbeProtocolError("a hit names material " + std::to_string(hit.m_Material) +
                                 ", which the request never used");
    return hit;
}

// The material ids an answer may name.
std::set<int> allowedMaterials(const ProbeRequest &request)
{
    std::set<int> ids = {HitAnswer::kNullMaterial, HitAnswer::kForeignMaterial, HitAnswer::kUnsetMaterial};
    for (const TriangleSpec &t : request.m_Triangles)
        ids.insert(t.m_Material);
    return ids;
}

size_t answerItemBytes(ProbeQueryKind kind)
{
    switch (kind) {
    case ProbeQueryKind::MeshShadowHit:
        return kShadowItemBytes;
    case ProbeQueryKind::SmoothNormals:
        return kNormalItemBytes;
    default:
        return kHitItemBytes;
    }
}

} // namespace

const char *probeFunctionName(ProbeQueryKind kind)
{
    switch (kind) {
    case ProbeQueryKind::MeshHit:
        return "TriangleMesh::hit";
    case ProbeQueryKind::MeshShadowHit:
        return "TriangleMesh::shadowHit";
    case ProbeQueryKind::TriangleHit:
        return "Triangle::hit";
    case ProbeQueryKind::SmoothNormals:
        return "MeshLoader::computeSmoothNormals";
    }
    return "?";
}

size_t ProbeRequest::answerCount() const { return isHitKind(m_Kind) ? m_Queries.size() : m_Vertices.size(); }

size_t ProbeRequest::answerLength(const std::string &begin) const
{
    if (begin.size() < kAnswerHeaderBytes)
        return 0;
    const auto u32At = [&](size_t at) {
        uint32_t value = 0;
        for (int i = 3; i >= 0; i--)
            value = value << 8 | uint8_t(begin[at + size_t(i)]);
        return value;
    };
    if (begin.compare(0, 4, kAnswerMagic, 4) != 0 || u32At(4) != kProbeProtocolVersion ||
        u32At(8) != uint32_t(m_Kind) || u32At(12) != answerCount())
        return kAnswerHeaderBytes;
    return kAnswerHeaderBytes + answerCount() * answerItemBytes(m_Kind);
}

std::string frameProbeRequest(const ProbeRequest &request)
{
    const std::string body = encodeProbeRequest(request);
    Writer out;
    out.u32(uint32_t(body.size()));
    return out.text() + body;
}

std::string encodeProbeRequest(const ProbeRequest &request)
{
    Writer out;
    writeHeader(out, kRequestMagic, request.m_Kind);
    if (isHitKind(request.m_Kind)) {
        out.count(request.m_Triangles.size());
        for (const TriangleSpec &t : request.m_Triangles)
            writeTriangle(out, t);
        out.count(request.m_Queries.size());
        for (const RayQuery &q : request.m_Queries)
            writeQuery(out, q);
    } else {
        out.count(request.m_Vertices.size());
        for (const vec3 &v : request.m_Vertices)
            out.vec(v);
        out.count(request.m_Indices.size());
        for (unsigned int index : request.m_Indices)
            out.u32(index);
    }
    return std::move(out.text());
}

ProbeRequest decodeProbeRequest(const std::string &bytes)
{
    Reader in(bytes);
    ProbeRequest request;
    request.m_Kind = readHeader(in, kRequestMagic, "a probe request");
    if (isHitKind(request.m_Kind)) {
        request.m_Triangles.resize(in.count(kTriangleBytes, "the triangles"));
        for (TriangleSpec &t : request.m_Triangles)
            t = readTriangle(in);
        request.m_Queries.resize(in.count(kQueryBytes, "the rays"));
        for (RayQuery &q : request.m_Queries)
            q = readQuery(in);
        if (request.m_Kind == ProbeQueryKind::TriangleHit && request.m_Triangles.size() != 1)
            throw ProbeProtocolError("a triangleHit request needs exactly one triangle");
    } else {
        request.m_Vertices.resize(in.count(kNormalItemBytes, "the vertices"));
        for (vec3 &v : request.m_Vertices)
            v = in.vec3At("the vertices");
        request.m_Indices.resize(in.count(4, "the indices"));
        for (unsigned int &index : request.m_Indices)
            index = in.u32("the indices");
    }
    in.expectEnd("the request");
    return request;
}

std::string encodeProbeAnswer(const ProbeAnswer &answer)
{
    Writer out;
    writeHeader(out, kAnswerMagic, answer.m_Kind);
    switch (answer.m_Kind) {
    case ProbeQueryKind::MeshShadowHit:
        out.count(answer.m_Blocked.size());
        for (bool blocked : answer.m_Blocked)
            out.u8(blocked ? 1 : 0);
        break;
    case ProbeQueryKind::SmoothNormals:
        out.count(answer.m_Normals.size());
        for (const vec3 &n : answer.m_Normals)
            out.vec(n);
        break;
    default:
        out.count(answer.m_Hits.size());
        for (const HitAnswer &hit : answer.m_Hits)
            writeHit(out, hit);
        break;
    }
    return std::move(out.text());
}

ProbeAnswer decodeProbeAnswer(const std::string &bytes, const ProbeRequest &request)
{
    Reader in(bytes);
    ProbeAnswer answer;
    answer.m_Kind = readHeader(in, kAnswerMagic, "an answer");
    if (answer.m_Kind != request.m_Kind)
        throw ProbeProtocolError(std::string("the answer is for ") + probeFunctionName(answer.m_Kind) + ", but " +
                                 probeFunctionName(request.m_Kind) + " was asked");
    const size_t count = in.count(answerItemBytes(answer.m_Kind), "the answer");
    if (count != request.answerCount())
        throw ProbeProtocolError("the answer has " + std::to_string(count) + " items for " +
                                 std::to_string(request.answerCount()) + " questions");
    const std::set<int> materials = allowedMaterials(request);
    for (size_t i = 0; i < count; i++) {
        if (answer.m_Kind == ProbeQueryKind::MeshShadowHit)
            answer.m_Blocked.push_back(readFlag(in, "a shadow answer") != 0);
        else if (answer.m_Kind == ProbeQueryKind::SmoothNormals)
            answer.m_Normals.push_back(in.vec3At("a normal"));
        else
            answer.m_Hits.push_back(readHit(in, materials));
    }
    in.expectEnd("the answer");
    return answer;
}
