// The fields of the CSV files the grader writes (gradebook.csv, similarity.csv), and
// read back (class.html reads similarity.csv).
#pragma once

#include <string>
#include <vector>

// s as one CSV field (RFC 4180): quoted, with its quotes doubled, when it holds a comma,
// a quote or a line break; else as it is.
inline std::string csvField(const std::string &s)
{
    if (s.find_first_of(",\"\r\n") == std::string::npos)
        return s;
    std::string q = "\"";
    for (char c : s)
        q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

// The fields of one CSV line as csvField writes them (a quoted field's doubled quotes
// made single again; a line break inside a field is not read across lines).
inline std::vector<std::string> csvFields(const std::string &line)
{
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); i++) {
        const char c = line[i];
        if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"')
            fields.back() += line[++i];
        else if (c == '"')
            quoted = !quoted;
        else if (c == ',' && !quoted)
            fields.emplace_back();
        else
            fields.back() += c;
    }
    return fields;
}
