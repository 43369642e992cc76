#include "StudentCode.h"

#include <algorithm>
#include <cctype>
#include <map>

#include "Regions.h"

namespace similarity {

namespace {

// text with its comments and string/character literals blanked (same length, newlines
// kept): what brace matching and name search read.
std::string codeOnly(const std::string &text)
{
    std::string code = text;
    enum { Code, Line, Block, Quote } state = Code;
    char quote = 0;
    for (std::size_t i = 0; i < text.size(); i++) {
        const char c = text[i], next = i + 1 < text.size() ? text[i + 1] : '\0';
        switch (state) {
        case Code:
            if (c == '/' && next == '/')
                state = Line;
            else if (c == '/' && next == '*')
                state = Block;
            else if (c == '"' || c == '\'')
                state = Quote, quote = c;
            if (state != Code)
                code[i] = ' ';
            continue;
        case Line:
            if (c == '\n')
                state = Code;
            break;
        case Block:
            if (c == '*' && next == '/')
                code[i + 1] = ' ', i++, state = Code;
            break;
        case Quote:
            if (c == '\\' && next != '\n')
                code[i + 1] = ' ', i++;
            else if (c == quote || c == '\n')
                state = Code;
            break;
        }
        if (c != '\n')
            code[i] = ' ';
    }
    return code;
}

bool isNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The position just past the bracket that closes the one at code[open], or npos.
std::size_t pastClosing(const std::string &code, std::size_t open)
{
    const char opening = code[open], closing = opening == '(' ? ')' : '}';
    int depth = 0;
    for (std::size_t i = open; i < code.size(); i++) {
        depth += code[i] == opening;
        depth -= code[i] == closing;
        if (depth == 0)
            return i + 1;
    }
    return std::string::npos;
}

std::size_t skipSpace(const std::string &code, std::size_t at)
{
    while (at < code.size() && std::isspace(static_cast<unsigned char>(code[at])))
        at++;
    return at;
}

} // namespace

const std::vector<std::string> &assignmentFunctions(const std::string &fileName)
{
    static const std::map<std::string, std::vector<std::string>> functions = {
        {"TriangleMesh.cpp", {"TriangleMesh::hit", "TriangleMesh::shadowHit"}},
        {"MeshLoader.cpp", {"MeshLoader::computeSmoothNormals"}},
        {"Triangle.cpp", {"Triangle::hit"}},
    };
    static const std::vector<std::string> none;
    const auto it = functions.find(fileName);
    return it == functions.end() ? none : it->second;
}

std::string functionBody(const std::string &text, const std::string &function)
{
    const std::string code = codeOnly(text);
    for (std::size_t at = code.find(function); at != std::string::npos; at = code.find(function, at + 1)) {
        const std::size_t end = at + function.size();
        if ((at > 0 && (isNameChar(code[at - 1]) || code[at - 1] == ':')) ||
            (end < code.size() && isNameChar(code[end])))
            continue;
        std::size_t open = skipSpace(code, end);
        if (open >= code.size() || code[open] != '(')
            continue;
        // Past the parameters, the qualifiers (const, noexcept, override) up to the body;
        // a ';' first is a declaration or a call.
        std::size_t i = pastClosing(code, open);
        while (i < code.size() && code[i] != '{' && code[i] != ';' && code[i] != '}')
            i++;
        if (i >= code.size() || code[i] != '{')
            continue;
        const std::size_t close = pastClosing(code, i);
        if (close == std::string::npos)
            return text.substr(i + 1);
        return text.substr(i + 1, close - 1 - (i + 1));
    }
    return "";
}

std::vector<Piece> studentPieces(const std::string &fileName, const std::string &text,
                                 const std::vector<std::string> &regionNames)
{
    std::vector<Piece> pieces;
    try {
        const regions::RegionFile file = regions::parseRegions(text, fileName);
        for (const std::string &name : regionNames)
            if (const regions::Region *r = file.find(name))
                pieces.push_back({fileName, name, false, r->m_Body});
        if (pieces.size() == regionNames.size())
            return pieces;
    } catch (const InputError &) {
        // malformed markers: as if there were none
    }
    return wholeFunctions(fileName, text);
}

std::vector<Piece> wholeFunctions(const std::string &fileName, const std::string &text)
{
    std::vector<Piece> pieces;
    for (const std::string &function : assignmentFunctions(fileName))
        pieces.push_back({fileName, function, true, functionBody(text, function)});
    return pieces;
}

std::string piecesAsSource(const std::vector<Piece> &pieces)
{
    std::string source;
    for (const Piece &p : pieces) {
        source += "// " + p.m_File + ": " + p.m_Name + (p.m_WholeFunction ? " (whole function)" : "") + "\n";
        source += "void piece()\n{\n" + p.m_Body;
        if (!p.m_Body.empty() && p.m_Body.back() != '\n')
            source += "\n";
        source += "}\n";
    }
    return source;
}

} // namespace similarity
