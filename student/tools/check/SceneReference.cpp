#include "SceneReference.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <system_error>
#include <vector>

#include "core/InputError.h"
#include "core/Platform.h"
#include "scene/SceneSyntax.h"

namespace fs = std::filesystem;

namespace {

void appendNumber(std::string &out, double value)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", value);
    out += buffer;
}

void appendValue(std::string &out, const SceneValue &v)
{
    switch (v.m_Kind) {
    case SceneValue::Kind::Number:
        appendNumber(out, v.m_Number);
        break;
    case SceneValue::Kind::String: // its length first: any text inside stays one value
        out += "\"" + std::to_string(v.m_Text.size()) + ":" + v.m_Text;
        break;
    case SceneValue::Kind::Identifier:
        out += v.m_Text;
        break;
    case SceneValue::Kind::Tuple:
        out += "(";
        for (const double x : v.m_Tuple) {
            appendNumber(out, x);
            out += ",";
        }
        out += ")";
        break;
    }
}

void appendStatements(std::string &out, const std::vector<SceneStatement> &statements)
{
    for (const SceneStatement &s : statements) {
        out += s.m_Name;
        if (s.m_Kind == SceneStatement::Kind::Assignment) {
            out += "=";
            appendValue(out, s.m_Value);
        } else if (s.m_Kind == SceneStatement::Kind::Block) {
            out += "{";
            appendStatements(out, s.m_Children);
            out += "}";
        }
        out += ";";
    }
}

} // namespace

std::string sceneContent(const fs::path &scene)
{
    try {
        const SceneSyntax syntax = parseSceneFile(platform::pathToUtf8(scene));
        std::string content;
        appendStatements(content, syntax.m_Statements);
        return content;
    } catch (const InputError &) {
        return std::string();
    }
}

fs::path referenceFor(const fs::path &scene, std::string &sameAs)
{
    sameAs.clear();
    const std::string own = platform::pathToUtf8(scene.stem()) + ".png";
    const fs::path folder = scene.parent_path() / "references";
    const std::string content = sceneContent(scene);
    std::ifstream record(folder / kReferenceContents, std::ios::binary);
    std::vector<std::string> matching; // the images rendered from this content
    for (std::string line; !content.empty() && std::getline(record, line);) {
        const std::size_t tab = line.find('\t');
        if (tab != std::string::npos && line.compare(tab + 1, std::string::npos, content) == 0)
            matching.push_back(line.substr(0, tab));
    }
    if (matching.empty() || std::find(matching.begin(), matching.end(), own) != matching.end())
        return folder / platform::pathFromUtf8(own);
    const std::string &other = matching.front();
    sameAs = other.substr(0, other.size() - 4) + ".cfg";
    return folder / platform::pathFromUtf8(other);
}
