// What judging found about one answer, without its wording: which check failed, what was
// expected, what came back, and the known mistake it looks like. Messages.h turns a
// diagnosis into text in the student's language.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "probe/ProbeClient.h"

namespace hidden {

// The key of the message tables (Messages.cpp): the check that failed or the mistake
// found, and the pieces (values, headings) the messages are made of.
enum class Kind {
    Correct, // nothing to say

    // Running the submission (Support.cpp's guard).
    CouldNotTest,      // {function} {what} {details}, the reason as a part
    CouldNotTestError, // {function} {what} {error}
    NotBuilt,
    Crashed,
    TimedOut,
    MemoryLimit,
    BadAnswer,
    SkippedAfterTimeoutInTest, // {function} {what}
    SkippedAfterTimeouts,      // {function} {what}
    AnswerCount,               // {function} {what} {expected} {got}

    // The heading and the last line of a failure report.
    MeshHitHeading,     // {what}
    ShadowHitHeading,   // {what}
    NormalsHeading,     // {what} {vertices} {triangles}
    TriangleHitHeading, // {what} {vertices} {normals} {texcoords}
    RaysWrong,          // {wrong} {total}
    ShadowRaysWrong,    // {wrong} {total}
    NormalsWrong,       // {wrong} {total}

    // How values are written.
    ExpectedGot, // {expected} {got}: "Expected ... Got ..."
    ListSeparator,
    AndMore,    // {count}
    Verbatim,   // {text}: words given by a test, already in the student's language
    RayValue,   // {origin} {direction}
    QueryValue, // {ray} {tmin} {tmax}
    NoUpperBound,
    MissValue,
    HitValue, // {t} {point} {normal} {texcoord} {material}
    NullMaterial,
    ForeignMaterial,
    MaterialValue,    // {id}
    TriangleValue,    // {id} {pos}
    TriangleAtValue,  // {triangle} {t}
    TriangleHitValue, // {triangle} {t} {point} {normal} {texcoord} {id}
    ExpectNoHit,
    ExpectOneOf,         // {triangles}
    ExpectGrazingMissOr, // {hit}
    ExpectMissOr,        // {hit}
    WeightedNormal,      // {index} {weight}
    VertexTriangle,      // {index} {a} {b} {c}
    UsedByNone,
    UsedByOne,  // {list}
    UsedByMany, // {count} {list}

    // TriangleMesh::hit
    MeshMissedHit,       // {head} {triangle} {t}
    HitJustAfterTmin,    // {gap}
    HitJustBeforeTmax,   // {gap}
    MeshWrongFields,     // {head} {triangle}; the wrong fields as parts
    FieldUnset,          // {field}
    WrongT,              // {expected} {got}
    WrongHitPoint,       // {expected} {got}
    WrongNormal,         // {expected} {got}
    WrongTexcoord,       // {expected} {got}
    WrongMaterial,       // {expected} {got}
    MixedRecord,         // {other}
    MeshUnknownMaterial, // {head} {material}
    NothingToHit,
    MeshNotCounted,      // {head} {triangle}
    NoArea,              // {triangle}
    PassesOutside,       // {triangle}
    BehindOrigin,        // {triangle} {t}
    NotAfterTmin,        // {triangle} {t} {tmin}
    NotBeforeTmax,       // {triangle} {t} {tmax}
    ShadowNotAfterTmin,  // {triangle} {t} {tmin}
    ShadowNotBeforeTmax, // {triangle} {t} {tmax}
    FartherThanNearest,  // {head} {triangle} {t} {nearest}: near tmin or tmax
    OnlyTFromNearest,    // {head} {triangle} {nearest}
    LastHitOverwrites,   // {head} {triangle} {t} {nearest}
    StopsAtFirstHit,     // {head} {triangle} {t} {nearest}
    NotTheNearest,       // {head} {triangle} {t} {nearest}

    // TriangleMesh::shadowHit
    ShadowMissedBlocker, // the reason as a part
    BlocksAt,            // {triangle} {t}
    ShadowFalseBlocker,  // the reason as a part
    NothingOnTheRay,

    // MeshLoader::computeSmoothNormals
    WrongVertexNormal, // {vertex} {position} {users} {expected} {got}
    NormalNotANumber,
    NormalMustStayZero,
    NormalNotWritten,
    NormalReversed,
    SumNotNormalised,              // {length}
    NormalWrongLengthAndDirection, // {length}
    UnweightedAverage,
    NormalOfOneTriangle, // {index}
    CheckTriangleVertices,

    // Triangle::hit's interpolation
    TriangleUnexpectedHit, // {t} {weights} {got}
    TriangleMissedHit,     // {t} {weights}
    TriangleWrongFields,   // {weights} {got}; what is wrong as parts
    TShouldBe,             // {expected}
    HitPointShouldBe,      // {expected}
    MaterialShouldBe,      // {expected}
    NormalShouldBe,        // {expected}
    TexcoordShouldBe,      // {expected}
    KeepFrameworkLines,
    NormalNotInterpolated,     // {index}
    InterpolatedNotNormalised, // {length}
    InterpolatedReversed,
    NormalWeightsOrder,      // {weights}
    TexcoordNotInterpolated, // {index}
    TexcoordWeightsOrder,

    Count // the number of kinds
};

// Values a message quotes that are written differently per language.
struct TriangleRef // "triangle 3 (m_Triangles[0])"
{
    int m_Id = -1;  // its material id, the tests' name for it
    int m_Pos = -1; // where it is in m_Triangles
};
struct TriangleAt // "triangle 3 (m_Triangles[0]) at t = 2"
{
    TriangleRef m_Triangle;
    Real m_T = 0;
};
struct TriangleHit // the complete record of a hit on one triangle
{
    TriangleRef m_Triangle;
    Real m_T = 0;
    vec3 m_Point{0}, m_Normal{0};
    vec2 m_Texcoord{0};
};
struct MeshExpectation // what TriangleMesh::hit may return
{
    bool m_MissOk = false;
    std::vector<TriangleHit> m_Hits; // one of these (several: a tie)
};
struct Material // a material id as HitAnswer gives it (or one of its special values)
{
    int m_Id = HitAnswer::kNullMaterial;
};
struct Weights // barycentric coordinates: "alpha = .., beta = .., gamma = .."
{
    std::array<Real, 3> m_W{};
};
struct WeightOrder // m_Normals[i] weighted by weight m_Perm[i] (0 alpha, 1 beta, 2 gamma)
{
    std::array<int, 3> m_Perm{};
};
struct VertexUsers // the triangles that use a vertex
{
    size_t m_Count = 0;
    std::vector<std::array<unsigned, 4>> m_First; // (triangle, its 3 vertex indices) of the first few
};

using Value = std::variant<std::monostate, Real, int, std::string, vec2, vec3, RayQuery, HitAnswer, Material,
                           TriangleRef, TriangleAt, TriangleHit, MeshExpectation, Weights, WeightOrder, VertexUsers>;

struct Diagnosis
{
    Kind m_Kind = Kind::Correct;
    Value m_Expected;                                    // {expected}
    Value m_Got;                                         // {got}
    std::vector<std::pair<std::string, Value>> m_Values; // every other {name}
    std::vector<Diagnosis> m_Parts;                      // {parts}: e.g. each wrong field of a record
    std::vector<Diagnosis> m_Hints;                      // sentences after the text: the mistake it looks like

    Diagnosis() = default;
    explicit Diagnosis(Kind kind) : m_Kind(kind) {}

    bool correct() const { return m_Kind == Kind::Correct; }
    Diagnosis &with(const std::string &name, Value value)
    {
        m_Values.emplace_back(name, std::move(value));
        return *this;
    }
    Diagnosis &expected(Value value)
    {
        m_Expected = std::move(value);
        return *this;
    }
    Diagnosis &got(Value value)
    {
        m_Got = std::move(value);
        return *this;
    }
    Diagnosis &part(Diagnosis d)
    {
        m_Parts.push_back(std::move(d));
        return *this;
    }
    Diagnosis &hint(Diagnosis d)
    {
        if (!d.correct())
            m_Hints.push_back(std::move(d));
        return *this;
    }
    // The value of that name (nullptr when there is none): for tests of the judging.
    const Value *value(const std::string &name) const
    {
        for (const auto &v : m_Values)
            if (v.first == name)
                return &v.second;
        return nullptr;
    }
};

} // namespace hidden
