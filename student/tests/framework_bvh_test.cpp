// Tests of the acceleration structures, the BVH (accel/Bvh.h) and the uniform grid
// (accel/Grid.h): their answers against brute force, and their structure.
//
// The reference is a brute-force loop over intersectTriangle written here, not
// TriangleMesh::hit (an assignment function, unfinished in the skeleton). It keeps
// the nearest hit, and on a tie the lowest triangle index, like any front-to-back
// loop that only accepts strictly nearer hits. Both structures must find the same
// triangle at the same t for every ray: random rays, camera rays, rays aimed exactly
// at vertices and edge midpoints, rays along the axes, rays leaving the surface,
// shadow rays.
//
// Framework tests: they pass with the skeleton too. Triangle::hit (assignment code)
// is only relied on for what the skeleton already does: t, position and material.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "accel/Bvh.h"
#include "accel/Grid.h"
#include "accel/TriangleBounds.h"
#include "core/Platform.h"
#include "geometry/MeshLoader.h"
#include "geometry/TriangleIntersection.h"
#include "geometry/TriangleMesh.h"
#include "material/DebugMaterials.h"
#include "scene/SceneBuilder.h"

// RAYLAB_SHARED_MODELS_DIR: the scanned meshes beside the lab (../shared/models). The
// lab's own build defines it; a packed lab (the handout) has no such folder and compiles
// the test of those meshes out.

namespace {

constexpr Real kInf = std::numeric_limits<Real>::infinity();
constexpr Real kPi = 3.14159265358979323846;

struct TestRay
{
    Ray m_Ray;
    Real m_TMin = 0;
    Real m_TMax = kInf;
};

// ---- the reference -------------------------------------------------------------------

struct Nearest
{
    bool m_Hit = false;
    size_t m_Index = 0;
    Real m_ParamT = 0;
};

Nearest bruteForceNearest(const std::vector<Triangle> &tris, const TestRay &ray)
{
    Nearest best;
    Real tmax = ray.m_TMax;
    for (size_t i = 0; i < tris.size(); i++) {
        const vec3 *v = tris[i].m_Vertices;
        TriangleIntersection isect;
        // tmax shrinks to the best t: only strictly nearer hits replace it.
        if (intersectTriangle(ray.m_Ray, v[0], v[1], v[2], ray.m_TMin, tmax, isect)) {
            tmax = isect.m_ParamT;
            best = {true, i, isect.m_ParamT};
        }
    }
    return best;
}

// ---- meshes ----------------------------------------------------------------------------

// Triangles with a distinct material each (never used for shading), so that a
// HitRecord's m_pMaterial tells which triangle Triangle::hit was called on.
struct TaggedMesh
{
    std::string m_Name;
    std::vector<PseudoNormalColorMaterial> m_Tags;
    std::vector<Triangle> m_Triangles;

    TaggedMesh(std::string name, std::vector<Triangle> triangles)
        : m_Name(std::move(name)), m_Tags(triangles.size()), m_Triangles(std::move(triangles))
    {
        for (size_t i = 0; i < m_Triangles.size(); i++)
            m_Triangles[i].m_pMaterial = &m_Tags[i];
    }
    TaggedMesh(const TaggedMesh &) = delete; // the tags are pointed at

    size_t indexOf(const Material *m) const
    {
        return static_cast<size_t>(static_cast<const PseudoNormalColorMaterial *>(m) - m_Tags.data());
    }
};

std::vector<Triangle> fromMeshData(const MeshData &mesh)
{
    return MeshLoader().makeTriangles(mesh, ShadingType::Flat, nullptr);
}

// An n x n grid of unit squares in the plane z = 0, two triangles each: every edge
// and vertex is shared, and every box is flat in z.
std::vector<Triangle> flatGrid(int n)
{
    MeshData m;
    for (int y = 0; y <= n; y++)
        for (int x = 0; x <= n; x++)
            m.m_Positions.emplace_back(x, y, 0);
    for (int y = 0; y < n; y++)
        for (int x = 0; x < n; x++) {
            const unsigned a = unsigned(y * (n + 1) + x), b = a + 1, c = a + unsigned(n) + 2, d = a + unsigned(n) + 1;
            m.m_Indices.insert(m.m_Indices.end(), {a, b, c, a, c, d});
        }
    return fromMeshData(m);
}

// A latitude-longitude sphere: fans of thin triangles meet at the poles.
std::vector<Triangle> uvSphere(int rings, int sectors)
{
    MeshData m;
    for (int i = 0; i <= rings; i++) {
        const Real theta = kPi * i / rings;
        for (int j = 0; j < sectors; j++) {
            const Real phi = 2 * kPi * j / sectors;
            m.m_Positions.emplace_back(std::sin(theta) * std::cos(phi), std::cos(theta),
                                       std::sin(theta) * std::sin(phi));
        }
    }
    for (int i = 0; i < rings; i++)
        for (int j = 0; j < sectors; j++) {
            const unsigned a = unsigned(i * sectors + j), b = unsigned(i * sectors + (j + 1) % sectors);
            const unsigned c = b + unsigned(sectors), d = a + unsigned(sectors);
            m.m_Indices.insert(m.m_Indices.end(), {a, c, b, a, d, c}); // degenerate at the poles
        }
    return fromMeshData(m);
}

// Random triangles of every size, overlapping, with exact duplicates (ties at the
// same t: the lower index must win), zero-area ones and long slivers.
std::vector<Triangle> triangleSoup(size_t count, unsigned seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<Real> u(-1, 1);
    std::vector<Triangle> tris;
    while (tris.size() < count) {
        const vec3 c(u(rng), u(rng), u(rng));
        const Real size = std::pow(10.0, -2.5 + 2.5 * (u(rng) + 1) / 2); // 0.003 .. 1
        const vec3 a = c + size * vec3(u(rng), u(rng), u(rng));
        const vec3 b = c + size * vec3(u(rng), u(rng), u(rng));
        vec3 d = c + size * vec3(u(rng), u(rng), u(rng));
        switch (tris.size() % 20) {
        case 0:
            d = a + (b - a) * 0.5;
            break; // collinear: zero area
        case 1:
            d = b;
            break; // two equal vertices
        case 2:
            d = a + (b - a) * 3.0 + vec3(0, 0, 1e-6);
            break; // a sliver
        default:
            break;
        }
        tris.emplace_back(a, b, d, nullptr);
        if (tris.size() % 25 == 0 && tris.size() < count)
            tris.push_back(tris[tris.size() / 2]); // an exact duplicate of an earlier one
    }
    return tris;
}

// Axis-aligned triangles (flat boxes in one axis) on a lattice, as in voxel meshes.
std::vector<Triangle> axisAlignedFaces(int n)
{
    std::vector<Triangle> tris;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            const Real x = i * 0.25, y = j * 0.25;
            tris.emplace_back(vec3(x, y, 0), vec3(x + 0.25, y, 0), vec3(x, y + 0.25, 0), nullptr);
            tris.emplace_back(vec3(x, 0, y), vec3(x, 0, y + 0.25), vec3(x + 0.25, 0, y), nullptr);
            tris.emplace_back(vec3(0.5, x, y), vec3(0.5, x + 0.25, y), vec3(0.5, x, y + 0.25), nullptr);
        }
    return tris;
}

std::vector<Triangle> translated(std::vector<Triangle> tris, const vec3 &by)
{
    for (Triangle &t : tris)
        for (vec3 &v : t.m_Vertices)
            v += by;
    return tris;
}

// ---- rays --------------------------------------------------------------------------------

struct Bounds
{
    vec3 m_Lo{kInf}, m_Hi{-kInf};

    explicit Bounds(const std::vector<Triangle> &tris)
    {
        for (const Triangle &t : tris)
            for (const vec3 &v : t.m_Vertices) {
                m_Lo = glm::min(m_Lo, v);
                m_Hi = glm::max(m_Hi, v);
            }
    }
    vec3 centre() const { return (m_Lo + m_Hi) * Real(0.5); }
    Real radius() const { return glm::length(m_Hi - m_Lo) * Real(0.5); }
};

class RayMaker
{
public:
    RayMaker(const std::vector<Triangle> &tris, unsigned seed) : m_Tris(tris), m_Bounds(tris), m_Rng(seed) {}

    // From a point outside the mesh towards a random point of its box; a third of
    // them with a random finite [tmin, tmax] window.
    void random(size_t n, std::vector<TestRay> &out)
    {
        for (size_t i = 0; i < n; i++) {
            const vec3 from = outside();
            const vec3 to = m_Bounds.m_Lo + (m_Bounds.m_Hi - m_Bounds.m_Lo) * vec3(unit(), unit(), unit());
            TestRay r{Ray(from, (to - from) * (0.1 + 3 * unit())), 0, kInf};
            if (i % 3 == 0) {
                r.m_TMin = 0.5 * unit();
                r.m_TMax = r.m_TMin + 2 * unit();
            }
            out.push_back(r);
        }
    }

    // Through the pixels of a w x h camera looking at the centre from outside.
    void camera(int w, int h, std::vector<TestRay> &out)
    {
        const vec3 eye = m_Bounds.centre() + 2.5 * m_Bounds.radius() * glm::normalize(vec3(0.3, 0.4, 1));
        const vec3 forward = glm::normalize(m_Bounds.centre() - eye);
        const vec3 right = glm::normalize(glm::cross(forward, vec3(0, 1, 0)));
        const vec3 up = glm::cross(right, forward);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                const Real sx = (x + 0.5) / w - 0.5, sy = (y + 0.5) / h - 0.5;
                out.push_back({Ray(eye, forward + 0.9 * (sx * right + sy * up)), 0, kInf});
            }
    }

    // Aimed exactly at a vertex, an edge midpoint or the centroid of a random
    // triangle, from outside; every fourth along a coordinate axis (direction
    // components exactly 0).
    void features(size_t n, std::vector<TestRay> &out)
    {
        for (size_t i = 0; i < n; i++) {
            const Triangle &t = pick();
            const int k = int(i % 3);
            vec3 target;
            switch ((i / 3) % 3) {
            case 0:
                target = t.m_Vertices[k];
                break;
            case 1:
                target = (t.m_Vertices[k] + t.m_Vertices[(k + 1) % 3]) * Real(0.5);
                break;
            default:
                target = (t.m_Vertices[0] + t.m_Vertices[1] + t.m_Vertices[2]) / Real(3);
                break;
            }
            if (i % 4 == 3) {
                vec3 dir(0);
                const int axis = int((i / 4) % 3);
                dir[axis] = (i / 12) % 2 ? 1 : -1;
                const Real back = 2 * m_Bounds.radius() + 1;
                out.push_back({Ray(target - back * dir, dir), 0, kInf});
            } else {
                const vec3 from = outside();
                out.push_back({Ray(from, target - from), 0, kInf});
            }
        }
    }

    // From random points on the surface in random directions (tmin 0 for some, so
    // that the triangle the ray starts on competes at t near 0).
    void fromSurface(size_t n, std::vector<TestRay> &out)
    {
        for (size_t i = 0; i < n; i++)
            out.push_back({Ray(onSurface(), direction()), i % 4 == 0 ? 0 : 1e-7, kInf});
    }

    // From surface points to a light outside: t in (eps, 1 - eps), as shadow rays are.
    void shadow(size_t n, std::vector<TestRay> &out)
    {
        const vec3 light = m_Bounds.centre() + 3 * m_Bounds.radius() * vec3(0.5, 0.7, 0.5);
        for (size_t i = 0; i < n; i++) {
            const vec3 from = onSurface();
            out.push_back({Ray(from, light - from), 1e-6, 1 - 1e-6});
        }
    }

private:
    Real unit() { return std::uniform_real_distribution<Real>(0, 1)(m_Rng); }
    vec3 direction()
    {
        const Real z = 2 * unit() - 1, phi = 2 * kPi * unit(), s = std::sqrt(std::max(Real(0), 1 - z * z));
        return vec3(s * std::cos(phi), s * std::sin(phi), z);
    }
    vec3 outside() { return m_Bounds.centre() + (1.5 + unit()) * (m_Bounds.radius() + 1e-3) * direction(); }
    const Triangle &pick() { return m_Tris[std::uniform_int_distribution<size_t>(0, m_Tris.size() - 1)(m_Rng)]; }
    vec3 onSurface()
    {
        const Triangle &t = pick();
        Real b = unit(), c = unit();
        if (b + c > 1) {
            b = 1 - b;
            c = 1 - c;
        }
        return (1 - b - c) * t.m_Vertices[0] + b * t.m_Vertices[1] + c * t.m_Vertices[2];
    }

    const std::vector<Triangle> &m_Tris;
    Bounds m_Bounds;
    std::mt19937_64 m_Rng;
};

std::vector<TestRay> allKindsOfRays(const std::vector<Triangle> &tris, size_t perKind, unsigned seed)
{
    RayMaker make(tris, seed);
    std::vector<TestRay> rays;
    make.random(perKind, rays);
    const int side = static_cast<int>(std::sqrt(double(perKind)));
    make.camera(side, side, rays);
    make.features(perKind, rays);
    make.fromSurface(perKind, rays);
    make.shadow(perKind, rays);
    return rays;
}

// ---- the comparison -------------------------------------------------------------------------

// For every ray: nearestHit (triangle and t), hit (the HitRecord of the same triangle
// at the same t) and shadowHit (whether anything is hit) of each structure against
// brute force.
template <class Accelerator>
struct Checked
{
    std::string m_Name;
    Accelerator m_Structure;
    size_t m_Wrong = 0;

    void check(const TaggedMesh &mesh, size_t i, const TestRay &ray, const Nearest &expected)
    {
        MeshHit got;
        const bool gotHit = m_Structure.nearestHit(ray.m_Ray, ray.m_TMin, ray.m_TMax, got);
        HitRecord rec;
        const bool recHit = m_Structure.hit(ray.m_Ray, ray.m_TMin, ray.m_TMax, rec);
        const bool blocked = m_Structure.shadowHit(ray.m_Ray, ray.m_TMin, ray.m_TMax);

        bool ok = gotHit == expected.m_Hit && recHit == expected.m_Hit && blocked == expected.m_Hit;
        if (ok && expected.m_Hit)
            ok = got.m_Triangle == expected.m_Index && got.m_ParamT == expected.m_ParamT &&
                 mesh.indexOf(rec.m_pMaterial) == expected.m_Index && rec.m_ParamT == expected.m_ParamT &&
                 rec.m_HitPos == ray.m_Ray.at(expected.m_ParamT);
        if (!ok && ++m_Wrong <= 5) {
            ADD_FAILURE() << mesh.m_Name << ": ray " << i << " (origin " << ray.m_Ray.m_Origin.x << ", "
                          << ray.m_Ray.m_Origin.y << ", " << ray.m_Ray.m_Origin.z << "; direction "
                          << ray.m_Ray.m_Direction.x << ", " << ray.m_Ray.m_Direction.y << ", "
                          << ray.m_Ray.m_Direction.z << "; t in " << ray.m_TMin << " .. " << ray.m_TMax
                          << "): brute force "
                          << (expected.m_Hit ? "hits triangle " + std::to_string(expected.m_Index) : "misses")
                          << " at t = " << expected.m_ParamT << "; the " << m_Name << " "
                          << (gotHit ? "hits triangle " + std::to_string(got.m_Triangle) : "misses")
                          << " at t = " << got.m_ParamT << " (hit(): " << recHit << ", shadowHit(): " << blocked << ")";
        }
    }
};

// The BVH is checked on each of its kernels (plain C++, SSE2, AVX2: those this
// processor has), each on a tree of its own.
void expectSameAsBruteForce(const TaggedMesh &mesh, const std::vector<TestRay> &rays)
{
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::unique_ptr<Checked<BvhMesh>>> bvhs;
    for (BvhKernel kernel : BvhMesh::availableKernels()) {
        bvhs.emplace_back(
            new Checked<BvhMesh>{std::string("BVH (") + BvhMesh::kernelName(kernel) + ")", BvhMesh(mesh.m_Triangles)});
        bvhs.back()->m_Structure.useKernel(kernel);
    }
    Checked<GridMesh> grid{"grid", GridMesh(mesh.m_Triangles)};
    size_t hits = 0;
    for (size_t i = 0; i < rays.size(); i++) {
        const Nearest expected = bruteForceNearest(mesh.m_Triangles, rays[i]);
        hits += expected.m_Hit;
        for (auto &bvh : bvhs)
            bvh->check(mesh, i, rays[i], expected);
        grid.check(mesh, i, rays[i], expected);
    }
    for (auto &bvh : bvhs)
        EXPECT_EQ(bvh->m_Wrong, 0u) << mesh.m_Name << ": " << bvh->m_Wrong << " of " << rays.size() << " rays differ ("
                                    << bvh->m_Name << ")";
    EXPECT_EQ(grid.m_Wrong, 0u) << mesh.m_Name << ": " << grid.m_Wrong << " of " << rays.size()
                                << " rays differ (grid)";
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("  %s: %zu triangles, %zu rays (%zu hit), BVH on %zu kernels and grid (%d x %d x %d cells) compared "
                "with brute force in %.2f s\n",
                mesh.m_Name.c_str(), mesh.m_Triangles.size(), rays.size(), hits, bvhs.size(),
                grid.m_Structure.resolution(0), grid.m_Structure.resolution(1), grid.m_Structure.resolution(2), secs);
}

void expectSameAsBruteForce(const std::string &name, std::vector<Triangle> tris, size_t raysPerKind, unsigned seed = 1)
{
    const TaggedMesh mesh(name, std::move(tris));
    expectSameAsBruteForce(mesh, allKindsOfRays(mesh.m_Triangles, raysPerKind, seed));
}

// ---- agreement with brute force ---------------------------------------------------------------

TEST(framework_AcceleratorAgreement, FlatGridThroughSharedEdgesAndVertices)
{
    expectSameAsBruteForce("flat grid 40x40", flatGrid(40), 10000);
}

TEST(framework_AcceleratorAgreement, SphereWithPoleFans)
{
    expectSameAsBruteForce("uv sphere 40x80", uvSphere(40, 80), 6000);
}

TEST(framework_AcceleratorAgreement, TriangleSoupWithDuplicatesAndDegenerates)
{
    expectSameAsBruteForce("triangle soup", triangleSoup(3000, 7), 6000);
}

TEST(framework_AcceleratorAgreement, AxisAlignedFaces)
{
    expectSameAsBruteForce("axis-aligned faces", axisAlignedFaces(12), 8000);
}

TEST(framework_AcceleratorAgreement, FarFromTheOrigin)
{
    // Coordinates near 1e4: float box bounds are coarse there, and must still hold.
    expectSameAsBruteForce("sphere at 1e4", translated(uvSphere(20, 40), vec3(1e4, -2e4, 3e3)), 4000);
}

// The BVH tests boxes in single precision where the ray and the mesh allow it (Bvh.h,
// BvhTraverse.h: tmin >= 0, every |origin| and the mesh within 2^40, every direction
// component between 2^-40 and 2^40 in size), widened by what rounding the ray's origin
// and inverse direction to float can move. Rays at the edges of that rule, aimed at
// vertices, edges and centres: origins that are no float, one direction component
// just above 2^-40 (the largest inverse the fast test takes: the widest slack) and just
// below it (the exact test then), starting on the surface and from afar.
std::vector<TestRay> raysAtTheFastBoxTestsLimits(const std::vector<Triangle> &tris, size_t n, unsigned seed)
{
    std::mt19937_64 rng(seed);
    auto unit = [&rng] { return std::uniform_real_distribution<Real>(-1, 1)(rng); };
    const Real tiny[] = {0x1p-40 * 1.0000001, 0x1p-40 * 0.9999999, 1e-9, 1e-6};
    std::vector<TestRay> rays;
    for (size_t i = 0; i < n; i++) {
        const Triangle &t = tris[std::uniform_int_distribution<size_t>(0, tris.size() - 1)(rng)];
        const int k = int(i % 3);
        const vec3 target = i % 2 ? t.m_Vertices[k] : (t.m_Vertices[k] + t.m_Vertices[(k + 1) % 3]) * Real(0.5);
        vec3 dir(unit(), unit(), unit());
        dir[(i / 2) % 3] = std::copysign(tiny[(i / 6) % 4], dir[(i / 2) % 3]);
        // From a point just off the surface (0.1 of the way back along the ray: no
        // float) or from afar.
        const Real back = (i / 24) % 2 ? Real(0.1) : Real(3.3);
        rays.push_back({Ray(target - back * dir, dir), (i / 48) % 2 ? Real(1e-9) : Real(0), kInf});
        rays.push_back({Ray(target - back * dir, dir), 0, back}); // ends right at the target
    }
    return rays;
}

TEST(framework_AcceleratorAgreement, RaysAtTheFastBoxTestsLimits)
{
    struct Case
    {
        const char *m_Name;
        Real m_Radius;
        vec3 m_Centre;
    };
    // The build widens boxes by 2^-20 of the mesh's largest coordinate: on a small mesh
    // near the origin (radius 0.001: 1e-9) that is far less than what rounding an
    // origin some 3 away to float moves (up to 2e-7), so there only the fast test's
    // own widening keeps the hits.
    for (const Case &c : {Case{"sphere", 1, vec3(0.1, -0.3, 0.2)},
                          Case{"sphere of radius 0.001, rays from 3000 radii away", 1e-3, vec3(1e-4, 0, -2e-4)},
                          Case{"sphere at 1e11 (fast box test, wide slack)", 1, vec3(1e11, 3, -1e11)},
                          Case{"sphere at 2e12 (beyond 2^40: exact box test)", 1, vec3(2e12, 0, 0)}}) {
        std::vector<Triangle> tris = uvSphere(12, 24);
        for (Triangle &t : tris)
            for (vec3 &v : t.m_Vertices)
                v = v * c.m_Radius + c.m_Centre;
        const TaggedMesh mesh(c.m_Name, std::move(tris));
        expectSameAsBruteForce(mesh, raysAtTheFastBoxTestsLimits(mesh.m_Triangles, 3000, 21));
    }
}

TEST(framework_AcceleratorAgreement, LabModels)
{
    for (const char *file : {"bunny.obj", "teapot.obj", "torus.obj"}) {
        const std::filesystem::path path = platform::pathFromUtf8(RAYLAB_MODELS_DIR) / file;
        if (!std::filesystem::exists(path))
            continue;
        expectSameAsBruteForce(file, fromMeshData(MeshLoader().read(platform::pathToUtf8(path))), 4000, 3);
    }
}

// The scanned meshes: fewer rays (brute force over ~50,000 triangles is the cost), and
// a patch of the bunny with many rays (real scanned geometry, cheaper to check).
#ifdef RAYLAB_SHARED_MODELS_DIR
TEST(framework_AcceleratorAgreement, ScannedMeshes)
{
    const std::filesystem::path shared = platform::pathFromUtf8(RAYLAB_SHARED_MODELS_DIR);
    const std::filesystem::path bunny = shared / "stanford-bunny.obj";
    const std::filesystem::path dragon = shared / "dragon_vrip_res3.ply";
    if (!std::filesystem::exists(bunny) || !std::filesystem::exists(dragon))
        GTEST_SKIP() << "no " << bunny << " or " << dragon << " (RAYLAB_SHARED_MODELS_DIR): "
                     << "the scanned meshes are not checked";
    expectSameAsBruteForce("stanford bunny", fromMeshData(MeshLoader().read(platform::pathToUtf8(bunny))), 300, 11);
    expectSameAsBruteForce("dragon", fromMeshData(MeshLoader().read(platform::pathToUtf8(dragon))), 300, 12);

    // The bunny's triangles within a sphere around a point of its surface.
    std::vector<Triangle> all = fromMeshData(MeshLoader().read(platform::pathToUtf8(bunny)));
    const vec3 centre = all[all.size() / 3].m_Vertices[0];
    std::vector<Triangle> patch;
    for (const Triangle &t : all)
        if (glm::length(t.m_Vertices[0] - centre) < 0.02)
            patch.push_back(t);
    ASSERT_GT(patch.size(), 1000u);
    expectSameAsBruteForce("bunny patch", std::move(patch), 8000, 13);
}
#endif // RAYLAB_SHARED_MODELS_DIR

// ---- small and odd cases -------------------------------------------------------------------------

// The same small cases for both structures.
template <class Accelerator>
class framework_Accelerator : public ::testing::Test
{};
using Accelerators = ::testing::Types<BvhMesh, GridMesh>;
// The empty last argument (the default name generator) keeps clang's -Wpedantic quiet.
TYPED_TEST_SUITE(framework_Accelerator, Accelerators, );

TYPED_TEST(framework_Accelerator, EmptyMeshIsNeverHit)
{
    const TypeParam mesh({});
    HitRecord rec;
    EXPECT_FALSE(mesh.hit(Ray(vec3(0), vec3(0, 0, -1)), 0, kInf, rec));
    EXPECT_FALSE(mesh.shadowHit(Ray(vec3(0), vec3(0, 0, -1)), 0, kInf));
}

TYPED_TEST(framework_Accelerator, OneTriangle)
{
    const TypeParam mesh({Triangle(vec3(0, 0, 0), vec3(1, 0, 0), vec3(0, 1, 0), nullptr)});
    MeshHit hit;
    ASSERT_TRUE(mesh.nearestHit(Ray(vec3(0.25, 0.25, 1), vec3(0, 0, -1)), 0, kInf, hit));
    EXPECT_EQ(hit.m_Triangle, 0u);
    EXPECT_EQ(hit.m_ParamT, 1.0);
    // The open interval: t = 1 exactly is outside (0, 1).
    EXPECT_FALSE(mesh.nearestHit(Ray(vec3(0.25, 0.25, 1), vec3(0, 0, -1)), 0, 1, hit));
    EXPECT_FALSE(mesh.shadowHit(Ray(vec3(0.25, 0.25, 1), vec3(0, 0, -1)), 1, kInf));
    EXPECT_FALSE(mesh.nearestHit(Ray(vec3(2, 2, 1), vec3(0, 0, -1)), 0, kInf, hit));
}

TYPED_TEST(framework_Accelerator, TiesGoToTheLowestIndex)
{
    // The same triangle three times, and a ray through the shared edge of a quad.
    const Triangle t(vec3(0, 0, 0), vec3(1, 0, 0), vec3(0, 1, 0), nullptr);
    std::vector<Triangle> tris(40, Triangle(vec3(5, 5, 5), vec3(6, 5, 5), vec3(5, 6, 5), nullptr));
    tris[17] = tris[3] = tris[29] = t;
    tris[8] = Triangle(vec3(1, 0, 0), vec3(1, 1, 0), vec3(0, 1, 0), nullptr);
    const TypeParam mesh(tris);
    MeshHit hit;
    ASSERT_TRUE(mesh.nearestHit(Ray(vec3(0.2, 0.2, 1), vec3(0, 0, -1)), 0, kInf, hit));
    EXPECT_EQ(hit.m_Triangle, 3u);
    ASSERT_TRUE(mesh.nearestHit(Ray(vec3(0.5, 0.5, 1), vec3(0, 0, -1)), 0, kInf, hit));
    EXPECT_EQ(hit.m_Triangle, 3u); // (0.5, 0.5) is on the edge both 3 and 8 have
}

TYPED_TEST(framework_Accelerator, TrianglesWithNonFiniteVerticesAreNeverHit)
{
    const Real nan = std::numeric_limits<Real>::quiet_NaN();
    std::vector<Triangle> tris = {Triangle(vec3(0, 0, 0), vec3(1, 0, 0), vec3(0, 1, 0), nullptr),
                                  Triangle(vec3(0, 0, -1), vec3(kInf, 0, -1), vec3(0, 1, -1), nullptr),
                                  Triangle(vec3(0, 0, 0.5), vec3(nan, 0, 0.5), vec3(0, 1, 0.5), nullptr)};
    const TypeParam mesh(tris);
    MeshHit hit;
    ASSERT_TRUE(mesh.nearestHit(Ray(vec3(0.2, 0.2, 1), vec3(0, 0, -1)), 0, kInf, hit));
    EXPECT_EQ(hit.m_Triangle, 0u);
    EXPECT_FALSE(mesh.nearestHit(Ray(vec3(0.2, 0.2, -0.5), vec3(0, 0, -1)), 0, kInf, hit));
}

TYPED_TEST(framework_Accelerator, NonFiniteAndZeroRaysHitNothing)
{
    // intersectTriangle never reports a hit for a NaN or infinite origin or
    // direction, nor for a zero direction (the determinant is 0 or not finite), so
    // brute force finds nothing and neither may the structure (nor loop forever).
    const std::vector<Triangle> tris = uvSphere(8, 16);
    const TypeParam mesh(tris);
    const Real nan = std::numeric_limits<Real>::quiet_NaN();
    for (const Ray &r : {Ray(vec3(nan, 0, 3), vec3(0, 0, -1)), Ray(vec3(0, 0, 3), vec3(0, nan, -1)),
                         Ray(vec3(0, 0, kInf), vec3(0, 0, -1)), Ray(vec3(0, 0, 3), vec3(0, 0, 0)),
                         Ray(vec3(0, 0, 0.2), vec3(0, 0, 0))}) {
        ASSERT_FALSE(bruteForceNearest(tris, {r, 0, kInf}).m_Hit);
        MeshHit hit;
        EXPECT_FALSE(mesh.nearestHit(r, 0, kInf, hit));
        EXPECT_FALSE(mesh.shadowHit(r, 0, kInf));
    }
}

// ---- the structure ---------------------------------------------------------------------------------

// Is p inside child c's box of node n?
bool contains(const BvhNode &n, int c, const vec3 &p)
{
    for (int a = 0; a < 3; a++)
        if (!(n.m_Lo[a][c] <= p[a] && p[a] <= n.m_Hi[a][c]))
            return false;
    return true;
}

TEST(framework_Bvh, EveryBoxHoldsWhatIsBelowIt)
{
    const std::vector<Triangle> tris = triangleSoup(5000, 3);
    const BvhMesh bvh(tris);
    ASSERT_GT(bvh.numNodes(), 2u);
    std::multiset<size_t> seen;
    // (node, depth) pairs still to visit.
    std::vector<std::pair<uint32_t, int>> todo = {{0, 1}};
    int deepest = 0;
    size_t visited = 0;
    while (!todo.empty()) {
        const auto [index, depth] = todo.back();
        todo.pop_back();
        visited++;
        deepest = std::max(deepest, depth);
        ASSERT_LT(index, bvh.numNodes());
        const BvhNode &n = bvh.node(index);
        for (int c = 0; c < BvhNode::kWidth; c++) {
            if (n.isNode(c)) {
                // The child node's boxes (the used slots) lie inside this one.
                const BvhNode &child = bvh.node(n.first(c));
                for (int cc = 0; cc < BvhNode::kWidth; cc++) {
                    if (child.isEmpty(cc))
                        continue;
                    const vec3 lo(child.m_Lo[0][cc], child.m_Lo[1][cc], child.m_Lo[2][cc]);
                    const vec3 hi(child.m_Hi[0][cc], child.m_Hi[1][cc], child.m_Hi[2][cc]);
                    EXPECT_TRUE(contains(n, c, lo) && contains(n, c, hi))
                        << "a box of node " << n.first(c) << " pokes out of child " << c << " of node " << index;
                }
                todo.push_back({n.first(c), depth + 1});
                continue;
            }
            if (n.isEmpty(c))
                continue;
            // A leaf: at most kMaxLeafSize triangles, each inside the box.
            EXPECT_LE(n.count(c), BvhMesh::kMaxLeafSize);
            // A leaf is one block: its first position is a block's lane 0.
            EXPECT_EQ(n.first(c) % BvhLeafBlock::kLanes, 0u);
            for (uint32_t k = n.first(c); k < n.first(c) + n.count(c); k++) {
                seen.insert(k);
                ASSERT_LT(bvh.leafTriangle(k), tris.size());
                const Triangle &t = tris[bvh.leafTriangle(k)];
                for (const vec3 &v : t.m_Vertices)
                    EXPECT_TRUE(contains(n, c, v)) << "triangle " << bvh.leafTriangle(k) << " pokes out of its leaf";
                // The block's lane holds v0 and the edges as intersectTriangle computes them.
                const BvhLeafBlock &block = bvh.block(k / BvhLeafBlock::kLanes);
                const size_t lane = k % BvhLeafBlock::kLanes;
                for (int a = 0; a < 3; a++) {
                    EXPECT_EQ(block.m_V0[a][lane], t.m_Vertices[0][a]);
                    EXPECT_EQ(block.m_E1[a][lane], t.m_Vertices[1][a] - t.m_Vertices[0][a]);
                    EXPECT_EQ(block.m_E2[a][lane], t.m_Vertices[2][a] - t.m_Vertices[0][a]);
                }
            }
        }
    }
    // Every node is reached exactly once (a tree, no node shared or lost).
    EXPECT_EQ(visited, bvh.numNodes());
    EXPECT_LE(deepest, BvhMesh::kMaxDepth);
    // Every leaf position is used exactly once, so every triangle is in one leaf.
    EXPECT_EQ(seen.size(), bvh.numTreeTriangles());
    EXPECT_EQ(std::set<size_t>(seen.begin(), seen.end()).size(), bvh.numTreeTriangles());
    // The soup's zero-area triangles (every 20th, a few with a zero edge) are thin or
    // left out; every other triangle is in the tree.
    EXPECT_GT(bvh.numThinTriangles(), 0u);
    EXPECT_LE(bvh.numTreeTriangles() + bvh.numThinTriangles(), tris.size());
    EXPECT_GE(bvh.numTreeTriangles(), tris.size() * 8 / 10);
}

TEST(framework_Bvh, LeavesHoldUpToFourTriangles)
{
    // The build counts a leaf's cost in blocks of four, so most leaves are full: on a
    // regular grid of 2 x 64 x 64 triangles fewer than a third of the lanes go unused.
    const BvhMesh bvh(flatGrid(64));
    ASSERT_EQ(bvh.numTreeTriangles(), 2u * 64 * 64);
    EXPECT_EQ(bvh.numThinTriangles(), 0u);
    EXPECT_EQ(bvh.firstThinBlock(), bvh.numBlocks());
    EXPECT_LT(bvh.numBlocks() * BvhLeafBlock::kLanes, bvh.numTreeTriangles() * 3 / 2);
}

TEST(framework_Bvh, KernelsOfThisProcessor)
{
    // Plain C++ runs everywhere and comes first; a build with SSE2 (every x86-64
    // processor; not an arm64 Mac, nor a build without it) has the SSE2 kernel; a new
    // tree runs on the last (fastest) one.
    const std::vector<BvhKernel> kernels = BvhMesh::availableKernels();
    ASSERT_FALSE(kernels.empty());
    EXPECT_EQ(kernels.front(), BvhKernel::Scalar);
#if defined(__SSE2__) || defined(_M_X64)
    EXPECT_NE(std::find(kernels.begin(), kernels.end(), BvhKernel::Sse2), kernels.end());
#endif
    BvhMesh bvh(flatGrid(4));
    EXPECT_EQ(bvh.kernel(), kernels.back());
    bvh.useKernel(BvhKernel::Scalar);
    EXPECT_EQ(bvh.kernel(), BvhKernel::Scalar);
    EXPECT_STREQ(BvhMesh::kernelName(BvhKernel::Avx2), "avx2");
}

TEST(framework_Bvh, EveryTriangleIsFoundAtItsCentroid)
{
    // A ray straight at each triangle's centroid finds that triangle (or a nearer one
    // that brute force finds too), so none was lost from the tree.
    const TaggedMesh mesh("uv sphere", uvSphere(30, 60));
    std::vector<TestRay> rays;
    for (const Triangle &t : mesh.m_Triangles) {
        const vec3 c = (t.m_Vertices[0] + t.m_Vertices[1] + t.m_Vertices[2]) / Real(3);
        rays.push_back({Ray(c * Real(3), c * Real(-2)), 0, kInf});
    }
    expectSameAsBruteForce(mesh, rays);
}

// ---- the scene key ----------------------------------------------------------------------------------

TEST(framework_Bvh, SceneKeyAcceleratorChoosesTheObject)
{
    auto build = [](const std::string &accel) {
        return buildScene(parseSceneText("triangle_mesh { " + accel + " filename = \"box.obj\"; }", "t.cfg"));
    };
    const Scene plain = build("");
    ASSERT_EQ(plain.m_Objects.size(), 1u);
    EXPECT_NE(dynamic_cast<const TriangleMesh *>(plain.m_Objects[0].get()), nullptr);
    const Scene none = build("accelerator = none;");
    EXPECT_NE(dynamic_cast<const TriangleMesh *>(none.m_Objects[0].get()), nullptr);
    const Scene bvh = build("accelerator = bvh;");
    const auto *b = dynamic_cast<const BvhMesh *>(bvh.m_Objects[0].get());
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(b->triangles().size(), 12u);
    const Scene grid = build("accelerator = grid;");
    const auto *g = dynamic_cast<const GridMesh *>(grid.m_Objects[0].get());
    ASSERT_NE(g, nullptr);
    EXPECT_EQ(g->triangles().size(), 12u);
    try {
        build("accelerator = kdtree;");
        FAIL() << "accelerator = kdtree; was accepted";
    } catch (const InputError &e) {
        EXPECT_NE(std::string(e.what()).find("expected none or bvh or grid"), std::string::npos) << e.what();
    }
}

// ---- the grid's structure ----------------------------------------------------------------------

TEST(framework_Grid, EveryTriangleIsListedInTheCellsOfItsCorners)
{
    // The cell holding a point p is floor((p - low corner) / cell size) on each axis;
    // every corner of a triangle lies in its box, so that cell must list it.
    const std::vector<Triangle> tris = uvSphere(20, 40);
    const GridMesh grid(tris);
    ASSERT_GT(grid.resolution(0) * grid.resolution(1) * grid.resolution(2), 1);
    size_t checked = 0;
    for (size_t i = 0; i < tris.size(); i++) {
        for (const vec3 &v : tris[i].m_Vertices) {
            int c[3];
            for (int a = 0; a < 3; a++) {
                const Real k = std::floor((v[a] - grid.lowCorner()[a]) / grid.cellSize()[a]);
                c[a] = static_cast<int>(std::clamp<Real>(k, 0, grid.resolution(a) - 1));
            }
            const std::vector<uint32_t> cell = grid.cell(c[0], c[1], c[2]);
            // Thin triangles are tested on every ray instead, and those with a zero
            // edge (at the poles) never hit anything.
            if (triangleBounds(tris[i], 0).m_Kind != TriangleKind::Boxed)
                continue;
            EXPECT_NE(std::find(cell.begin(), cell.end(), uint32_t(i)), cell.end())
                << "triangle " << i << " is missing from cell (" << c[0] << ", " << c[1] << ", " << c[2] << ")";
            checked++;
        }
    }
    EXPECT_GT(checked, tris.size() * 2); // most triangles are not thin
}

TEST(framework_Grid, AboutTwoCellsPerTriangleAndCubeShaped)
{
    // The cells are cubes of side longest extent / cbrt(2 n), so the 1 x 1 x 0 box of a
    // flat 40 x 40 grid (3,200 triangles, cbrt(6,400) = 18.6) gets 18 x 18 x 1 or so.
    const GridMesh flat(flatGrid(40));
    EXPECT_EQ(flat.resolution(2), 1);
    EXPECT_GE(flat.resolution(0), 17);
    EXPECT_LE(flat.resolution(0), 20);
    EXPECT_EQ(flat.resolution(0), flat.resolution(1));
    EXPECT_EQ(GridMesh({}).resolution(0), 0); // no triangles, no cells
}

} // namespace
