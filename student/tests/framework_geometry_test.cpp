// Tests of the framework's geometry: the ray-triangle test (TriangleIntersection.h),
// flat Triangle objects (Triangle.cpp) and spheres (Sphere.cpp).
//
// These are framework tests: they pass with the skeleton as well as with the solution,
// so they never rely on what the assignment adds (normal/texcoord interpolation,
// TriangleMesh, smooth normals). Every expected value is worked out by hand in the
// comment beside it.

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <cmath>
#include <limits>

#include "geometry/Sphere.h"
#include "geometry/Triangle.h"
#include "geometry/TriangleIntersection.h"
#include "material/DebugMaterials.h"

namespace {

constexpr Real kInf = std::numeric_limits<Real>::infinity();
constexpr Real kTol = 1e-12;

// The unit right triangle in the z = 0 plane used throughout:
//   v0 = (0,0,0), v1 = (1,0,0), v2 = (0,1,0).
// A point (x, y, 0) of its plane is alpha*v0 + beta*v1 + gamma*v2 with
// beta = x, gamma = y, alpha = 1 - x - y; it is inside when all three are in [0, 1].
const vec3 kV0(0, 0, 0), kV1(1, 0, 0), kV2(0, 1, 0);

// A ray straight down (-z) from height 1 onto the point (x, y, 0): it reaches the
// plane at t = 1.
Ray downOnto(Real x, Real y) { return Ray(vec3(x, y, 1), vec3(0, 0, -1)); }

bool hitsUnitTriangle(const Ray &r, Real tmin = 0, Real tmax = kInf)
{
    TriangleIntersection isect;
    return intersectTriangle(r, kV0, kV1, kV2, tmin, tmax, isect);
}

// ---- intersectTriangle ----------------------------------------------------------------

TEST(framework_intersectTriangle, HitInsideGivesKnownBarycentricsAndT)
{
    // Onto (0.25, 0.5, 0): beta = x = 0.25, gamma = y = 0.5, alpha = 1 - 0.75 = 0.25;
    // from z = 1 along (0,0,-1) the plane is reached at t = 1.
    TriangleIntersection isect;
    ASSERT_TRUE(intersectTriangle(downOnto(0.25, 0.5), kV0, kV1, kV2, 0, kInf, isect));
    EXPECT_NEAR(isect.m_ParamT, 1.0, kTol);
    EXPECT_NEAR(isect.m_Alpha, 0.25, kTol);
    EXPECT_NEAR(isect.m_Beta, 0.25, kTol);
    EXPECT_NEAR(isect.m_Gamma, 0.5, kTol);
}

TEST(framework_intersectTriangle, BarycentricsReproduceTheHitPoint)
{
    // A slanted triangle and an oblique ray. The ray aims at
    // p = 0.2*v0 + 0.3*v1 + 0.5*v2 from o = p + (1, 2, 3), with direction -(1, 2, 3)/2,
    // so it reaches p at t = 2 (t is in units of the unnormalised direction).
    const vec3 v0(1, 0, 0), v1(0, 2, 0), v2(0, 0, 3);
    const vec3 p = 0.2 * v0 + 0.3 * v1 + 0.5 * v2; // (0.2, 0.6, 1.5)
    const Ray r(p + vec3(1, 2, 3), -vec3(1, 2, 3) / Real(2));
    TriangleIntersection isect;
    ASSERT_TRUE(intersectTriangle(r, v0, v1, v2, 0, kInf, isect));
    EXPECT_NEAR(isect.m_ParamT, 2.0, kTol);
    EXPECT_NEAR(isect.m_Alpha, 0.2, kTol);
    EXPECT_NEAR(isect.m_Beta, 0.3, kTol);
    EXPECT_NEAR(isect.m_Gamma, 0.5, kTol);
    EXPECT_NEAR(isect.m_Alpha + isect.m_Beta + isect.m_Gamma, 1.0, kTol);
    EXPECT_VEC3_NEAR(p, r.at(isect.m_ParamT), kTol);
}

TEST(framework_intersectTriangle, TIsInUnitsOfTheUnnormalisedDirection)
{
    // Same target as above but the direction has length 4: the plane is 1 away, t = 1/4.
    TriangleIntersection isect;
    const Ray r(vec3(0.25, 0.5, 1), vec3(0, 0, -4));
    ASSERT_TRUE(intersectTriangle(r, kV0, kV1, kV2, 0, kInf, isect));
    EXPECT_NEAR(isect.m_ParamT, 0.25, kTol);
}

TEST(framework_intersectTriangle, BothFacesAreHit)
{
    // The front (counter-clockwise) face looks towards +z. From below (z = -1, going +z)
    // the ray sees the back face; it is still a hit, at the same t and barycentrics.
    TriangleIntersection front, back;
    ASSERT_TRUE(intersectTriangle(downOnto(0.25, 0.5), kV0, kV1, kV2, 0, kInf, front));
    ASSERT_TRUE(intersectTriangle(Ray(vec3(0.25, 0.5, -1), vec3(0, 0, 1)), kV0, kV1, kV2, 0, kInf, back));
    EXPECT_NEAR(back.m_ParamT, 1.0, kTol);
    EXPECT_NEAR(back.m_Alpha, front.m_Alpha, kTol);
    EXPECT_NEAR(back.m_Beta, front.m_Beta, kTol);
    EXPECT_NEAR(back.m_Gamma, front.m_Gamma, kTol);
    // Reversing the vertex order (v0, v2, v1) flips the front face: still a hit,
    // with beta and gamma swapped (v1 and v2 swapped places).
    TriangleIntersection flipped;
    ASSERT_TRUE(intersectTriangle(downOnto(0.25, 0.5), kV0, kV2, kV1, 0, kInf, flipped));
    EXPECT_NEAR(flipped.m_Beta, 0.5, kTol);
    EXPECT_NEAR(flipped.m_Gamma, 0.25, kTol);
}

TEST(framework_intersectTriangle, ParallelRaysMiss)
{
    // Direction (1,0,0) lies in the plane z = 0: the determinant is 0.
    EXPECT_FALSE(hitsUnitTriangle(Ray(vec3(-1, 0.25, 1), vec3(1, 0, 0)))); // above the plane
    EXPECT_FALSE(hitsUnitTriangle(Ray(vec3(-1, 0.25, 0), vec3(1, 0, 0)))); // inside the plane
    EXPECT_FALSE(hitsUnitTriangle(Ray(vec3(-1, -1, 0), vec3(1, 1, 0))));   // along the diagonal
}

TEST(framework_intersectTriangle, ZeroAreaTrianglesMiss)
{
    TriangleIntersection isect;
    // Three collinear points on the x axis; the ray goes through (0.5, 0, 0), which is on
    // the "triangle" (a segment), but a triangle without area never counts as hit.
    EXPECT_FALSE(intersectTriangle(downOnto(0.5, 0), vec3(0, 0, 0), vec3(1, 0, 0), vec3(2, 0, 0), 0, kInf, isect));
    // Two equal vertices.
    EXPECT_FALSE(intersectTriangle(downOnto(0.5, 0), vec3(0, 0, 0), vec3(1, 0, 0), vec3(1, 0, 0), 0, kInf, isect));
    // All three equal, the ray through that point.
    EXPECT_FALSE(intersectTriangle(downOnto(0, 0), vec3(0), vec3(0), vec3(0), 0, kInf, isect));
}

TEST(framework_intersectTriangle, EdgesAndVerticesAreHit)
{
    // On the boundary one barycentric is exactly 0 (or beta + gamma exactly 1);
    // the boundary belongs to the triangle (each coordinate in [0, 1]).
    TriangleIntersection isect;
    // Midpoint of edge v1-v2, (0.5, 0.5): beta = gamma = 0.5, alpha = 0.
    ASSERT_TRUE(intersectTriangle(downOnto(0.5, 0.5), kV0, kV1, kV2, 0, kInf, isect));
    EXPECT_NEAR(isect.m_Alpha, 0.0, kTol);
    EXPECT_NEAR(isect.m_Beta, 0.5, kTol);
    EXPECT_NEAR(isect.m_Gamma, 0.5, kTol);
    // Midpoint of edge v0-v1, (0.5, 0): gamma = 0.
    ASSERT_TRUE(intersectTriangle(downOnto(0.5, 0), kV0, kV1, kV2, 0, kInf, isect));
    EXPECT_NEAR(isect.m_Gamma, 0.0, kTol);
    // Midpoint of edge v0-v2, (0, 0.5): beta = 0.
    ASSERT_TRUE(intersectTriangle(downOnto(0, 0.5), kV0, kV1, kV2, 0, kInf, isect));
    EXPECT_NEAR(isect.m_Beta, 0.0, kTol);
    // The three vertices: all weight on one of them.
    ASSERT_TRUE(intersectTriangle(downOnto(0, 0), kV0, kV1, kV2, 0, kInf, isect));
    EXPECT_NEAR(isect.m_Alpha, 1.0, kTol);
    ASSERT_TRUE(intersectTriangle(downOnto(1, 0), kV0, kV1, kV2, 0, kInf, isect));
    EXPECT_NEAR(isect.m_Beta, 1.0, kTol);
    ASSERT_TRUE(intersectTriangle(downOnto(0, 1), kV0, kV1, kV2, 0, kInf, isect));
    EXPECT_NEAR(isect.m_Gamma, 1.0, kTol);
}

TEST(framework_intersectTriangle, JustOutsideMisses)
{
    const Real e = 1e-9;
    EXPECT_FALSE(hitsUnitTriangle(downOnto(0.5 + e, 0.5))); // beta + gamma = 1 + e > 1
    EXPECT_FALSE(hitsUnitTriangle(downOnto(0.5, 0.5 + e))); // beta + gamma = 1 + e > 1
    EXPECT_FALSE(hitsUnitTriangle(downOnto(-e, 0.25)));     // beta = -e < 0
    EXPECT_FALSE(hitsUnitTriangle(downOnto(0.25, -e)));     // gamma = -e < 0
    EXPECT_FALSE(hitsUnitTriangle(downOnto(1 + e, 0)));     // beyond vertex v1
    EXPECT_FALSE(hitsUnitTriangle(downOnto(-e, -e)));       // beyond vertex v0
    EXPECT_FALSE(hitsUnitTriangle(downOnto(2, 2)));         // far away
    // ... while the same distance inside still hits.
    EXPECT_TRUE(hitsUnitTriangle(downOnto(0.5 - e, 0.5)));
    EXPECT_TRUE(hitsUnitTriangle(downOnto(e, 0.25)));
}

TEST(framework_intersectTriangle, TminAndTmaxAreExclusive)
{
    // The hit is at t = 1 exactly (see HitInsideGivesKnownBarycentricsAndT).
    const Ray r = downOnto(0.25, 0.5);
    EXPECT_TRUE(hitsUnitTriangle(r, 0, kInf));
    EXPECT_TRUE(hitsUnitTriangle(r, 0.999, 1.001));
    EXPECT_FALSE(hitsUnitTriangle(r, 1, kInf)); // t > tmin fails for t == tmin
    EXPECT_FALSE(hitsUnitTriangle(r, 0, 1));    // t < tmax fails for t == tmax
    EXPECT_FALSE(hitsUnitTriangle(r, 1.001, kInf));
    EXPECT_FALSE(hitsUnitTriangle(r, 0, 0.999));
    // Behind the origin (t = -1) does not count with tmin = 0.
    EXPECT_FALSE(hitsUnitTriangle(Ray(vec3(0.25, 0.5, -1), vec3(0, 0, -1)), 0, kInf));
    EXPECT_TRUE(hitsUnitTriangle(Ray(vec3(0.25, 0.5, -1), vec3(0, 0, -1)), -2, kInf));
}

TEST(framework_intersectTriangle, MissLeavesOutputAlone)
{
    TriangleIntersection isect;
    isect.m_ParamT = 42;
    isect.m_Alpha = isect.m_Beta = isect.m_Gamma = -7;
    EXPECT_FALSE(intersectTriangle(downOnto(2, 2), kV0, kV1, kV2, 0, kInf, isect));
    EXPECT_FALSE(intersectTriangle(downOnto(0.25, 0.5), kV0, kV1, kV2, 0, 0.5, isect));
    EXPECT_EQ(isect.m_ParamT, 42);
    EXPECT_EQ(isect.m_Alpha, -7);
    EXPECT_EQ(isect.m_Beta, -7);
    EXPECT_EQ(isect.m_Gamma, -7);
}

TEST(framework_intersectTriangle, NonFiniteInputMisses)
{
    const Real nan = std::numeric_limits<Real>::quiet_NaN();
    EXPECT_FALSE(hitsUnitTriangle(Ray(vec3(0.25, 0.5, 1), vec3(nan, 0, -1))));
    EXPECT_FALSE(hitsUnitTriangle(Ray(vec3(nan, 0.5, 1), vec3(0, 0, -1))));
    EXPECT_FALSE(hitsUnitTriangle(Ray(vec3(0.25, 0.5, 1), vec3(0, 0, 0)))); // no direction
}

// ---- Triangle (flat: all three normals equal) -------------------------------------------

TEST(framework_Triangle, ConstructorMakesAFlatTriangle)
{
    // (v1 - v0) x (v2 - v0) = (1,0,0) x (0,1,0) = (0,0,1): counter-clockwise seen from +z.
    const PseudoNormalColorMaterial material;
    const Triangle tri(kV0, kV1, kV2, &material);
    for (int k = 0; k < 3; k++)
        EXPECT_VEC3_NEAR(vec3(0, 0, 1), tri.m_Normals[k], 0);
    EXPECT_EQ(tri.m_Texcoords[0], vec2(0, 0));
    EXPECT_EQ(tri.m_Texcoords[1], vec2(1, 0));
    EXPECT_EQ(tri.m_Texcoords[2], vec2(0, 1));
    EXPECT_EQ(tri.m_pMaterial, &material);
    // The face normal is unit length even for a big triangle: (4,0,0) x (0,0,-4) = (0,16,0)
    // -> (0,1,0). Reversed order flips it.
    EXPECT_VEC3_NEAR(vec3(0, 1, 0), Triangle(vec3(0), vec3(4, 0, 0), vec3(0, 0, -4), nullptr).faceNormal(), kTol);
    EXPECT_VEC3_NEAR(vec3(0, -1, 0), Triangle(vec3(0), vec3(0, 0, -4), vec3(4, 0, 0), nullptr).faceNormal(), kTol);
    // Degenerate: the zero vector, not NaN.
    EXPECT_EQ(Triangle(vec3(0), vec3(1, 0, 0), vec3(2, 0, 0), nullptr).faceNormal(), vec3(0));
}

TEST(framework_Triangle, FlatHitFillsTheRecord)
{
    // With three equal normals, any weighting of them gives the face normal, so this
    // holds whether or not Triangle::hit interpolates.
    const PseudoNormalColorMaterial material;
    const Triangle tri(kV0, kV1, kV2, &material);
    HitRecord rec;
    ASSERT_TRUE(tri.hit(downOnto(0.25, 0.5), 0, kInf, rec));
    EXPECT_NEAR(rec.m_ParamT, 1.0, kTol);
    EXPECT_VEC3_NEAR(vec3(0.25, 0.5, 0), rec.m_HitPos, kTol);
    EXPECT_VEC3_NEAR(vec3(0, 0, 1), rec.m_Normal, kTol);
    EXPECT_EQ(rec.m_pMaterial, &material);
    EXPECT_FALSE(tri.hit(downOnto(0.25, 0.5), 0, 1, rec)); // tmax exclusive
    EXPECT_FALSE(tri.hit(downOnto(0.75, 0.5), 0, kInf, rec));
}

TEST(framework_Triangle, ShadowHitRespectsBounds)
{
    const Triangle tri(kV0, kV1, kV2, nullptr);
    const Ray r = downOnto(0.25, 0.5); // hit at t = 1
    EXPECT_TRUE(tri.shadowHit(r, 0, 2));
    EXPECT_TRUE(tri.shadowHit(Ray(vec3(0.25, 0.5, -1), vec3(0, 0, 1)), 0, 2)); // back face
    EXPECT_FALSE(tri.shadowHit(r, 0, 1));
    EXPECT_FALSE(tri.shadowHit(r, 1, 2));
    EXPECT_FALSE(tri.shadowHit(downOnto(0.75, 0.5), 0, 2));
}

// ---- Sphere -----------------------------------------------------------------------------

// Centre (0, 0, -5), radius 1. A ray from the origin along -z enters at z = -4 (t = 4)
// and leaves at z = -6 (t = 6).
const vec3 kCenter(0, 0, -5);
const Ray kAlongMinusZ(vec3(0), vec3(0, 0, -1));

TEST(framework_Sphere, NearestRootIsTheEntryPoint)
{
    const PseudoNormalColorMaterial material;
    const Sphere sphere(kCenter, 1, &material);
    HitRecord rec;
    ASSERT_TRUE(sphere.hit(kAlongMinusZ, 0, kInf, rec));
    EXPECT_NEAR(rec.m_ParamT, 4.0, kTol);
    EXPECT_VEC3_NEAR(vec3(0, 0, -4), rec.m_HitPos, kTol);
    EXPECT_VEC3_NEAR(vec3(0, 0, 1), rec.m_Normal, kTol); // (hit - centre) / radius
    EXPECT_EQ(rec.m_pMaterial, &material);
}

TEST(framework_Sphere, TminPastTheEntryGivesTheExit)
{
    // tmin = 4.5 skips the entry root t = 4; the exit t = 6 is at (0,0,-6) where the
    // outward normal is (0,0,-1), pointing away from the viewer: it is not flipped.
    const Sphere sphere(kCenter, 1, nullptr);
    HitRecord rec;
    ASSERT_TRUE(sphere.hit(kAlongMinusZ, 4.5, kInf, rec));
    EXPECT_NEAR(rec.m_ParamT, 6.0, kTol);
    EXPECT_VEC3_NEAR(vec3(0, 0, -6), rec.m_HitPos, kTol);
    EXPECT_VEC3_NEAR(vec3(0, 0, -1), rec.m_Normal, kTol);
    // tmin exactly at the entry root: exclusive, so again the exit.
    ASSERT_TRUE(sphere.hit(kAlongMinusZ, 4, kInf, rec));
    EXPECT_NEAR(rec.m_ParamT, 6.0, kTol);
}

TEST(framework_Sphere, FromInsideTheNearRootIsBehind)
{
    // From the centre along (2,0,0): |t * (2,0,0)| = 1 at t = -0.5 and t = 0.5. With
    // tmin = 0 the negative root is skipped: t = 0.5, at (1,0,-5), normal (1,0,0) outward.
    const Sphere sphere(kCenter, 1, nullptr);
    HitRecord rec;
    ASSERT_TRUE(sphere.hit(Ray(kCenter, vec3(2, 0, 0)), 0, kInf, rec));
    EXPECT_NEAR(rec.m_ParamT, 0.5, kTol);
    EXPECT_VEC3_NEAR(vec3(1, 0, -5), rec.m_HitPos, kTol);
    EXPECT_VEC3_NEAR(vec3(1, 0, 0), rec.m_Normal, kTol);
}

TEST(framework_Sphere, TmaxIsExclusive)
{
    const Sphere sphere(kCenter, 1, nullptr);
    HitRecord rec;
    EXPECT_FALSE(sphere.hit(kAlongMinusZ, 0, 4, rec)); // entry at t = 4 == tmax
    EXPECT_TRUE(sphere.hit(kAlongMinusZ, 0, 4.001, rec));
    EXPECT_FALSE(sphere.hit(kAlongMinusZ, 4.5, 6, rec));  // exit at t = 6 == tmax
    EXPECT_FALSE(sphere.hit(kAlongMinusZ, 6, kInf, rec)); // both roots <= tmin
}

TEST(framework_Sphere, MissesAndGrazes)
{
    const Sphere sphere(kCenter, 1, nullptr);
    HitRecord rec;
    // Offset 1.001 > radius from the axis: no root.
    EXPECT_FALSE(sphere.hit(Ray(vec3(1.001, 0, 0), vec3(0, 0, -1)), 0, kInf, rec));
    // The sphere is behind the ray.
    EXPECT_FALSE(sphere.hit(Ray(vec3(0), vec3(0, 0, 1)), 0, kInf, rec));
    // No direction: never a hit (and no division by zero).
    EXPECT_FALSE(sphere.hit(Ray(vec3(0), vec3(0)), 0, kInf, rec));
    // Offset 0.6 from the axis: x^2 + dz^2 = 1 -> dz = 0.8, entry at t = 5 - 0.8 = 4.2,
    // hit point (0.6, 0, -4.2), normal (0.6, 0, 0.8).
    ASSERT_TRUE(sphere.hit(Ray(vec3(0.6, 0, 0), vec3(0, 0, -1)), 0, kInf, rec));
    EXPECT_NEAR(rec.m_ParamT, 4.2, kTol);
    EXPECT_VEC3_NEAR(vec3(0.6, 0, 0.8), rec.m_Normal, kTol);
}

TEST(framework_Sphere, NormalIsUnitAndOutwardEverywhere)
{
    // Radius 2.5 (the normal must be divided by the radius), rays from a point outside
    // towards points scattered over the sphere's front.
    const vec3 c(1, -2, 3);
    const Real radius = 2.5;
    const Sphere sphere(c, radius, nullptr);
    const vec3 eye(4, 5, 13);
    int hits = 0;
    for (int i = -3; i <= 3; i++) {
        for (int j = -3; j <= 3; j++) {
            const vec3 aim = c + vec3(0.5 * i, 0.5 * j, 0);
            HitRecord rec;
            if (!sphere.hit(Ray(eye, aim - eye), 0, kInf, rec))
                continue;
            hits++;
            EXPECT_NEAR(glm::length(rec.m_Normal), 1.0, 1e-12);
            EXPECT_NEAR(glm::distance(rec.m_HitPos, c), radius, 1e-9);           // on the surface
            EXPECT_NEAR(glm::dot(rec.m_Normal, rec.m_HitPos - c), radius, 1e-9); // outward
            EXPECT_LT(glm::dot(rec.m_Normal, aim - eye), 0);                     // the entry faces the ray
        }
    }
    EXPECT_EQ(hits, 49); // every aim point is within 1.5*sqrt(2) < 2.5 of the centre
}

TEST(framework_Sphere, TexcoordsAreLongitudeAndLatitude)
{
    // u = 0.5 + atan2(n.x, n.z) / (2 pi), v = 0.5 + asin(n.y) / pi.
    const Sphere sphere(vec3(0), 1, nullptr);
    HitRecord rec;
    // Front (+z): n = (0,0,1): u = 0.5, v = 0.5.
    ASSERT_TRUE(sphere.hit(Ray(vec3(0, 0, 5), vec3(0, 0, -1)), 0, kInf, rec));
    EXPECT_NEAR(rec.m_Texcoord.x, 0.5, kTol);
    EXPECT_NEAR(rec.m_Texcoord.y, 0.5, kTol);
    // +x: atan2(1, 0) = pi/2 -> u = 0.75.
    ASSERT_TRUE(sphere.hit(Ray(vec3(5, 0, 0), vec3(-1, 0, 0)), 0, kInf, rec));
    EXPECT_NEAR(rec.m_Texcoord.x, 0.75, kTol);
    // Top (+y): asin(1) = pi/2 -> v = 1.
    ASSERT_TRUE(sphere.hit(Ray(vec3(0, 5, 0), vec3(0, -1, 0)), 0, kInf, rec));
    EXPECT_NEAR(rec.m_Texcoord.y, 1.0, kTol);
}

TEST(framework_Sphere, ShadowHitRespectsBounds)
{
    // Roots at t = 4 and t = 6.
    const Sphere sphere(kCenter, 1, nullptr);
    EXPECT_TRUE(sphere.shadowHit(kAlongMinusZ, 0, kInf));
    EXPECT_TRUE(sphere.shadowHit(kAlongMinusZ, 0, 4.1));
    EXPECT_FALSE(sphere.shadowHit(kAlongMinusZ, 0, 4));     // exclusive
    EXPECT_FALSE(sphere.shadowHit(kAlongMinusZ, 0, 3.9));   // stops short of the sphere
    EXPECT_FALSE(sphere.shadowHit(kAlongMinusZ, 4.5, 5.5)); // inside, no surface crossed
    EXPECT_TRUE(sphere.shadowHit(kAlongMinusZ, 4.5, 7));    // the exit at t = 6
    EXPECT_FALSE(sphere.shadowHit(kAlongMinusZ, 6, kInf));
    EXPECT_FALSE(sphere.shadowHit(Ray(vec3(2, 0, 0), vec3(0, 0, -1)), 0, kInf));
}

} // namespace
