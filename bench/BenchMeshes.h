// The meshes the benchmark runs on: the scanned models from the shared models folder
// and a generated mesh of about a million triangles.
#pragma once

#include <string>
#include <vector>

#include "geometry/Triangle.h"
#include "mesh/MeshData.h"

struct BenchMesh
{
    std::string m_Name;                // short name for the tables: bunny, dragon, ...
    MeshData m_Data;                   // positions fitted into the unit box at the origin
    std::vector<Triangle> m_Triangles; // flat triangles made from m_Data, same order
    bool m_Small = false;              // small enough for brute force
};

// Centres the mesh's box at the origin and scales its longest side to 1 (what the
// scene files do by default).
void normalizeMesh(MeshData &mesh);

// A torus whose tube is displaced by a few sine waves: 2 * rings * sides triangles.
MeshData makeBumpyTorus(int rings, int sides);

// A bench mesh of the (already fitted) mesh data, with its flat triangles.
BenchMesh makeBenchMesh(const std::string &name, MeshData data, bool small);

// The shared scanned meshes found in dir (bunny, dragon, buddha, armadillo) followed by the
// generated one. Missing files are reported on stdout and skipped.
std::vector<BenchMesh> loadBenchMeshes(const std::string &dir);
