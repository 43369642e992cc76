// The public tests' results as GoogleTest writes them with --gtest_output=json:FILE, read
// for the self-check's report. The handout builds with CMake and a compiler alone, and
// carries no JSON library (third_party/ holds GoogleTest, GLM, stb and fast_float): this
// small reader of standard JSON (RFC 8259) is all it needs.
#pragma once

#include <string>
#include <utility>
#include <vector>

// One JSON value.
struct JsonValue
{
    enum class Kind { Null, Bool, Number, String, Array, Object };

    Kind m_Kind = Kind::Null;
    bool m_Bool = false;
    double m_Number = 0;
    std::string m_String; // UTF-8, escapes resolved
    std::vector<JsonValue> m_Items;
    std::vector<std::pair<std::string, JsonValue>> m_Members; // in the file's order

    // The member called name of an object, or nullptr.
    const JsonValue *member(const std::string &name) const;
    // The member's text when it is a string, else "".
    std::string text(const std::string &name) const;
};

// Parses JSON text; false with error ("line 3: expected ':'") when it is not JSON.
bool parseJson(const std::string &text, JsonValue &value, std::string &error);

// One test as GoogleTest ran it.
struct GtestCase
{
    enum class Outcome { Passed, Failed, Skipped };

    std::string m_Suite, m_Name;
    Outcome m_Outcome = Outcome::Passed;
    std::string m_Message; // the failures' texts (or why it was skipped), one after another
};

// The tests of a --gtest_output=json file, in its order; false with error when the file
// cannot be read or is not GoogleTest's JSON.
bool readGtestJson(const std::string &path, std::vector<GtestCase> &cases, std::string &error);
