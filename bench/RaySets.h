// The ray sets every implementation is timed on: camera rays, shadow rays towards a
// point light, and incoherent rays leaving the surface in random directions.
#pragma once

#include <string>
#include <vector>

#include "accel/Bvh.h"
#include "core/Ray.h"
#include "mesh/MeshData.h"

struct BenchRay
{
    Ray m_Ray;
    Real m_TMin = 0;
    Real m_TMax = 0;
};

struct RaySet
{
    std::string m_Name;    // primary, shadow, incoherent
    bool m_AnyHit = false; // shadow rays ask only whether anything blocks them
    std::vector<BenchRay> m_Rays;
};

// One ray through the centre of each pixel of a width x height image of a camera
// looking at the unit box from the front and a little above.
RaySet primaryRays(int width, int height);

// From the hit point of each primary ray that hits (found with bvh) to the light.
RaySet shadowRays(const RaySet &primary, const BvhMesh &bvh, const vec3 &light);

// count rays from random points on random triangles in uniformly random directions.
RaySet incoherentRays(const MeshData &mesh, size_t count, unsigned seed);
