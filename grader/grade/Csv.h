// A field of the CSV files the grader writes (gradebook.csv, similarity.csv).
#pragma once

#include <string>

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
