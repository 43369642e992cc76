// The skeleton files students edit (student/assignment/*.cpp) and the reference solution
// (solution/*.cpp) must be the same file outside the assignment regions (Regions.h),
// so that what is graded with a student's file is exactly what the solution was tested
// with.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "Regions.h"

namespace {

std::string join(const std::vector<std::string> &names)
{
    std::string s = "[";
    for (size_t i = 0; i < names.size(); i++)
        s += (i ? ", " : "") + names[i];
    return s + "]";
}

// The comparison of student/assignment/<file> with solution/<file>.
void expectSameOutsideRegions(const std::string &file)
{
    const std::string skeletonPath = std::string(RAYLAB_SOURCE_DIR) + "/student/assignment/" + file;
    const std::string solutionPath = std::string(RAYLAB_SOURCE_DIR) + "/solution/" + file;
    regions::RegionFile skeleton, solution;
    try {
        skeleton = regions::readRegionFile(skeletonPath);
        solution = regions::readRegionFile(solutionPath);
    } catch (const InputError &e) {
        FAIL() << e.what();
    }
    EXPECT_FALSE(skeleton.m_Regions.empty()) << skeletonPath << " has no \"// BEGIN ASSIGNMENT <name>\" region";
    EXPECT_EQ(skeleton.names(), solution.names())
        << "the assignment regions differ: " << skeletonPath << " has " << join(skeleton.names()) << ", "
        << solutionPath << " has " << join(solution.names());

    const std::vector<regions::NumberedLine> a = regions::outsideLines(skeleton);
    const std::vector<regions::NumberedLine> b = regions::outsideLines(solution);
    const size_t common = std::min(a.size(), b.size());
    for (size_t i = 0; i < common; i++) {
        if (a[i].m_Text != b[i].m_Text) {
            ADD_FAILURE() << file << " differs outside the assignment regions:\n  " << skeletonPath << ":"
                          << a[i].m_Number << ": " << a[i].m_Text << "\n  " << solutionPath << ":" << b[i].m_Number
                          << ": " << b[i].m_Text;
            return;
        }
    }
    if (a.size() != b.size()) {
        const bool skeletonLonger = a.size() > b.size();
        const regions::NumberedLine &extra = skeletonLonger ? a[common] : b[common];
        ADD_FAILURE() << file
                      << " differs outside the assignment regions: " << (skeletonLonger ? solutionPath : skeletonPath)
                      << " ends where " << (skeletonLonger ? skeletonPath : solutionPath) << " goes on with line "
                      << extra.m_Number << ": " << extra.m_Text;
    }
}

} // namespace

TEST(skeleton_drift, TriangleMesh_cpp_matches_solution_outside_regions)
{
    expectSameOutsideRegions("TriangleMesh.cpp");
}

TEST(skeleton_drift, MeshLoader_cpp_matches_solution_outside_regions) { expectSameOutsideRegions("MeshLoader.cpp"); }

TEST(skeleton_drift, Triangle_cpp_matches_solution_outside_regions) { expectSameOutsideRegions("Triangle.cpp"); }
