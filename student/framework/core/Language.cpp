#include "core/Language.h"

#include <algorithm>

#include "core/Platform.h"

bool parseLang(const std::string &code, Lang &lang)
{
    if (code == "en")
        lang = Lang::En;
    else if (code == "ja")
        lang = Lang::Ja;
    else
        return false;
    return true;
}

const char *langCode(Lang lang) { return lang == Lang::Ja ? "ja" : "en"; }

Lang langFromEnvironment()
{
    Lang lang = Lang::En;
    if (const auto chosen = platform::environmentVariable("RAYLAB_LANG"); chosen && parseLang(*chosen, lang))
        return lang;
    for (const char *name : {"LC_ALL", "LC_MESSAGES", "LANG"}) {
        const auto locale = platform::environmentVariable(name);
        if (locale && !locale->empty())
            return locale->rfind("ja", 0) == 0 ? Lang::Ja : Lang::En;
    }
    return platform::userInterfaceIsJapanese() ? Lang::Ja : Lang::En;
}

Lang processLang()
{
    static const Lang lang = langFromEnvironment();
    return lang;
}

std::string fillIn(const std::string &pattern, const MessageValues &values)
{
    std::string text;
    for (size_t i = 0; i < pattern.size();) {
        const size_t close = pattern[i] == '{' ? pattern.find('}', i) : std::string::npos;
        std::string name = close == std::string::npos ? "" : pattern.substr(i + 1, close - i - 1);
        const bool capital = !name.empty() && name[0] == '^';
        if (capital)
            name.erase(0, 1);
        const auto value = std::find_if(values.begin(), values.end(), [&](const auto &v) { return v.first == name; });
        if (name.empty() || value == values.end()) {
            text += pattern[i++];
            continue;
        }
        std::string written = value->second;
        if (capital && !written.empty() && written[0] >= 'a' && written[0] <= 'z')
            written[0] = char(written[0] - 'a' + 'A');
        text += written;
        i = close + 1;
    }
    return text;
}

std::string say(const Text &text, Lang lang, const MessageValues &values)
{
    return fillIn(patternIn(text, lang), values);
}
