// The benchmark's own rays on the Stanford bunny (from the shared models folder, as
// make bench uses them): every ray of the primary, shadow and incoherent sets gives
// the same answer, to the bit, through every kernel of the BVH (plain C++, SSE2,
// AVX2: those this processor has), and a sample of them the same answer as a
// brute-force loop over intersectTriangle written here (the nearest hit, the lowest
// triangle index on a tie, as any front-to-back loop that only accepts strictly
// nearer hits).
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>

#include "BenchMeshes.h"
#include "RaySets.h"
#include "accel/Bvh.h"
#include "geometry/MeshLoader.h"
#include "geometry/TriangleIntersection.h"

namespace {

struct Answer
{
    bool m_Hit = false;
    size_t m_Triangle = 0;
    Real m_ParamT = 0;

    bool operator==(const Answer &o) const
    {
        // t compared as bits: the same double, not merely a close one.
        return m_Hit == o.m_Hit &&
               (!m_Hit || (m_Triangle == o.m_Triangle && std::memcmp(&m_ParamT, &o.m_ParamT, sizeof(Real)) == 0));
    }
};

Answer bvhAnswer(const BvhMesh &bvh, const RaySet &set, const BenchRay &r)
{
    Answer a;
    MeshHit hit;
    if (set.m_AnyHit) {
        a.m_Hit = bvh.shadowHit(r.m_Ray, r.m_TMin, r.m_TMax);
    } else if (bvh.nearestHit(r.m_Ray, r.m_TMin, r.m_TMax, hit)) {
        a = {true, hit.m_Triangle, hit.m_ParamT};
    }
    return a;
}

Answer bruteForce(const std::vector<Triangle> &tris, const RaySet &set, const BenchRay &r)
{
    Answer a;
    a.m_ParamT = r.m_TMax;
    for (size_t i = 0; i < tris.size(); i++) {
        TriangleIntersection hit;
        const Triangle &t = tris[i];
        if (intersectTriangle(r.m_Ray, t.m_Vertices[0], t.m_Vertices[1], t.m_Vertices[2], r.m_TMin, a.m_ParamT, hit)) {
            a = {true, i, hit.m_ParamT};
            if (set.m_AnyHit)
                return {true, 0, 0};
        }
    }
    return a.m_Hit ? a : Answer{};
}

TEST(lab_BenchRays, EveryKernelAndBruteForceGiveTheSameBitsOnTheBunny)
{
    const std::filesystem::path path = std::filesystem::path(RAYLAB_SHARED_MODELS_DIR) / "stanford-bunny.obj";
    if (!std::filesystem::exists(path))
        GTEST_SKIP() << "no " << path << ": the bench's rays on the bunny are not checked";
    MeshData data = MeshLoader().read(path.string());
    normalizeMesh(data);
    const BenchMesh mesh = makeBenchMesh("bunny", data, true);
    BvhMesh bvh(mesh.m_Triangles);
    const RaySet primary = primaryRays(512, 512);
    const RaySet sets[] = {primary, shadowRays(primary, bvh, vec3(2, 3, 4)), incoherentRays(data, 512 * 512, 12345)};

    // Brute force (0.5 ms a ray) on every 499th ray only.
    constexpr size_t kBruteEvery = 499;
    const std::vector<BvhKernel> kernels = BvhMesh::availableKernels();
    for (const RaySet &set : sets) {
        size_t differ = 0, bruteDiffer = 0, hits = 0;
        for (size_t i = 0; i < set.m_Rays.size(); i++) {
            bvh.useKernel(BvhKernel::Scalar);
            const Answer scalar = bvhAnswer(bvh, set, set.m_Rays[i]);
            hits += scalar.m_Hit;
            for (BvhKernel k : kernels) {
                bvh.useKernel(k);
                if (!(bvhAnswer(bvh, set, set.m_Rays[i]) == scalar) && ++differ <= 5)
                    ADD_FAILURE() << set.m_Name << " ray " << i << ": the " << BvhMesh::kernelName(k)
                                  << " kernel differs from the scalar one";
            }
            if (i % kBruteEvery == 0 && !(bruteForce(mesh.m_Triangles, set, set.m_Rays[i]) == scalar) &&
                ++bruteDiffer <= 5)
                ADD_FAILURE() << set.m_Name << " ray " << i << ": brute force differs from the BVH";
        }
        EXPECT_EQ(differ, 0u) << set.m_Name;
        EXPECT_EQ(bruteDiffer, 0u) << set.m_Name;
        // Hits and misses both (the bunny fills part of the camera's view; a few
        // shadow rays are blocked), so both kinds of answer were compared.
        EXPECT_GT(hits, 0u) << set.m_Name;
        EXPECT_LT(hits, set.m_Rays.size()) << set.m_Name;
        std::printf("  %s: %zu rays (%zu hit) on %zu kernels, %zu of them by brute force: the same bits\n",
                    set.m_Name.c_str(), set.m_Rays.size(), hits, kernels.size(),
                    (set.m_Rays.size() + kBruteEvery - 1) / kBruteEvery);
    }
}

} // namespace
