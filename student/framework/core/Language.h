// The language of everything the lab writes for people (the raytracer, the public tests,
// the self-check, the hidden tests, the grader): one value, chosen once (from --lang,
// else the environment), and one way to write a text in every language.
//
// A Text is one message in each language, side by side, so that each text is written
// once per language and the two can be read together. A pattern names the values it
// quotes in braces, "t is {got} instead of {expected}", so that each language puts them
// where its sentence needs them. Tables of texts keyed by an enum (MessageRow) serve
// where a message is chosen by a kind (the hidden tests' diagnoses, the report's words).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

enum class Lang { En, Ja };

// Every language, for tests that go through all of them.
constexpr Lang kAllLangs[] = {Lang::En, Lang::Ja};

// "en" or "ja" gives true and sets lang; anything else gives false and leaves it.
bool parseLang(const std::string &code, Lang &lang);

// "en" or "ja": how the language is named on a command line or in RAYLAB_LANG.
const char *langCode(Lang lang);

// What the environment asks for: RAYLAB_LANG when it is "en" or "ja"; else the locale
// (the first of LC_ALL, LC_MESSAGES and LANG that is set and not empty): Japanese when it
// starts with "ja"; where none is set, on Windows, the user's display language.
Lang langFromEnvironment();

// The language of this process's messages: langFromEnvironment(), asked once.
Lang processLang();

// One text in every language. Each is a pattern for fillIn.
struct Text
{
    const char *m_En;
    const char *m_Ja;
};

// The text's pattern in lang.
inline const char *patternIn(const Text &text, Lang lang) { return lang == Lang::Ja ? text.m_Ja : text.m_En; }

// One of two wordings: en in English, ja in Japanese.
inline const std::string &inLang(Lang lang, const std::string &en, const std::string &ja)
{
    return lang == Lang::Ja ? ja : en;
}

// The values a pattern quotes, by name, already written out in the reader's language.
using MessageValues = std::vector<std::pair<std::string, std::string>>;

// pattern with each "{name}" replaced by the value of that name, and "{^name}" by the value
// with its first letter capitalised (for the start of an English sentence); a name with no
// value is left as it is (the message tables' tests look for those).
std::string fillIn(const std::string &pattern, const MessageValues &values);

// The text in lang with its values filled in.
std::string say(const Text &text, Lang lang, const MessageValues &values = {});

// The text in this process's language (processLang()).
inline std::string say(const Text &text, const MessageValues &values = {}) { return say(text, processLang(), values); }

// One row of a message table: a key and its text. A text that quotes a list ("{parts}")
// says how its items are joined, in each language.
template <class Key>
struct MessageRow
{
    Key m_Key;
    Text m_Text;
    Text m_Join = {"", ""};
};

// The row of key in a table, or nullptr when the table has none.
template <class Key, std::size_t N>
const MessageRow<Key> *rowOf(const MessageRow<Key> (&table)[N], Key key)
{
    for (const MessageRow<Key> &row : table)
        if (row.m_Key == key)
            return &row;
    return nullptr;
}
