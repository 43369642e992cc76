// The student's language for the hidden tests' messages (RAYLAB_LANG, see Language.h),
// and the writing of the numbers, vectors and triangles that the messages quote.
#pragma once

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "core/Language.h"
#include "probe/ProbeClient.h"

namespace feedback {

// The language of every message, read from the environment once.
inline Lang lang()
{
    static const Lang chosen = langFromEnvironment();
    return chosen;
}

} // namespace feedback

// The wording in the student's language, for the tests' descriptions of their input.
inline std::string say(const std::string &en, const std::string &ja) { return inLang(feedback::lang(), en, ja); }

// A number as a student reads it: up to 9 significant digits, "NaN", "infinity".
inline std::string num(Real x)
{
    if (std::isnan(x))
        return "NaN";
    if (std::isinf(x))
        return x > 0 ? "infinity" : "-infinity";
    if (x == 0)
        return "0"; // not "-0"
    std::ostringstream s;
    s << std::setprecision(9) << x;
    return s.str();
}

inline std::string str(const vec3 &v) { return "(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ")"; }
inline std::string str(const vec2 &v) { return "(" + num(v.x) + ", " + num(v.y) + ")"; }

// A triangle's three vertices.
inline std::string str(const TriangleSpec &t)
{
    return "[" + str(t.m_Vertices[0]) + ", " + str(t.m_Vertices[1]) + ", " + str(t.m_Vertices[2]) + "]";
}
