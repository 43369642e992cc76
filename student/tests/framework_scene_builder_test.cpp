// Tests of SceneBuilder.cpp: scene files (.cfg) turned into a Scene, with the handout's
// triangle_mesh block, its defaults, mesh transforms, every block kind, and the errors.
//
// These are framework tests: they pass with the skeleton as well as with the solution.
// They look at meshes only through TriangleMesh::m_Triangles (never through
// TriangleMesh::hit or smooth normals). Each test writes its scene files and a tiny OBJ
// into a fresh temporary folder, removed at the end. Line and column numbers in the
// expected errors are counted by hand; the comments show the count (the lines of the
// handout's block, scenes/mesh_test.cfg: kHandoutBlockLines in TestSupport.h).

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>

#include "core/InputError.h"
#include "core/Platform.h"
#include "geometry/Sphere.h"
#include "geometry/Triangle.h"
#include "geometry/TriangleMesh.h"
#include "material/DebugMaterials.h"
#include "material/MirrorMaterial.h"
#include "material/PhongMaterial.h"
#include "render/Image.h"
#include "scene/SceneBuilder.h"

namespace fs = std::filesystem;

namespace {

constexpr Real kTol = 1e-12;

// Our own bunny_409.obj: a tetrahedron with the bounding box x in [2,6], y in [1,3],
// z in [-1,1] (centre (4,2,0), longest side 4). Normalising maps p to (p - (4,2,0)) / 4:
//   v1 (2,1,-1) -> (-0.5,-0.25,-0.25)   v2 (6,1,-1) -> ( 0.5,-0.25,-0.25)
//   v3 (2,3,-1) -> (-0.5, 0.25,-0.25)   v4 (2,1, 1) -> (-0.5,-0.25, 0.25)
// Triangle 0 is (v1, v3, v2): its face normal (v3-v1) x (v2-v1) points along -z
// ((0,2,0) x (4,0,0) = (0,0,-8)), outward from the tetrahedron.
const std::string kTinyObj = "# a tetrahedron standing in for the bunny\n"
                             "v 2 1 -1\n"
                             "v 6 1 -1\n"
                             "v 2 3 -1\n"
                             "v 2 1 1\n"
                             "f 1 3 2\n"
                             "f 1 2 4\n"
                             "f 1 4 3\n"
                             "f 2 3 4\n";

std::string replaceOnce(std::string text, const std::string &from, const std::string &to)
{
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "test text lacks: " << from;
    if (at != std::string::npos)
        text.replace(at, from.size(), to);
    return text;
}

// The handout's block with extra statements inserted after its shading_type line (13).
std::string handoutWith(const HandoutBlock &block, const std::string &extra)
{
    const std::string line = block.shadingStatement() + "\n";
    return replaceOnce(block.m_Text, line, line + extra);
}

// The handout's block with line 13 replaced by statement.
std::string withShadingLine(const HandoutBlock &block, const std::string &statement)
{
    return replaceOnce(block.m_Text, block.shadingStatement(), statement);
}

bool contains(const std::string &text, const std::string &part) { return text.find(part) != std::string::npos; }

const TriangleMesh *onlyMesh(const Scene &scene)
{
    EXPECT_EQ(scene.m_Objects.size(), 1u);
    if (scene.m_Objects.size() != 1)
        return nullptr;
    const auto *mesh = dynamic_cast<const TriangleMesh *>(scene.m_Objects[0].get());
    EXPECT_NE(mesh, nullptr) << "the object is not a TriangleMesh";
    return mesh;
}

// Tangents of the half angles of the camera's view, (horizontal, vertical), measured
// from the rays through the right and top edge midpoints.
vec2 halfExtents(const Camera &cam)
{
    const vec3 w = cam.ray(0.5, 0.5).m_Direction;
    const vec3 right = cam.ray(1, 0.5).m_Direction;
    const vec3 top = cam.ray(0.5, 0).m_Direction;
    return vec2(glm::length(right / glm::dot(right, w) - w), glm::length(top / glm::dot(top, w) - w));
}

const Real kPi = 3.14159265358979323846;

// Sets an environment variable for as long as it lives, then puts back what was there.
class EnvironmentVariable
{
public:
    EnvironmentVariable(std::string name, const std::string &value)
        : m_Name(std::move(name)), m_Saved(platform::environmentVariable(m_Name))
    {
        EXPECT_TRUE(platform::setEnvironment(m_Name, &value)) << m_Name;
    }
    ~EnvironmentVariable() { platform::setEnvironment(m_Name, m_Saved ? &*m_Saved : nullptr); }
    EnvironmentVariable(const EnvironmentVariable &) = delete;
    EnvironmentVariable &operator=(const EnvironmentVariable &) = delete;

private:
    std::string m_Name;
    std::optional<std::string> m_Saved;
};

// Each test gets a fresh folder holding bunny_409.obj; it is removed afterwards.
class framework_scene_builder : public ::testing::Test
{
protected:
    void SetUp() override
    {
        const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
        m_Dir =
            fs::temp_directory_path() / ("raylab_scene_builder_test_" +
                                         std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                                         "_" + std::to_string(platform::processId()) + "_" + std::to_string(stamp));
        ASSERT_TRUE(fs::create_directories(m_Dir));
        write("bunny_409.obj", kTinyObj);
    }

    void TearDown() override
    {
        std::error_code ec;
        fs::remove_all(m_Dir, ec);
    }

    // Writes text (as bytes) to name inside the folder; returns the full path.
    std::string write(const std::string &name, const std::string &text)
    {
        const fs::path path = m_Dir / platform::pathFromUtf8(name);
        fs::create_directories(path.parent_path());
        std::ofstream out(path, std::ios::binary);
        out << text;
        return platform::pathToUtf8(path);
    }

    Scene load(const std::string &name, const std::string &text) { return loadScene(write(name, text)); }

    // The error that loading the scene text throws (name "scene.cfg"). Fails the test if
    // it loads, or if the error does not name the file at line:column and hold every part.
    void expectError(const std::string &text, long line, long column, std::initializer_list<std::string> parts,
                     const std::string &name = "scene.cfg")
    {
        const std::string path = write(name, text);
        try {
            loadScene(path);
            ADD_FAILURE() << "expected an InputError at " << name << ":" << line << ":" << column;
        } catch (const InputError &e) {
            const std::string what = e.what();
            EXPECT_EQ(e.pos().m_File, path) << what;
            EXPECT_EQ(e.pos().m_Line, line) << what;
            EXPECT_EQ(e.pos().m_Column, column) << what;
            const std::string where = name + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: ";
            EXPECT_TRUE(contains(what, where)) << what << "\n  lacks: " << where;
            for (const std::string &part : parts)
                EXPECT_TRUE(contains(what, part)) << what << "\n  lacks: " << part;
        }
    }

    fs::path m_Dir;
};

} // namespace

// ---- the handout's block and its defaults ------------------------------------------------

TEST_F(framework_scene_builder, HandoutBlockLoadsWithDefaults)
{
    std::string block;
    if (!readHandoutBlock(block))
        return;
    const Scene scene = load("mesh test.cfg", block);
    const TriangleMesh *mesh = onlyMesh(scene);
    ASSERT_NE(mesh, nullptr);
    EXPECT_EQ(mesh->m_Triangles.size(), 4u);

    // One material, the pseudo normal colour, used by every triangle.
    ASSERT_EQ(scene.m_Materials.size(), 1u);
    EXPECT_NE(dynamic_cast<const PseudoNormalColorMaterial *>(scene.m_Materials[0].get()), nullptr);
    for (const Triangle &t : mesh->m_Triangles)
        EXPECT_EQ(t.m_pMaterial, scene.m_Materials[0].get());

    // A default light (above, right and in front), the default image and output name.
    ASSERT_EQ(scene.m_Lights.size(), 1u);
    EXPECT_VEC3_NEAR(vec3(2, 3, 4), scene.m_Lights[0].m_Position, 0);
    EXPECT_VEC3_NEAR(vec3(1, 1, 1), scene.m_Lights[0].m_Intensity, 0);
    EXPECT_EQ(scene.m_Image.m_Width, 512);
    EXPECT_EQ(scene.m_Image.m_Height, 512);
    EXPECT_EQ(scene.m_Image.m_SamplesPerPixel, 1);
    EXPECT_EQ(scene.m_Image.m_Output, "mesh test.png"); // the scene file's stem + ".png"
    EXPECT_EQ(scene.m_MaxDepth, 5);

    // The default camera: from (0,0,3) at the origin, where the normalised mesh sits,
    // fov 30 degrees, aspect 512/512 = 1.
    const Ray centre = scene.m_Camera.ray(0.5, 0.5);
    EXPECT_VEC3_NEAR(vec3(0, 0, 3), centre.m_Origin, 0);
    EXPECT_VEC3_NEAR(vec3(0, 0, -1), centre.m_Direction, kTol);
    const vec2 ext = halfExtents(scene.m_Camera);
    EXPECT_NEAR(ext.y, std::tan(kPi / 12), kTol);
    EXPECT_NEAR(ext.x, ext.y, kTol);
}

TEST_F(framework_scene_builder, HandoutBlockIsNormalisedIntoAUnitBoxAtTheOrigin)
{
    HandoutBlock block;
    if (!readHandoutBlock(block))
        return;
    const Scene scene = load("mesh test.cfg", block.m_Text);
    const TriangleMesh *mesh = onlyMesh(scene);
    ASSERT_NE(mesh, nullptr);
    ASSERT_EQ(mesh->m_Triangles.size(), 4u);
    vec3 lo(INFINITY), hi(-INFINITY);
    for (const Triangle &t : mesh->m_Triangles)
        for (const vec3 &v : t.m_Vertices) {
            lo = glm::min(lo, v);
            hi = glm::max(hi, v);
        }
    // Bounding box centre 0 and longest side 1 (the others keep their proportions).
    EXPECT_VEC3_NEAR(vec3(0), (lo + hi) * 0.5, kTol);
    EXPECT_VEC3_NEAR(vec3(1, 0.5, 0.5), hi - lo, kTol);
    // Triangle 0 is (v1, v3, v2) of the file, mapped as in the comment on kTinyObj.
    const Triangle &t0 = mesh->m_Triangles[0];
    EXPECT_VEC3_NEAR(vec3(-0.5, -0.25, -0.25), t0.m_Vertices[0], kTol);
    EXPECT_VEC3_NEAR(vec3(-0.5, 0.25, -0.25), t0.m_Vertices[1], kTol);
    EXPECT_VEC3_NEAR(vec3(0.5, -0.25, -0.25), t0.m_Vertices[2], kTol);
    // Flat shading: all three normals are the face normal (0,0,-1). Smooth normals are
    // the assignment's (computeSmoothNormals), checked by the assignment_* tests.
    if (block.m_Shading == "flat")
        for (const vec3 &n : t0.m_Normals)
            EXPECT_VEC3_NEAR(vec3(0, 0, -1), n, kTol);
    // The OBJ has no vt: texture coordinates are (0,0).
    for (const vec2 &uv : t0.m_Texcoords)
        EXPECT_EQ(uv, vec2(0));
}

TEST_F(framework_scene_builder, SmoothShadingLoadsTheSameGeometry)
{
    HandoutBlock block;
    if (!readHandoutBlock(block))
        return;
    // The other shading type changes only the normals (smooth ones are the assignment's
    // part, not checked here); the vertices are the same as with the block's own.
    const std::string other = block.m_Shading == "flat" ? "smooth" : "flat";
    const Scene scene = load("other.cfg", withShadingLine(block, "shading_type = " + other + ";"));
    const TriangleMesh *mesh = onlyMesh(scene);
    ASSERT_NE(mesh, nullptr);
    ASSERT_EQ(mesh->m_Triangles.size(), 4u);
    EXPECT_VEC3_NEAR(vec3(-0.5, -0.25, -0.25), mesh->m_Triangles[0].m_Vertices[0], kTol);
}

TEST_F(framework_scene_builder, NormalizeFalseKeepsTheCoordinates)
{
    HandoutBlock block;
    if (!readHandoutBlock(block))
        return;
    const Scene scene = load("scene.cfg", handoutWith(block, "normalize = false;\n"));
    const TriangleMesh *mesh = onlyMesh(scene);
    ASSERT_NE(mesh, nullptr);
    ASSERT_EQ(mesh->m_Triangles.size(), 4u);
    const Triangle &t0 = mesh->m_Triangles[0]; // (v1, v3, v2) as in the file
    EXPECT_VEC3_NEAR(vec3(2, 1, -1), t0.m_Vertices[0], 0);
    EXPECT_VEC3_NEAR(vec3(2, 3, -1), t0.m_Vertices[1], 0);
    EXPECT_VEC3_NEAR(vec3(6, 1, -1), t0.m_Vertices[2], 0);
    const Triangle &t3 = mesh->m_Triangles[3]; // f 2 3 4
    EXPECT_VEC3_NEAR(vec3(6, 1, -1), t3.m_Vertices[0], 0);
    EXPECT_VEC3_NEAR(vec3(2, 3, -1), t3.m_Vertices[1], 0);
    EXPECT_VEC3_NEAR(vec3(2, 1, 1), t3.m_Vertices[2], 0);
}

// Triangle 0 (f 1 3 2) of a loaded mesh: where the file's v1 = (2,1,-1) and
// v2 = (6,1,-1) ended up, and its first normal.
namespace {

struct TwoVertices
{
    vec3 v1, v2, normal;
};

TwoVertices transformed(const Scene &scene)
{
    const auto *mesh = scene.m_Objects.empty() ? nullptr : dynamic_cast<const TriangleMesh *>(scene.m_Objects[0].get());
    EXPECT_NE(mesh, nullptr);
    if (!mesh || mesh->m_Triangles.empty())
        return {};
    const Triangle &t0 = mesh->m_Triangles[0];
    return {t0.m_Vertices[0], t0.m_Vertices[2], t0.m_Normals[0]};
}

} // namespace

TEST_F(framework_scene_builder, ScaleRotateTranslate)
{
    HandoutBlock block;
    if (!readHandoutBlock(block))
        return;
    struct Case
    {
        const char *extra;
        vec3 v1, v2;
    };
    // All with normalize = false, so the file's coordinates go in as they are.
    // v1 = (2,1,-1), v2 = (6,1,-1); v2 - v1 = 4 * (+x).
    const Case cases[] = {
        // scale: a number scales every axis, a tuple each axis.
        {"scale = 2;", vec3(4, 2, -2), vec3(12, 2, -2)},
        {"scale = (1, 2, 3);", vec3(2, 2, -3), vec3(6, 2, -3)},
        // rotate about y by 90 degrees (right-handed): (x,y,z) -> (z, y, -x), so +x maps
        // to -z: v1 -> (-1, 1, -2), v2 -> (-1, 1, -6).
        {"rotate = (0, 90, 0);", vec3(-1, 1, -2), vec3(-1, 1, -6)},
        // about x by 90: (x,y,z) -> (x, -z, y), +y maps to +z.
        {"rotate = (90, 0, 0);", vec3(2, 1, 1), vec3(6, 1, 1)},
        // about z by 90: (x,y,z) -> (-y, x, z), +x maps to +y.
        {"rotate = (0, 0, 90);", vec3(-1, 2, -1), vec3(-1, 6, -1)},
        // x first, then y: (x,y,z) -> (x,-z,y) -> (y, -z, -x).
        {"rotate = (90, 90, 0);", vec3(1, 1, -2), vec3(1, 1, -6)},
        {"translate = (1, 2, 3);", vec3(3, 3, 2), vec3(7, 3, 2)},
        // scale, then rotate, then translate: (4,2,-2) -> (-2,2,-4) -> (-1,4,-1).
        {"scale = 2; rotate = (0, 90, 0); translate = (1, 2, 3);", vec3(-1, 4, -1), vec3(-1, 4, -9)},
    };
    for (const Case &c : cases) {
        SCOPED_TRACE(c.extra);
        const Scene scene = load("scene.cfg", handoutWith(block, std::string("normalize = false;\n") + c.extra + "\n"));
        const TwoVertices t = transformed(scene);
        EXPECT_VEC3_NEAR(c.v1, t.v1, 1e-12);
        EXPECT_VEC3_NEAR(c.v2, t.v2, 1e-12);
    }
}

TEST_F(framework_scene_builder, NormaliseComesBeforeTheTransformAndNormalsFollow)
{
    HandoutBlock block;
    if (!readHandoutBlock(block))
        return;
    // The block made flat: the normal checked is the face normal, not the assignment's.
    block = {withShadingLine(block, "shading_type = flat;"), "flat"};
    // Normalised v1 = (-0.5,-0.25,-0.25); scale 2 -> (-1,-0.5,-0.5); rotate y 90 ->
    // (z, y, -x) = (-0.5,-0.5,1); translate (0,0,-1) -> (-0.5,-0.5,0).
    // The flat normal (0,0,-1) of triangle 0 turns with the mesh to (-1,0,0).
    const Scene scene =
        load("scene.cfg", handoutWith(block, "scale = 2;\nrotate = (0,90,0);\ntranslate = (0,0,-1);\n"));
    const TwoVertices t = transformed(scene);
    EXPECT_VEC3_NEAR(vec3(-0.5, -0.5, 0), t.v1, 1e-12);
    EXPECT_VEC3_NEAR(vec3(-0.5, -0.5, -2), t.v2, 1e-12); // (1,-0.5,-0.5) -> (-0.5,-0.5,-1) - z
    EXPECT_VEC3_NEAR(vec3(-1, 0, 0), t.normal, 1e-12);
}

// ---- every block kind ---------------------------------------------------------------------

TEST_F(framework_scene_builder, AllBlocksFillTheSceneFields)
{
    // A 2x2 PNG for the textured material, beside the scene.
    writePng(platform::pathToUtf8(m_Dir / "checker.png"), Image(2, 2));
    const std::string text = R"cfg(// every kind of block
camera {
    position = (1, 2, 10);
    target = (0, 1, 0);
    up = (0, 1, 0);
    fov = 45;
}
image {
    width = 64;
    height = 32;
    samples_per_pixel = 4;
    output = "picture.png";
}
background = (0.1, 0.2, 0.3);
ambient_light = (0.05, 0.06, 0.07);
max_depth = 3;
point_light { position = (5, 5, 5); intensity = (1, 0.5, 0.25); }
point_light { position = (-5, 5, 5); }
sphere {
    center = (1, 0, -1);
    radius = 0.75;
    phong_material { ambient = (0.1, 0.1, 0.1); diffuse = (0.5, 1, 0.5); specular = (0, 1, 0); shininess = 16; };
}
sphere { mirror_material { reflectance = (0.5, 0.6, 0.7); } }
triangle {
    v0 = (0, 0, 0);
    v1 = (2, 0, 0);
    v2 = (0, 2, 0);
    pseudo_texcoord_color_material;
}
triangle { textured_phong_material { texture = "checker.png"; diffuse = (1, 1, 0.5); } }
sphere { mirror_material; }
)cfg";
    const Scene scene = load("all.cfg", text);

    // Camera: the centre ray points from (1,2,10) to (0,1,0), i.e. along (-1,-1,-10);
    // vertical half angle 22.5 degrees; aspect 64/32 = 2.
    const Ray centre = scene.m_Camera.ray(0.5, 0.5);
    EXPECT_VEC3_NEAR(vec3(1, 2, 10), centre.m_Origin, 0);
    EXPECT_VEC3_NEAR(glm::normalize(vec3(-1, -1, -10)), centre.m_Direction, kTol);
    EXPECT_EQ(scene.m_Camera.m_FovY, 45);
    const vec2 ext = halfExtents(scene.m_Camera);
    EXPECT_NEAR(ext.y, std::tan(kPi / 8), 1e-12);
    EXPECT_NEAR(ext.x, 2 * ext.y, 1e-12);

    EXPECT_EQ(scene.m_Image.m_Width, 64);
    EXPECT_EQ(scene.m_Image.m_Height, 32);
    EXPECT_EQ(scene.m_Image.m_SamplesPerPixel, 4);
    EXPECT_EQ(fs::path(scene.m_Image.m_Output).filename().string(), "picture.png");
    EXPECT_VEC3_NEAR(vec3(0.1, 0.2, 0.3), scene.m_Background, 0);
    EXPECT_VEC3_NEAR(vec3(0.05, 0.06, 0.07), scene.m_AmbientLight, 0);
    EXPECT_EQ(scene.m_MaxDepth, 3);

    // Lights in file order; an intensity not given is (1,1,1).
    ASSERT_EQ(scene.m_Lights.size(), 2u);
    EXPECT_VEC3_NEAR(vec3(5, 5, 5), scene.m_Lights[0].m_Position, 0);
    EXPECT_VEC3_NEAR(vec3(1, 0.5, 0.25), scene.m_Lights[0].m_Intensity, 0);
    EXPECT_VEC3_NEAR(vec3(-5, 5, 5), scene.m_Lights[1].m_Position, 0);
    EXPECT_VEC3_NEAR(vec3(1, 1, 1), scene.m_Lights[1].m_Intensity, 0);

    // Objects in file order, each with its own material.
    ASSERT_EQ(scene.m_Objects.size(), 5u);
    EXPECT_EQ(scene.m_Materials.size(), 5u);

    const auto *s0 = dynamic_cast<const Sphere *>(scene.m_Objects[0].get());
    ASSERT_NE(s0, nullptr);
    EXPECT_VEC3_NEAR(vec3(1, 0, -1), s0->m_Center, 0);
    EXPECT_EQ(s0->m_Radius, 0.75);
    const auto *phong = dynamic_cast<const PhongMaterial *>(s0->m_pMaterial);
    ASSERT_NE(phong, nullptr);
    EXPECT_VEC3_NEAR(vec3(0.1), phong->m_Ambient, 0);
    EXPECT_VEC3_NEAR(vec3(0.5, 1, 0.5), phong->m_Diffuse, 0);
    EXPECT_VEC3_NEAR(vec3(0, 1, 0), phong->m_Specular, 0);
    EXPECT_EQ(phong->m_Shininess, 16);

    const auto *s1 = dynamic_cast<const Sphere *>(scene.m_Objects[1].get());
    ASSERT_NE(s1, nullptr);
    EXPECT_VEC3_NEAR(vec3(0), s1->m_Center, 0); // default centre and radius
    EXPECT_EQ(s1->m_Radius, 0.5);
    const auto *mirror = dynamic_cast<const MirrorMaterial *>(s1->m_pMaterial);
    ASSERT_NE(mirror, nullptr);
    EXPECT_VEC3_NEAR(vec3(0.5, 0.6, 0.7), mirror->m_Reflectance, 0);

    const auto *t2 = dynamic_cast<const Triangle *>(scene.m_Objects[2].get());
    ASSERT_NE(t2, nullptr);
    EXPECT_VEC3_NEAR(vec3(0, 0, 0), t2->m_Vertices[0], 0);
    EXPECT_VEC3_NEAR(vec3(2, 0, 0), t2->m_Vertices[1], 0);
    EXPECT_VEC3_NEAR(vec3(0, 2, 0), t2->m_Vertices[2], 0);
    EXPECT_VEC3_NEAR(vec3(0, 0, 1), t2->m_Normals[0], kTol); // flat: the face normal
    EXPECT_NE(dynamic_cast<const PseudoTexcoordColorMaterial *>(t2->m_pMaterial), nullptr);

    const auto *t3 = dynamic_cast<const Triangle *>(scene.m_Objects[3].get());
    ASSERT_NE(t3, nullptr);
    EXPECT_VEC3_NEAR(vec3(0, 0, 0), t3->m_Vertices[0], 0); // default vertices
    EXPECT_VEC3_NEAR(vec3(1, 0, 0), t3->m_Vertices[1], 0);
    EXPECT_VEC3_NEAR(vec3(0, 1, 0), t3->m_Vertices[2], 0);
    const auto *textured = dynamic_cast<const TexturedPhongMaterial *>(t3->m_pMaterial);
    ASSERT_NE(textured, nullptr);
    EXPECT_VEC3_NEAR(vec3(1, 1, 0.5), textured->m_Diffuse, 0);
    ASSERT_NE(textured->m_pTexture, nullptr);
    EXPECT_EQ(textured->m_pTexture->width(), 2);
    EXPECT_EQ(textured->m_pTexture->height(), 2);

    // A bare mirror_material: reflectance 0.9 by default.
    const auto *s4 = dynamic_cast<const Sphere *>(scene.m_Objects[4].get());
    ASSERT_NE(s4, nullptr);
    const auto *bareMirror = dynamic_cast<const MirrorMaterial *>(s4->m_pMaterial);
    ASSERT_NE(bareMirror, nullptr);
    EXPECT_VEC3_NEAR(vec3(0.9), bareMirror->m_Reflectance, 0);
}

TEST_F(framework_scene_builder, SetImageSizeChangesSizeAndAspect)
{
    std::string block;
    if (!readHandoutBlock(block))
        return;
    Scene scene = load("mesh test.cfg", block);
    setImageSize(scene, 200, 100);
    EXPECT_EQ(scene.m_Image.m_Width, 200);
    EXPECT_EQ(scene.m_Image.m_Height, 100);
    // Same camera, same vertical field of view (30 degrees), twice as wide.
    const Ray centre = scene.m_Camera.ray(0.5, 0.5);
    EXPECT_VEC3_NEAR(vec3(0, 0, 3), centre.m_Origin, 0);
    EXPECT_VEC3_NEAR(vec3(0, 0, -1), centre.m_Direction, kTol);
    const vec2 ext = halfExtents(scene.m_Camera);
    EXPECT_NEAR(ext.y, std::tan(kPi / 12), kTol);
    EXPECT_NEAR(ext.x, 2 * ext.y, kTol);
    // And back to a tall image: aspect 1/3.
    setImageSize(scene, 30, 90);
    EXPECT_NEAR(halfExtents(scene.m_Camera).x, std::tan(kPi / 12) / 3, kTol);
}

// ---- where mesh files are found ---------------------------------------------------------

TEST_F(framework_scene_builder, MeshPathsResolveRelativeToTheSceneFile)
{
    std::string block;
    if (!readHandoutBlock(block))
        return;
    // The scene in a sub-folder, the mesh in a folder beside it.
    write("meshes/tiny.obj", kTinyObj);
    const Scene scene = load("scenes/scene.cfg", replaceOnce(block, "\"bunny_409.obj\"", "\"../meshes/tiny.obj\""));
    const TriangleMesh *mesh = onlyMesh(scene);
    ASSERT_NE(mesh, nullptr);
    EXPECT_EQ(mesh->m_Triangles.size(), 4u);
    // An absolute path works as it is.
    const std::string absolute = platform::pathToUtf8(m_Dir / "meshes" / "tiny.obj");
    const Scene scene2 = load("elsewhere/scene.cfg", replaceOnce(block, "\"bunny_409.obj\"", "\"" + absolute + "\""));
    ASSERT_NE(onlyMesh(scene2), nullptr);
}

TEST_F(framework_scene_builder, MeshPathsFallBackToTheModelsFolder)
{
    std::string block;
    if (!readHandoutBlock(block))
        return;
    // Not beside the scene, but in the folder named by RAYLAB_MODELS_DIR.
    write("models_here/only_in_models.obj", kTinyObj);
    const EnvironmentVariable models("RAYLAB_MODELS_DIR", platform::pathToUtf8(m_Dir / "models_here"));
    try {
        const Scene scene = load("scenes/scene.cfg", replaceOnce(block, "bunny_409.obj", "only_in_models.obj"));
        const TriangleMesh *mesh = onlyMesh(scene);
        ASSERT_NE(mesh, nullptr);
        EXPECT_EQ(mesh->m_Triangles.size(), 4u);
    } catch (const std::exception &e) {
        ADD_FAILURE() << e.what();
    }
}

// A scene written on Windows names folders with backslashes; they separate folders on
// every platform. A single backslash is an ordinary character in a string, and "\\" is
// an escaped one: both name the same file.
TEST_F(framework_scene_builder, BackslashesInAMeshPathSeparateFolders)
{
    std::string block;
    if (!readHandoutBlock(block))
        return;
    write("sub/box.obj", kTinyObj);
    for (const std::string written : {R"(sub\box.obj)", R"(sub\\box.obj)", "sub/box.obj"}) {
        try {
            const Scene scene = load("scene.cfg", replaceOnce(block, "bunny_409.obj", written));
            const TriangleMesh *mesh = onlyMesh(scene);
            ASSERT_NE(mesh, nullptr) << written;
            EXPECT_EQ(mesh->m_Triangles.size(), 4u) << written;
        } catch (const std::exception &e) {
            ADD_FAILURE() << written << ": " << e.what();
        }
    }
    // Also relative to the scene's own folder, and up from it.
    write("scenes/deeper/scene.cfg", replaceOnce(block, "bunny_409.obj", R"(..\..\sub\box.obj)"));
    EXPECT_NE(onlyMesh(loadScene(platform::pathToUtf8(m_Dir / "scenes" / "deeper" / "scene.cfg"))), nullptr);
}

TEST_F(framework_scene_builder, BackslashesInTheOutputPathSeparateFolders)
{
    const Scene scene = load("scene.cfg", R"(image { output = "renders\picture.png"; })");
    EXPECT_EQ(scene.m_Image.m_Output, "renders/picture.png");
}

// Folder and file names in any script (UTF-8 in the scene and in the API), also where
// the system's own file names are UTF-16 (Windows).
TEST_F(framework_scene_builder, NonAsciiFolderAndFileNames)
{
    std::string block;
    if (!readHandoutBlock(block))
        return;
    write("日本語/うさぎ.obj", kTinyObj);
    const std::string path = write("日本語/シーン.cfg", replaceOnce(block, "bunny_409.obj", "うさぎ.obj"));
    const Scene scene = loadScene(path);
    const TriangleMesh *mesh = onlyMesh(scene);
    ASSERT_NE(mesh, nullptr);
    EXPECT_EQ(mesh->m_Triangles.size(), 4u);
    EXPECT_EQ(scene.m_Image.m_Output, "シーン.png"); // the scene file's name
    // A missing one is named as written.
    try {
        loadScene(write("日本語/b.cfg", replaceOnce(block, "bunny_409.obj", "かめ.obj")));
        ADD_FAILURE() << "expected an InputError";
    } catch (const InputError &e) {
        EXPECT_TRUE(contains(e.what(), "file 'かめ.obj' not found")) << e.what();
    }
}

// ---- errors -------------------------------------------------------------------------------

TEST_F(framework_scene_builder, UnknownKeySuggestsTheNearestName)
{
    HandoutBlock block;
    if (!readHandoutBlock(block))
        return;
    // Line 13 of the block, column 1.
    const std::string misspelt = "shadng_type = " + block.m_Shading + ";";
    expectError(withShadingLine(block, misspelt), 13, 1,
                {"unknown key 'shadng_type' in triangle_mesh; did you mean 'shading_type'?"});
    // Indented by 4: column 5.
    expectError(withShadingLine(block, "    " + misspelt), 13, 5, {"did you mean 'shading_type'"});
    // At the top level: "sphere" misspelt on line 1.
    expectError("spher { radius = 1; }\n", 1, 1, {"unknown key 'spher'", "did you mean 'sphere'"});
    // Nothing close: no suggestion.
    expectError("sphere { colour_of_the_sky = 1; }\n", 1, 10, {"unknown key 'colour_of_the_sky' in sphere"});
}

TEST_F(framework_scene_builder, MisspeltChoiceSuggestsTheValue)
{
    HandoutBlock block;
    if (!readHandoutBlock(block))
        return;
    // "shading_type = " is 15 characters: the value starts at column 16 of line 13.
    expectError(withShadingLine(block, "shading_type = smoth;"), 13, 16, {"'smoth'", "did you mean 'smooth'"});
    expectError(handoutWith(block, "normalize = yes;\n"), 14, 13, {"expected true or false for 'normalize'"});
}

TEST_F(framework_scene_builder, MissingMeshFileIsReportedAtTheFilename)
{
    std::string block;
    if (!readHandoutBlock(block))
        return;
    // "filename = " is 11 characters: the value starts at column 12 of line 15.
    expectError(replaceOnce(block, "bunny_409.obj", "no_such_mesh.obj"), 15, 12, {"no_such_mesh.obj", "not found"});
    // A missing absolute path: same place.
    expectError(replaceOnce(block, "\"bunny_409.obj\"", "\"/no/such/dir/mesh.obj\""), 15, 12, {"not found"});
}

TEST_F(framework_scene_builder, ValueOfTheWrongKind)
{
    // "    radius = " is 13 characters: the value at line 3, column 14.
    expectError("sphere\n{\n    radius = \"a\";\n}\n", 3, 14, {"expected a number for 'radius'"});
    // A number where a tuple belongs: "sphere { center = " is 18 characters.
    expectError("sphere { center = 1; }\n", 1, 19, {"expected a tuple of 3 numbers"});
    // A tuple of the wrong length.
    expectError("background = (1, 2);\n", 1, 14, {"expected a tuple of 3 numbers"});
    // A string where a number belongs, in a nested block: "image { width = " is 16.
    expectError("image { width = \"wide\"; }\n", 1, 17, {"expected a number for 'width'"});
    // A value where none is allowed, and a block given a value.
    expectError("sphere { pseudo_normal_color_material = 1; }\n", 1, 10, {"takes no value"});
    expectError("camera = 1;\n", 1, 1, {"'camera' is a block"});
}

TEST_F(framework_scene_builder, ValuesOutOfRange)
{
    expectError("image { width = 0; }\n", 1, 17, {"'width' must be between"});
    expectError("image { height = 2.5; }\n", 1, 18, {"whole number"});
    expectError("camera { fov = 180; }\n", 1, 16, {"'fov' must be between"});
    expectError("sphere { radius = -1; }\n", 1, 19, {"'radius' must be between"});
    expectError("max_depth = -1;\n", 1, 13, {"'max_depth' must be between"});
}

TEST_F(framework_scene_builder, SameKeyTwice)
{
    HandoutBlock block;
    if (!readHandoutBlock(block))
        return;
    // The second radius, line 3 column 3; the first was on line 2.
    expectError("sphere {\n  radius = 1;\n  radius = 2;\n}\n", 3, 3, {"'radius' is given twice in sphere", "line 2"});
    // Repeated top-level blocks are fine (several spheres), repeated keys in a mesh are not.
    expectError(handoutWith(block, "shading_type = smooth;\n"), 14, 1, {"given twice"});
}

TEST_F(framework_scene_builder, TwoMaterialsInOneObject)
{
    std::string block;
    if (!readHandoutBlock(block))
        return;
    expectError("sphere {\n  pseudo_normal_color_material;\n  mirror_material;\n}\n", 3, 3, {"one material", "line 2"});
    // The handout block with its phong_material un-commented: lines 4 ("/*") and 11
    // ("*/") become empty, so phong_material on line 5 is the second material.
    std::string both = replaceOnce(block, "/*\n", "\n");
    both = replaceOnce(both, "*/\n", "\n");
    expectError(both, 5, 1, {"one material", "line 3"});
}

TEST_F(framework_scene_builder, MeshWithoutFilename)
{
    std::string block;
    if (!readHandoutBlock(block))
        return;
    // The error points at the block's name, line 1 column 1.
    expectError(replaceOnce(block, "filename = \"bunny_409.obj\";", ""), 1, 1, {"needs a mesh file"});
}

TEST_F(framework_scene_builder, BadCameraIsRefused)
{
    // Looking straight along 'up' leaves no right vector.
    expectError("camera {\n position = (0, 5, 0);\n target = (0, 0, 0);\n}\n", 1, 1, {"camera"});
}

TEST_F(framework_scene_builder, MeshErrorsNameTheObjFile)
{
    std::string block;
    if (!readHandoutBlock(block))
        return;
    // Line 2 of the OBJ: "v 1 abc 0": the bad number starts at column 5.
    write("bunny_409.obj", "v 0 0 0\nv 1 abc 0\nv 0 1 0\nf 1 2 3\n");
    const std::string path = write("scene.cfg", block);
    try {
        loadScene(path);
        ADD_FAILURE() << "expected an InputError";
    } catch (const InputError &e) {
        const std::string what = e.what();
        EXPECT_EQ(fs::path(e.pos().m_File).filename().string(), "bunny_409.obj") << what;
        EXPECT_EQ(e.pos().m_Line, 2) << what;
        EXPECT_EQ(e.pos().m_Column, 5) << what;
        EXPECT_TRUE(contains(what, "bunny_409.obj:2:5: error: ")) << what;
        EXPECT_TRUE(contains(what, "abc")) << what;
    }

    // An index past the end: "f 1 2 7" on line 4, the 7 at column 7.
    write("bunny_409.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
    try {
        loadScene(path);
        ADD_FAILURE() << "expected an InputError";
    } catch (const InputError &e) {
        const std::string what = e.what();
        EXPECT_TRUE(contains(what, "bunny_409.obj:4:7: error: ")) << what;
        EXPECT_TRUE(contains(what, "out of range")) << what;
    }
}

TEST_F(framework_scene_builder, UnsupportedMeshFormat)
{
    std::string block;
    if (!readHandoutBlock(block))
        return;
    write("mesh.stl", "solid nothing\nendsolid nothing\n");
    const std::string path = write("scene.cfg", replaceOnce(block, "bunny_409.obj", "mesh.stl"));
    try {
        loadScene(path);
        ADD_FAILURE() << "expected an InputError";
    } catch (const InputError &e) {
        EXPECT_TRUE(contains(e.what(), "mesh.stl")) << e.what();
        EXPECT_TRUE(contains(e.what(), ".obj")) << e.what(); // says what is supported
        // Positioned at the filename value in the scene: the handout block's line 15,
        // column 12 (after `filename = `).
        EXPECT_TRUE(contains(e.what(), "scene.cfg:15:12")) << e.what();
    }
}

TEST_F(framework_scene_builder, MeshPathThatIsAFolderIsAnError)
{
    std::string block;
    if (!readHandoutBlock(block))
        return;
    // A folder named like a mesh, given by absolute path: an InputError, not a crash.
    fs::create_directory(m_Dir / "d.obj");
    const std::string path =
        write("scene.cfg", replaceOnce(block, "bunny_409.obj", platform::pathToUtf8(m_Dir / "d.obj")));
    EXPECT_THROW(loadScene(path), InputError);
}

TEST_F(framework_scene_builder, MissingSceneFile)
{
    const std::string path = platform::pathToUtf8(m_Dir / "no_such_scene.cfg");
    try {
        loadScene(path);
        ADD_FAILURE() << "expected an InputError";
    } catch (const InputError &e) {
        EXPECT_TRUE(contains(e.what(), "no_such_scene.cfg")) << e.what();
    }
}

TEST_F(framework_scene_builder, SyntaxErrorsCarryThePosition)
{
    // A missing ';' after the value on line 2: reported just after the value ("  radius = 1"
    // is 12 characters, so column 13).
    expectError("sphere {\n  radius = 1\n}\n", 2, 13, {"expected ';'"});
}
