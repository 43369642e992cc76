// What the assignment tests' failure messages share. Each message itself is a Text
// (core/Language.h), English and Japanese side by side, written beside the assertion
// that uses it and said in the language of the process (RAYLAB_LANG=ja|en, else the
// locale); these helpers write the values a message quotes and the hint that a TODO
// has not been filled in yet.
#pragma once

#include <iomanip>
#include <sstream>
#include <string>

#include "core/Language.h"
#include "core/Real.h"

// The files students edit, as they are named from the handout's root.
constexpr const char *kTriangleMeshFile = "student/assignment/TriangleMesh.cpp";
constexpr const char *kMeshLoaderFile = "student/assignment/MeshLoader.cpp";
constexpr const char *kTriangleFile = "student/assignment/Triangle.cpp";

// A number as a stream writes it by default (6 significant digits): "2", "0.5", "1e-05".
inline std::string num(Real x)
{
    std::ostringstream s;
    s << x;
    return s.str();
}

// A vector, with 9 significant digits: enough to see a difference of the tolerance.
inline std::string str(const vec3 &v)
{
    std::ostringstream s;
    s << std::setprecision(9) << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return s.str();
}

inline std::string str(const vec2 &v)
{
    std::ostringstream s;
    s << std::setprecision(9) << "(" << v.x << ", " << v.y << ")";
    return s.str();
}

// The question at the end of a message whose answer looks untouched.
constexpr Text kIsTheTodoFilledIn = {"Is the TODO in {file} ({where}) filled in?",
                                     "{file} の TODO ({where}) は埋めましたか?"};
constexpr Text kAreTheTodosFilledIn = {"Are the TODOs in {file} ({where}) filled in?",
                                       "{file} の TODO ({where}) はすべて埋めましたか?"};

// sentence after the one before it: after a space in English, directly in Japanese;
// nothing when sentence is empty.
inline std::string nextSentence(const std::string &sentence)
{
    if (sentence.empty())
        return "";
    return (processLang() == Lang::Ja ? "" : " ") + sentence;
}

// The question, as the next sentence of a message, only when the answer looks like what
// the skeleton gives with its TODO still open (untouched); after a real attempt that is
// wrong the question would only mislead, so it is left out ("").
inline std::string todoHint(bool untouched, const char *file, const std::string &where,
                            const Text &question = kIsTheTodoFilledIn)
{
    if (!untouched)
        return "";
    return nextSentence(say(question, {{"file", file}, {"where", where}}));
}
