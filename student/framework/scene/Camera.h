// A pinhole camera.
#pragma once

#include "core/Ray.h"

class Camera
{
public:
    // fovY: the vertical field of view in degrees; aspect: width / height.
    void setup(const vec3 &position, const vec3 &target, const vec3 &up, Real fovY, Real aspect);

    // The ray through the image point (sx, sy), both in [0, 1]: (0, 0) is the top-left
    // corner of the image, (1, 1) the bottom-right. The direction is unit length.
    Ray ray(Real sx, Real sy) const;

    vec3 m_Position{0, 0, 3};
    vec3 m_Target{0};
    vec3 m_Up{0, 1, 0};
    Real m_FovY = 30;

private:
    vec3 m_Corner{0};     // the top-left corner of the image plane at distance 1
    vec3 m_Horizontal{0}; // from the left edge to the right edge
    vec3 m_Vertical{0};   // from the top edge to the bottom edge
};
