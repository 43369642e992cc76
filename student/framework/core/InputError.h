// Errors in files the user gave us (scenes, meshes, images), with a position.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/Language.h"

// Where in an input file something happened. line and column start at 1;
// 0 means "not known" (for example a position inside binary data).
struct SourcePos
{
    std::string m_File;
    long m_Line = 0;
    long m_Column = 0;

    // "file:line:column", "file:line" or "file", depending on what is known.
    std::string str() const
    {
        std::string s = m_File;
        if (m_Line > 0)
            s += ":" + std::to_string(m_Line);
        if (m_Line > 0 && m_Column > 0)
            s += ":" + std::to_string(m_Column);
        return s;
    }
};

// A value quoted by a message, as each language writes it: a name, a number or a piece of
// the file reads the same in all (one string); a phrase such as "a number" / "数値" is
// worded in each.
struct Worded
{
    std::string m_En;
    std::string m_Ja;

    Worded(std::string same) : m_En(same), m_Ja(std::move(same)) {}
    Worded(const char *same) : Worded(std::string(same)) {}
    Worded(std::string en, std::string ja) : m_En(std::move(en)), m_Ja(std::move(ja)) {}

    const std::string &in(Lang lang) const { return inLang(lang, m_En, m_Ja); }
};

// The values of a message, by name, each worded in every language.
using WordedValues = std::vector<std::pair<std::string, Worded>>;

// The values as lang writes them, for say() and fillIn().
inline MessageValues valuesIn(Lang lang, const WordedValues &values)
{
    MessageValues written;
    for (const auto &[name, value] : values)
        written.emplace_back(name, value.in(lang));
    return written;
}

// Thrown for malformed input. what() is "file:line:column: error: message" in English (the
// tests read that); text(lang) says the same in the reader's language.
class InputError : public std::runtime_error
{
public:
    // A message written in every language, its values worded in each (kindName's "a number"
    // / "数値"; a name or a number reads the same in all).
    InputError(const SourcePos &pos, const Text &message, const WordedValues &values = {})
        : InputError(pos, say(message, Lang::En, valuesIn(Lang::En, values)),
                     say(message, Lang::Ja, valuesIn(Lang::Ja, values)))
    {}

    // A message in English only (the system's words for a failure, say); in Japanese it is
    // shown after a Japanese "error:".
    InputError(const SourcePos &pos, const std::string &message) : InputError(pos, message, message) {}

    const SourcePos &pos() const { return m_Pos; }
    const std::string &message() const { return m_Message; } // without the position, in English

    // "file:line:column: error: message" in lang.
    std::string text(Lang lang) const
    {
        return lang == Lang::Ja ? m_Pos.str() + ": エラー: " + m_MessageJa : std::string(what());
    }

private:
    InputError(const SourcePos &pos, const std::string &en, const std::string &ja)
        : std::runtime_error(pos.str() + ": error: " + en), m_Pos(pos), m_Message(en), m_MessageJa(ja)
    {}

    SourcePos m_Pos;
    std::string m_Message;
    std::string m_MessageJa;
};
