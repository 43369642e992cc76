// raytracer: renders a scene file to a PNG image.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "core/InputError.h"
#include "core/Platform.h"
#include "render/Renderer.h"
#include "scene/SceneBuilder.h"

namespace {

const char *kUsage =
    "usage: raytracer SCENE.cfg [-o out.png] [--width W] [--height H] [--spp N] [--threads N]\n"
    "\n"
    "Renders the scene file SCENE.cfg to a PNG image.\n"
    "\n"
    "  -o, --output FILE  the image to write (default: the scene's image.output,\n"
    "                     else the scene file's name with .png)\n"
    "  --width W          image width in pixels (default: the scene's, else 512)\n"
    "  --height H         image height in pixels (default: the scene's, else 512)\n"
    "  --spp N            samples per pixel (default: the scene's, else 1)\n"
    "  --threads N        render threads (default: one per CPU); the image is the same\n"
    "                     for any number of threads\n"
    "  -q, --quiet        no progress or summary on stderr\n"
    "  -h, --help         show this help\n"
    "\n"
    "Exit status: 0 on success, 2 for bad arguments or a bad scene/mesh file,\n"
    "1 when the image cannot be written.\n";

struct Args
{
    std::string scene, output;
    int width = 0, height = 0, spp = 0, threads = 0;
    bool quiet = false;
};

[[noreturn]] void usageError(const std::string &message)
{
    std::fprintf(stderr, "raytracer: %s\n(run 'raytracer --help' for usage)\n", message.c_str());
    std::exit(2);
}

int positiveInt(const char *option, const std::string &text, int max)
{
    char *end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (end == text.c_str() || *end != '\0' || v < 1 || v > max)
        usageError(std::string(option) + " expects a whole number from 1 to " + std::to_string(max) +
                   ", got '" + text + "'");
    return static_cast<int>(v);
}

// argv: the arguments in UTF-8, argv[0] the program.
Args parseArgs(const std::vector<std::string> &argv)
{
    Args a;
    for (std::size_t i = 1; i < argv.size(); i++) {
        const std::string &arg = argv[i];
        auto next = [&]() -> const std::string & {
            if (i + 1 >= argv.size())
                usageError("option " + arg + " needs a value");
            return argv[++i];
        };
        if (arg == "-h" || arg == "--help") {
            std::fputs(kUsage, stdout);
            std::exit(0);
        } else if (arg == "-o" || arg == "--output") {
            a.output = next();
        } else if (arg == "--width") {
            a.width = positiveInt("--width", next(), 16384);
        } else if (arg == "--height") {
            a.height = positiveInt("--height", next(), 16384);
        } else if (arg == "--spp") {
            a.spp = positiveInt("--spp", next(), 4096);
        } else if (arg == "--threads") {
            a.threads = positiveInt("--threads", next(), 1024);
        } else if (arg == "-q" || arg == "--quiet") {
            a.quiet = true;
        } else if (!arg.empty() && arg[0] == '-') {
            usageError("unknown option '" + arg + "'");
        } else if (a.scene.empty()) {
            a.scene = arg;
        } else {
            usageError("only one scene file, please (got '" + a.scene + "' and '" + arg + "')");
        }
    }
    if (a.scene.empty())
        usageError("no scene file given");
    return a;
}

} // namespace

int main(int argc, char **argv)
{
    // File names in UTF-8 whatever the system (日本語/scene.cfg on Windows too), and
    // messages that show them as such.
    platform::useUtf8Console();
    const Args args = parseArgs(platform::utf8Arguments(argc, argv));
    Scene scene;
    try {
        scene = loadScene(args.scene);
    } catch (const InputError &e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "%s: error: %s\n", args.scene.c_str(), e.what());
        return 2;
    }
    if (args.width || args.height)
        setImageSize(scene, args.width ? args.width : scene.m_Image.m_Width,
                     args.height ? args.height : scene.m_Image.m_Height);
    if (args.spp)
        scene.m_Image.m_SamplesPerPixel = args.spp;
    const std::string output = args.output.empty() ? scene.m_Image.m_Output : args.output;

    RenderOptions options;
    options.m_Threads = args.threads;
    options.m_ShowProgress = !args.quiet;
    const Image image = render(scene, options);
    try {
        writePng(output, image);
    } catch (const std::exception &e) {
        std::fprintf(stderr, "raytracer: %s\n", e.what());
        return 1;
    }
    if (!args.quiet)
        std::fprintf(stderr, "wrote %s (%dx%d)\n", output.c_str(), image.m_Width, image.m_Height);
    return 0;
}
