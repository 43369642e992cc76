// Tests of the framework's rendering side: Camera, the materials (debug colours, Phong
// with shadows, mirror), Texture, RecursiveRayTracer, Renderer and Image/writePng.
//
// These are framework tests: they pass with the skeleton as well as with the solution.
// Scenes are built by hand from spheres and flat single triangles only (no
// TriangleMesh, no smooth normals). Every expected value is worked out by hand in the
// comment beside it.

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/InputError.h"
#include "core/Platform.h"
#include "geometry/Sphere.h"
#include "geometry/Triangle.h"
#include "material/DebugMaterials.h"
#include "material/MirrorMaterial.h"
#include "material/PhongMaterial.h"
#include "material/Texture.h"
#include "render/Image.h"
#include "render/RecursiveRayTracer.h"
#include "render/Renderer.h"
#include "scene/Camera.h"
#include "scene/Scene.h"

namespace {

namespace fs = std::filesystem;

constexpr Real kInf = std::numeric_limits<Real>::infinity();
constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();
constexpr Real kTol = 1e-12;

// A material of one fixed colour, whatever the hit: makes traced colours easy to predict.
class ConstantMaterial : public Material
{
public:
    explicit ConstantMaterial(const vec3 &color) : m_Color(color) {}
    vec3 shade(const Ray &, const HitRecord &, const RecursiveRayTracer &, int) const override { return m_Color; }
    vec3 m_Color;
};

// Adds a material to the scene (which owns it) and returns it.
template <class M, class... Args>
const M *addMaterial(Scene &scene, Args &&...args)
{
    auto m = std::make_unique<M>(std::forward<Args>(args)...);
    const M *p = m.get();
    scene.m_Materials.push_back(std::move(m));
    return p;
}

void addSphere(Scene &scene, const vec3 &center, Real radius, const Material *material)
{
    scene.m_Objects.push_back(std::make_unique<Sphere>(center, radius, material));
}

// A fresh, empty folder for one test, removed again at the end.
class TempDir
{
public:
    TempDir()
    {
        const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
        const ::testing::TestInfo *info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_Path = fs::temp_directory_path() / ("raylab_render_test_" + std::string(info ? info->name() : "x") + "_" +
                                              std::to_string(platform::processId()) + "_" + std::to_string(stamp));
        fs::create_directories(m_Path);
    }
    ~TempDir()
    {
        std::error_code ec;
        fs::remove_all(m_Path, ec);
    }
    const fs::path &path() const { return m_Path; }

    // The names of the entries directly in the folder.
    std::set<std::string> entries() const
    {
        std::set<std::string> names;
        for (const auto &e : fs::directory_iterator(m_Path))
            names.insert(platform::pathToUtf8(e.path().filename()));
        return names;
    }

private:
    fs::path m_Path;
};

// ---- Camera -----------------------------------------------------------------------------

// The half extents (tangents of the half angles) of the image plane at distance 1,
// measured from the rays through the edge midpoints: (horizontal, vertical).
vec2 halfExtents(const Camera &cam, const vec3 &forward)
{
    const vec3 right = cam.ray(1, 0.5).m_Direction;
    const vec3 top = cam.ray(0.5, 0).m_Direction;
    const vec3 w = glm::normalize(forward);
    // d / (d . w) is the point on the plane at distance 1; minus w leaves the offset.
    return vec2(glm::length(right / glm::dot(right, w) - w), glm::length(top / glm::dot(top, w) - w));
}

TEST(framework_Camera, CentreRayPointsAtTheTarget)
{
    Camera cam;
    cam.setup(vec3(1, 2, 3), vec3(4, -2, 3), vec3(0, 1, 0), 40, 1.5);
    const Ray r = cam.ray(0.5, 0.5);
    EXPECT_VEC3_NEAR(vec3(1, 2, 3), r.m_Origin, 0);
    // target - position = (3, -4, 0), length 5.
    EXPECT_VEC3_NEAR(vec3(0.6, -0.8, 0), r.m_Direction, kTol);
}

TEST(framework_Camera, CornerRaysAtHalfTheFovLookingDownMinusZ)
{
    // From (0,0,3) at the origin, up +y, fov 60 degrees, aspect 2 (width/height):
    // half height h = tan(30 deg) = 1/sqrt(3), half width = 2h. Right is +x, image-up +y.
    // The corner at image point (0,0) (top-left) is then in direction (-2h, h, -1),
    // (1,1) (bottom-right) is (2h, -h, -1), the top edge midpoint (0, h, -1).
    Camera cam;
    cam.setup(vec3(0, 0, 3), vec3(0), vec3(0, 1, 0), 60, 2);
    const Real h = std::tan(3.14159265358979323846 / 6);
    EXPECT_NEAR(h, 1 / std::sqrt(3.0), kTol);
    EXPECT_VEC3_NEAR(glm::normalize(vec3(-2 * h, h, -1)), cam.ray(0, 0).m_Direction, kTol);
    EXPECT_VEC3_NEAR(glm::normalize(vec3(2 * h, h, -1)), cam.ray(1, 0).m_Direction, kTol);
    EXPECT_VEC3_NEAR(glm::normalize(vec3(-2 * h, -h, -1)), cam.ray(0, 1).m_Direction, kTol);
    EXPECT_VEC3_NEAR(glm::normalize(vec3(2 * h, -h, -1)), cam.ray(1, 1).m_Direction, kTol);
    // The top and bottom edge midpoints are +-fov/2 = +-30 degrees from the axis.
    const Real pi = 3.14159265358979323846;
    const vec3 top = cam.ray(0.5, 0).m_Direction, bottom = cam.ray(0.5, 1).m_Direction;
    EXPECT_NEAR(std::atan2(top.y, -top.z), pi / 6, kTol);
    EXPECT_NEAR(std::atan2(bottom.y, -bottom.z), -pi / 6, kTol);
    // Left and right: atan(aspect * tan(fov/2)) = atan(2/sqrt(3)).
    const vec3 left = cam.ray(0, 0.5).m_Direction, right = cam.ray(1, 0.5).m_Direction;
    EXPECT_NEAR(std::atan2(right.x, -right.z), std::atan(2 * h), kTol);
    EXPECT_NEAR(std::atan2(left.x, -left.z), -std::atan(2 * h), kTol);
    // Every ray direction is unit length.
    for (Real sx : {0.0, 0.3, 1.0})
        for (Real sy : {0.0, 0.7, 1.0})
            EXPECT_NEAR(glm::length(cam.ray(sx, sy).m_Direction), 1.0, kTol);
}

TEST(framework_Camera, RightHandedFrameForAnotherView)
{
    // From (5,0,0) at the origin, up +y: forward (-1,0,0), right = forward x up = (0,0,-1).
    // fov 90: half height tan(45) = 1; aspect 1: half width 1. The top-left ray is
    // forward - right + up = (-1, 1, 1).
    Camera cam;
    cam.setup(vec3(5, 0, 0), vec3(0), vec3(0, 1, 0), 90, 1);
    EXPECT_VEC3_NEAR(vec3(-1, 0, 0), cam.ray(0.5, 0.5).m_Direction, kTol);
    EXPECT_VEC3_NEAR(glm::normalize(vec3(-1, 1, 1)), cam.ray(0, 0).m_Direction, kTol);
    EXPECT_VEC3_NEAR(glm::normalize(vec3(-1, -1, -1)), cam.ray(1, 1).m_Direction, kTol);
    // An up vector not perpendicular to the view still gives a level image: up (1,1,0)
    // leans along the view, yet forward x up = (-1,0,0) x (1,1,0) = (0,0,-1) is still
    // the right vector, so the right edge midpoint is forward + right = (-1,0,-1).
    Camera tilted;
    tilted.setup(vec3(5, 0, 0), vec3(0), vec3(1, 1, 0), 90, 1);
    EXPECT_VEC3_NEAR(glm::normalize(vec3(-1, 0, -1)), tilted.ray(1, 0.5).m_Direction, kTol);
}

TEST(framework_Camera, AspectScalesTheHorizontalExtentOnly)
{
    Camera cam;
    cam.setup(vec3(0, 0, 3), vec3(0), vec3(0, 1, 0), 30, 1.6);
    const vec2 ext = halfExtents(cam, vec3(0, 0, -1));
    const Real h = std::tan(3.14159265358979323846 / 12); // tan(15 deg)
    EXPECT_NEAR(ext.y, h, kTol);
    EXPECT_NEAR(ext.x, 1.6 * h, kTol);
}

// ---- materials --------------------------------------------------------------------------

// A hit record at p with normal n and material m.
HitRecord hitAt(const vec3 &p, const vec3 &n, const Material *m = nullptr)
{
    HitRecord rec;
    rec.m_HitPos = p;
    rec.m_Normal = n;
    rec.m_pMaterial = m;
    return rec;
}

TEST(framework_materials, PseudoNormalColourIsHalfNormalPlusHalf)
{
    const Scene scene;
    const RecursiveRayTracer tracer(scene);
    const PseudoNormalColorMaterial m;
    const Ray r(vec3(0, 0, 5), vec3(0, 0, -1));
    // 0.5 * n + 0.5, exactly (halves are exact in binary).
    EXPECT_EQ(m.shade(r, hitAt(vec3(0), vec3(1, 0, 0)), tracer, 0), vec3(1, 0.5, 0.5));
    EXPECT_EQ(m.shade(r, hitAt(vec3(0), vec3(0, -1, 0)), tracer, 0), vec3(0.5, 0, 0.5));
    EXPECT_EQ(m.shade(r, hitAt(vec3(0), vec3(0, 0, 1)), tracer, 0), vec3(0.5, 0.5, 1));
    EXPECT_EQ(m.shade(r, hitAt(vec3(0), vec3(0, 0, -1)), tracer, 0), vec3(0.5, 0.5, 0));
    // (0.6, 0, -0.8) -> (0.8, 0.5, 0.1).
    EXPECT_VEC3_NEAR(vec3(0.8, 0.5, 0.1), m.shade(r, hitAt(vec3(0), vec3(0.6, 0, -0.8)), tracer, 0), kTol);
}

TEST(framework_materials, PseudoTexcoordColourIsUV0Clamped)
{
    const Scene scene;
    const RecursiveRayTracer tracer(scene);
    const PseudoTexcoordColorMaterial m;
    const Ray r(vec3(0, 0, 5), vec3(0, 0, -1));
    HitRecord rec = hitAt(vec3(0), vec3(0, 0, 1));
    rec.m_Texcoord = vec2(0.25, 0.75);
    EXPECT_EQ(m.shade(r, rec, tracer, 0), vec3(0.25, 0.75, 0));
    rec.m_Texcoord = vec2(-0.5, 1.5); // clamped to (0, 1)
    EXPECT_EQ(m.shade(r, rec, tracer, 0), vec3(0, 1, 0));
    rec.m_Texcoord = vec2(3, -2);
    EXPECT_EQ(m.shade(r, rec, tracer, 0), vec3(1, 0, 0));
}

// The Phong set-up used below. The surface point is the origin with normal +z, seen
// from (0,0,5) straight down: v = (0,0,1). The light is at (0,2,2), so
//   l = (0,1,1)/sqrt2, n.l = 1/sqrt2 (45 degrees),
//   r = 2(n.l)n - l = (0,-1,1)/sqrt2, r.v = 1/sqrt2, and with shininess 2: (r.v)^2 = 1/2.
// Material ka = (0.5,0.5,0.5), kd = (0.2,0.4,0.6), ks = (1,0.5,0), light intensity
// (1, 0.5, 2), scene ambient light (0.1, 0.2, 0.3):
//   ambient  = ka * La             = (0.05, 0.1, 0.15)
//   diffuse  = I * kd * (1/sqrt2)  = (0.2, 0.2, 1.2) / sqrt2
//   specular = I * ks * 1/2        = (0.5, 0.125, 0)
struct PhongSetup
{
    Scene scene;
    const PhongMaterial *material;
    Ray view{vec3(0, 0, 5), vec3(0, 0, -1)};
    vec3 ambientOnly{0.05, 0.1, 0.15};
    vec3 lit;

    PhongSetup()
    {
        scene.m_AmbientLight = vec3(0.1, 0.2, 0.3);
        PointLight light;
        light.m_Position = vec3(0, 2, 2);
        light.m_Intensity = vec3(1, 0.5, 2);
        scene.m_Lights.push_back(light);
        material = addMaterial<PhongMaterial>(scene, vec3(0.5), vec3(0.2, 0.4, 0.6), vec3(1, 0.5, 0), 2);
        const Real s = 1 / std::sqrt(Real(2));
        lit = ambientOnly + vec3(0.2, 0.2, 1.2) * s + vec3(0.5, 0.125, 0);
    }

    vec3 shade(const vec3 &normal) const
    {
        const RecursiveRayTracer tracer(scene);
        return material->shade(view, hitAt(vec3(0), normal, material), tracer, 0);
    }
};

TEST(framework_materials, PhongOneLightAt45Degrees)
{
    PhongSetup s;
    EXPECT_VEC3_NEAR(s.lit, s.shade(vec3(0, 0, 1)), 1e-12);
    // (0.05 + 0.2/sqrt2 + 0.5, ...) ~ (0.69142, 0.36642, 1.0)
    EXPECT_NEAR(s.lit.x, 0.691421356, 1e-8);
}

TEST(framework_materials, PhongWithoutLightsIsAmbient)
{
    PhongSetup s;
    s.scene.m_Lights.clear();
    EXPECT_VEC3_NEAR(s.ambientOnly, s.shade(vec3(0, 0, 1)), 1e-12);
}

TEST(framework_materials, PhongLightBelowTheSurfaceAddsNothing)
{
    // Light at (0,2,-2): n.l = -1/sqrt2 < 0.
    PhongSetup s;
    s.scene.m_Lights[0].m_Position = vec3(0, 2, -2);
    EXPECT_VEC3_NEAR(s.ambientOnly, s.shade(vec3(0, 0, 1)), 1e-12);
}

TEST(framework_materials, PhongTwoLightsAdd)
{
    // A second light mirrored to (0,-2,2): n.l is again 1/sqrt2 and r = (0,1,1)/sqrt2
    // gives r.v = 1/sqrt2, so it adds the same diffuse + specular again.
    PhongSetup s;
    PointLight second = s.scene.m_Lights[0];
    second.m_Position = vec3(0, -2, 2);
    s.scene.m_Lights.push_back(second);
    EXPECT_VEC3_NEAR(s.ambientOnly + 2.0 * (s.lit - s.ambientOnly), s.shade(vec3(0, 0, 1)), 1e-12);
}

TEST(framework_materials, PhongSphereOccluderCastsAShadow)
{
    // A small sphere on the segment from the point to the light, centred at (0,1,1).
    PhongSetup s;
    addSphere(s.scene, vec3(0, 1, 1), 0.25, s.material);
    EXPECT_VEC3_NEAR(s.ambientOnly, s.shade(vec3(0, 0, 1)), 1e-12);
}

TEST(framework_materials, PhongTriangleOccluderCastsAShadow)
{
    // A flat triangle in the plane z = 1 around (0,1,1), where the segment crosses it.
    PhongSetup s;
    s.scene.m_Objects.push_back(std::make_unique<Triangle>(vec3(-1, 0, 1), vec3(1, 0, 1), vec3(0, 2, 1), s.material));
    EXPECT_VEC3_NEAR(s.ambientOnly, s.shade(vec3(0, 0, 1)), 1e-12);
}

TEST(framework_materials, PhongObjectsOffTheSegmentDoNotShadow)
{
    PhongSetup s;
    addSphere(s.scene, vec3(0, 4, 4), 0.5, s.material); // beyond the light, on the same line
    addSphere(s.scene, vec3(3, 1, 1), 0.5, s.material); // beside the segment
    addSphere(s.scene, vec3(0, 0, -2), 1, s.material);  // under the surface point
    EXPECT_VEC3_NEAR(s.lit, s.shade(vec3(0, 0, 1)), 1e-12);
}

TEST(framework_materials, PhongBackFacingNormalIsFlippedToTheViewer)
{
    // The record's normal (0,0,-1) faces away from the viewer at +z; the material lights
    // the side that faces the viewer, i.e. uses (0,0,1): same colour as the front case.
    PhongSetup s;
    EXPECT_VEC3_NEAR(s.lit, s.shade(vec3(0, 0, -1)), 1e-12);
}

TEST(framework_materials, TexturedPhongMultipliesTheDiffuseByTheTexture)
{
    // A 1x1 texture of (0.5, 1, 0.25): kd becomes (0.1, 0.4, 0.15); with no specular and
    // no ambient the colour is I * kd * (1/sqrt2).
    PhongSetup s;
    auto texture = std::make_shared<Texture>(1, 1, std::vector<vec3>{vec3(0.5, 1, 0.25)});
    const auto *m = addMaterial<TexturedPhongMaterial>(s.scene, vec3(0), vec3(0.2, 0.4, 0.6), vec3(0), 2, texture);
    const RecursiveRayTracer tracer(s.scene);
    const vec3 c = m->shade(s.view, hitAt(vec3(0), vec3(0, 0, 1), m), tracer, 0);
    EXPECT_VEC3_NEAR(vec3(0.1, 0.2, 0.3) / std::sqrt(Real(2)), c, 1e-12);
}

// The mirror set-up: a ray from (-1,0,1) along (1,0,-1) hits the origin (normal +z) and
// is reflected along (1,0,1), towards a sphere of constant colour (0.8, 0.6, 0.4)
// centred at (2,0,2).
struct MirrorSetup
{
    Scene scene;
    const MirrorMaterial *mirror;
    Ray incoming{vec3(-1, 0, 1), vec3(1, 0, -1)};

    MirrorSetup()
    {
        scene.m_Background = vec3(0.3, 0.3, 0.3);
        mirror = addMaterial<MirrorMaterial>(scene, vec3(0.5, 0.25, 1));
        addSphere(scene, vec3(2, 0, 2), 0.5, addMaterial<ConstantMaterial>(scene, vec3(0.8, 0.6, 0.4)));
    }

    vec3 shade(int depth) const
    {
        const RecursiveRayTracer tracer(scene);
        return mirror->shade(incoming, hitAt(vec3(0), vec3(0, 0, 1), mirror), tracer, depth);
    }
};

TEST(framework_materials, MirrorReflectsWithItsReflectance)
{
    // reflectance * colour seen = (0.5, 0.25, 1) * (0.8, 0.6, 0.4) = (0.4, 0.15, 0.4).
    MirrorSetup s;
    EXPECT_VEC3_NEAR(vec3(0.4, 0.15, 0.4), s.shade(0), 1e-12);
    // Reflected away from the sphere (coming in along (-1,0,-1), leaving along (-1,0,1)):
    // the background (0.3,0.3,0.3) times the reflectance.
    const RecursiveRayTracer tracer(s.scene);
    const vec3 c =
        s.mirror->shade(Ray(vec3(1, 0, 1), vec3(-1, 0, -1)), hitAt(vec3(0), vec3(0, 0, 1), s.mirror), tracer, 0);
    EXPECT_VEC3_NEAR(vec3(0.15, 0.075, 0.3), c, 1e-12);
}

TEST(framework_materials, MirrorRespectsMaxDepth)
{
    // The reflected ray has depth + 1; past m_MaxDepth traceRec returns black (not the
    // background, not the sphere).
    MirrorSetup s;
    s.scene.m_MaxDepth = 3;
    EXPECT_VEC3_NEAR(vec3(0.4, 0.15, 0.4), s.shade(2), 1e-12); // reflected ray at depth 3: fine
    EXPECT_EQ(s.shade(3), vec3(0));                            // reflected ray at depth 4
    s.scene.m_MaxDepth = 0;
    EXPECT_EQ(s.shade(0), vec3(0));
}

TEST(framework_materials, MirrorSphereFromInsideEndsAtMaxDepth)
{
    // Inside a mirror sphere every reflected ray hits the sphere again: the recursion ends
    // only at max_depth, where black comes back, so the whole path is black.
    Scene scene;
    scene.m_Background = vec3(1);
    scene.m_MaxDepth = 6;
    addSphere(scene, vec3(0), 1, addMaterial<MirrorMaterial>(scene, vec3(0.9)));
    const RecursiveRayTracer tracer(scene);
    EXPECT_EQ(tracer.traceRec(Ray(vec3(0), vec3(0.3, 0.4, 0.5)), 0), vec3(0));
}

// ---- RecursiveRayTracer -------------------------------------------------------------------

TEST(framework_RecursiveRayTracer, NearestObjectWinsWhateverTheOrder)
{
    // Along -z from z = 5: a red sphere at z = -3 (entry t = 7) and a green one at z = 0
    // (entry t = 4); the green one is nearer, in either order of m_Objects.
    for (int order = 0; order < 2; order++) {
        Scene scene;
        const auto *red = addMaterial<ConstantMaterial>(scene, vec3(1, 0, 0));
        const auto *green = addMaterial<ConstantMaterial>(scene, vec3(0, 1, 0));
        if (order == 0) {
            addSphere(scene, vec3(0, 0, -3), 1, red);
            addSphere(scene, vec3(0, 0, 0), 1, green);
        } else {
            addSphere(scene, vec3(0, 0, 0), 1, green);
            addSphere(scene, vec3(0, 0, -3), 1, red);
        }
        const RecursiveRayTracer tracer(scene);
        EXPECT_EQ(tracer.traceRec(Ray(vec3(0, 0, 5), vec3(0, 0, -1)), 0), vec3(0, 1, 0)) << order;
    }
}

TEST(framework_RecursiveRayTracer, MissGivesTheBackgroundAndDepthPastMaxGivesBlack)
{
    Scene scene;
    scene.m_Background = vec3(0.1, 0.2, 0.3);
    scene.m_MaxDepth = 2;
    const RecursiveRayTracer tracer(scene);
    const Ray r(vec3(0), vec3(0, 0, -1));
    EXPECT_EQ(tracer.traceRec(r, 0), vec3(0.1, 0.2, 0.3));
    EXPECT_EQ(tracer.traceRec(r, 2), vec3(0.1, 0.2, 0.3));
    EXPECT_EQ(tracer.traceRec(r, 3), vec3(0));
}

TEST(framework_RecursiveRayTracer, ObjectWithoutMaterialShowsItsNormal)
{
    // No material: the pseudo normal colour. Front of a sphere seen along -z: (0.5,0.5,1).
    Scene scene;
    addSphere(scene, vec3(0), 1, nullptr);
    const RecursiveRayTracer tracer(scene);
    EXPECT_VEC3_NEAR(vec3(0.5, 0.5, 1), tracer.traceRec(Ray(vec3(0, 0, 5), vec3(0, 0, -1)), 0), kTol);
}

TEST(framework_RecursiveRayTracer, InShadowStopsAtTheLight)
{
    Scene scene;
    addSphere(scene, vec3(0, 0, 5), 1, nullptr);
    const RecursiveRayTracer tracer(scene);
    EXPECT_TRUE(tracer.inShadow(vec3(0), vec3(0, 0, 10)));  // sphere between
    EXPECT_FALSE(tracer.inShadow(vec3(0), vec3(0, 0, 3)));  // light before the sphere
    EXPECT_FALSE(tracer.inShadow(vec3(0), vec3(0, 10, 0))); // other direction
}

// ---- Texture ----------------------------------------------------------------------------

// 2 x 2 texels, row 0 at the top:   red   green
//                                   blue  white
// Texel (x, y) has its centre at u = (x + 0.5) / 2, v = 1 - (y + 0.5) / 2.
Texture fourColours() { return Texture(2, 2, {vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1), vec3(1, 1, 1)}); }

TEST(framework_Texture, TexelCentresReturnTheTexel)
{
    const Texture t = fourColours();
    EXPECT_EQ(t.width(), 2);
    EXPECT_EQ(t.height(), 2);
    EXPECT_VEC3_NEAR(vec3(1, 0, 0), t.sample(vec2(0.25, 0.75)), kTol); // top-left
    EXPECT_VEC3_NEAR(vec3(0, 1, 0), t.sample(vec2(0.75, 0.75)), kTol); // top-right
    EXPECT_VEC3_NEAR(vec3(0, 0, 1), t.sample(vec2(0.25, 0.25)), kTol); // bottom-left
    EXPECT_VEC3_NEAR(vec3(1, 1, 1), t.sample(vec2(0.75, 0.25)), kTol); // bottom-right
}

TEST(framework_Texture, VOneIsTheTopRow)
{
    // A column of four rows: row y has grey level y/3 (row 0, the top, is black).
    // Row centres: v = 1 - (y + 0.5)/4 = 0.875, 0.625, 0.375, 0.125.
    const Texture t(1, 4, {vec3(0), vec3(1.0 / 3), vec3(2.0 / 3), vec3(1)});
    EXPECT_VEC3_NEAR(vec3(0), t.sample(vec2(0.5, 0.875)), kTol);
    EXPECT_VEC3_NEAR(vec3(1.0 / 3), t.sample(vec2(0.5, 0.625)), kTol);
    EXPECT_VEC3_NEAR(vec3(2.0 / 3), t.sample(vec2(0.5, 0.375)), kTol);
    EXPECT_VEC3_NEAR(vec3(1), t.sample(vec2(0.5, 0.125)), kTol);
}

TEST(framework_Texture, BilinearBetweenTexelCentres)
{
    const Texture t = fourColours();
    // Halfway between red and green (u = 0.5 on the top row): (0.5, 0.5, 0).
    EXPECT_VEC3_NEAR(vec3(0.5, 0.5, 0), t.sample(vec2(0.5, 0.75)), kTol);
    // Halfway between red and blue (v = 0.5 on the left column): (0.5, 0, 0.5).
    EXPECT_VEC3_NEAR(vec3(0.5, 0, 0.5), t.sample(vec2(0.25, 0.5)), kTol);
    // The middle: the average of all four, (0.5, 0.5, 0.5).
    EXPECT_VEC3_NEAR(vec3(0.5, 0.5, 0.5), t.sample(vec2(0.5, 0.5)), kTol);
    // A quarter of the way from red to green: u = 0.25 + 0.125: (0.75, 0.25, 0).
    EXPECT_VEC3_NEAR(vec3(0.75, 0.25, 0), t.sample(vec2(0.375, 0.75)), kTol);
}

TEST(framework_Texture, RepeatsOutsideTheUnitSquare)
{
    const Texture t = fourColours();
    // Whole-number shifts of (u, v) give the same texel.
    EXPECT_VEC3_NEAR(vec3(1, 0, 0), t.sample(vec2(1.25, 0.75)), kTol);
    EXPECT_VEC3_NEAR(vec3(1, 0, 0), t.sample(vec2(-0.75, 2.75)), kTol);
    EXPECT_VEC3_NEAR(vec3(1, 1, 1), t.sample(vec2(-1.25, -0.75)), kTol);
    // At the edge u = 0 the lookup blends the left column with the right one it wraps to
    // (no clamping): on the top row, halfway between red and green.
    EXPECT_VEC3_NEAR(vec3(0.5, 0.5, 0), t.sample(vec2(0, 0.75)), kTol);
    EXPECT_VEC3_NEAR(vec3(0.5, 0.5, 0), t.sample(vec2(1, 0.75)), kTol);
    // Likewise at v = 1 / v = 0 on the left column: halfway between red and blue.
    EXPECT_VEC3_NEAR(vec3(0.5, 0, 0.5), t.sample(vec2(0.25, 1)), kTol);
    EXPECT_VEC3_NEAR(vec3(0.5, 0, 0.5), t.sample(vec2(0.25, 0)), kTol);
}

TEST(framework_Texture, NonFiniteCoordinatesGiveBlack)
{
    const Texture t = fourColours();
    EXPECT_EQ(t.sample(vec2(kNaN, 0.5)), vec3(0));
    EXPECT_EQ(t.sample(vec2(0.5, kInf)), vec3(0));
}

TEST(framework_Texture, LoadsAPngWrittenByWritePng)
{
    // 2x1 image: (1, 0, 0.2) and (0, 1, 1) -> bytes (255, 0, 51) and (0, 255, 255)
    // (0.2 * 255 = 51); loading gives byte / 255 back.
    TempDir dir;
    Image img(2, 1);
    img.at(0, 0) = vec3(1, 0, 0.2);
    img.at(1, 0) = vec3(0, 1, 1);
    const std::string path = platform::pathToUtf8(dir.path() / "tex.png");
    writePng(path, img);
    const Texture t = Texture::load(path);
    ASSERT_EQ(t.width(), 2);
    ASSERT_EQ(t.height(), 1);
    EXPECT_VEC3_NEAR(vec3(1, 0, 51.0 / 255), t.sample(vec2(0.25, 0.5)), kTol);
    EXPECT_VEC3_NEAR(vec3(0, 1, 1), t.sample(vec2(0.75, 0.5)), kTol);
}

TEST(framework_Texture, LoadingAMissingFileThrowsInputError)
{
    TempDir dir;
    const std::string path = platform::pathToUtf8(dir.path() / "missing.png");
    try {
        Texture::load(path);
        FAIL() << "expected an InputError";
    } catch (const InputError &e) {
        EXPECT_NE(std::string(e.what()).find("missing.png"), std::string::npos) << e.what();
    }
}

// ---- Renderer ---------------------------------------------------------------------------

// A small scene with everything that costs per-pixel work: Phong spheres with shadows, a
// mirror triangle, several samples per pixel, and an image size that is not a multiple
// of the 16-pixel tiles.
void buildBusyScene(Scene &scene)
{
    scene.m_Image.m_Width = 37;
    scene.m_Image.m_Height = 29;
    scene.m_Image.m_SamplesPerPixel = 3; // not a square: the golden-ratio pattern
    scene.m_Camera.setup(vec3(0, 0.5, 4), vec3(0), vec3(0, 1, 0), 40, 37.0 / 29);
    scene.m_Background = vec3(0.05, 0.1, 0.2);
    const auto *red = addMaterial<PhongMaterial>(scene, vec3(0.1), vec3(0.8, 0.2, 0.2), vec3(0.5), 20);
    const auto *blue = addMaterial<PhongMaterial>(scene, vec3(0.1), vec3(0.2, 0.2, 0.8), vec3(0.5), 50);
    addSphere(scene, vec3(-0.5, 0, 0), 0.5, red);
    addSphere(scene, vec3(0.6, 0.2, -0.5), 0.6, blue);
    scene.m_Objects.push_back(std::make_unique<Triangle>(vec3(-3, -0.5, 2), vec3(3, -0.5, 2), vec3(0, -0.5, -4),
                                                         addMaterial<MirrorMaterial>(scene, vec3(0.7))));
    scene.m_Lights.push_back(PointLight{});
    PointLight second;
    second.m_Position = vec3(-3, 2, 1);
    second.m_Intensity = vec3(0.4, 0.4, 0.3);
    scene.m_Lights.push_back(second);
}

TEST(framework_Renderer, ImageIsTheSameForAnyNumberOfThreads)
{
    Scene scene;
    buildBusyScene(scene);
    std::vector<Image> images;
    for (int threads : {1, 2, 3}) {
        RenderOptions options;
        options.m_Threads = threads;
        options.m_ShowProgress = false;
        images.push_back(render(scene, options));
    }
    ASSERT_EQ(images[0].m_Width, 37);
    ASSERT_EQ(images[0].m_Height, 29);
    const std::vector<unsigned char> one = images[0].toRgb8();
    ASSERT_EQ(one.size(), 37u * 29u * 3u);
    // The picture is not trivial: several distinct byte values appear.
    EXPECT_GT(std::set<unsigned char>(one.begin(), one.end()).size(), 10u);
    for (size_t i = 1; i < images.size(); i++) {
        EXPECT_EQ(images[i].toRgb8(), one) << i + 1 << " threads";
        // Bit-identical in linear floating point too, not just after rounding to bytes.
        ASSERT_EQ(images[i].m_Pixels.size(), images[0].m_Pixels.size());
        size_t differing = 0;
        for (size_t p = 0; p < images[0].m_Pixels.size(); p++)
            if (images[i].m_Pixels[p] != images[0].m_Pixels[p])
                differing++;
        EXPECT_EQ(differing, 0u) << i + 1 << " threads";
    }
}

TEST(framework_Renderer, CentrePixelOfAPseudoNormalSphere)
{
    // Camera at (0,0,3) looking down -z at a sphere of radius 1 at the origin. With an
    // odd size (33 x 33) the centre pixel (16,16) is sampled at (16.5/33, 16.5/33) =
    // (0.5, 0.5): the ray along -z, hitting (0,0,1) where n = (0,0,1): colour
    // 0.5*(0,0,1) + 0.5 = (0.5, 0.5, 1).
    Scene scene;
    scene.m_Image.m_Width = scene.m_Image.m_Height = 33;
    scene.m_Camera.setup(vec3(0, 0, 3), vec3(0), vec3(0, 1, 0), 60, 1);
    addSphere(scene, vec3(0), 1, addMaterial<PseudoNormalColorMaterial>(scene));
    RenderOptions options;
    options.m_ShowProgress = false;
    const Image img = render(scene, options);
    EXPECT_VEC3_NEAR(vec3(0.5, 0.5, 1), img.at(16, 16), 1.0 / 255);
    EXPECT_EQ(img.toRgb8()[3 * (16 * 33 + 16) + 2], 255); // blue: 1 -> 255
    // The corner rays (tan(30 deg)*sqrt2 ~ 0.82 off axis) pass the sphere, whose angular
    // radius from distance 3 is asin(1/3) ~ 19.5 deg: background black.
    EXPECT_EQ(img.at(0, 0), vec3(0));
    EXPECT_EQ(img.at(32, 32), vec3(0));
    // Above the centre the normal tilts up (+y, greener); to the right it tilts +x.
    EXPECT_GT(img.at(16, 10).y, 0.5);
    EXPECT_GT(img.at(22, 16).x, 0.5);
}

TEST(framework_Renderer, CropRendersOnlyItsRectangleTheRestBlack)
{
    // The busy scene has no black pixel of its own (its background is not black), so a
    // black pixel outside the crop is one left unrendered; inside the crop (5, 3)..(20, 11),
    // both corners included, every pixel is the full render's, bit for bit.
    Scene scene;
    buildBusyScene(scene);
    RenderOptions options;
    options.m_ShowProgress = false;
    const Image full = render(scene, options);
    options.m_Crop = PixelRect{{5, 3}, {20, 11}};
    const Image cropped = render(scene, options);
    ASSERT_EQ(cropped.m_Width, full.m_Width);
    ASSERT_EQ(cropped.m_Height, full.m_Height);
    int inside = 0;
    for (int y = 0; y < full.m_Height; y++)
        for (int x = 0; x < full.m_Width; x++) {
            ASSERT_NE(full.at(x, y), vec3(0)) << x << ", " << y;
            const bool in = x >= 5 && x <= 20 && y >= 3 && y <= 11;
            inside += in;
            EXPECT_EQ(cropped.at(x, y), in ? full.at(x, y) : vec3(0)) << x << ", " << y;
        }
    EXPECT_EQ(inside, 16 * 9);
}

TEST(framework_Renderer, PixelCentreRayIsTheOneSampleRay)
{
    // With 1 sample per pixel the render follows the ray through the pixel's centre:
    // pixel (16, 16) of 33 x 33 is image point (16.5/33, 16.5/33) = (0.5, 0.5), the ray
    // from the camera towards its target.
    Scene scene;
    scene.m_Image.m_Width = scene.m_Image.m_Height = 33;
    scene.m_Camera.setup(vec3(0, 0, 3), vec3(0), vec3(0, 1, 0), 60, 1);
    const Ray r = pixelCentreRay(scene, 16, 16);
    EXPECT_VEC3_NEAR(vec3(0, 0, 3), r.m_Origin, 1e-12);
    EXPECT_VEC3_NEAR(vec3(0, 0, -1), glm::normalize(r.m_Direction), 1e-12);
}

// A material that returns a NaN, an infinity and one finite channel.
class BrokenMaterial : public Material
{
public:
    vec3 shade(const Ray &, const HitRecord &, const RecursiveRayTracer &, int) const override
    {
        return vec3(std::numeric_limits<Real>::quiet_NaN(), std::numeric_limits<Real>::infinity(), 0.25);
    }
};

TEST(framework_Renderer, NonFinitePixelsAreMagentaAndListed)
{
    // The sphere fills the whole view (camera inside it): every pixel sees the broken
    // material, whose colour has a NaN and an infinity. No such pixel may come out black
    // (it would hide the mistake): each is magenta (1, 0, 1), and the report lists all
    // 8 x 6 = 48 of them row by row from the top left, (0, 0), (1, 0), ..., (7, 5).
    Scene scene;
    scene.m_Image.m_Width = 8;
    scene.m_Image.m_Height = 6;
    scene.m_Image.m_SamplesPerPixel = 4;
    scene.m_Camera.setup(vec3(0, 0, 0.5), vec3(0), vec3(0, 1, 0), 60, 8.0 / 6);
    addSphere(scene, vec3(0), 10, addMaterial<BrokenMaterial>(scene));
    RenderOptions options;
    options.m_Threads = 2;
    options.m_ShowProgress = false;
    RenderReport report;
    const Image img = render(scene, options, &report);
    for (int y = 0; y < 6; y++)
        for (int x = 0; x < 8; x++)
            EXPECT_EQ(img.at(x, y), vec3(1, 0, 1)) << x << "," << y;
    const std::vector<unsigned char> rgb = img.toRgb8();
    EXPECT_EQ(rgb[0], 255);
    EXPECT_EQ(rgb[1], 0);
    EXPECT_EQ(rgb[2], 255);
    ASSERT_EQ(report.m_NotFinite.size(), 48u);
    for (size_t i = 0; i < report.m_NotFinite.size(); i++) {
        EXPECT_EQ(report.m_NotFinite[i].m_X, int(i % 8)) << i;
        EXPECT_EQ(report.m_NotFinite[i].m_Y, int(i / 8)) << i;
    }
}

// A finite scene reports no pixel: the busy scene (spheres, a mirror, two lights).
TEST(framework_Renderer, FiniteScenesReportNoPixel)
{
    Scene scene;
    buildBusyScene(scene);
    RenderOptions options;
    options.m_ShowProgress = false;
    RenderReport report;
    render(scene, options, &report);
    EXPECT_TRUE(report.m_NotFinite.empty()) << report.m_NotFinite.size() << " pixels";
}

TEST(framework_Renderer, TinyImagesRender)
{
    // 1 x 1 and a 1-pixel-high strip: fewer tiles than threads.
    Scene scene;
    scene.m_Background = vec3(0.25, 0.5, 0.75);
    scene.m_Image.m_Width = scene.m_Image.m_Height = 1;
    RenderOptions options;
    options.m_Threads = 4;
    options.m_ShowProgress = false;
    Image img = render(scene, options);
    ASSERT_EQ(img.m_Pixels.size(), 1u);
    EXPECT_EQ(img.at(0, 0), vec3(0.25, 0.5, 0.75));
    scene.m_Image.m_Width = 40;
    img = render(scene, options);
    ASSERT_EQ(img.m_Pixels.size(), 40u);
    EXPECT_EQ(img.at(39, 0), vec3(0.25, 0.5, 0.75));
}

// ---- Image ------------------------------------------------------------------------------

TEST(framework_Image, ToRgb8ClampsAndRounds)
{
    // Each channel: clamp to [0,1], times 255, round to nearest (halves away from zero).
    Image img(3, 2);
    img.at(0, 0) = vec3(-0.5, 0, 1);                            // -> 0, 0, 255
    img.at(1, 0) = vec3(2, kNaN, 0.5);                          // -> 255, 0 (NaN), 128 (127.5 rounds up)
    img.at(2, 0) = vec3(kInf, -kInf, 0.2);                      // -> 255, 0, 51 (0.2*255 = 51)
    img.at(0, 1) = vec3(0.0019, 0.002, 0.999);                  // 0.4845 -> 0, 0.51 -> 1, 254.745 -> 255
    img.at(1, 1) = vec3(100.0 / 255, 100.4 / 255, 100.6 / 255); // -> 100, 100, 101
    img.at(2, 1) = vec3(1.0 / 255, 254.0 / 255, 0.998);         // -> 1, 254, 254 (254.49)
    const std::vector<unsigned char> expected = {
        0, 0, 255, 255, 0,   128, 255, 0,   51,  // row 0 (the top), left to right
        0, 1, 255, 100, 100, 101, 1,   254, 254, // row 1
    };
    EXPECT_EQ(img.toRgb8(), expected);
}

TEST(framework_Image, PixelsAreRowMajorFromTheTop)
{
    Image img(2, 3);
    EXPECT_EQ(img.m_Pixels.size(), 6u);
    img.at(1, 2) = vec3(1); // last pixel
    EXPECT_EQ(img.m_Pixels[5], vec3(1));
    img.at(0, 1) = vec3(0.5);
    EXPECT_EQ(img.m_Pixels[2], vec3(0.5));
}

TEST(framework_Image, WritePngIntoAMissingFolderThrowsAndLeavesNothing)
{
    TempDir dir;
    const fs::path missing = dir.path() / "no_such_folder";
    const fs::path path = missing / "out.png";
    Image img(4, 4);
    EXPECT_THROW(writePng(platform::pathToUtf8(path), img), std::runtime_error);
    EXPECT_FALSE(fs::exists(path));
    EXPECT_FALSE(fs::exists(missing)); // not created on the way
    EXPECT_TRUE(dir.entries().empty());
}

TEST(framework_Image, WritePngOverAFolderThrowsAndLeavesNoTemporaryFile)
{
    // The target is an existing folder: the temporary file can be written but not
    // renamed over it. The error must remove the temporary file again.
    TempDir dir;
    fs::create_directory(dir.path() / "out.png");
    Image img(4, 4);
    EXPECT_THROW(writePng(platform::pathToUtf8(dir.path() / "out.png"), img), std::runtime_error);
    EXPECT_EQ(dir.entries(), std::set<std::string>{"out.png"});
    EXPECT_TRUE(fs::is_directory(dir.path() / "out.png"));
}

TEST(framework_Image, WritePngLeavesOnlyTheFile)
{
    TempDir dir;
    Image img(3, 2);
    img.at(2, 1) = vec3(1, 0.5, 0);
    const fs::path path = dir.path() / "picture.png";
    writePng(platform::pathToUtf8(path), img);
    // Exactly the PNG, no temporary file beside it.
    EXPECT_EQ(dir.entries(), std::set<std::string>{"picture.png"});
    // It is a PNG of the right size and content (read back through Texture::load:
    // 0.5 -> byte 128 -> 128/255).
    const Texture back = Texture::load(platform::pathToUtf8(path));
    EXPECT_EQ(back.width(), 3);
    EXPECT_EQ(back.height(), 2);
    // The bottom-right texel's centre: u = 2.5/3, v = 1 - 1.5/2 = 0.25.
    EXPECT_VEC3_NEAR(vec3(1, 128.0 / 255, 0), back.sample(vec2(2.5 / 3, 0.25)), 1e-9);

    // Writing again replaces the file, still without leftovers.
    Image black(5, 1);
    writePng(platform::pathToUtf8(path), black);
    EXPECT_EQ(dir.entries(), std::set<std::string>{"picture.png"});
    EXPECT_EQ(Texture::load(platform::pathToUtf8(path)).width(), 5);
}

} // namespace
