// Errors in files the user gave us (scenes, meshes, images), with a position.
#pragma once

#include <stdexcept>
#include <string>

// Where in an input file something happened. line and column start at 1;
// 0 means "not known" (for example a position inside binary data).
struct SourcePos
{
    std::string file;
    long line = 0;
    long column = 0;

    // "file:line:column", "file:line" or "file", depending on what is known.
    std::string str() const
    {
        std::string s = file;
        if (line > 0)
            s += ":" + std::to_string(line);
        if (line > 0 && column > 0)
            s += ":" + std::to_string(column);
        return s;
    }
};

// Thrown for malformed input. what() is "file:line:column: error: message".
class InputError : public std::runtime_error
{
public:
    InputError(const SourcePos &pos, const std::string &message)
        : std::runtime_error(pos.str() + ": error: " + message), m_Pos(pos), m_Message(message)
    {
    }

    const SourcePos &pos() const { return m_Pos; }
    const std::string &message() const { return m_Message; } // without the position

private:
    SourcePos m_Pos;
    std::string m_Message;
};
