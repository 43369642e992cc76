#include "scene/Camera.h"

#include <cmath>

void Camera::setup(const vec3 &position, const vec3 &target, const vec3 &up, Real fovY, Real aspect)
{
    m_Position = position;
    m_Target = target;
    m_Up = up;
    m_FovY = fovY;
    const vec3 w = glm::normalize(target - position); // viewing direction
    const vec3 u = glm::normalize(glm::cross(w, up)); // right
    const vec3 v = glm::cross(u, w);                  // up on the image
    const Real halfHeight = std::tan(glm::radians(fovY) / 2);
    const Real halfWidth = halfHeight * aspect;
    m_Horizontal = 2 * halfWidth * u;
    m_Vertical = -2 * halfHeight * v;
    m_Corner = w - halfWidth * u + halfHeight * v;
}

Ray Camera::ray(Real sx, Real sy) const
{
    return Ray(m_Position, glm::normalize(m_Corner + sx * m_Horizontal + sy * m_Vertical));
}
