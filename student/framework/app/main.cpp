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

const char *kUsage = "usage: raytracer SCENE.cfg [-o out.png] [--width W] [--height H] [--spp N] [--threads N]\n"
                     "\n"
                     "Renders the scene file SCENE.cfg to a PNG image.\n"
                     "\n"
                     "  -o, --output FILE  the image to write (default: the scene's image.m_Output,\n"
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
    std::string m_Scene, m_Output;
    int m_Width = 0, m_Height = 0, m_Spp = 0, m_Threads = 0;
    bool m_Quiet = false;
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
        usageError(std::string(option) + " expects a whole number from 1 to " + std::to_string(max) + ", got '" + text +
                   "'");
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
            a.m_Output = next();
        } else if (arg == "--width") {
            a.m_Width = positiveInt("--width", next(), 16384);
        } else if (arg == "--height") {
            a.m_Height = positiveInt("--height", next(), 16384);
        } else if (arg == "--spp") {
            a.m_Spp = positiveInt("--spp", next(), 4096);
        } else if (arg == "--threads") {
            a.m_Threads = positiveInt("--threads", next(), 1024);
        } else if (arg == "-q" || arg == "--quiet") {
            a.m_Quiet = true;
        } else if (!arg.empty() && arg[0] == '-') {
            usageError("unknown option '" + arg + "'");
        } else if (a.m_Scene.empty()) {
            a.m_Scene = arg;
        } else {
            usageError("only one scene file, please (got '" + a.m_Scene + "' and '" + arg + "')");
        }
    }
    if (a.m_Scene.empty())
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
        scene = loadScene(args.m_Scene);
    } catch (const InputError &e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "%s: error: %s\n", args.m_Scene.c_str(), e.what());
        return 2;
    }
    if (args.m_Width || args.m_Height)
        setImageSize(scene, args.m_Width ? args.m_Width : scene.m_Image.m_Width,
                     args.m_Height ? args.m_Height : scene.m_Image.m_Height);
    if (args.m_Spp)
        scene.m_Image.m_SamplesPerPixel = args.m_Spp;
    const std::string output = args.m_Output.empty() ? scene.m_Image.m_Output : args.m_Output;

    RenderOptions options;
    options.m_Threads = args.m_Threads;
    options.m_ShowProgress = !args.m_Quiet;
    const Image image = render(scene, options);
    try {
        writePng(output, image);
    } catch (const std::exception &e) {
        std::fprintf(stderr, "raytracer: %s\n", e.what());
        return 1;
    }
    if (!args.m_Quiet)
        std::fprintf(stderr, "wrote %s (%dx%d)\n", output.c_str(), image.m_Width, image.m_Height);
    return 0;
}
