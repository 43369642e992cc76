#include "Regions.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "core/Platform.h"

namespace regions {

namespace {

const std::string kBegin = "BEGIN";
const std::string kEnd = "END";
const std::string kAssignment = "ASSIGNMENT";

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string upper(std::string s)
{
    for (char &c : s)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

// Edit distance, small strings only: how near a word is to ASSIGNMENT.
std::size_t distance(const std::string &a, const std::string &b)
{
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); j++)
        row[j] = j;
    for (std::size_t i = 1; i <= a.size(); i++) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); j++) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

// The word of letters at text[at...], and at moved past it.
std::string wordAt(const std::string &text, std::size_t &at)
{
    const std::size_t start = at;
    while (at < text.size() && std::isalpha(static_cast<unsigned char>(text[at])))
        at++;
    return text.substr(start, at - start);
}

struct Marker
{
    bool m_Begin = false;
    std::string m_Name;
    long m_Column = 0; // of the "//"
};

// Whether line is a marker (filling marker), is none (false), or looks like one
// without being one (throws). A comment that starts with BEGIN or END followed by a
// word close to ASSIGNMENT (in any case) looks like one.
bool readMarker(const std::string &line, const std::string &path, long lineNumber, Marker &marker)
{
    const std::size_t slashes = line.find("//");
    if (slashes == std::string::npos)
        return false;
    std::size_t at = slashes + 2;
    while (at < line.size() && isBlank(line[at]))
        at++;
    const std::string first = upper(wordAt(line, at));
    if (first != kBegin && first != kEnd)
        return false;
    while (at < line.size() && isBlank(line[at]))
        at++;
    if (distance(upper(wordAt(line, at)), kAssignment) > 2)
        return false;

    const SourcePos pos{path, lineNumber, static_cast<long>(slashes) + 1};
    for (std::size_t i = 0; i < slashes; i++) {
        if (!isBlank(line[i]))
            throw InputError(SourcePos{path, lineNumber, static_cast<long>(i) + 1},
                             "expected a region marker alone on its line, found code before it");
    }
    marker.m_Begin = first == kBegin;
    marker.m_Column = pos.m_Column;
    const std::string keyword = (marker.m_Begin ? kBegin : kEnd) + " " + kAssignment;
    const std::string prefix = "// " + keyword;
    const std::size_t nameStart = slashes + prefix.size();
    std::size_t nameEnd = line.size();
    while (nameEnd > nameStart && isBlank(line[nameEnd - 1]))
        nameEnd--;
    const bool named = nameEnd > nameStart;
    if (line.compare(slashes, prefix.size(), prefix) != 0 ||
        (named && (line[nameStart] != ' ' || isBlank(line[nameStart + 1]))))
        throw InputError(pos, "expected '" + prefix + " <name>' (capitals, one space between the words)");
    const SourcePos namePos{path, lineNumber, static_cast<long>(nameStart) + 1};
    if (!named)
        throw InputError(namePos, "expected a region name after '" + prefix + "'");
    marker.m_Name = line.substr(nameStart + 1, nameEnd - nameStart - 1);
    if (std::any_of(marker.m_Name.begin(), marker.m_Name.end(), isBlank))
        throw InputError(SourcePos{path, lineNumber, static_cast<long>(nameStart) + 2},
                         "expected a region name of one word, found '" + marker.m_Name + "'");
    return true;
}

std::vector<std::string> splitLines(const std::string &text)
{
    std::vector<std::string> lines;
    std::size_t start = 0;
    for (std::size_t nl = text.find('\n'); nl != std::string::npos; nl = text.find('\n', start)) {
        lines.push_back(text.substr(start, nl - start));
        start = nl + 1;
    }
    lines.push_back(text.substr(start));
    return lines;
}

std::string joinLines(const std::vector<std::string> &lines)
{
    std::string text;
    for (std::size_t i = 0; i < lines.size(); i++)
        text += (i ? "\n" : "") + lines[i];
    return text;
}

std::string listOf(const std::vector<std::string> &names)
{
    std::string s;
    for (const std::string &n : names)
        s += (s.empty() ? "" : ", ") + n;
    return s.empty() ? "none" : s;
}

// Where a region's BEGIN marker is, for messages about it.
SourcePos beginOf(const RegionFile &file, const Region &region)
{
    const std::string &line = file.m_Lines[static_cast<std::size_t>(region.m_BeginLine) - 1];
    return SourcePos{file.m_Path, region.m_BeginLine, static_cast<long>(line.find("//")) + 1};
}

std::string readText(const std::string &path)
{
    std::ifstream in(platform::pathFromUtf8(path), std::ios::binary);
    std::ostringstream text;
    if (in)
        text << in.rdbuf();
    if (!in || in.bad())
        throw InputError(SourcePos{path, 0, 0}, "cannot read the file");
    return text.str();
}

} // namespace

const Region *RegionFile::find(const std::string &name) const
{
    for (const Region &r : m_Regions)
        if (r.m_Name == name)
            return &r;
    return nullptr;
}

std::vector<std::string> RegionFile::names() const
{
    std::vector<std::string> names;
    for (const Region &r : m_Regions)
        names.push_back(r.m_Name);
    return names;
}

RegionFile parseRegions(const std::string &text, const std::string &path)
{
    RegionFile file;
    file.m_Path = path;
    file.m_Lines = splitLines(text);
    Region *open = nullptr;
    long openColumn = 0;
    for (std::size_t i = 0; i < file.m_Lines.size(); i++) {
        const long number = static_cast<long>(i) + 1;
        const std::string &line = file.m_Lines[i];
        Marker m;
        if (!readMarker(line, path, number, m)) {
            if (open)
                open->m_Body += line + "\n";
            continue;
        }
        const SourcePos pos{path, number, m.m_Column};
        if (m.m_Begin) {
            if (open)
                throw InputError(pos, "BEGIN ASSIGNMENT " + m.m_Name + " inside region " + open->m_Name +
                                          " (begun at line " + std::to_string(open->m_BeginLine) +
                                          "): expected '// END ASSIGNMENT " + open->m_Name +
                                          "' first; regions do not nest");
            if (const Region *before = file.find(m.m_Name))
                throw InputError(pos, "region " + m.m_Name + " appears twice (first at line " +
                                          std::to_string(before->m_BeginLine) + "); expected each name once");
            file.m_Regions.push_back(Region{m.m_Name, static_cast<int>(number), 0, ""});
            open = &file.m_Regions.back();
            openColumn = m.m_Column;
        } else if (!open) {
            throw InputError(pos, "END ASSIGNMENT " + m.m_Name + " without a '// BEGIN ASSIGNMENT " + m.m_Name +
                                      "' before it");
        } else if (m.m_Name != open->m_Name) {
            throw InputError(pos, "END ASSIGNMENT " + m.m_Name + " closes region " + open->m_Name + " (begun at line " +
                                      std::to_string(open->m_BeginLine) + "): expected '// END ASSIGNMENT " +
                                      open->m_Name + "'");
        } else {
            open->m_EndLine = static_cast<int>(number);
            open = nullptr;
        }
    }
    if (open)
        throw InputError(SourcePos{path, open->m_BeginLine, openColumn},
                         "BEGIN ASSIGNMENT " + open->m_Name + " has no '// END ASSIGNMENT " + open->m_Name +
                             "' before the end of the file");
    return file;
}

std::vector<NumberedLine> outsideLines(const RegionFile &file)
{
    std::vector<NumberedLine> kept;
    std::size_t next = 0; // index into m_Regions of the next region
    for (std::size_t i = 0; i < file.m_Lines.size(); i++) {
        const int number = static_cast<int>(i) + 1;
        if (next < file.m_Regions.size() && number > file.m_Regions[next].m_BeginLine &&
            number < file.m_Regions[next].m_EndLine)
            continue;
        if (next < file.m_Regions.size() && number == file.m_Regions[next].m_EndLine)
            next++;
        kept.push_back(NumberedLine{number, file.m_Lines[i]});
    }
    return kept;
}

std::string outsideText(const RegionFile &file)
{
    std::vector<std::string> lines;
    for (const NumberedLine &l : outsideLines(file))
        lines.push_back(l.m_Text);
    return joinLines(lines);
}

RegionFile parseBodies(const std::string &text, const std::string &path)
{
    RegionFile bodies = parseRegions(text, path);
    for (const NumberedLine &l : outsideLines(bodies)) {
        const std::size_t first = l.m_Text.find_first_not_of(" \t\r");
        if (first == std::string::npos || l.m_Text.find("//") == first)
            continue; // a blank line, or a marker (parseRegions made sure of that)
        throw InputError(SourcePos{path, l.m_Number, static_cast<long>(first) + 1},
                         "expected '// BEGIN ASSIGNMENT <name>' or a blank line: a bodies file holds only regions");
    }
    return bodies;
}

RegionFile readRegionFile(const std::string &path) { return parseRegions(readText(path), path); }

RegionFile readBodiesFile(const std::string &path) { return parseBodies(readText(path), path); }

std::string splice(const RegionFile &base, const RegionFile &bodies, Unchanged unchanged)
{
    for (const Region &r : bodies.m_Regions) {
        const Region *target = base.find(r.m_Name);
        if (!target)
            throw InputError(beginOf(bodies, r), "region " + r.m_Name + " is not in " + base.m_Path +
                                                     " (expected one of: " + listOf(base.names()) + ")");
        if (unchanged == Unchanged::Refuse && target->m_Body == r.m_Body)
            throw InputError(beginOf(bodies, r), "region " + r.m_Name + " is the same as in " + base.m_Path +
                                                     ": expected only regions that differ");
    }
    std::string out;
    std::size_t next = 0;
    for (std::size_t i = 0; i < base.m_Lines.size(); i++) {
        const int number = static_cast<int>(i) + 1;
        const Region *region = next < base.m_Regions.size() ? &base.m_Regions[next] : nullptr;
        const Region *replacement = region ? bodies.find(region->m_Name) : nullptr;
        if (replacement && number > region->m_BeginLine && number < region->m_EndLine)
            continue;
        if (replacement && number == region->m_EndLine)
            out += replacement->m_Body;
        if (region && number == region->m_EndLine)
            next++;
        out += base.m_Lines[i];
        if (i + 1 < base.m_Lines.size())
            out += "\n";
    }
    return out;
}

} // namespace regions
