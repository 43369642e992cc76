// How the pixel trace compares an answer with the exact one (render/PixelTrace.h).
#pragma once

#include <string>
#include <vector>

#include "render/PixelTrace.h"

// Appends to findings what is wrong with the answers of ray, the trace's ray number index.
void addFindings(const TracedRay &ray, int index, std::vector<Finding> &findings);

// A number as the trace writes it (6 significant digits; "inf", "nan" as printf does).
std::string traceNumber(Real v);
// "(x, y, z)" and "(u, v)".
std::string traceVector(const vec3 &v);
std::string traceVector(const vec2 &v);
