#include "scene/SceneBuilder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <system_error>

#include "accel/Bvh.h"
#include "accel/Grid.h"
#include "core/Platform.h"
#include "geometry/MeshLoader.h"
#include "geometry/Sphere.h"
#include "geometry/TriangleMesh.h"
#include "material/DebugMaterials.h"
#include "material/MirrorMaterial.h"
#include "material/PhongMaterial.h"
#include "scene/Suggest.h"

#ifndef RAYLAB_MODELS_DIR
#define RAYLAB_MODELS_DIR "models"
#endif

namespace fs = std::filesystem;

namespace {

// A path written in a scene file, with '/' for every backslash: a backslash separates
// folders on every platform, so that a scene written on Windows ("sub\box.obj") works
// elsewhere too.
std::string withForwardSlashes(std::string path)
{
    std::replace(path.begin(), path.end(), '\\', '/');
    return path;
}

[[noreturn]] void fail(const SourcePos &pos, const Text &message, const WordedValues &values = {})
{
    throw InputError(pos, message, values);
}

// What a value is, as the "found ..." of a message says it.
Worded kindName(const SceneValue &v)
{
    switch (v.m_Kind) {
    case SceneValue::Kind::Number:
        return {"a number", "数値"};
    case SceneValue::Kind::String:
        return {"a string", "文字列"};
    case SceneValue::Kind::Identifier:
        return "'" + v.m_Text + "'";
    case SceneValue::Kind::Tuple:
        return {"a tuple of " + std::to_string(v.m_Tuple.size()),
                "要素が " + std::to_string(v.m_Tuple.size()) + " 個のタプル"};
    }
    return {"a value", "値"};
}

// ---- reading values --------------------------------------------------------

// The statement must be `name = value;`.
const SceneValue &valueOf(const SceneStatement &s, const Worded &expected)
{
    if (s.m_Kind != SceneStatement::Kind::Assignment)
        fail(s.m_Pos,
             {"'{key}' needs a value: write {key} = {expected};",
              "'{key}' には値が必要です: {key} = {expected}; と書いてください"},
             {{"key", s.m_Name}, {"expected", expected}});
    return s.m_Value;
}

// A bound as written in a message: 1e-12, 179, 16384.
std::string shortNumber(Real x)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", x);
    return buffer;
}

Real number(const SceneStatement &s, Real lo, Real hi)
{
    const SceneValue &v = valueOf(s, {"<number>", "<数値>"});
    if (v.m_Kind != SceneValue::Kind::Number)
        fail(v.m_Pos,
             {"expected a number for '{key}', found {found}", "'{key}' には数値が必要ですが、{found}があります"},
             {{"key", s.m_Name}, {"found", kindName(v)}});
    if (!(v.m_Number >= lo && v.m_Number <= hi))
        fail(v.m_Pos, {"'{key}' must be between {lo} and {hi}", "'{key}' は {lo} 以上 {hi} 以下にしてください"},
             {{"key", s.m_Name}, {"lo", shortNumber(lo)}, {"hi", shortNumber(hi)}});
    return v.m_Number;
}

int integer(const SceneStatement &s, int lo, int hi)
{
    const Real x = number(s, lo, hi);
    if (x != std::floor(x))
        fail(s.m_Value.m_Pos, {"expected a whole number for '{key}'", "'{key}' には整数が必要です"},
             {{"key", s.m_Name}});
    return static_cast<int>(x);
}

vec3 tuple3(const SceneStatement &s)
{
    const SceneValue &v = valueOf(s, "(x, y, z)");
    if (v.m_Kind != SceneValue::Kind::Tuple || v.m_Tuple.size() != 3)
        fail(v.m_Pos,
             {"expected a tuple of 3 numbers (x, y, z) for '{key}', found {found}",
              "'{key}' には 3 つの数値のタプル (x, y, z) が必要ですが、{found}があります"},
             {{"key", s.m_Name}, {"found", kindName(v)}});
    for (double x : v.m_Tuple)
        if (!std::isfinite(x))
            fail(v.m_Pos, {"'{key}' must be finite", "'{key}' は有限の値にしてください"}, {{"key", s.m_Name}});
    return vec3(v.m_Tuple[0], v.m_Tuple[1], v.m_Tuple[2]);
}

std::string string(const SceneStatement &s)
{
    const SceneValue &v = valueOf(s, "\"...\"");
    if (v.m_Kind != SceneValue::Kind::String)
        fail(v.m_Pos,
             {"expected a \"string\" for '{key}', found {found}",
              "'{key}' には \"文字列\" が必要ですが、{found}があります"},
             {{"key", s.m_Name}, {"found", kindName(v)}});
    return v.m_Text;
}

std::string choice(const SceneStatement &s, const std::vector<std::string> &allowed)
{
    Worded list("", "");
    for (const auto &a : allowed) {
        list.m_En += (list.m_En.empty() ? "" : " or ") + a;
        list.m_Ja += (list.m_Ja.empty() ? "" : " または ") + a;
    }
    const SceneValue &v = valueOf(s, list);
    if (v.m_Kind != SceneValue::Kind::Identifier)
        fail(v.m_Pos,
             {"expected {list} for '{key}', found {found}", "'{key}' には {list} が必要ですが、{found}があります"},
             {{"list", list}, {"key", s.m_Name}, {"found", kindName(v)}});
    for (const auto &a : allowed)
        if (v.m_Text == a)
            return a;
    fail(v.m_Pos,
         {"expected {list} for '{key}', found '{value}'{suggestion}",
          "'{key}' には {list} が必要ですが、'{value}' があります{suggestion}"},
         {{"list", list}, {"key", s.m_Name}, {"value", v.m_Text}, {"suggestion", didYouMean(v.m_Text, allowed)}});
}

bool boolean(const SceneStatement &s) { return choice(s, {"true", "false"}) == "true"; }

void expectBlock(const SceneStatement &s)
{
    if (s.m_Kind != SceneStatement::Kind::Block)
        fail(s.m_Pos,
             {"'{key}' is a block: write {key} { ... }", "'{key}' はブロックです: {key} { ... } と書いてください"},
             {{"key", s.m_Name}});
}

void expectBareOrBlock(const SceneStatement &s)
{
    if (s.m_Kind == SceneStatement::Kind::Assignment)
        fail(s.m_Pos,
             {"'{key}' takes no value: write {key}; or {key} { ... }",
              "'{key}' は値をとりません: {key}; または {key} { ... } と書いてください"},
             {{"key", s.m_Name}});
}

// ---- blocks ----------------------------------------------------------------

using Handler = std::function<void(const SceneStatement &)>;

// Calls the handler of each statement in a block (or the file), refusing unknown
// names (with a suggestion) and names given twice.
void dispatch(const std::vector<SceneStatement> &statements, const Worded &where,
              const std::map<std::string, Handler> &handlers, bool allowRepeats = false)
{
    std::map<std::string, long> seenAt;
    for (const SceneStatement &s : statements) {
        const auto it = handlers.find(s.m_Name);
        if (it == handlers.end()) {
            std::vector<std::string> names;
            for (const auto &h : handlers)
                names.push_back(h.first);
            fail(
                s.m_Pos,
                {"unknown key '{key}' in {where}{suggestion}", "{where} に '{key}' というキーはありません{suggestion}"},
                {{"key", s.m_Name}, {"where", where}, {"suggestion", didYouMean(s.m_Name, names)}});
        }
        if (!allowRepeats) {
            const auto [prev, fresh] = seenAt.emplace(s.m_Name, s.m_Pos.m_Line);
            if (!fresh)
                fail(s.m_Pos,
                     {"'{key}' is given twice in {where} (first at line {line})",
                      "{where} に '{key}' が 2 回書かれています (1 回目は {line} 行目)"},
                     {{"key", s.m_Name}, {"where", where}, {"line", std::to_string(prev->second)}});
        }
        it->second(s);
    }
}

class Builder
{
public:
    explicit Builder(const SceneSyntax &syntax) : m_Syntax(syntax)
    {
        m_SceneDir = platform::pathFromUtf8(syntax.m_File).parent_path();
    }

    Scene build()
    {
        bool anyLight = false;
        vec3 camPos = m_Scene.m_Camera.m_Position, camTarget = m_Scene.m_Camera.m_Target;
        vec3 camUp = m_Scene.m_Camera.m_Up;
        Real fov = m_Scene.m_Camera.m_FovY;

        std::map<std::string, Handler> top;
        top["camera"] = [&](const SceneStatement &s) {
            expectBlock(s);
            dispatch(s.m_Children, "camera",
                     {
                         {"position", [&](const SceneStatement &c) { camPos = tuple3(c); }},
                         {"target", [&](const SceneStatement &c) { camTarget = tuple3(c); }},
                         {"up", [&](const SceneStatement &c) { camUp = tuple3(c); }},
                         {"fov", [&](const SceneStatement &c) { fov = number(c, 1, 179); }},
                     });
            if (glm::length(glm::cross(camTarget - camPos, camUp)) == 0)
                fail(s.m_Pos, {"camera: position, target and up must not be in line "
                               "(the view direction must differ from 'up')",
                               "camera: position、target、up が一直線に並んでいます "
                               "(視線の向きを 'up' と違う向きにしてください)"});
        };
        top["image"] = [&](const SceneStatement &s) {
            expectBlock(s);
            ImageSettings &img = m_Scene.m_Image;
            dispatch(s.m_Children, "image",
                     {
                         {"width", [&](const SceneStatement &c) { img.m_Width = integer(c, 1, 16384); }},
                         {"height", [&](const SceneStatement &c) { img.m_Height = integer(c, 1, 16384); }},
                         {"samples_per_pixel",
                          [&](const SceneStatement &c) { img.m_SamplesPerPixel = integer(c, 1, 4096); }},
                         {"output", [&](const SceneStatement &c) { img.m_Output = withForwardSlashes(string(c)); }},
                     });
        };
        top["background"] = [&](const SceneStatement &s) { m_Scene.m_Background = tuple3(s); };
        top["ambient_light"] = [&](const SceneStatement &s) { m_Scene.m_AmbientLight = tuple3(s); };
        top["max_depth"] = [&](const SceneStatement &s) { m_Scene.m_MaxDepth = integer(s, 0, 64); };
        top["point_light"] = [&](const SceneStatement &s) {
            expectBlock(s);
            PointLight light;
            dispatch(s.m_Children, "point_light",
                     {
                         {"position", [&](const SceneStatement &c) { light.m_Position = tuple3(c); }},
                         {"intensity", [&](const SceneStatement &c) { light.m_Intensity = tuple3(c); }},
                     });
            m_Scene.m_Lights.push_back(light);
            anyLight = true;
        };
        top["sphere"] = [&](const SceneStatement &s) { sphere(s); };
        top["triangle"] = [&](const SceneStatement &s) { triangle(s); };
        top["triangle_mesh"] = [&](const SceneStatement &s) { triangleMesh(s); };
        dispatch(m_Syntax.m_Statements, {"the scene file", "シーンファイル"}, top, /*allowRepeats=*/true);

        if (!anyLight)
            m_Scene.m_Lights.push_back(PointLight{}); // above, right and in front
        if (m_Scene.m_Image.m_Output.empty())
            m_Scene.m_Image.m_Output = platform::pathToUtf8(platform::pathFromUtf8(m_Syntax.m_File).stem()) + ".png";
        m_Scene.m_Camera.setup(camPos, camTarget, camUp, fov, Real(m_Scene.m_Image.m_Width) / m_Scene.m_Image.m_Height);
        return std::move(m_Scene);
    }

private:
    // The material handlers shared by every object block; the last material wins is
    // not allowed: an object has one material.
    void addMaterialHandlers(std::map<std::string, Handler> &h, const Material *&material, SourcePos &materialPos)
    {
        auto set = [&material, &materialPos](const SceneStatement &s, std::unique_ptr<Material> m, Scene &scene) {
            if (material)
                fail(s.m_Pos,
                     {"an object has one material, and one was already given at line {line}",
                      "物体のマテリアルは 1 つだけです。{line} 行目ですでに指定されています"},
                     {{"line", std::to_string(materialPos.m_Line)}});
            material = m.get();
            materialPos = s.m_Pos;
            scene.m_Materials.push_back(std::move(m));
        };
        h["pseudo_normal_color_material"] = [&, set](const SceneStatement &s) {
            expectBareOrBlock(s);
            set(s, std::make_unique<PseudoNormalColorMaterial>(), m_Scene);
        };
        h["pseudo_texcoord_color_material"] = [&, set](const SceneStatement &s) {
            expectBareOrBlock(s);
            set(s, std::make_unique<PseudoTexcoordColorMaterial>(), m_Scene);
        };
        h["phong_material"] = [&, set](const SceneStatement &s) {
            expectBlock(s);
            vec3 ka(0), kd(0.5), ks(0.5);
            Real shininess = 32;
            dispatch(s.m_Children, "phong_material", phongKeys(ka, kd, ks, shininess));
            set(s, std::make_unique<PhongMaterial>(ka, kd, ks, shininess), m_Scene);
        };
        h["textured_phong_material"] = [&, set](const SceneStatement &s) {
            expectBlock(s);
            vec3 ka(0), kd(1), ks(0.2);
            Real shininess = 32;
            std::shared_ptr<const Texture> texture;
            auto keys = phongKeys(ka, kd, ks, shininess);
            keys["texture"] = [&](const SceneStatement &c) {
                texture = std::make_shared<Texture>(Texture::load(resolve(c, string(c))));
            };
            dispatch(s.m_Children, "textured_phong_material", keys);
            if (!texture)
                fail(s.m_Pos, {"textured_phong_material needs texture = \"image.png\";",
                               "textured_phong_material には texture = \"image.png\"; が必要です"});
            set(s, std::make_unique<TexturedPhongMaterial>(ka, kd, ks, shininess, texture), m_Scene);
        };
        h["mirror_material"] = [&, set](const SceneStatement &s) {
            expectBareOrBlock(s);
            vec3 reflectance(0.9);
            dispatch(s.m_Children, "mirror_material",
                     {
                         {"reflectance", [&](const SceneStatement &c) { reflectance = tuple3(c); }},
                     });
            set(s, std::make_unique<MirrorMaterial>(reflectance), m_Scene);
        };
    }

    static std::map<std::string, Handler> phongKeys(vec3 &ka, vec3 &kd, vec3 &ks, Real &shininess)
    {
        return {
            {"ambient", [&](const SceneStatement &c) { ka = tuple3(c); }},
            {"diffuse", [&](const SceneStatement &c) { kd = tuple3(c); }},
            {"specular", [&](const SceneStatement &c) { ks = tuple3(c); }},
            {"shininess", [&](const SceneStatement &c) { shininess = number(c, 0, 1e6); }},
        };
    }

    void sphere(const SceneStatement &s)
    {
        expectBlock(s);
        vec3 center(0);
        Real radius = 0.5;
        const Material *material = nullptr;
        SourcePos materialPos;
        std::map<std::string, Handler> keys = {
            {"center", [&](const SceneStatement &c) { center = tuple3(c); }},
            {"radius", [&](const SceneStatement &c) { radius = number(c, 1e-12, 1e12); }},
        };
        addMaterialHandlers(keys, material, materialPos);
        dispatch(s.m_Children, "sphere", keys);
        m_Scene.m_Objects.push_back(std::make_unique<Sphere>(center, radius, material));
    }

    void triangle(const SceneStatement &s)
    {
        expectBlock(s);
        vec3 v[3] = {vec3(0), vec3(1, 0, 0), vec3(0, 1, 0)};
        const Material *material = nullptr;
        SourcePos materialPos;
        std::map<std::string, Handler> keys;
        for (int k = 0; k < 3; k++)
            keys["v" + std::to_string(k)] = [&v, k](const SceneStatement &c) { v[k] = tuple3(c); };
        addMaterialHandlers(keys, material, materialPos);
        dispatch(s.m_Children, "triangle", keys);
        m_Scene.m_Objects.push_back(std::make_unique<Triangle>(v[0], v[1], v[2], material));
    }

    void triangleMesh(const SceneStatement &s)
    {
        expectBlock(s);
        const Material *material = nullptr;
        SourcePos materialPos;
        ShadingType shading = ShadingType::Flat;
        std::string filename;
        const SceneStatement *filenameStatement = nullptr;
        bool normalize = true;
        vec3 scale(1), rotate(0), translate(0);
        // none: the student's brute-force TriangleMesh; bvh, grid: the framework's
        // BvhMesh, GridMesh.
        std::string accelerator = "none";
        std::map<std::string, Handler> keys = {
            {"accelerator",
             [&](const SceneStatement &c) {
                 accelerator = choice(c, {"none", "bvh", "grid"});
             }},
            {"shading_type",
             [&](const SceneStatement &c) {
                 shading = choice(c, {"flat", "smooth"}) == "smooth" ? ShadingType::Smooth : ShadingType::Flat;
             }},
            {"filename",
             [&](const SceneStatement &c) {
                 filename = string(c);
                 filenameStatement = &c;
             }},
            {"normalize", [&](const SceneStatement &c) { normalize = boolean(c); }},
            {"scale",
             [&](const SceneStatement &c) {
                 if (c.m_Kind == SceneStatement::Kind::Assignment && c.m_Value.m_Kind == SceneValue::Kind::Number)
                     scale = vec3(number(c, -1e12, 1e12));
                 else
                     scale = tuple3(c);
                 if (scale.x == 0 || scale.y == 0 || scale.z == 0)
                     fail(c.m_Value.m_Pos, {"'scale' must not be 0: it would flatten the mesh",
                                            "'scale' を 0 にはできません: メッシュがつぶれてしまいます"});
             }},
            {"rotate", [&](const SceneStatement &c) { rotate = tuple3(c); }},
            {"translate", [&](const SceneStatement &c) { translate = tuple3(c); }},
        };
        addMaterialHandlers(keys, material, materialPos);
        dispatch(s.m_Children, "triangle_mesh", keys);
        if (!filenameStatement)
            fail(s.m_Pos, {"triangle_mesh needs a mesh file: filename = \"bunny_409.obj\";",
                           "triangle_mesh にはメッシュファイルが必要です: filename = \"bunny_409.obj\";"});

        const std::string ext = platform::pathToUtf8(platform::pathFromUtf8(withForwardSlashes(filename)).extension());
        if (ext != ".obj" && ext != ".ply" && ext != ".OBJ" && ext != ".PLY")
            fail(filenameStatement->m_Value.m_Pos,
                 {"unsupported mesh format of '{file}'; expected a .obj or .ply file",
                  "'{file}' は読めないメッシュ形式です。.obj か .ply のファイルを指定してください"},
                 {{"file", filename}});
        const MeshLoader loader;
        MeshData mesh = loader.read(resolve(*filenameStatement, filename));
        transformMesh(mesh, normalize, scale, rotate, translate);
        std::vector<Triangle> triangles = loader.makeTriangles(mesh, shading, material);
        if (accelerator == "bvh")
            m_Scene.m_Objects.push_back(std::make_unique<BvhMesh>(std::move(triangles)));
        else if (accelerator == "grid")
            m_Scene.m_Objects.push_back(std::make_unique<GridMesh>(std::move(triangles)));
        else
            m_Scene.m_Objects.push_back(std::make_unique<TriangleMesh>(std::move(triangles)));
    }

    // normalize: centre the bounding box at the origin and fit its longest side to 1;
    // then scale, rotate (degrees about x, then y, then z) and translate.
    static void transformMesh(MeshData &mesh, bool normalize, const vec3 &scale, const vec3 &rotate,
                              const vec3 &translate)
    {
        vec3 center(0);
        Real fit = 1;
        if (normalize && !mesh.m_Positions.empty()) {
            vec3 lo(INFINITY), hi(-INFINITY);
            for (const vec3 &p : mesh.m_Positions) {
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
            center = (lo + hi) * Real(0.5);
            const Real extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
            fit = extent > 0 ? 1 / extent : 1;
        }
        const vec3 r = glm::radians(rotate);
        const mat3 rx(1, 0, 0, 0, std::cos(r.x), std::sin(r.x), 0, -std::sin(r.x), std::cos(r.x));
        const mat3 ry(std::cos(r.y), 0, -std::sin(r.y), 0, 1, 0, std::sin(r.y), 0, std::cos(r.y));
        const mat3 rz(std::cos(r.z), std::sin(r.z), 0, -std::sin(r.z), std::cos(r.z), 0, 0, 0, 1);
        const mat3 rotation = rz * ry * rx;
        for (vec3 &p : mesh.m_Positions)
            p = rotation * ((p - center) * fit * scale) + translate;
        // Normals from the file follow the rotation (and the inverse scale).
        for (vec3 &n : mesh.m_CornerNormals) {
            const vec3 m = rotation * (n / scale);
            const Real len = glm::length(m);
            n = len > 0 ? m / len : vec3(0);
        }
    }

    // A path from the scene file (UTF-8; a backslash separates folders as '/' does):
    // relative to the scene's folder, then to models/. The result is UTF-8 with '/'.
    std::string resolve(const SceneStatement &s, const std::string &name) const
    {
        const fs::path p = platform::pathFromUtf8(withForwardSlashes(name));
        std::error_code error; // a path that cannot be looked at is one that is not there
        if (p.is_absolute()) {
            if (fs::is_regular_file(p, error))
                return platform::pathToUtf8(p);
            fail(s.m_Value.m_Pos, {"file '{file}' not found", "ファイル '{file}' が見つかりません"}, {{"file", name}});
        }
        std::vector<fs::path> dirs = {m_SceneDir};
        if (const std::optional<std::string> env = platform::environmentVariable("RAYLAB_MODELS_DIR"))
            dirs.push_back(platform::pathFromUtf8(*env));
        dirs.push_back(platform::pathFromUtf8(RAYLAB_MODELS_DIR));
        std::string tried;
        for (const fs::path &dir : dirs) {
            const fs::path candidate = dir / p;
            if (fs::is_regular_file(candidate, error))
                return platform::pathToUtf8(candidate);
            tried += (tried.empty() ? "" : ", ") + platform::pathToUtf8(dir.empty() ? fs::path(".") : dir);
        }
        fail(s.m_Value.m_Pos,
             {"file '{file}' not found (looked in {folders})",
              "ファイル '{file}' が見つかりません (探した場所: {folders})"},
             {{"file", name}, {"folders", tried}});
    }

    const SceneSyntax &m_Syntax;
    fs::path m_SceneDir;
    Scene m_Scene;
};

} // namespace

Scene buildScene(const SceneSyntax &syntax) { return Builder(syntax).build(); }

Scene loadScene(const std::string &path) { return buildScene(parseSceneFile(path)); }

void setImageSize(Scene &scene, int width, int height)
{
    scene.m_Image.m_Width = width;
    scene.m_Image.m_Height = height;
    Camera &c = scene.m_Camera;
    c.setup(c.m_Position, c.m_Target, c.m_Up, c.m_FovY, Real(width) / height);
}
