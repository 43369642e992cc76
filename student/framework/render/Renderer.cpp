#include "render/Renderer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "core/Language.h"
#include "core/Platform.h"
#include "render/RecursiveRayTracer.h"

namespace {

constexpr int kTileSize = 16;

// Position of sample i of n inside a pixel, in [0, 1)^2: the cell centres of a
// sqrt(n) x sqrt(n) grid when n is a square, else a golden-ratio lattice. It depends
// only on (i, n), so every pixel uses the same fixed pattern.
vec2 samplePosition(int i, int n)
{
    if (n == 1)
        return vec2(0.5, 0.5);
    int side = 1;
    while (side * side < n)
        side++;
    if (side * side == n)
        return vec2((i % side + 0.5) / side, (i / side + 0.5) / side);
    // Fibonacci-like lattice: x = (i + 0.5)/n, y = frac(i * golden ratio + 0.5).
    const Real golden = 0.6180339887498949;
    const Real y = (i + 0.5) * golden;
    return vec2((i + 0.5) / n, y - static_cast<int>(y));
}

Ray sampleRay(const Scene &scene, int x, int y, const vec2 &s)
{
    return scene.m_Camera.ray((x + s.x) / scene.m_Image.m_Width, (y + s.y) / scene.m_Image.m_Height);
}

bool isFinite(const vec3 &c) { return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z); }

// The pixel's colour, the average of its samples; false when a sample was not finite (a
// NaN normal, a division by zero): the pixel is then kNotFiniteColour, never silently black.
bool renderPixel(const Scene &scene, const RecursiveRayTracer &tracer, int x, int y, vec3 &colour)
{
    const int n = std::max(1, scene.m_Image.m_SamplesPerPixel);
    vec3 sum(0);
    for (int i = 0; i < n; i++) {
        const vec2 s = samplePosition(i, n);
        const vec3 c = tracer.traceRec(sampleRay(scene, x, y, s), 0);
        if (!isFinite(c)) {
            colour = kNotFiniteColour;
            return false;
        }
        sum += c;
    }
    colour = sum / Real(n);
    return true;
}

} // namespace

Ray pixelCentreRay(const Scene &scene, int x, int y) { return sampleRay(scene, x, y, samplePosition(0, 1)); }

Image render(const Scene &scene, const RenderOptions &options, RenderReport *report)
{
    const int width = scene.m_Image.m_Width;
    const int height = scene.m_Image.m_Height;
    Image image(width, height);
    const RecursiveRayTracer tracer(scene);

    const int tilesX = (width + kTileSize - 1) / kTileSize;
    const int tilesY = (height + kTileSize - 1) / kTileSize;
    const int numTiles = tilesX * tilesY;
    std::atomic<int> nextTile{0};
    std::atomic<int> tilesDone{0};
    // Whether each pixel came out finite, written by the thread that renders it.
    std::vector<unsigned char> finite(size_t(width) * height, 1);

    auto worker = [&]() {
        for (int tile; (tile = nextTile.fetch_add(1)) < numTiles;) {
            const int x0 = (tile % tilesX) * kTileSize;
            const int y0 = (tile / tilesX) * kTileSize;
            for (int y = y0; y < std::min(y0 + kTileSize, height); y++)
                for (int x = x0; x < std::min(x0 + kTileSize, width); x++) {
                    if (options.m_Crop && !options.m_Crop->contains(x, y))
                        image.at(x, y) = vec3(0);
                    else
                        finite[size_t(y) * width + x] = renderPixel(scene, tracer, x, y, image.at(x, y));
                }
            tilesDone.fetch_add(1);
        }
    };

    int threads = options.m_Threads > 0 ? options.m_Threads : static_cast<int>(std::thread::hardware_concurrency());
    threads = std::max(1, std::min(threads, numTiles));
    std::vector<std::thread> pool;
    for (int i = 1; i < threads; i++)
        pool.emplace_back(worker);

    // The calling thread works too; progress is reported between tiles once the
    // render has taken more than a second.
    const bool showProgress = options.m_ShowProgress && platform::stderrIsTerminal();
    const std::string rendering = say(Text{"rendering", "描画中"});
    const auto start = std::chrono::steady_clock::now();
    bool printed = false;
    if (!showProgress) {
        worker();
    } else {
        std::thread progress([&]() {
            while (tilesDone.load() < numTiles) {
                std::this_thread::sleep_for(std::chrono::milliseconds(200));
                const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                if (secs > 1.0) {
                    std::fprintf(stderr, "\r%s %3d%%  %.1f s", rendering.c_str(), 100 * tilesDone.load() / numTiles,
                                 secs);
                    printed = true;
                }
            }
        });
        worker();
        progress.join();
    }
    for (auto &t : pool)
        t.join();
    if (printed)
        std::fprintf(stderr, "\r%s 100%%  %.1f s\n", rendering.c_str(),
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (report)
        for (int y = 0; y < height; y++)
            for (int x = 0; x < width; x++)
                if (!finite[size_t(y) * width + x])
                    report->m_NotFinite.push_back({x, y});
    return image;
}
