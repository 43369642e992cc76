// Everything a render needs: objects, materials, lights, camera and image settings.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "geometry/GeometricObject.h"
#include "material/Material.h"
#include "scene/Camera.h"

struct PointLight
{
    vec3 m_Position{2, 3, 4};
    vec3 m_Intensity{1, 1, 1}; // RGB, no fall-off with distance
};

struct ImageSettings
{
    int m_Width = 512;
    int m_Height = 512;
    int m_SamplesPerPixel = 1; // > 1: stratified samples inside each pixel
    std::string m_Output;      // the PNG to write
};

struct Scene
{
    std::vector<std::unique_ptr<GeometricObject>> m_Objects;
    std::vector<std::unique_ptr<Material>> m_Materials; // owned here, used by the objects
    std::vector<PointLight> m_Lights;
    vec3 m_AmbientLight{0.1, 0.1, 0.1};
    vec3 m_Background{0, 0, 0};
    Camera m_Camera;
    ImageSettings m_Image;
    int m_MaxDepth = 5; // rays deeper than this return black
};
