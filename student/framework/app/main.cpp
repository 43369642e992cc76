// raytracer: renders a scene file to a PNG image.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "core/InputError.h"
#include "core/Language.h"
#include "core/Platform.h"
#include "render/Renderer.h"
#include "scene/SceneBuilder.h"

namespace {

const Text kUsage = {"usage: raytracer SCENE.cfg [-o out.png] [--width W] [--height H] [--spp N] [--threads N]\n"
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
                     "1 when the image cannot be written.\n"
                     "Messages are in Japanese under a Japanese locale; RAYLAB_LANG=en or ja chooses.\n",
                     "使い方: raytracer SCENE.cfg [-o out.png] [--width W] [--height H] [--spp N] [--threads N]\n"
                     "\n"
                     "シーンファイル SCENE.cfg を描画して PNG 画像に保存します。\n"
                     "\n"
                     "  -o, --output FILE  保存する画像 (省略時: シーンの image.m_Output、\n"
                     "                     なければシーンファイル名の拡張子を .png にしたもの)\n"
                     "  --width W          画像の幅 (画素。省略時: シーンの値、なければ 512)\n"
                     "  --height H         画像の高さ (画素。省略時: シーンの値、なければ 512)\n"
                     "  --spp N            1 画素あたりのサンプル数 (省略時: シーンの値、なければ 1)\n"
                     "  --threads N        描画スレッド数 (省略時: CPU の数)。スレッド数によらず\n"
                     "                     同じ画像になります\n"
                     "  -q, --quiet        進み具合とまとめを stderr に出さない\n"
                     "  -h, --help         このヘルプを表示\n"
                     "\n"
                     "終了コード: 成功なら 0、引数やシーン・メッシュファイルの誤りなら 2、\n"
                     "画像を書き込めなければ 1。\n"
                     "メッセージは日本語のロケールでは日本語になります。RAYLAB_LANG=en または ja でも選べます。\n"};

// How many not-finite pixels are listed by their coordinates.
constexpr std::size_t kNotFiniteListed = 3;

struct Args
{
    std::string m_Scene, m_Output;
    int m_Width = 0, m_Height = 0, m_Spp = 0, m_Threads = 0;
    bool m_Quiet = false;
};

[[noreturn]] void usageError(const Text &message, const MessageValues &values = {})
{
    const std::string text = say(message, values);
    const std::string help =
        say(Text{"(run 'raytracer --help' for usage)", "(使い方は 'raytracer --help' で表示されます)"});
    std::fprintf(stderr, "raytracer: %s\n%s\n", text.c_str(), help.c_str());
    std::exit(2);
}

int positiveInt(const char *option, const std::string &text, int max)
{
    char *end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (end == text.c_str() || *end != '\0' || v < 1 || v > max)
        usageError(Text{"{option} expects a whole number from 1 to {max}, got '{text}'",
                        "{option} には 1 から {max} までの整数を指定してください ('{text}' が指定されました)"},
                   {{"option", option}, {"max", std::to_string(max)}, {"text", text}});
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
                usageError(Text{"option {option} needs a value", "オプション {option} には値が必要です"},
                           {{"option", arg}});
            return argv[++i];
        };
        if (arg == "-h" || arg == "--help") {
            std::fputs(say(kUsage).c_str(), stdout);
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
            usageError(Text{"unknown option '{option}'", "'{option}' というオプションはありません"}, {{"option", arg}});
        } else if (a.m_Scene.empty()) {
            a.m_Scene = arg;
        } else {
            usageError(Text{"only one scene file, please (got '{first}' and '{second}')",
                            "シーンファイルは 1 つだけ指定してください ('{first}' と '{second}' が指定されました)"},
                       {{"first", a.m_Scene}, {"second", arg}});
        }
    }
    if (a.m_Scene.empty())
        usageError(Text{"no scene file given", "シーンファイルが指定されていません"});
    return a;
}

// "12 pixels are NaN ..., first at (52, 26), (53, 26), (54, 26)": what a student needs to find
// them (image coordinates, (0, 0) top left, as in the PNG and the self-check's report).
std::string notFiniteMessage(const std::vector<PixelCoord> &pixels)
{
    std::string where;
    for (std::size_t i = 0; i < pixels.size() && i < kNotFiniteListed; i++)
        where += (i ? ", (" : "(") + std::to_string(pixels[i].m_X) + ", " + std::to_string(pixels[i].m_Y) + ")";
    if (pixels.size() > kNotFiniteListed)
        where += ", ...";
    return say(Text{"{count} pixels NaN, first at {where}: a colour was not a finite number (NaN or infinity), "
                    "painted magenta (255, 0, 255). Look for a division by zero or a normal of length 0.",
                    "{count} 画素が NaN、最初は {where}: 色が有限の数になりませんでした (NaN か無限大)。"
                    "マゼンタ (255, 0, 255) で塗っています。0 での割り算や長さ 0 の法線がないか確かめてください。"},
               {{"count", std::to_string(pixels.size())}, {"where", where}});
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
        std::fprintf(stderr, "%s\n", e.text(processLang()).c_str());
        return 2;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "%s\n", InputError(SourcePos{args.m_Scene}, e.what()).text(processLang()).c_str());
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
    RenderReport report;
    const Image image = render(scene, options, &report);
    try {
        writePng(output, image);
    } catch (const std::exception &e) {
        std::fprintf(stderr, "raytracer: %s\n", e.what());
        return 1;
    }
    if (!report.m_NotFinite.empty())
        std::fprintf(stderr, "raytracer: %s\n", notFiniteMessage(report.m_NotFinite).c_str());
    if (!args.m_Quiet)
        std::fprintf(stderr, "%s\n",
                     say(Text{"wrote {file} ({width}x{height})", "{file} に保存しました ({width}x{height})"},
                         {{"file", output},
                          {"width", std::to_string(image.m_Width)},
                          {"height", std::to_string(image.m_Height)}})
                         .c_str());
    return 0;
}
