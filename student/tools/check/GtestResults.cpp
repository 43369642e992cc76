#include "GtestResults.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/Platform.h"

namespace {

constexpr int kMaxDepth = 64; // GoogleTest nests 5 deep; anything deeper is not its file

class JsonParser
{
public:
    explicit JsonParser(const std::string &text) : m_Text(text) {}

    bool parseDocument(JsonValue &value)
    {
        if (!parseValue(value, 0))
            return false;
        skipSpace();
        return m_At == m_Text.size() || fail("text after the end of the JSON value");
    }

    std::string m_Error;

private:
    bool fail(const std::string &what)
    {
        if (m_Error.empty()) {
            long line = 1;
            for (std::size_t i = 0; i < m_At && i < m_Text.size(); i++)
                line += m_Text[i] == '\n';
            m_Error = "line " + std::to_string(line) + ": " + what;
        }
        return false;
    }

    void skipSpace()
    {
        while (m_At < m_Text.size() &&
               (m_Text[m_At] == ' ' || m_Text[m_At] == '\t' || m_Text[m_At] == '\n' || m_Text[m_At] == '\r'))
            m_At++;
    }

    bool take(char c)
    {
        skipSpace();
        if (m_At < m_Text.size() && m_Text[m_At] == c) {
            m_At++;
            return true;
        }
        return false;
    }

    bool word(const char *w)
    {
        const std::string s = w;
        if (m_Text.compare(m_At, s.size(), s) != 0)
            return false;
        m_At += s.size();
        return true;
    }

    bool parseValue(JsonValue &v, int depth)
    {
        if (depth > kMaxDepth)
            return fail("nested too deep");
        skipSpace();
        if (m_At >= m_Text.size())
            return fail("unexpected end of the text");
        const char c = m_Text[m_At];
        if (c == '{')
            return parseObject(v, depth);
        if (c == '[')
            return parseArray(v, depth);
        if (c == '"') {
            v.m_Kind = JsonValue::Kind::String;
            return parseString(v.m_String);
        }
        if (word("true") || word("false")) {
            v.m_Kind = JsonValue::Kind::Bool;
            v.m_Bool = c == 't';
            return true;
        }
        if (word("null"))
            return true;
        return parseNumber(v);
    }

    bool parseNumber(JsonValue &v)
    {
        const char *start = m_Text.c_str() + m_At;
        char *end = nullptr;
        v.m_Number = std::strtod(start, &end);
        if (end == start)
            return fail("expected a value");
        v.m_Kind = JsonValue::Kind::Number;
        m_At += static_cast<std::size_t>(end - start);
        return true;
    }

    bool parseObject(JsonValue &v, int depth)
    {
        v.m_Kind = JsonValue::Kind::Object;
        m_At++; // '{'
        if (take('}'))
            return true;
        do {
            std::string name;
            skipSpace();
            if (m_At >= m_Text.size() || m_Text[m_At] != '"')
                return fail("expected a member's name");
            if (!parseString(name))
                return false;
            if (!take(':'))
                return fail("expected ':'");
            v.m_Members.emplace_back(name, JsonValue());
            if (!parseValue(v.m_Members.back().second, depth + 1))
                return false;
        } while (take(','));
        return take('}') || fail("expected ',' or '}'");
    }

    bool parseArray(JsonValue &v, int depth)
    {
        v.m_Kind = JsonValue::Kind::Array;
        m_At++; // '['
        if (take(']'))
            return true;
        do {
            v.m_Items.emplace_back();
            if (!parseValue(v.m_Items.back(), depth + 1))
                return false;
        } while (take(','));
        return take(']') || fail("expected ',' or ']'");
    }

    // Four hex digits at m_At.
    bool hex4(unsigned &code)
    {
        code = 0;
        for (int i = 0; i < 4; i++, m_At++) {
            const char c = m_At < m_Text.size() ? m_Text[m_At] : '\0';
            const int digit = c >= '0' && c <= '9'   ? c - '0'
                              : c >= 'a' && c <= 'f' ? c - 'a' + 10
                              : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                                     : -1;
            if (digit < 0)
                return fail("expected four hex digits after \\u");
            code = code * 16 + static_cast<unsigned>(digit);
        }
        return true;
    }

    static void appendUtf8(std::string &out, unsigned code)
    {
        if (code < 0x80) {
            out += static_cast<char>(code);
        } else if (code < 0x800) {
            out += static_cast<char>(0xC0 | (code >> 6));
            out += static_cast<char>(0x80 | (code & 0x3F));
        } else if (code < 0x10000) {
            out += static_cast<char>(0xE0 | (code >> 12));
            out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (code & 0x3F));
        } else {
            out += static_cast<char>(0xF0 | (code >> 18));
            out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
            out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (code & 0x3F));
        }
    }

    // A \u escape (m_At after the 'u'), with the second half of a surrogate pair; a lone
    // surrogate becomes U+FFFD.
    bool unicodeEscape(std::string &out)
    {
        unsigned code = 0;
        if (!hex4(code))
            return false;
        if (code >= 0xD800 && code <= 0xDBFF && m_Text.compare(m_At, 2, "\\u") == 0) {
            const std::size_t back = m_At;
            m_At += 2;
            unsigned low = 0;
            if (!hex4(low))
                return false;
            if (low >= 0xDC00 && low <= 0xDFFF)
                code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
            else
                m_At = back;
        }
        appendUtf8(out, code >= 0xD800 && code <= 0xDFFF ? 0xFFFD : code);
        return true;
    }

    bool parseString(std::string &out)
    {
        m_At++; // '"'
        while (m_At < m_Text.size() && m_Text[m_At] != '"') {
            const char c = m_Text[m_At++];
            if (c != '\\') {
                out += c;
                continue;
            }
            const char e = m_At < m_Text.size() ? m_Text[m_At++] : '\0';
            const char *const plain = "\"\\/bfnrt", *const meant = "\"\\/\b\f\n\r\t";
            const char *found = e ? std::strchr(plain, e) : nullptr;
            if (found)
                out += meant[found - plain];
            else if (e != 'u' || !unicodeEscape(out))
                return fail("bad escape in a string");
        }
        return take('"') || fail("unterminated string");
    }

    const std::string &m_Text;
    std::size_t m_At = 0;
};

// The texts of the objects in array member name of v, joined by blank lines: the
// "failure" of each of "failures", the "message" of each of "skipped".
std::string joinedTexts(const JsonValue &v, const char *name, const char *field)
{
    std::string joined;
    if (const JsonValue *list = v.member(name))
        for (const JsonValue &item : list->m_Items) {
            const std::string t = item.text(field);
            if (!t.empty())
                joined += (joined.empty() ? "" : "\n\n") + t;
        }
    return joined;
}

} // namespace

const JsonValue *JsonValue::member(const std::string &name) const
{
    for (const auto &m : m_Members)
        if (m.first == name)
            return &m.second;
    return nullptr;
}

std::string JsonValue::text(const std::string &name) const
{
    const JsonValue *v = member(name);
    return v && v->m_Kind == Kind::String ? v->m_String : std::string();
}

bool parseJson(const std::string &text, JsonValue &value, std::string &error)
{
    JsonParser parser(text);
    value = JsonValue();
    if (parser.parseDocument(value))
        return true;
    error = parser.m_Error;
    return false;
}

bool readGtestJson(const std::string &path, std::vector<GtestCase> &cases, std::string &error)
{
    std::FILE *file = platform::openFile(platform::pathFromUtf8(path), "rb");
    if (!file) {
        error = path + ": " + platform::errorText(errno);
        return false;
    }
    std::string text;
    char buffer[65536];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, file)) > 0;)
        text.append(buffer, n);
    std::fclose(file);
    JsonValue root;
    if (!parseJson(text, root, error)) {
        error = path + ": " + error;
        return false;
    }
    const JsonValue *suites = root.member("testsuites");
    if (!suites || suites->m_Kind != JsonValue::Kind::Array) {
        error = path + ": no \"testsuites\": not GoogleTest's JSON";
        return false;
    }
    cases.clear();
    for (const JsonValue &suite : suites->m_Items) {
        const JsonValue *tests = suite.member("testsuite");
        for (const JsonValue &t : tests ? tests->m_Items : std::vector<JsonValue>()) {
            if (t.text("status") == "NOTRUN") // filtered out or DISABLED_
                continue;
            GtestCase c;
            c.m_Suite = suite.text("name");
            c.m_Name = t.text("name");
            c.m_Message = joinedTexts(t, "failures", "failure");
            if (!c.m_Message.empty())
                c.m_Outcome = GtestCase::Outcome::Failed;
            else if (t.text("result") == "SKIPPED") {
                c.m_Outcome = GtestCase::Outcome::Skipped;
                c.m_Message = joinedTexts(t, "skipped", "message");
            }
            cases.push_back(c);
        }
    }
    return true;
}
