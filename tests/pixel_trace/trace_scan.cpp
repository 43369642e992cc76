// trace_scan SCENE.cfg [--size W,H] [--crop X0,Y0,X1,Y1] --expect KIND|none: traces every
// pixel of the scene (at size W x H where given; or of the rectangle) with the pixel trace and prints, for each finding kind seen,
// how many pixels show it and the first one. Exit status 0 when KIND is among them (for
// "none": when no pixel has any finding), 1 otherwise, 2 for bad arguments.
// Linked with one implementation of the assignment (tests/CMakeLists.txt).
#include <cstdio>
#include <map>
#include <string>

#include "render/PixelTrace.h"
#include "scene/SceneBuilder.h"

namespace {

bool readInts(const char *text, int *values, int count)
{
    return count == 2 ? std::sscanf(text, "%d,%d", &values[0], &values[1]) == 2
                      : std::sscanf(text, "%d,%d,%d,%d", &values[0], &values[1], &values[2], &values[3]) == 4;
}

} // namespace

int main(int argc, char **argv)
{
    std::string expect;
    int size[2] = {0, 0}, crop[4] = {0, 0, -1, -1};
    bool ok = argc >= 2;
    for (int i = 2; ok && i + 1 < argc; i += 2) {
        const std::string option = argv[i];
        if (option == "--expect")
            expect = argv[i + 1];
        else if (option == "--size")
            ok = readInts(argv[i + 1], size, 2);
        else if (option == "--crop")
            ok = readInts(argv[i + 1], crop, 4);
        else
            ok = false;
    }
    if (!ok || argc % 2 != 0 || expect.empty()) {
        std::fprintf(stderr, "usage: trace_scan SCENE.cfg [--size W,H] [--crop X0,Y0,X1,Y1] --expect KIND|none\n");
        return 2;
    }
    Scene scene = loadScene(argv[1]);
    if (size[0] > 0)
        setImageSize(scene, size[0], size[1]);
    if (crop[2] < 0) {
        crop[2] = scene.m_Image.m_Width - 1;
        crop[3] = scene.m_Image.m_Height - 1;
    }
    std::map<std::string, std::pair<int, std::string>> seen; // kind -> (pixels, first pixel and message)
    for (int y = crop[1]; y <= crop[3]; y++)
        for (int x = crop[0]; x <= crop[2]; x++) {
            const PixelTrace trace = tracePixel(scene, x, y);
            std::map<std::string, bool> here;
            for (const Finding &f : trace.m_Findings) {
                const std::string kind = findingName(f.m_Kind);
                if (here[kind])
                    continue;
                here[kind] = true;
                auto &entry = seen[kind];
                if (entry.first++ == 0)
                    entry.second = "(" + std::to_string(x) + ", " + std::to_string(y) + ") ray " +
                                   std::to_string(f.m_Ray) + ": " + findingMessage(f, Lang::En);
            }
        }
    for (const auto &[kind, entry] : seen)
        std::printf("%s: %d pixels, first %s\n", kind.c_str(), entry.first, entry.second.c_str());
    if (expect == "none") {
        std::printf(seen.empty() ? "no findings, as expected\n" : "expected no findings\n");
        return seen.empty() ? 0 : 1;
    }
    const bool found = seen.count(expect) > 0;
    std::printf(found ? "found %s, as expected\n" : "expected %s, not found\n", expect.c_str());
    return found ? 0 : 1;
}
