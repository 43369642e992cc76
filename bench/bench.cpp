// raylab_bench: how fast the lab's BVH is, next to brute force and Embree 3.
//
//   raylab_bench [--quick]
//
// On one thread and the same rays for every implementation it times closest-hit and
// any-hit queries on the scanned Stanford meshes (from the shared models folder) and
// a generated mesh of a million triangles, and checks that the answers agree. Then it
// times a render on one and on two threads, and the mesh readers against
// tinyobjloader. Besides the tables it prints one "bench: key=value ..." line per
// measurement, for scripts. --quick uses fewer and smaller rays (a smoke test).
//
// The BVH runs on each of its kernels (impl=bvh: the fastest this processor has;
// bvh-sse2, bvh-scalar), Embree in its default mode (impl=embree, the bar: vs_embree
// is taken against it), in robust mode and limited to AVX2 and to SSE4.2. They take
// turns within each of 11 trials, so that all meet the same moments of a shared
// machine; the tables give the median and the range over the trials.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "BenchMeshes.h"
#include "CpuTime.h"
#include "EmbreeMesh.h"
#include "LoaderBench.h"
#include "RaySets.h"
#include "accel/Bvh.h"
#include "accel/Grid.h"
#include "geometry/TriangleIntersection.h"
#include "geometry/TriangleMesh.h"
#include "render/Renderer.h"
#include "scene/SceneBuilder.h"

#ifndef RAYLAB_SHARED_MODELS_DIR
#define RAYLAB_SHARED_MODELS_DIR "../shared/models"
#endif
#ifndef RAYLAB_SOURCE_DIR
#define RAYLAB_SOURCE_DIR "."
#endif

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Processor milliseconds of work, on all threads (Embree's builder may use helpers).
double millisecondsOf(const std::function<void()> &work)
{
    const double start = processSeconds();
    work();
    return 1e3 * (processSeconds() - start);
}

// Processor seconds of one call of pass(), the calls repeated for at least minSeconds.
double secondsPerPass(const std::function<void()> &pass, double minSeconds)
{
    int passes = 0;
    const double start = threadSeconds();
    do {
        pass();
        passes++;
    } while (threadSeconds() - start < minSeconds);
    return (threadSeconds() - start) / passes;
}

// The best of a few trials (the best, because on a shared machine noise only adds time).
double bestSecondsPerPass(const std::function<void()> &pass, double minSeconds, int trials)
{
    double best = INFINITY;
    for (int trial = 0; trial < trials; trial++)
        best = std::min(best, secondsPerPass(pass, minSeconds));
    return best;
}

// The same on the wall clock, for work on several threads.
double bestWallSeconds(const std::function<void()> &work, int trials)
{
    double best = INFINITY;
    for (int trial = 0; trial < trials; trial++) {
        const auto start = Clock::now();
        work();
        best = std::min(best, secondsSince(start));
    }
    return best;
}

struct Settings
{
    int m_Width = 512, m_Height = 512; // primary rays: one per pixel
    size_t m_Incoherent = 512 * 512;
    size_t m_BruteForceRays = 2000; // brute force only gets the first this many rays
    double m_MinSeconds = 0.1;      // per implementation and timing trial
    int m_Trials = 11;              // the traversals take turns within each
    int m_GridTrials = 3;           // the grid (slow) and the loaders: the best of these
    int m_RenderTrials = 15;        // each of one and two threads
};

// What both sides of a comparison said about one ray.
struct Answer
{
    bool m_Hit = false;
    size_t m_Triangle = 0;
    Real m_ParamT = 0;
    Real m_EdgeDistance = 1; // smallest barycentric weight of the hit (0 on an edge)
};

// Counts of the per-ray comparison of two implementations.
struct Agreement
{
    size_t m_Rays = 0;
    size_t m_Disagree = 0;
    // Answers that differ only where single and double precision may legitimately
    // differ: a hit within 1e-4 (barycentric) of an edge, or t within 1e-4 of the
    // ray's ends. Reported, not counted as disagreement.
    size_t m_EdgeCases = 0;

    bool ok() const { return m_Disagree == 0; }
};

constexpr Real kEdge = 1e-4;

bool nearlyEqualT(Real a, Real b) { return std::fabs(a - b) <= 1e-4 * std::max(Real(1), std::fabs(a)); }

void compare(const Answer &a, const Answer &b, const BenchRay &ray, Agreement &out)
{
    out.m_Rays++;
    if (a.m_Hit == b.m_Hit && (!a.m_Hit || nearlyEqualT(a.m_ParamT, b.m_ParamT)))
        return;
    auto nearEnd = [&ray](const Answer &x) {
        return x.m_Hit && (std::fabs(x.m_ParamT - ray.m_TMin) <= kEdge * std::max(Real(1), ray.m_TMin) ||
                           std::fabs(x.m_ParamT - ray.m_TMax) <= kEdge * std::max(Real(1), ray.m_TMax));
    };
    const bool edgy =
        (a.m_Hit && a.m_EdgeDistance < kEdge) || (b.m_Hit && b.m_EdgeDistance < kEdge) || nearEnd(a) || nearEnd(b);
    (edgy ? out.m_EdgeCases : out.m_Disagree)++;
}

// ---- the answers of each implementation, for the agreement check -------------------

Answer bvhAnswer(const BvhMesh &bvh, const BenchRay &ray)
{
    Answer a;
    MeshHit hit;
    a.m_Hit = bvh.nearestHit(ray.m_Ray, ray.m_TMin, ray.m_TMax, hit);
    if (a.m_Hit) {
        const Triangle &t = bvh.triangles()[hit.m_Triangle];
        TriangleIntersection isect;
        intersectTriangle(ray.m_Ray, t.m_Vertices[0], t.m_Vertices[1], t.m_Vertices[2], ray.m_TMin, ray.m_TMax, isect);
        a.m_Triangle = hit.m_Triangle;
        a.m_ParamT = hit.m_ParamT;
        a.m_EdgeDistance = std::min({isect.m_Alpha, isect.m_Beta, isect.m_Gamma});
    }
    return a;
}

Answer embreeAnswer(const EmbreeMesh &embree, const BenchRay &ray)
{
    Answer a;
    EmbreeHit hit;
    a.m_Hit = embree.nearestHit(ray, hit);
    if (a.m_Hit) {
        a.m_Triangle = hit.m_Triangle;
        a.m_ParamT = hit.m_ParamT;
        a.m_EdgeDistance = std::min({Real(1) - hit.m_U - hit.m_V, Real(hit.m_U), Real(hit.m_V)});
    }
    return a;
}

Agreement compareWithEmbree(const RaySet &set, const BvhMesh &bvh, const EmbreeMesh &embree)
{
    Agreement agreement;
    for (const BenchRay &ray : set.m_Rays) {
        if (set.m_AnyHit) {
            const bool a = bvh.shadowHit(ray.m_Ray, ray.m_TMin, ray.m_TMax);
            const bool b = embree.occluded(ray);
            if (a == b) {
                agreement.m_Rays++;
                continue;
            }
            // Which blockers made the difference: the nearest ones tell.
            compare(bvhAnswer(bvh, ray), embreeAnswer(embree, ray), ray, agreement);
        } else {
            compare(bvhAnswer(bvh, ray), embreeAnswer(embree, ray), ray, agreement);
        }
    }
    return agreement;
}

// Brute force must give exactly what the BVH gives: the same t and the same triangle
// (the hit record of the same Triangle::hit call, so the same position and normal).
Agreement compareWithBruteForce(const RaySet &set, size_t count, const BvhMesh &bvh, const TriangleMesh &brute)
{
    Agreement agreement;
    for (size_t i = 0; i < count; i++) {
        const BenchRay &ray = set.m_Rays[i];
        agreement.m_Rays++;
        bool same;
        if (set.m_AnyHit) {
            same =
                bvh.shadowHit(ray.m_Ray, ray.m_TMin, ray.m_TMax) == brute.shadowHit(ray.m_Ray, ray.m_TMin, ray.m_TMax);
        } else {
            HitRecord a, b;
            const bool ha = bvh.hit(ray.m_Ray, ray.m_TMin, ray.m_TMax, a);
            const bool hb = brute.hit(ray.m_Ray, ray.m_TMin, ray.m_TMax, b);
            same =
                ha == hb && (!ha || (a.m_ParamT == b.m_ParamT && a.m_HitPos == b.m_HitPos && a.m_Normal == b.m_Normal));
        }
        if (!same)
            agreement.m_Disagree++;
    }
    return agreement;
}

// The grid must give exactly what the BVH gives (both give what brute force gives):
// the same triangle at the same t, or for shadow rays the same answer.
Agreement compareGridWithBvh(const RaySet &set, const GridMesh &grid, const BvhMesh &bvh)
{
    Agreement agreement;
    for (const BenchRay &ray : set.m_Rays) {
        agreement.m_Rays++;
        bool same;
        if (set.m_AnyHit) {
            same =
                grid.shadowHit(ray.m_Ray, ray.m_TMin, ray.m_TMax) == bvh.shadowHit(ray.m_Ray, ray.m_TMin, ray.m_TMax);
        } else {
            MeshHit a, b;
            const bool ha = grid.nearestHit(ray.m_Ray, ray.m_TMin, ray.m_TMax, a);
            const bool hb = bvh.nearestHit(ray.m_Ray, ray.m_TMin, ray.m_TMax, b);
            same = ha == hb && (!ha || (a.m_Triangle == b.m_Triangle && a.m_ParamT == b.m_ParamT));
        }
        if (!same)
            agreement.m_Disagree++;
    }
    return agreement;
}

// Every kernel of the BVH must give exactly what the default one gives: the same
// triangle at the same t (bit for bit), the same shadow answers.
Agreement compareKernels(const RaySet &set, BvhMesh &bvh, BvhKernel kernel)
{
    const BvhKernel usual = bvh.kernel();
    Agreement agreement;
    for (const BenchRay &ray : set.m_Rays) {
        agreement.m_Rays++;
        MeshHit a, b;
        bvh.useKernel(usual);
        const bool ha = set.m_AnyHit ? bvh.shadowHit(ray.m_Ray, ray.m_TMin, ray.m_TMax)
                                     : bvh.nearestHit(ray.m_Ray, ray.m_TMin, ray.m_TMax, a);
        bvh.useKernel(kernel);
        const bool hb = set.m_AnyHit ? bvh.shadowHit(ray.m_Ray, ray.m_TMin, ray.m_TMax)
                                     : bvh.nearestHit(ray.m_Ray, ray.m_TMin, ray.m_TMax, b);
        if (ha != hb || a.m_Triangle != b.m_Triangle || std::memcmp(&a.m_ParamT, &b.m_ParamT, sizeof(Real)) != 0)
            agreement.m_Disagree++;
    }
    bvh.useKernel(usual);
    return agreement;
}

// ---- timing ----------------------------------------------------------------------

volatile size_t g_Sink; // keeps the compiler from dropping the work

// The BVH or the grid: one pass over the rays.
template <class Structure>
void tracePass(const RaySet &set, const Structure &structure)
{
    size_t hits = 0;
    MeshHit hit;
    for (const BenchRay &r : set.m_Rays)
        hits += set.m_AnyHit ? structure.shadowHit(r.m_Ray, r.m_TMin, r.m_TMax)
                             : structure.nearestHit(r.m_Ray, r.m_TMin, r.m_TMax, hit);
    g_Sink = hits;
}

// The grid: the best of a few trials (it is too slow to take turns with the others).
double gridMrays(const RaySet &set, const GridMesh &grid, const Settings &s)
{
    const double secs = bestSecondsPerPass([&] { tracePass(set, grid); }, s.m_MinSeconds, s.m_GridTrials);
    return set.m_Rays.size() / secs / 1e6;
}

// The implementations take turns within each of s.m_Trials trials, so that all of
// them meet the same moments of a shared machine; returns each one's Mrays/s, one
// per trial.
std::vector<std::vector<double>> takeTurns(const std::vector<std::function<void()>> &passes, size_t rays,
                                           const Settings &s)
{
    std::vector<std::vector<double>> mrays(passes.size());
    for (int trial = 0; trial < s.m_Trials; trial++)
        for (size_t i = 0; i < passes.size(); i++)
            mrays[i].push_back(rays / secondsPerPass(passes[i], s.m_MinSeconds) / 1e6);
    return mrays;
}

double bruteMrays(const RaySet &set, size_t count, const TriangleMesh &brute)
{
    const double secs = bestSecondsPerPass(
        [&] {
            size_t hits = 0;
            HitRecord rec;
            for (size_t i = 0; i < count; i++) {
                const BenchRay &r = set.m_Rays[i];
                hits += set.m_AnyHit ? brute.shadowHit(r.m_Ray, r.m_TMin, r.m_TMax)
                                     : brute.hit(r.m_Ray, r.m_TMin, r.m_TMax, rec);
            }
            g_Sink = hits;
        },
        0, 1);
    return count / secs / 1e6;
}

// ---- reporting -------------------------------------------------------------------

struct Row
{
    Row(std::string mesh, std::string rays, std::string impl)
        : m_Mesh(std::move(mesh)), m_Rays(std::move(rays)), m_Impl(std::move(impl))
    {}

    std::string m_Mesh, m_Rays, m_Impl;
    size_t m_NumRays = 0;
    double m_Mrays = 0;      // the median of the trials where they took turns
    double m_VsEmbree = NAN; // NAN: no Embree
    // Over the trials (where they took turns): the range of Mrays/s, and of the ratio
    // to Embree's default in the same trial (its median is m_VsEmbree).
    double m_MraysLo = NAN, m_MraysHi = NAN, m_VsEmbreeLo = NAN, m_VsEmbreeHi = NAN;
    double m_BuildMs = NAN;
    double m_BytesPerTriangle = NAN;
    Agreement m_Agreement;
    std::string m_Note;
};

std::string fixed(double x, int decimals)
{
    if (std::isnan(x))
        return "na";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
    return buf;
}

void printTableHeader()
{
    std::printf("\n%-9s %-10s %-13s %8s %9s %-15s %9s %-11s %9s %8s %-6s %s\n", "mesh", "rays", "impl", "rays#",
                "Mrays/s", "(range)", "vs_embree", "(range)", "build_ms", "B/tri", "agree", "note");
}

// Mrays/s with three significant digits at least (brute force is far below 1).
std::string mrays(double x) { return fixed(x, x >= 1 ? 3 : x >= 0.01 ? 4 : 6); }

void printRow(const Row &r)
{
    const std::string mraysRange = std::isnan(r.m_MraysLo) ? "" : mrays(r.m_MraysLo) + ".." + mrays(r.m_MraysHi);
    const std::string ratioRange =
        std::isnan(r.m_VsEmbreeLo) ? "" : fixed(r.m_VsEmbreeLo, 2) + ".." + fixed(r.m_VsEmbreeHi, 2);
    std::printf("%-9s %-10s %-13s %8zu %9s %-15s %9s %-11s %9s %8s %-6s %s\n", r.m_Mesh.c_str(), r.m_Rays.c_str(),
                r.m_Impl.c_str(), r.m_NumRays, mrays(r.m_Mrays).c_str(), mraysRange.c_str(),
                fixed(r.m_VsEmbree, 4).c_str(), ratioRange.c_str(), fixed(r.m_BuildMs, 1).c_str(),
                fixed(r.m_BytesPerTriangle, 1).c_str(), r.m_Agreement.ok() ? "yes" : "NO", r.m_Note.c_str());
}

void printScriptLine(const Row &r)
{
    // The fields after agree= are the trials' ranges (where they took turns) and the
    // memory per triangle.
    std::printf("bench: mesh=%s rays=%s impl=%s mrays=%s vs_embree=%s build_ms=%s agree=%d", r.m_Mesh.c_str(),
                r.m_Rays.c_str(), r.m_Impl.c_str(), mrays(r.m_Mrays).c_str(),
                fixed(r.m_VsEmbree, r.m_VsEmbree < 0.01 ? 6 : 2).c_str(), fixed(r.m_BuildMs, 1).c_str(),
                r.m_Agreement.ok() ? 1 : 0);
    if (!std::isnan(r.m_VsEmbreeLo))
        std::printf(" vs_embree_range=%s..%s", fixed(r.m_VsEmbreeLo, 2).c_str(), fixed(r.m_VsEmbreeHi, 2).c_str());
    if (!std::isnan(r.m_MraysLo))
        std::printf(" mrays_range=%s..%s", mrays(r.m_MraysLo).c_str(), mrays(r.m_MraysHi).c_str());
    std::printf(" bytes_per_tri=%s\n", fixed(r.m_BytesPerTriangle, 1).c_str());
}

std::string agreementNote(const Agreement &a, const char *against)
{
    std::string note = "vs " + std::string(against) + ": " + std::to_string(a.m_Rays) + " rays";
    if (a.m_Disagree)
        note += ", " + std::to_string(a.m_Disagree) + " DIFFER";
    if (a.m_EdgeCases)
        note += ", " + std::to_string(a.m_EdgeCases) + " edge cases";
    return note;
}

// ---- the tracing benchmark ---------------------------------------------------------

// The median of the values.
double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n == 0 ? NAN : n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// A row's Mrays/s from its trials, and its ratio to Embree's default trial by trial.
void setTimes(Row &row, const std::vector<double> &mrays, const std::vector<double> *embree)
{
    row.m_Mrays = median(mrays);
    row.m_MraysLo = *std::min_element(mrays.begin(), mrays.end());
    row.m_MraysHi = *std::max_element(mrays.begin(), mrays.end());
    if (!embree)
        return;
    std::vector<double> ratios;
    for (size_t i = 0; i < mrays.size(); i++)
        ratios.push_back(mrays[i] / (*embree)[i]);
    row.m_VsEmbree = median(ratios);
    row.m_VsEmbreeLo = *std::min_element(ratios.begin(), ratios.end());
    row.m_VsEmbreeHi = *std::max_element(ratios.begin(), ratios.end());
}

// The Embree set-ups timed beside the BVH: the default first (the bar every ratio is
// taken against), then robust mode (the like-for-like comparison: the BVH loses no
// ray either) and Embree limited to AVX2 and to SSE4.2 (beside our AVX2 and SSE2).
const struct
{
    const char *m_Impl;
    EmbreeMode m_Mode;
} kEmbreeModes[] = {
    {"embree", {}},
    {"embree-robust", {"", true}},
    {"embree-avx2", {"avx2", false}},
    {"embree-sse42", {"sse4.2", false}},
};

// Everything built over one mesh, with its build times (process milliseconds, the
// best of three builds).
struct Built
{
    std::unique_ptr<BvhMesh> m_Bvh;
    double m_BvhMs = INFINITY;
    std::vector<std::unique_ptr<EmbreeMesh>> m_Embree; // one per kEmbreeModes, or none
    double m_EmbreeMs = INFINITY;                      // Embree's default
    std::unique_ptr<GridMesh> m_Grid;
    double m_GridMs = INFINITY;
    std::unique_ptr<TriangleMesh> m_Brute;
};

Built buildAll(const BenchMesh &mesh)
{
    Built b;
    for (int i = 0; i < 3; i++) {
        std::vector<Triangle> triangles = mesh.m_Triangles; // the scene builder moves them in too
        b.m_Bvh.reset();
        b.m_BvhMs =
            std::min(b.m_BvhMs, millisecondsOf([&] { b.m_Bvh = std::make_unique<BvhMesh>(std::move(triangles)); }));
    }
    if (EmbreeMesh::available()) {
        for (int i = 0; i < 3; i++) {
            const EmbreeMesh embree(mesh.m_Data);
            b.m_EmbreeMs = std::min(b.m_EmbreeMs, embree.buildMs());
        }
        for (const auto &mode : kEmbreeModes)
            b.m_Embree.push_back(std::make_unique<EmbreeMesh>(mesh.m_Data, mode.m_Mode));
    }
    for (int i = 0; i < 3; i++) {
        std::vector<Triangle> triangles = mesh.m_Triangles;
        b.m_Grid.reset();
        b.m_GridMs =
            std::min(b.m_GridMs, millisecondsOf([&] { b.m_Grid = std::make_unique<GridMesh>(std::move(triangles)); }));
    }
    if (mesh.m_Small)
        b.m_Brute = std::make_unique<TriangleMesh>(mesh.m_Triangles);
    return b;
}

// The BVH on each of its kernels (the default, the fastest, first: impl=bvh) and
// Embree in each mode, taking turns on the same rays.
std::vector<Row> traversalRows(const BenchMesh &mesh, const RaySet &set, Built &b, const Settings &s)
{
    std::vector<BvhKernel> kernels = BvhMesh::availableKernels();
    std::reverse(kernels.begin(), kernels.end());
    std::vector<std::function<void()>> passes;
    for (BvhKernel k : kernels)
        passes.push_back([&set, &b, k] {
            b.m_Bvh->useKernel(k);
            tracePass(set, *b.m_Bvh);
        });
    std::vector<std::shared_ptr<const EmbreeRaySet>> embreeRays;
    for (const auto &e : b.m_Embree) {
        embreeRays.push_back(e->convert(set)); // outside the timing
        passes.push_back([&e, rays = embreeRays.back()] { g_Sink = e->trace(*rays); });
    }
    const std::vector<std::vector<double>> mrays = takeTurns(passes, set.m_Rays.size(), s);
    b.m_Bvh->useKernel(kernels.front());

    const double nTris = double(mesh.m_Triangles.size());
    const std::vector<double> *bar = b.m_Embree.empty() ? nullptr : &mrays[kernels.size()];
    std::vector<Row> rows;
    for (size_t i = 0; i < kernels.size(); i++) {
        Row r(mesh.m_Name, set.m_Name,
              i == 0 ? std::string("bvh") : std::string("bvh-") + BvhMesh::kernelName(kernels[i]));
        r.m_NumRays = set.m_Rays.size();
        setTimes(r, mrays[i], bar);
        r.m_BuildMs = b.m_BvhMs;
        r.m_BytesPerTriangle = double(b.m_Bvh->memoryBytes()) / nTris;
        r.m_Agreement = i == 0 ? (bar ? compareWithEmbree(set, *b.m_Bvh, *b.m_Embree[0]) : Agreement{})
                               : compareKernels(set, *b.m_Bvh, kernels[i]);
        r.m_Note = i == 0 ? (bar ? agreementNote(r.m_Agreement, "embree") : "embree: not installed")
                          : "same bits as bvh: " + agreementNote(r.m_Agreement, "bvh");
        rows.push_back(r);
    }
    for (size_t i = 0; i < b.m_Embree.size(); i++) {
        Row e(mesh.m_Name, set.m_Name, kEmbreeModes[i].m_Impl);
        e.m_NumRays = set.m_Rays.size();
        setTimes(e, mrays[kernels.size() + i], bar);
        e.m_BuildMs = i == 0 ? b.m_EmbreeMs : NAN;
        e.m_BytesPerTriangle = double(b.m_Embree[i]->memoryBytes()) / nTris;
        e.m_Agreement = compareWithEmbree(set, *b.m_Bvh, *b.m_Embree[i]);
        e.m_Note = i == 0 ? "build x" + fixed(b.m_BvhMs / b.m_EmbreeMs, 2) + " (bvh/embree)"
                          : agreementNote(e.m_Agreement, "bvh");
        rows.push_back(e);
    }
    return rows;
}

std::vector<Row> benchMesh(const BenchMesh &mesh, const Settings &s)
{
    const size_t nTris = mesh.m_Triangles.size();
    std::printf("mesh %s: %zu triangles: building ...\n", mesh.m_Name.c_str(), nTris);
    std::fflush(stdout);
    Built b = buildAll(mesh);

    const RaySet primary = primaryRays(s.m_Width, s.m_Height);
    const RaySet sets[] = {primary, shadowRays(primary, *b.m_Bvh, vec3(2, 3, 4)),
                           incoherentRays(mesh.m_Data, s.m_Incoherent, 12345)};

    std::vector<Row> rows;
    for (const RaySet &set : sets) {
        const size_t firstRow = rows.size();
        for (Row &r : traversalRows(mesh, set, b, s))
            rows.push_back(std::move(r));
        const Row &bvh = rows[firstRow];
        const double embreeMrays =
            b.m_Embree.empty() ? NAN : rows[firstRow + BvhMesh::availableKernels().size()].m_Mrays;
        if (b.m_Brute) {
            const size_t count = std::min(s.m_BruteForceRays, set.m_Rays.size());
            Row f(mesh.m_Name, set.m_Name, "brute");
            f.m_NumRays = count;
            f.m_Mrays = bruteMrays(set, count, *b.m_Brute);
            f.m_VsEmbree = f.m_Mrays / embreeMrays;
            f.m_BuildMs = 0;
            f.m_BytesPerTriangle = 0;
            f.m_Agreement = compareWithBruteForce(set, count, *b.m_Bvh, *b.m_Brute);
            f.m_Note =
                "bvh is x" + fixed(bvh.m_Mrays / f.m_Mrays, 0) + " faster; " + agreementNote(f.m_Agreement, "bvh");
            rows.push_back(f);
        }
        Row g(mesh.m_Name, set.m_Name, "grid");
        g.m_NumRays = set.m_Rays.size();
        g.m_Mrays = gridMrays(set, *b.m_Grid, s);
        g.m_BuildMs = b.m_GridMs;
        g.m_BytesPerTriangle = double(b.m_Grid->memoryBytes()) / double(nTris);
        g.m_VsEmbree = g.m_Mrays / embreeMrays;
        g.m_Agreement = compareGridWithBvh(set, *b.m_Grid, *b.m_Bvh);
        g.m_Note = "bvh is x" + fixed(bvh.m_Mrays / g.m_Mrays, 1) + " faster; " + agreementNote(g.m_Agreement, "bvh");
        rows.push_back(g);
        for (size_t i = firstRow; i < rows.size(); i++)
            printRow(rows[i]);
        std::fflush(stdout);
    }
    return rows;
}

// ---- two-thread render scaling -------------------------------------------------------

// A Phong bunny with a shadow on a floor, through the BVH.
std::string writeRenderScene(const std::string &meshPath)
{
    const std::string path = (std::filesystem::temp_directory_path() / "raylab_bench_scene.cfg").string();
    std::ofstream f(path);
    f << "camera { position = (0.9, 0.9, 2.6); target = (0, -0.05, 0); fov = 30; }\n"
         "image { width = 960; height = 720; }\n"
         "point_light { position = (-2, 3, 2); intensity = (0.9, 0.9, 0.9); }\n"
         "triangle_mesh {\n"
         "  phong_material { ambient = (0.2, 0.4, 0.2); diffuse = (0.5, 1, 0.5); specular = (0, 1, 0); shininess = 32; "
         "};\n"
         "  shading_type = smooth;\n"
         "  accelerator = bvh;\n"
         "  filename = \""
      << meshPath
      << "\";\n"
         "}\n"
         "triangle { v0 = (-3, -0.5, -3); v1 = (-3, -0.5, 3); v2 = (3, -0.5, 3); phong_material { diffuse = (0.7, 0.7, "
         "0.7); }; }\n"
         "triangle { v0 = (-3, -0.5, -3); v1 = (3, -0.5, 3); v2 = (3, -0.5, -3); phong_material { diffuse = (0.7, 0.7, "
         "0.7); }; }\n";
    return path;
}

// The first control for the render scaling: pure arithmetic that needs no memory (eight
// independent multiply-add chains), split over the given number of threads. On a
// machine whose two cores are both free it runs twice as fast on two threads; when
// another program holds the second core it does not, and neither can the render.
volatile double g_controlSink;
// Runs share(t) for t = 0 .. threads - 1, share 0 on the calling thread, the others
// on threads of their own, and waits for all.
template <class Share>
void onThreads(int threads, Share share)
{
    std::vector<std::thread> helpers;
    for (int t = 1; t < threads; t++)
        helpers.emplace_back(share, t);
    share(0);
    for (std::thread &t : helpers)
        t.join();
}

void controlWork(int threads)
{
    constexpr long kSteps = 20'000'000;
    onThreads(threads, [threads](int) {
        double a[8] = {1, 2, 3, 4, 5, 6, 7, 8};
        for (long i = 0; i < kSteps / threads; i++)
            for (double &x : a)
                x = x * 1.0000001 + 1e-9;
        g_controlSink = a[0] + a[1] + a[2] + a[3] + a[4] + a[5] + a[6] + a[7];
    });
}

// The second control: random reads, each depending on the one before, all over a
// table as large as a big scene's data (the threads share it, as they share the
// scene). On a machine whose memory and caches the two cores do not have to share
// with other programs this too runs twice as fast on two threads.
std::vector<std::uint32_t> makeControlTable()
{
    // A single cycle through all entries (Sattolo's shuffle), so reads never settle
    // into a short loop.
    std::vector<std::uint32_t> next(std::size_t(4) << 20); // 16 MB
    for (std::uint32_t i = 0; i < next.size(); i++)
        next[i] = i;
    std::mt19937 rng(7);
    for (std::size_t i = next.size() - 1; i > 0; i--)
        std::swap(next[i], next[std::uniform_int_distribution<std::size_t>(0, i - 1)(rng)]);
    return next;
}

void controlMemory(const std::vector<std::uint32_t> &next, int threads)
{
    constexpr long kReads = 1'000'000;
    onThreads(threads, [&next, threads](int t) {
        auto at = static_cast<std::uint32_t>(t * 977); // each thread its own place in the cycle
        for (long i = 0; i < kReads / threads; i++)
            at = next[at];
        g_controlSink = at;
    });
}

void benchRenderScaling(const std::string &meshPath, const Settings &s)
{
    const std::vector<std::uint32_t> table = makeControlTable();
    double memory[2] = {INFINITY, INFINITY};
    const Scene scene = loadScene(writeRenderScene(meshPath));
    Image images[2];
    double secs[2] = {INFINITY, INFINITY};
    double control[2] = {INFINITY, INFINITY};
    // One and two threads take turns, so that both meet the same moments of a shared
    // machine (another program on the second core slows only the two-thread render);
    // the best of m_RenderTrials each.
    for (int trial = 0; trial < s.m_RenderTrials; trial++) {
        for (int threads = 1; threads <= 2; threads++) {
            RenderOptions options;
            options.m_Threads = threads;
            options.m_ShowProgress = false;
            secs[threads - 1] =
                std::min(secs[threads - 1], bestWallSeconds([&] { images[threads - 1] = render(scene, options); }, 1));
            control[threads - 1] = std::min(control[threads - 1], bestWallSeconds([&] { controlWork(threads); }, 1));
            memory[threads - 1] =
                std::min(memory[threads - 1], bestWallSeconds([&] { controlMemory(table, threads); }, 1));
        }
    }
    const double ceiling = control[0] / control[1];
    const double memoryCeiling = memory[0] / memory[1];
    const bool identical = images[0].m_Pixels == images[1].m_Pixels;
    const double speedup = secs[0] / secs[1];
    std::printf("\nrender %dx%d, %s (BVH, Phong, shadows): 1 thread %.1f ms, 2 threads %.1f ms: "
                "x%.2f, images %s (hardware threads: %u)\n",
                scene.m_Image.m_Width, scene.m_Image.m_Height,
                std::filesystem::path(meshPath).filename().string().c_str(), 1e3 * secs[0], 1e3 * secs[1], speedup,
                identical ? "identical" : "DIFFER", std::thread::hardware_concurrency());
    std::printf("controls, in the same turns: arithmetic 1 thread %.1f ms, 2 threads %.1f ms: x%.2f; "
                "random reads over 16 MB 1 thread %.1f ms, 2 threads %.1f ms: x%.2f\n",
                1e3 * control[0], 1e3 * control[1], ceiling, 1e3 * memory[0], 1e3 * memory[1], memoryCeiling);
    std::printf("bench: render threads=2 speedup=%.2f control_arith=%.2f control_memory=%.2f identical=%d\n", speedup,
                ceiling, memoryCeiling, identical ? 1 : 0);
}

// The first three fields of /proc/loadavg (Linux), or "unknown": how busy the
// machine was, which the two-thread render timing depends on.
std::string loadAverage()
{
    std::ifstream f("/proc/loadavg");
    std::string one, five, fifteen;
    if (!(f >> one >> five >> fifteen))
        return "unknown";
    return one + " " + five + " " + fifteen;
}

} // namespace

int main(int argc, char **argv)
{
    Settings s;
    std::string only;            // --mesh NAME: only that mesh in the tracing part
    std::set<std::string> parts; // --part NAME (repeatable): only those parts
    for (int i = 1; i < argc; i++) {
        if (std::strcmp(argv[i], "--quick") == 0) {
            s = Settings{128, 128, 128 * 128, 200, 0.02, 3, 1, 2};
        } else if (std::strcmp(argv[i], "--mesh") == 0 && i + 1 < argc) {
            only = argv[++i];
        } else if (std::strcmp(argv[i], "--part") == 0 && i + 1 < argc) {
            parts.insert(argv[++i]);
        } else {
            std::fprintf(stderr, "usage: raylab_bench [--quick] [--mesh bunny|dragon|buddha|torus1m] "
                                 "[--part tracing|render|loaders]...\n");
            return 2;
        }
    }
    auto wanted = [&parts](const char *part) { return parts.empty() || parts.count(part) > 0; };
    const std::string shared = RAYLAB_SHARED_MODELS_DIR;
    std::printf("raylab_bench: one thread for rays and builds; same rays for every implementation\n");
    std::printf("embree: %s\n", EmbreeMesh::available() ? "Embree 3, threads=1" : "not installed, skipped");
    std::string kernels;
    for (BvhKernel k : BvhMesh::availableKernels())
        kernels += std::string(kernels.empty() ? "" : ", ") + BvhMesh::kernelName(k);
    std::printf("bvh: kernels on this processor: %s (impl=bvh: the last)\n", kernels.c_str());
    if (EmbreeMesh::available())
        for (const auto &mode : kEmbreeModes)
            std::printf("embree: %-14s %s\n", mode.m_Impl, EmbreeMesh::describe(mode.m_Mode).c_str());
    std::printf("tinyobjloader: %s\n", tinyObjAvailable() ? "installed" : "not installed, skipped");
    std::printf("machine: %u hardware threads; load average (1, 5, 15 min): %s\n", std::thread::hardware_concurrency(),
                loadAverage().c_str());
    std::printf("models: %s%s\n", shared.c_str(),
                std::filesystem::exists(shared) ? "" : " (not found: the scanned meshes are skipped)");

    std::vector<Row> rows;
    for (const BenchMesh &mesh : wanted("tracing") ? loadBenchMeshes(shared) : std::vector<BenchMesh>{}) {
        if (!only.empty() && mesh.m_Name != only)
            continue;
        printTableHeader();
        for (Row &r : benchMesh(mesh, s))
            rows.push_back(std::move(r));
        std::printf("\n");
    }
    std::printf("\n");
    for (const Row &r : rows)
        printScriptLine(r);

    if (wanted("render")) {
        const std::string bunny = (std::filesystem::path(shared) / "stanford-bunny.obj").string();
        benchRenderScaling(
            std::filesystem::exists(bunny) ? bunny : std::string(RAYLAB_SOURCE_DIR) + "/models/bunny.obj", s);
    }
    if (wanted("loaders"))
        benchLoaders(shared, s.m_GridTrials);
    std::printf("\nload average at the end: %s\n", loadAverage().c_str());

    bool allAgree = true;
    for (const Row &r : rows)
        allAgree = allAgree && r.m_Agreement.ok();
    std::printf("\n%s\n", allAgree ? "all implementations agree on every ray" : "DISAGREEMENT: see the rows marked NO");
    return allAgree ? 0 : 1;
}
