// Renders a scene into an image on several threads, tile by tile.
#pragma once

#include <optional>
#include <vector>

#include "render/Image.h"
#include "scene/Scene.h"

// A pixel of an image: (0, 0) is the top left, as in the PNG.
struct PixelCoord
{
    int m_X = 0;
    int m_Y = 0;
};

// The pixels from m_From to m_To, both included (x from m_From.m_X to m_To.m_X, y likewise).
struct PixelRect
{
    PixelCoord m_From, m_To;
    bool contains(int x, int y) const { return x >= m_From.m_X && x <= m_To.m_X && y >= m_From.m_Y && y <= m_To.m_Y; }
};

struct RenderOptions
{
    int m_Threads = 0;               // 0: one per hardware thread
    bool m_ShowProgress = true;      // on stderr, only when it is a terminal and the render is slow
    std::optional<PixelRect> m_Crop; // only its pixels are rendered, the rest stay black
};

// What a render found besides the image.
struct RenderReport
{
    // The pixels where a sample's colour was not a finite number (NaN or infinity), row
    // by row from the top: they are painted kNotFiniteColour, so that they show.
    std::vector<PixelCoord> m_NotFinite;
};

// Magenta (255, 0, 255): a colour no shipped scene shows, for pixels that are not finite.
inline const vec3 kNotFiniteColour(1, 0, 1);

// The ray through the centre of pixel (x, y): the one a render with 1 sample per pixel follows.
Ray pixelCentreRay(const Scene &scene, int x, int y);

// The image depends only on the scene, never on the number of threads: every pixel
// is computed on its own, with samples placed from the pixel's coordinates alone.
// report, where given, receives what the render found.
Image render(const Scene &scene, const RenderOptions &options = {}, RenderReport *report = nullptr);
