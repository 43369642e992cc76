#include "RaySets.h"

#include <cmath>
#include <limits>
#include <random>

#include "scene/Camera.h"

namespace {

// Secondary rays start and end this far (in t) from the surfaces and the light, well
// above the rounding error of single-precision Embree at these distances.
constexpr Real kOffset = 1e-4;

} // namespace

RaySet primaryRays(int width, int height)
{
    Camera camera;
    camera.setup(vec3(0.4, 0.3, 2.8), vec3(0, 0, 0), vec3(0, 1, 0), 25, Real(width) / height);
    RaySet set{"primary", false, {}};
    set.m_Rays.reserve(size_t(width) * height);
    for (int y = 0; y < height; y++)
        for (int x = 0; x < width; x++)
            set.m_Rays.push_back(
                {camera.ray((x + 0.5) / width, (y + 0.5) / height), 0, std::numeric_limits<Real>::infinity()});
    return set;
}

RaySet shadowRays(const RaySet &primary, const BvhMesh &bvh, const vec3 &light)
{
    RaySet set{"shadow", true, {}};
    for (const BenchRay &p : primary.m_Rays) {
        MeshHit hit;
        if (!bvh.nearestHit(p.m_Ray, p.m_TMin, p.m_TMax, hit))
            continue;
        const vec3 from = p.m_Ray.at(hit.m_ParamT);
        // Unnormalised direction: the light is at t = 1.
        set.m_Rays.push_back({Ray(from, light - from), kOffset, 1 - kOffset});
    }
    return set;
}

RaySet incoherentRays(const MeshData &mesh, size_t count, unsigned seed)
{
    RaySet set{"incoherent", false, {}};
    const size_t nTris = mesh.numTriangles();
    if (nTris == 0)
        return set;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<Real> uniform(0, 1);
    std::uniform_int_distribution<size_t> pick(0, nTris - 1);
    set.m_Rays.reserve(count);
    while (set.m_Rays.size() < count) {
        const unsigned *idx = &mesh.m_Indices[3 * pick(rng)];
        Real b = uniform(rng), c = uniform(rng);
        if (b + c > 1) { // fold the square onto the triangle
            b = 1 - b;
            c = 1 - c;
        }
        const vec3 from =
            (1 - b - c) * mesh.m_Positions[idx[0]] + b * mesh.m_Positions[idx[1]] + c * mesh.m_Positions[idx[2]];
        // A uniformly random unit direction.
        const Real z = 2 * uniform(rng) - 1;
        const Real phi = 2 * 3.14159265358979323846 * uniform(rng);
        const Real s = std::sqrt(std::max(Real(0), 1 - z * z));
        const vec3 dir(s * std::cos(phi), s * std::sin(phi), z);
        set.m_Rays.push_back({Ray(from, dir), kOffset, std::numeric_limits<Real>::infinity()});
    }
    return set;
}
