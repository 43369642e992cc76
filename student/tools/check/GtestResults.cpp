#include "GtestResults.h"

#include <nlohmann/json.hpp>

#include "core/InputError.h"
#include "mesh/ReadFile.h"

namespace {

using nlohmann::json;

// The characters of utf8 (valid UTF-8, as nlohmann-json gives) as code points; false when
// one is U+0100 or above.
bool latin1Bytes(const std::string &utf8, std::string &bytes)
{
    bytes.clear();
    for (std::size_t i = 0; i < utf8.size(); i++) {
        const auto c = static_cast<unsigned char>(utf8[i]);
        if (c < 0x80) {
            bytes += static_cast<char>(c);
        } else if ((c == 0xC2 || c == 0xC3) && i + 1 < utf8.size()) {
            const auto next = static_cast<unsigned char>(utf8[++i]);
            bytes += static_cast<char>(((c & 0x03) << 6) | (next & 0x3F));
        } else {
            return false;
        }
    }
    return true;
}

// The string member name of object o, "" when it has none.
std::string textOf(const json &o, const char *name)
{
    const auto it = o.find(name);
    return it != o.end() && it->is_string() ? gtestText(it->get<std::string>()) : std::string();
}

// The texts of the objects in array member name of test, joined by blank lines: the
// "failure" of each of "failures", the "message" of each of "skipped".
std::string joinedTexts(const json &test, const char *name, const char *field)
{
    std::string joined;
    const auto list = test.find(name);
    if (list == test.end() || !list->is_array())
        return joined;
    for (const json &item : *list) {
        const std::string t = item.is_object() ? textOf(item, field) : std::string();
        if (!t.empty())
            joined += (joined.empty() ? "" : "\n\n") + t;
    }
    return joined;
}

} // namespace

std::string gtestText(const std::string &text)
{
    std::string bytes;
    if (!latin1Bytes(text, bytes))
        return text;
    try {
        json(bytes).dump(); // throws where the bytes are not UTF-8 (error_handler_t::strict)
    } catch (const json::type_error &) {
        return text;
    }
    return bytes;
}

bool readGtestJson(const std::string &path, std::vector<GtestCase> &cases, std::string &error)
{
    std::string text;
    try {
        text = readWholeFile(path);
    } catch (const InputError &e) {
        error = e.what();
        return false;
    }
    const json root = json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (root.is_discarded()) {
        error = path + ": not JSON";
        return false;
    }
    const auto suites = root.is_object() ? root.find("testsuites") : root.end();
    if (suites == root.end() || !suites->is_array()) {
        error = path + ": no \"testsuites\": not GoogleTest's JSON";
        return false;
    }
    cases.clear();
    for (const json &suite : *suites) {
        const auto tests = suite.is_object() ? suite.find("testsuite") : suite.end();
        if (tests == suite.end() || !tests->is_array())
            continue;
        for (const json &t : *tests) {
            if (!t.is_object() || textOf(t, "status") == "NOTRUN") // filtered out or DISABLED_
                continue;
            GtestCase c;
            c.m_Suite = textOf(suite, "name");
            c.m_Name = textOf(t, "name");
            c.m_Message = joinedTexts(t, "failures", "failure");
            if (!c.m_Message.empty()) {
                c.m_Outcome = GtestCase::Outcome::Failed;
            } else if (textOf(t, "result") == "SKIPPED") {
                c.m_Outcome = GtestCase::Outcome::Skipped;
                c.m_Message = joinedTexts(t, "skipped", "message");
            }
            cases.push_back(c);
        }
    }
    return true;
}
