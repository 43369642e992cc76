// The public tests' results as GoogleTest writes them with --gtest_output=json:FILE, read
// (with nlohmann-json) for the self-check's report.
#pragma once

#include <string>
#include <vector>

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

// GoogleTest writes each byte of a UTF-8 text as its own escape (\u00E3 \u0081 \u0082 for
// "あ"), so its JSON reads as Latin-1 characters: the bytes they stand for, where every
// character is below U+0100 and the bytes are UTF-8; else text as it is.
std::string gtestText(const std::string &text);
