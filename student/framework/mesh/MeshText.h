// Small text helpers shared by the mesh readers.
#pragma once

#include <string>
#include <string_view>

#include <fast_float/fast_float.h>

namespace meshtext {

// Blanks inside a line (line ends are handled separately).
inline bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }
inline bool isLineEnd(char c) { return c == '\n' || c == '\r'; }
inline bool isSpace(char c) { return isBlank(c) || isLineEnd(c); }

// Parses a decimal or scientific floating-point number (an optional leading '+' is
// accepted, as C's strtod does). Returns the end of the number, or nullptr when
// [first, last) does not start with one. "nan" and "inf" parse; callers reject them.
inline const char *parseReal(const char *first, const char *last, double &value)
{
    if (first != last && *first == '+') {
        ++first;
        if (first != last && (*first == '-' || *first == '+'))
            return nullptr;
    }
    fast_float::from_chars_result r = fast_float::from_chars(first, last, value);
    return r.ec == std::errc() ? r.ptr : nullptr;
}

// A token as it should appear in a message: quoted, cut after 40 characters,
// bytes outside printable ASCII written as \xNN.
inline std::string quote(std::string_view token)
{
    const size_t maxChars = 40;
    static const char hex[] = "0123456789abcdef";
    std::string s = "'";
    for (size_t i = 0; i < token.size() && i < maxChars; ++i) {
        unsigned char c = static_cast<unsigned char>(token[i]);
        if (c >= 0x20 && c < 0x7f) {
            s += static_cast<char>(c);
        } else {
            s += "\\x";
            s += hex[c >> 4];
            s += hex[c & 15];
        }
    }
    if (token.size() > maxChars)
        s += "...";
    return s + "'";
}

} // namespace meshtext
