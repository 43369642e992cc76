// raytracer: renders a scene file to a PNG image.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "core/AtomicWrite.h"
#include "core/InputError.h"
#include "core/Language.h"
#include "core/Platform.h"
#include "render/PixelTrace.h"
#include "render/Renderer.h"
#include "scene/SceneBuilder.h"

namespace {

const Text kUsage = {"usage: raytracer SCENE.cfg [-o out.png] [--width W] [--height H] [--spp N] [--threads N]\n"
                     "                 [--crop X0,Y0,X1,Y1] [--pixel X,Y [--json]]\n"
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
                     "  --crop X0,Y0,X1,Y1 render only the pixels from (X0, Y0) to (X1, Y1), both\n"
                     "                     included; the rest stays black\n"
                     "  --pixel X,Y        write no image: trace the centre ray of pixel (X, Y)\n"
                     "                     ((0, 0) is the top left, as in the PNG) and print every ray,\n"
                     "                     every object's answer and what a mesh's answer gets wrong\n"
                     "                     beside the exact one (docs/pixel-trace.md); with -o, into\n"
                     "                     that file\n"
                     "  --json             with --pixel: print the trace as one JSON object\n"
                     "  -q, --quiet        no progress or summary on stderr\n"
                     "  -h, --help         show this help\n"
                     "\n"
                     "Exit status: 0 on success, 2 for bad arguments or a bad scene/mesh file,\n"
                     "1 when the image cannot be written.\n"
                     "Messages are in Japanese under a Japanese locale; RAYLAB_LANG=en or ja chooses.\n",
                     "使い方: raytracer SCENE.cfg [-o out.png] [--width W] [--height H] [--spp N] [--threads N]\n"
                     "              [--crop X0,Y0,X1,Y1] [--pixel X,Y [--json]]\n"
                     "              [--crop X0,Y0,X1,Y1] [--pixel X,Y [--json]]\n"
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
                     "  --crop X0,Y0,X1,Y1 (X0, Y0) から (X1, Y1) まで (両端を含む) の画素だけを描画し、\n"
                     "                     残りは黒のままにする\n"
                     "  --pixel X,Y        画像は書かず、画素 (X, Y) の中心を通るレイを追って ((0, 0) は\n"
                     "                     PNG と同じく左上)、すべてのレイ、各物体の答え、メッシュの答えの\n"
                     "                     正解との違いを表示する (docs/pixel-trace.md)。-o があればその\n"
                     "                     ファイルに書く\n"
                     "  --json             --pixel と一緒に: 追跡結果を 1 つの JSON オブジェクトで表示\n"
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
    std::vector<int> m_Pixel; // --pixel X,Y: empty when not given
    std::vector<int> m_Crop;  // --crop X0,Y0,X1,Y1: empty when not given
    bool m_Json = false;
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

// "12,34" (count whole numbers >= 0 separated by commas): the numbers; else a usage error
// naming the option and the form it expects.
std::vector<int> pixelNumbers(const char *option, const char *form, const std::string &text, std::size_t count)
{
    std::vector<int> values;
    const char *p = text.c_str();
    while (values.size() < count) {
        char *end = nullptr;
        const long v = std::strtol(p, &end, 10);
        if (end == p || *p == '-' || *p == '+' || *p == ' ' || v > 1000000)
            break;
        values.push_back(static_cast<int>(v));
        p = end;
        if (values.size() < count && *p++ != ',')
            break;
    }
    if (values.size() != count || *p != '\0')
        usageError(Text{"{option} expects {form} (whole numbers from 0, pixel coordinates), got '{text}'",
                        "{option} には {form} (0 以上の整数、画素の座標) を指定してください ('{text}' "
                        "が指定されました)"},
                   {{"option", option}, {"form", form}, {"text", text}});
    return values;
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
        } else if (arg == "--pixel") {
            a.m_Pixel = pixelNumbers("--pixel", "X,Y", next(), 2);
        } else if (arg == "--crop") {
            a.m_Crop = pixelNumbers("--crop", "X0,Y0,X1,Y1", next(), 4);
        } else if (arg == "--json") {
            a.m_Json = true;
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
    if (a.m_Json && a.m_Pixel.empty())
        usageError(Text{"--json goes with --pixel X,Y", "--json は --pixel X,Y と一緒に使います"});
    if (!a.m_Pixel.empty() && !a.m_Crop.empty())
        usageError(Text{"--pixel and --crop do not go together: --pixel writes no image",
                        "--pixel と --crop は一緒に使えません: --pixel は画像を書きません"});
    if (!a.m_Crop.empty() && (a.m_Crop[0] > a.m_Crop[2] || a.m_Crop[1] > a.m_Crop[3]))
        usageError(Text{"--crop X0,Y0,X1,Y1 needs X0 <= X1 and Y0 <= Y1",
                        "--crop X0,Y0,X1,Y1 では X0 <= X1、Y0 <= Y1 にしてください"});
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
                    "painted magenta (255, 0, 255). Look for a division by zero or a normal of length 0; "
                    "try --pixel {x},{y} to see what happens there.",
                    "{count} 画素が NaN、最初は {where}: 色が有限の数になりませんでした (NaN か無限大)。"
                    "マゼンタ (255, 0, 255) で塗っています。0 での割り算や長さ 0 の法線がないか確かめてください。"
                    "--pixel {x},{y} でその画素で起きていることを表示できます。"},
               {{"count", std::to_string(pixels.size())},
                {"where", where},
                {"x", std::to_string(pixels[0].m_X)},
                {"y", std::to_string(pixels[0].m_Y)}});
}

// The pixel (x, y) must lie in the image: else a usage error that says its size.
void checkInImage(const char *option, int x, int y, const Scene &scene)
{
    if (x < scene.m_Image.m_Width && y < scene.m_Image.m_Height)
        return;
    usageError(Text{"{option}: pixel ({x}, {y}) is outside the {width}x{height} image (x from 0 to {lastX}, y "
                    "from 0 to {lastY})",
                    "{option}: 画素 ({x}, {y}) は {width}x{height} の画像の外です (x は 0 から {lastX}、y は 0 から "
                    "{lastY})"},
               {{"option", option},
                {"x", std::to_string(x)},
                {"y", std::to_string(y)},
                {"width", std::to_string(scene.m_Image.m_Width)},
                {"height", std::to_string(scene.m_Image.m_Height)},
                {"lastX", std::to_string(scene.m_Image.m_Width - 1)},
                {"lastY", std::to_string(scene.m_Image.m_Height - 1)}});
}

// raytracer --pixel: the trace, as text or JSON, on stdout or (-o) in a file.
int tracePixelCommand(const Args &args, const Scene &scene)
{
    checkInImage("--pixel", args.m_Pixel[0], args.m_Pixel[1], scene);
    const PixelTrace trace = tracePixel(scene, args.m_Pixel[0], args.m_Pixel[1]);
    const std::string out = args.m_Json ? pixelTraceJson(trace, processLang()) : pixelTraceText(trace, processLang());
    if (args.m_Output.empty()) {
        std::fputs(out.c_str(), stdout);
        return 0;
    }
    std::string error;
    if (writeTextFileAtomically(args.m_Output, out, error))
        return 0;
    std::fprintf(stderr, "raytracer: %s\n", error.c_str());
    return 1;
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
    if (!args.m_Pixel.empty())
        return tracePixelCommand(args, scene);
    const std::string output = args.m_Output.empty() ? scene.m_Image.m_Output : args.m_Output;

    RenderOptions options;
    options.m_Threads = args.m_Threads;
    options.m_ShowProgress = !args.m_Quiet;
    if (!args.m_Crop.empty()) {
        checkInImage("--crop", args.m_Crop[2], args.m_Crop[3], scene);
        options.m_Crop = PixelRect{{args.m_Crop[0], args.m_Crop[1]}, {args.m_Crop[2], args.m_Crop[3]}};
    }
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
