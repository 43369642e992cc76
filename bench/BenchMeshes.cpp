#include "BenchMeshes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/InputError.h"
#include "geometry/MeshLoader.h"

void normalizeMesh(MeshData &mesh)
{
    if (mesh.m_Positions.empty())
        return;
    vec3 lo(INFINITY), hi(-INFINITY);
    for (const vec3 &p : mesh.m_Positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const vec3 centre = (lo + hi) * Real(0.5);
    const Real extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    const Real fit = extent > 0 ? 1 / extent : 1;
    for (vec3 &p : mesh.m_Positions)
        p = (p - centre) * fit;
}

MeshData makeBumpyTorus(int rings, int sides)
{
    const Real kPi = 3.14159265358979323846;
    const Real major = 1.0, minor = 0.35;
    MeshData mesh;
    mesh.m_Positions.reserve(size_t(rings) * sides);
    for (int i = 0; i < rings; i++) {
        const Real u = 2 * kPi * i / rings;
        for (int j = 0; j < sides; j++) {
            const Real v = 2 * kPi * j / sides;
            // Ripples of several sizes, so that the BVH sees detail at every scale.
            const Real bump = 0.12 * std::sin(7 * u) * std::sin(5 * v) + 0.04 * std::sin(41 * u + 3 * v) +
                              0.015 * std::sin(173 * u) * std::cos(97 * v);
            const Real r = minor * (1 + bump);
            mesh.m_Positions.emplace_back((major + r * std::cos(v)) * std::cos(u), r * std::sin(v),
                                          (major + r * std::cos(v)) * std::sin(u));
        }
    }
    mesh.m_Indices.reserve(size_t(rings) * sides * 6);
    for (int i = 0; i < rings; i++) {
        for (int j = 0; j < sides; j++) {
            const unsigned a = unsigned(i * sides + j);
            const unsigned b = unsigned(((i + 1) % rings) * sides + j);
            const unsigned c = unsigned(((i + 1) % rings) * sides + (j + 1) % sides);
            const unsigned d = unsigned(i * sides + (j + 1) % sides);
            mesh.m_Indices.insert(mesh.m_Indices.end(), {a, b, c, a, c, d});
        }
    }
    normalizeMesh(mesh);
    return mesh;
}

BenchMesh makeBenchMesh(const std::string &name, MeshData data, bool small)
{
    BenchMesh m;
    m.m_Name = name;
    m.m_Data = std::move(data);
    m.m_Triangles = MeshLoader().makeTriangles(m.m_Data, ShadingType::Flat, nullptr);
    m.m_Small = small;
    return m;
}

std::vector<BenchMesh> loadBenchMeshes(const std::string &dir)
{
    const struct
    {
        const char *m_Name, *m_File;
    } scanned[] = {
        {"bunny", "stanford-bunny.obj"},
        {"dragon", "dragon_vrip_res3.ply"},
        {"buddha", "happy_vrip_res3.ply"},
        {"armadillo", "armadillo_remeshed.obj"},
    };
    std::vector<BenchMesh> meshes;
    for (const auto &s : scanned) {
        const std::string path = (std::filesystem::path(dir) / s.m_File).string();
        if (!std::filesystem::exists(path)) {
            std::printf("mesh %s: %s not found, skipped\n", s.m_Name, path.c_str());
            continue;
        }
        try {
            MeshData data = MeshLoader().read(path);
            normalizeMesh(data);
            meshes.push_back(makeBenchMesh(s.m_Name, std::move(data), true));
        } catch (const InputError &e) {
            std::printf("mesh %s: %s, skipped\n", s.m_Name, e.what());
        }
    }
    meshes.push_back(makeBenchMesh("torus1m", makeBumpyTorus(1000, 500), false));
    return meshes;
}
