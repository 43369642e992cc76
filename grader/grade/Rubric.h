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
    std::string m_Reference; // grader/references/<scene name>.png, rendered at m_Width x m_Height
    std::string m_Name;      // the scene's file name without .cfg
    int m_Width = 0;         // the grading render's size ("size": [width, height]), usually
    int m_Height = 0;        // smaller than the scene's own, which students render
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

// The grading reference of a scene: grader/references/<scene name>.png (`make
// references` renders it with the solution at the rubric's size).
std::string referenceImageFor(const std::string &scenePath);
