// The language of what the grader and the students' self-check write for people: one
// value, chosen once (from --lang, else the environment), and message tables per language
// that turn a key and its values into text.
//
// A message table is an array of {key, pattern} rows, one array per language. A pattern
// names the values it quotes in braces, "t is {got} instead of {expected}", so that each
// language puts them where its sentence needs them.
// This lives beside the image comparison because the students' self-check (raylab_check),
// which the handout carries with this folder, speaks the same languages.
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

// What the environment asks for: RAYLAB_LANG when it is "en" or "ja", else Japanese when
// LANG starts with "ja", else English.
Lang langFromEnvironment();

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

// One row of a message table. A pattern that quotes a list ("{parts}") says how its items
// are joined.
template <class Key>
struct MessageRow
{
    Key m_Key;
    const char *m_Pattern;
    const char *m_Join = "";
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
