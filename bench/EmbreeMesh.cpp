#include "EmbreeMesh.h"

#ifdef RAYLAB_HAVE_EMBREE

#include <algorithm>
#include <atomic>
#include <cctype>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <embree3/rtcore.h>

#include "core/Platform.h"

#include "CpuTime.h"

namespace {

// Embree reports every allocation here; the sum is its memory in use.
bool countBytes(void *user, ssize_t bytes, bool /*post*/)
{
    static_cast<std::atomic<long long> *>(user)->fetch_add(bytes);
    return true;
}

void toEmbree(const BenchRay &in, RTCRay &out)
{
    out.org_x = float(in.m_Ray.m_Origin.x);
    out.org_y = float(in.m_Ray.m_Origin.y);
    out.org_z = float(in.m_Ray.m_Origin.z);
    out.dir_x = float(in.m_Ray.m_Direction.x);
    out.dir_y = float(in.m_Ray.m_Direction.y);
    out.dir_z = float(in.m_Ray.m_Direction.z);
    out.tnear = float(in.m_TMin);
    out.tfar = float(in.m_TMax);
    out.time = 0;
    out.mask = ~0u;
    out.id = 0;
    out.flags = 0;
}

} // namespace

struct EmbreeMesh::Impl
{
    RTCDevice m_Device = nullptr;
    RTCScene m_Scene = nullptr;
    std::atomic<long long> m_Allocated{0};
    // Shared with Embree (so its own allocations are only the BVH). Embree reads
    // vertex buffers 16 bytes at a time, hence one float of padding at the end.
    std::vector<float> m_Vertices;
    std::vector<unsigned> m_Indices;
};

bool EmbreeMesh::available() { return true; }

namespace {

// The device of a mode: one thread, like our build and traversal, and its instruction
// set where the mode names one.
std::string deviceConfig(const EmbreeMode &mode)
{
    return "threads=1" + (mode.m_Isa.empty() ? std::string() : ",isa=" + mode.m_Isa);
}

// Embree's words of a verbose run: its report on stdout while a device is made and a
// one-triangle scene built with verbose=2.
std::string verboseReport(const std::string &config)
{
    return platform::capturedStdout([&config] {
        RTCDevice device = rtcNewDevice((config + ",verbose=2").c_str());
        if (!device)
            return;
        RTCScene scene = rtcNewScene(device);
        RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto *v = static_cast<float *>(
            rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 4));
        auto *i = static_cast<unsigned *>(
            rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), 1));
        const float corners[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0};
        std::copy(corners, corners + 12, v);
        i[0] = 0, i[1] = 1, i[2] = 2;
        rtcCommitGeometry(geom);
        rtcAttachGeometry(scene, geom);
        rtcReleaseGeometry(geom);
        rtcCommitScene(scene);
        rtcReleaseScene(scene);
        rtcReleaseDevice(device);
    });
}

// The words of the report's line that ends with the given words, without them.
std::vector<std::string> wordsOfLineEndingWith(const std::string &report, const std::string &ending)
{
    std::istringstream lines(report);
    for (std::string line; std::getline(lines, line);) {
        const size_t at = line.find(ending);
        if (at == std::string::npos)
            continue;
        std::istringstream words(line.substr(0, at));
        std::vector<std::string> out;
        for (std::string w; words >> w;)
            if (w != "Targets" && w != ":")
                out.push_back(w);
        return out;
    }
    return {};
}

} // namespace

std::string EmbreeMesh::describe(const EmbreeMode &mode)
{
    const std::string report = verboseReport(deviceConfig(mode));
    // Its kernels: the last of the targets the processor supports that it was built for.
    const std::vector<std::string> supported = wordsOfLineEndingWith(report, "(supported)");
    const std::vector<std::string> built = wordsOfLineEndingWith(report, "(compile time enabled)");
    std::string isa = "?";
    for (const std::string &t : supported)
        if (std::find(built.begin(), built.end(), t) != built.end())
            isa = t;
    for (char &c : isa)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    std::string structure = "?";
    const size_t at = report.find("building ");
    if (at != std::string::npos)
        structure = report.substr(at + 9, report.find(" ...", at) - at - 9);
    return report.empty() ? "" : isa + "; " + structure;
}

EmbreeMesh::EmbreeMesh(const MeshData &mesh, const EmbreeMode &mode) : m_Impl(std::make_unique<Impl>())
{
    Impl &e = *m_Impl;
    e.m_Device = rtcNewDevice(deviceConfig(mode).c_str());
    if (!e.m_Device)
        throw std::runtime_error("embree: rtcNewDevice failed");
    rtcSetDeviceMemoryMonitorFunction(e.m_Device, countBytes, &e.m_Allocated);

    const double start = processSeconds();
    e.m_Vertices.reserve(3 * mesh.m_Positions.size() + 1);
    for (const vec3 &p : mesh.m_Positions)
        e.m_Vertices.insert(e.m_Vertices.end(), {float(p.x), float(p.y), float(p.z)});
    e.m_Vertices.push_back(0);
    e.m_Indices.assign(mesh.m_Indices.begin(), mesh.m_Indices.end());

    const long long before = e.m_Allocated.load();
    e.m_Scene = rtcNewScene(e.m_Device);
    if (mode.m_Robust)
        rtcSetSceneFlags(e.m_Scene, RTC_SCENE_FLAG_ROBUST);
    RTCGeometry geom = rtcNewGeometry(e.m_Device, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, e.m_Vertices.data(), 0,
                               3 * sizeof(float), mesh.m_Positions.size());
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, e.m_Indices.data(), 0,
                               3 * sizeof(unsigned), mesh.numTriangles());
    rtcCommitGeometry(geom);
    rtcAttachGeometry(e.m_Scene, geom);
    rtcReleaseGeometry(geom);
    rtcCommitScene(e.m_Scene);
    m_BuildMs = 1e3 * (processSeconds() - start);
    m_Bytes = size_t(e.m_Allocated.load() - before);
}

EmbreeMesh::~EmbreeMesh()
{
    if (m_Impl->m_Scene)
        rtcReleaseScene(m_Impl->m_Scene);
    rtcReleaseDevice(m_Impl->m_Device);
}

bool EmbreeMesh::nearestHit(const BenchRay &ray, EmbreeHit &hit) const
{
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh;
    toEmbree(ray, rh.ray);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(m_Impl->m_Scene, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID)
        return false;
    hit.m_Triangle = rh.hit.primID;
    hit.m_ParamT = rh.ray.tfar;
    hit.m_U = rh.hit.u;
    hit.m_V = rh.hit.v;
    return true;
}

bool EmbreeMesh::occluded(const BenchRay &ray) const
{
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay r;
    toEmbree(ray, r);
    rtcOccluded1(m_Impl->m_Scene, &context, &r);
    return r.tfar < 0; // Embree sets tfar to -inf when something blocks the ray
}

struct EmbreeRaySet
{
    bool m_AnyHit = false;
    std::vector<RTCRayHit> m_Rays;
};

std::shared_ptr<const EmbreeRaySet> EmbreeMesh::convert(const RaySet &set) const
{
    auto out = std::make_shared<EmbreeRaySet>();
    out->m_AnyHit = set.m_AnyHit;
    out->m_Rays.resize(set.m_Rays.size());
    for (size_t i = 0; i < set.m_Rays.size(); i++) {
        toEmbree(set.m_Rays[i], out->m_Rays[i].ray);
        out->m_Rays[i].hit.geomID = RTC_INVALID_GEOMETRY_ID;
        out->m_Rays[i].hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    }
    return out;
}

size_t EmbreeMesh::trace(const EmbreeRaySet &rays) const
{
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    size_t hits = 0;
    for (const RTCRayHit &prepared : rays.m_Rays) {
        // Embree writes its answer into the ray: a copy each time.
        if (rays.m_AnyHit) {
            RTCRay r = prepared.ray;
            rtcOccluded1(m_Impl->m_Scene, &context, &r);
            hits += r.tfar < 0;
        } else {
            RTCRayHit rh = prepared;
            rtcIntersect1(m_Impl->m_Scene, &context, &rh);
            hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        }
    }
    return hits;
}

#else // no Embree: a stand-in that says so

struct EmbreeMesh::Impl
{};

bool EmbreeMesh::available() { return false; }
std::string EmbreeMesh::describe(const EmbreeMode &) { return ""; }
struct EmbreeRaySet
{};

EmbreeMesh::EmbreeMesh(const MeshData &, const EmbreeMode &) {}
std::shared_ptr<const EmbreeRaySet> EmbreeMesh::convert(const RaySet &) const { return nullptr; }
size_t EmbreeMesh::trace(const EmbreeRaySet &) const { return 0; }
EmbreeMesh::~EmbreeMesh() = default;
bool EmbreeMesh::nearestHit(const BenchRay &, EmbreeHit &) const { return false; }
bool EmbreeMesh::occluded(const BenchRay &) const { return false; }

#endif
