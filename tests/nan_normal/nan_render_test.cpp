// The renderer with a Triangle::hit whose normals are NaN (tests/nan_normal/Triangle.cpp.regions,
// spliced into the solution's Triangle.cpp): the handout's scene, pseudo normal colours.
// Every pixel that sees the mesh gets the colour 0.5 * n + 0.5 of a NaN normal, so it must
// be magenta (1, 0, 1) and listed; every other pixel sees only the black background (the
// scene sets none: SceneBuilder's default) and is neither.
#include <gtest/gtest.h>

#include "render/Renderer.h"
#include "scene/SceneBuilder.h"

#ifndef RAYLAB_SOURCE_DIR
#define RAYLAB_SOURCE_DIR "."
#endif

TEST(lab_nan_normal, PixelsOnTheMeshAreMagentaAndCounted)
{
    Scene scene = loadScene(RAYLAB_SOURCE_DIR "/scenes/mesh_test.cfg");
    setImageSize(scene, 64, 64);
    RenderOptions options;
    options.m_ShowProgress = false;
    RenderReport report;
    const Image image = render(scene, options, &report);
    size_t magenta = 0;
    for (int y = 0; y < image.m_Height; y++)
        for (int x = 0; x < image.m_Width; x++) {
            const vec3 c = image.at(x, y);
            if (c == vec3(1, 0, 1))
                magenta++;
            else
                EXPECT_EQ(c, vec3(0)) << "pixel (" << x << ", " << y << ") is neither magenta nor background";
        }
    // The normalised bunny fills a good part of the view: more than 5 % of 64 x 64 pixels.
    EXPECT_GT(magenta, 64u * 64u / 20u);
    ASSERT_EQ(report.m_NotFinite.size(), magenta);
    // Listed row by row from the top left.
    for (size_t i = 1; i < report.m_NotFinite.size(); i++) {
        const PixelCoord a = report.m_NotFinite[i - 1], b = report.m_NotFinite[i];
        EXPECT_TRUE(a.m_Y < b.m_Y || (a.m_Y == b.m_Y && a.m_X < b.m_X)) << i;
    }
    for (const PixelCoord &p : report.m_NotFinite)
        EXPECT_EQ(image.at(p.m_X, p.m_Y), vec3(1, 0, 1));
}
