// The syntax tree of a scene file (.cfg), before any meaning is given to names.
//
//   file       := statement*
//   statement  := name '{' statement* '}' [';']      -- a block
//               | name '=' value ';'                 -- an assignment
//               | name ';'                           -- a bare statement
//   value      := number | "string" | identifier | '(' number (',' number)* ')'
//   comments   := '//' to end of line  |  '/*' ... '*/'   (UTF-8 allowed inside)
//
//   name       := [A-Za-z_][A-Za-z0-9_]*            (identifier values look the same)
//   number     := [+-] (digits ['.' [digits]] | '.' digits) [(e|E) [+-] digits]   e.g. -1 .5 1e-3 +2
//   "string"   := no line break inside; the only escapes are \" and \\, any other
//                 backslash is itself ("C:\models\bunny.obj"); UTF-8 allowed inside
//
// Block comments do not nest. Blocks nest at most 64 deep. Outside comments and
// strings only ASCII is allowed; a UTF-8 byte order mark at the start is skipped.
// Lines end at LF, CRLF or CR; columns count UTF-8 characters (a tab is one).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/InputError.h"

struct SceneValue
{
    enum class Kind { Number, String, Identifier, Tuple };

    Kind m_Kind = Kind::Number;
    double m_Number = 0;         // Kind::Number
    std::string m_Text;          // Kind::String (unquoted, escapes resolved) or Kind::Identifier
    std::vector<double> m_Tuple; // Kind::Tuple
    SourcePos m_Pos;             // where the value starts
};

struct SceneStatement
{
    enum class Kind { Block, Assignment, Bare };

    Kind m_Kind = Kind::Bare;
    std::string m_Name;                     // the identifier that starts the statement
    SourcePos m_Pos;                        // where m_Name starts
    SceneValue m_Value;                     // Kind::Assignment
    std::vector<SceneStatement> m_Children; // Kind::Block
};

struct SceneSyntax
{
    std::string m_File;                       // the path it was read from
    std::vector<SceneStatement> m_Statements; // top level
};

// Parses scene text. fileName is used in positions. Throws InputError on a syntax
// error, saying what was expected ("expected ';' after value", ...).
SceneSyntax parseSceneText(std::string_view text, const std::string &fileName);

// Reads and parses a scene file (path in UTF-8). Throws InputError (also when it
// cannot be read, "cannot open scene file: ...", or is larger than 2 GiB).
SceneSyntax parseSceneFile(const std::string &path);
