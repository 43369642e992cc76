// Scalar and vector types used everywhere in the lab.
#pragma once

#include <glm/glm.hpp>

// All geometry is computed in double precision.
using Real = double;

using vec2 = glm::tvec2<Real>;
using vec3 = glm::tvec3<Real>;
using vec4 = glm::tvec4<Real>;
using mat3 = glm::tmat3x3<Real>;
using mat4 = glm::tmat4x4<Real>;
