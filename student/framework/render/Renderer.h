// Renders a scene into an image on several threads, tile by tile.
#pragma once

#include "render/Image.h"
#include "scene/Scene.h"

struct RenderOptions
{
    int m_Threads = 0;          // 0: one per hardware thread
    bool m_ShowProgress = true; // on stderr, only when it is a terminal and the render is slow
};

// The image depends only on the scene, never on the number of threads: every pixel
// is computed on its own, with samples placed from the pixel's coordinates alone.
Image render(const Scene &scene, const RenderOptions &options = {});
