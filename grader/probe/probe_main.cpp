// The probe: the only program that runs a submission's code. Linked with the pristine
// framework and one submission's TriangleMesh.cpp, MeshLoader.cpp and Triangle.cpp, it
// reads requests (ProbeProtocol.h) from stdin one after another; for each it builds the
// objects exactly as the framework does, calls the submission's functions, and writes
// what they returned to fd 3. It judges nothing: the expected values stay in the grader.
//
// Exit status: 0 at the end of stdin, 2 for a request it cannot read. Whatever the
// submission prints goes to stdout/stderr, apart from the answers.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <string>

#include "geometry/MeshLoader.h"
#include "geometry/TriangleMesh.h"
#include "material/Material.h"
#include "probe/ProbeProtocol.h"

namespace {

constexpr int kAnswerFd = 3;

// A material that only tells which TriangleSpec id it stands for.
class ProbeMaterial : public Material
{
public:
    explicit ProbeMaterial(int id) : m_Id(id) {}
    vec3 shade(const Ray &, const HitRecord &, const RecursiveRayTracer &, int) const override { return vec3(0); }
    int id() const { return m_Id; }

private:
    int m_Id;
};

// One Material object per distinct id, and the way back from a pointer to its id.
class Materials
{
public:
    Materials() : m_Unset(HitAnswer::kUnsetMaterial) {}

    const Material *forId(int id)
    {
        if (id == HitAnswer::kNullMaterial)
            return nullptr;
        std::unique_ptr<ProbeMaterial> &material = m_ById[id];
        if (!material)
            material = std::make_unique<ProbeMaterial>(id);
        return material.get();
    }

    // The placeholder put into a HitRecord before a call.
    const Material *unset() const { return &m_Unset; }

    int idOf(const Material *material) const
    {
        if (!material)
            return HitAnswer::kNullMaterial;
        if (material == &m_Unset)
            return HitAnswer::kUnsetMaterial;
        // Compare addresses only: the pointer may point anywhere.
        for (const auto &entry : m_ById) {
            if (entry.second.get() == material)
                return entry.first;
        }
        return HitAnswer::kForeignMaterial;
    }

private:
    std::map<int, std::unique_ptr<ProbeMaterial>> m_ById;
    ProbeMaterial m_Unset;
};

Triangle makeTriangle(const TriangleSpec &spec, Materials &materials)
{
    Triangle triangle;
    for (int k = 0; k < 3; k++) {
        triangle.m_Vertices[k] = spec.m_Vertices[k];
        triangle.m_Normals[k] = spec.m_Normals[k];
        triangle.m_Texcoords[k] = spec.m_Texcoords[k];
    }
    triangle.m_pMaterial = materials.forId(spec.m_Material);
    return triangle;
}

// A record whose every field says "not written".
HitRecord unsetRecord(const Materials &materials)
{
    HitRecord record;
    record.m_ParamT = HitAnswer::kUnsetValue;
    record.m_HitPos = vec3(HitAnswer::kUnsetValue);
    record.m_Normal = vec3(HitAnswer::kUnsetValue);
    record.m_Texcoord = vec2(HitAnswer::kUnsetValue);
    record.m_pMaterial = materials.unset();
    return record;
}

HitAnswer toAnswer(bool hit, const HitRecord &record, const Materials &materials)
{
    HitAnswer answer;
    answer.m_Hit = hit;
    answer.m_ParamT = record.m_ParamT;
    answer.m_HitPos = record.m_HitPos;
    answer.m_Normal = record.m_Normal;
    answer.m_Texcoord = record.m_Texcoord;
    answer.m_Material = materials.idOf(record.m_pMaterial);
    return answer;
}

// hit on every query, with a fresh placeholder record each time.
template <class Object>
std::vector<HitAnswer> askHits(const Object &object, const ProbeRequest &request, const Materials &materials)
{
    std::vector<HitAnswer> hits;
    for (const RayQuery &q : request.m_Queries) {
        HitRecord record = unsetRecord(materials);
        const bool hit = object.hit(q.m_Ray, q.m_Tmin, q.m_Tmax, record);
        hits.push_back(toAnswer(hit, record, materials));
    }
    return hits;
}

// As MeshLoader::makeTriangles does: the normals start as zeros.
std::vector<vec3> askSmoothNormals(const ProbeRequest &request)
{
    std::vector<vec3> normals(request.m_Vertices.size(), vec3(0));
    MeshLoader loader;
    loader.computeSmoothNormals(static_cast<int>(request.m_Vertices.size()), request.m_Vertices.data(), normals.data(),
                                static_cast<int>(request.m_Indices.size() / 3), request.m_Indices.data());
    return normals;
}

ProbeAnswer answerRequest(const ProbeRequest &request)
{
    ProbeAnswer answer;
    answer.m_Kind = request.m_Kind;
    Materials materials;
    std::vector<Triangle> triangles;
    for (const TriangleSpec &spec : request.m_Triangles)
        triangles.push_back(makeTriangle(spec, materials));

    switch (request.m_Kind) {
    case ProbeQueryKind::MeshHit:
        answer.m_Hits = askHits(TriangleMesh{triangles}, request, materials);
        break;
    case ProbeQueryKind::MeshShadowHit: {
        const TriangleMesh mesh{triangles};
        for (const RayQuery &q : request.m_Queries)
            answer.m_Blocked.push_back(mesh.shadowHit(q.m_Ray, q.m_Tmin, q.m_Tmax));
        break;
    }
    case ProbeQueryKind::TriangleHit:
        answer.m_Hits = askHits(triangles.at(0), request, materials);
        break;
    case ProbeQueryKind::SmoothNormals:
        answer.m_Normals = askSmoothNormals(request);
        break;
    }
    return answer;
}

// Reads size bytes of stdin into bytes; how many came (fewer only at its end).
size_t readStdin(std::string &bytes, size_t size)
{
    bytes.resize(size);
    size_t done = 0;
    while (done < size) {
        const ssize_t n = read(0, &bytes[done], size - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            break;
        done += size_t(n);
    }
    bytes.resize(done);
    return done;
}

enum class Next { Request, End, Unreadable };

// The next request's frame: u32 length, then the request.
Next readRequest(std::string &request)
{
    std::string length;
    const size_t got = readStdin(length, 4);
    if (got < 4)
        return got == 0 ? Next::End : Next::Unreadable;
    size_t size = 0;
    for (int i = 3; i >= 0; i--)
        size = size << 8 | uint8_t(length[size_t(i)]);
    return readStdin(request, size) == size ? Next::Request : Next::Unreadable;
}

bool writeAnswer(const std::string &bytes)
{
    for (size_t done = 0; done < bytes.size();) {
        const ssize_t n = write(kAnswerFd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        done += size_t(n);
    }
    return true;
}

} // namespace

int main()
{
    for (std::string bytes;;) {
        const Next next = readRequest(bytes);
        if (next == Next::End)
            break;
        ProbeRequest request;
        try {
            if (next == Next::Unreadable)
                throw ProbeProtocolError("the input ends inside a request");
            request = decodeProbeRequest(bytes);
        } catch (const ProbeProtocolError &error) {
            std::fprintf(stderr, "probe: unreadable request: %s\n", error.what());
            std::fflush(nullptr);
            _exit(2);
        }
        const std::string answer = encodeProbeAnswer(answerRequest(request));
        // What the submission printed goes out first, then the answer.
        std::cout.flush();
        std::cerr.flush();
        std::fflush(nullptr);
        if (!writeAnswer(answer))
            _exit(1);
    }
    // An exit that skips static destructors, so that nothing of the submission runs
    // after the last answer.
    std::fflush(nullptr);
    _exit(0);
}
