// The grading rubric (grader/rubric.json): points per test suite and per image.
#pragma once

#include <string>
#include <vector>

#include "ImageDiff.h"

struct RubricSuite
{
    std::string m_Name;  // the hidden tests' suite, e.g. "hidden_mesh_hit"
    std::string m_Title; // for people, e.g. "TriangleMesh::hit"
    double m_Points = 0; // split evenly among the suite's tests
    std::string m_Visibility;
};

struct RubricImage
{
    std::string m_Scene;     // path relative to the source tree, e.g. "scenes/mesh_test.cfg"
    std::string m_Reference; // <scene folder>/references/<scene name>.png
    std::string m_Name;      // the scene's file name without .cfg
    double m_Points = 0;
    std::string m_Visibility;
};

struct Rubric
{
    std::vector<RubricSuite> m_Suites;
    std::vector<RubricImage> m_Images;
    DiffOptions m_Diff;

    double total() const;
};

// Reads and checks a rubric; throws std::runtime_error saying what is wrong (unknown
// visibility, points that do not add up to 100, ...).
Rubric loadRubric(const std::string &path);

// The reference image of a scene: <scene folder>/references/<scene name>.png.
std::string referenceImageFor(const std::string &scenePath);
