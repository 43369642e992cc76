// Errors in files the user gave us (scenes, meshes, images), with a position.
#pragma once

#include <stdexcept>
#include <string>

// Where in an input file something happened. line and column start at 1;
// 0 means "not known" (for example a position inside binary data).
struct SourcePos
{
    std::string m_File;
    long m_Line = 0;
    long m_Column = 0;

    // "file:line:column", "file:line" or "file", depending on what is known.
    std::string str() const
    {
        std::string s = m_File;
        if (m_Line > 0)
            s += ":" + std::to_string(m_Line);
        if (m_Line > 0 && m_Column > 0)
            s += ":" + std::to_string(m_Column);
        return s;
    }
};

// Thrown for malformed input. what() is "file:line:column: error: message".
class InputError : public std::runtime_error
{
public:
    InputError(const SourcePos &pos, const std::string &message)
        : std::runtime_error(pos.str() + ": error: " + message), m_Pos(pos), m_Message(message)
    {}

    const SourcePos &pos() const { return m_Pos; }
    const std::string &message() const { return m_Message; } // without the position

private:
    SourcePos m_Pos;
    std::string m_Message;
};
