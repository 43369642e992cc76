// Reads scene text into a SceneSyntax tree. See SceneSyntax.h for the grammar.
//
// Two layers: a Lexer that turns bytes into tokens (skipping whitespace and
// comments and keeping track of line and column), and a Parser that checks the
// order of the tokens and builds the statements. Both report problems as
// InputError at the exact place the problem starts.
//
// Positions: lines start at 1 and end at LF, CRLF or a lone CR. Columns start
// at 1 and count characters (UTF-8 code points), so a Japanese character in a
// comment or string moves the column by one, as does a tab.

#include "scene/SceneSyntax.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <system_error>
#include <utility>

#include <fast_float/fast_float.h>

#include "mesh/ReadFile.h"

namespace {

constexpr int kMaxBlockDepth = 64;

bool isNameStart(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }

bool isDigit(char c) { return c >= '0' && c <= '9'; }

bool isNameChar(char c) { return isNameStart(c) || isDigit(c); }

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

// UTF-8 continuation bytes (10xxxxxx) belong to the character before them, so
// they do not move the column.
bool isContinuationByte(unsigned char c) { return (c & 0xC0) == 0x80; }

std::string hex(std::uint32_t value, int digits)
{
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "%0*X", digits, static_cast<unsigned>(value));
    return buffer;
}

// ---------------------------------------------------------------------------
// Explaining a stray non-ASCII character.

struct DecodedChar
{
    std::uint32_t m_CodePoint = 0;
    std::size_t m_Length = 0; // bytes; 0 when the bytes are not valid UTF-8
};

// Decodes the UTF-8 sequence at the start of bytes (which is not empty).
DecodedChar decodeUtf8(std::string_view bytes)
{
    const auto lead = static_cast<unsigned char>(bytes[0]);
    std::size_t length = 0;
    std::uint32_t cp = 0;
    std::uint32_t minimum = 0; // smallest code point allowed for this length (no overlong forms)
    if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2, cp = lead & 0x1F, minimum = 0x80;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3, cp = lead & 0x0F, minimum = 0x800;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4, cp = lead & 0x07, minimum = 0x10000;
    } else {
        return {};
    }
    if (bytes.size() < length)
        return {};
    for (std::size_t i = 1; i < length; ++i) {
        const auto c = static_cast<unsigned char>(bytes[i]);
        if (!isContinuationByte(c))
            return {};
        cp = (cp << 6) | (c & 0x3F);
    }
    const bool surrogate = cp >= 0xD800 && cp <= 0xDFFF;
    if (cp < minimum || cp > 0x10FFFF || surrogate)
        return {};
    return {cp, length};
}

// The ASCII character someone most likely meant by a look-alike, or 0.
char asciiLookalike(std::uint32_t cp)
{
    if (cp >= 0xFF01 && cp <= 0xFF5E) // full-width forms of '!' .. '~'
        return static_cast<char>(cp - 0xFF01 + '!');
    switch (cp) {
    case 0x3000: // ideographic (full-width) space
    case 0x00A0: // no-break space, often pasted from web pages
        return ' ';
    case 0x3001:
        return ','; // 、
    case 0x3002:
        return '.'; // 。
    case 0x201C:
    case 0x201D:
        return '"'; // curly double quotes
    case 0x2212:
    case 0x2013:
    case 0x2014:
        return '-'; // minus sign, dashes
    default:
        return 0;
    }
}

[[noreturn]] void fail(const SourcePos &pos, const Text &message, const WordedValues &values = {})
{
    throw InputError(pos, message, values);
}

Worded describeAsciiChar(char c)
{
    if (c == ' ')
        return {"an ASCII space", "半角スペース"};
    return {std::string("ASCII '") + c + "'", std::string("半角の '") + c + "'"};
}

// Fails on a non-ASCII byte sequence found outside comments and strings.
[[noreturn]] void failOnNonAscii(const SourcePos &pos, std::string_view rest)
{
    const DecodedChar decoded = decodeUtf8(rest);
    if (decoded.m_Length == 0) {
        const auto byte = static_cast<unsigned char>(rest[0]);
        fail(pos,
             {"unexpected byte 0x{byte}, which is not valid UTF-8 (save the scene file as UTF-8)",
              "バイト 0x{byte} は UTF-8 として正しくありません (シーンファイルを UTF-8 で保存してください)"},
             {{"byte", hex(byte, 2)}});
    }
    const char ascii = asciiLookalike(decoded.m_CodePoint);
    const WordedValues values = {{"char", std::string(rest.substr(0, decoded.m_Length))},
                                 {"code", "U+" + hex(decoded.m_CodePoint, 4)},
                                 {"ascii", describeAsciiChar(ascii)}};
    const bool fullWidth =
        decoded.m_CodePoint == 0x3000 || (decoded.m_CodePoint >= 0xFF01 && decoded.m_CodePoint <= 0xFF5E);
    if (fullWidth)
        fail(pos,
             {"unexpected full-width character '{char}' ({code}); use {ascii}",
              "全角文字 '{char}' ({code}) は使えません。{ascii} を使ってください"},
             values);
    if (ascii != 0)
        fail(pos,
             {"unexpected character '{char}' ({code}); use {ascii}",
              "文字 '{char}' ({code}) は使えません。{ascii} を使ってください"},
             values);
    fail(pos,
         {"unexpected character '{char}' ({code}); only ASCII is allowed outside comments and strings",
          "文字 '{char}' ({code}) は使えません。コメントと文字列の外に書けるのは ASCII 文字だけです"},
         values);
}

// Fails on an ASCII byte that starts no token.
[[noreturn]] void failOnAsciiByte(const SourcePos &pos, char c)
{
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7F)
        fail(pos, {"unexpected control character U+{code}", "制御文字 U+{code} は書けません"},
             {{"code", hex(byte, 4)}});
    if (c == '\'')
        fail(pos, {"unexpected character '''; strings are written in double quotes \"...\"",
                   "ここに ''' は書けません。文字列はダブルクォート \"...\" で囲みます"});
    fail(pos, {"unexpected character '{char}'", "ここに '{char}' は書けません"}, {{"char", std::string(1, c)}});
}

// ---------------------------------------------------------------------------
// Tokens.

struct Token
{
    enum class Kind { Name, Number, String, LBrace, RBrace, Semicolon, Equals, LParen, RParen, Comma, End };

    Kind m_Kind = Kind::End;
    std::string m_Text;  // Name: the name; Number: as written; String: unquoted, escapes resolved
    double m_Number = 0; // Number
    SourcePos m_Pos;     // first character
    SourcePos m_End;     // just after the last character
};

// How a token is named in "found ..." parts of messages.
Worded describe(const Token &token)
{
    switch (token.m_Kind) {
    case Token::Kind::Name:
    case Token::Kind::Number:
        return "'" + token.m_Text + "'";
    case Token::Kind::String:
        return {"a string", "文字列"};
    case Token::Kind::LBrace:
        return "'{'";
    case Token::Kind::RBrace:
        return "'}'";
    case Token::Kind::Semicolon:
        return "';'";
    case Token::Kind::Equals:
        return "'='";
    case Token::Kind::LParen:
        return "'('";
    case Token::Kind::RParen:
        return "')'";
    case Token::Kind::Comma:
        return "','";
    case Token::Kind::End:
        return {"end of file", "ファイルの終わり"};
    }
    return "?";
}

// ---------------------------------------------------------------------------
// The lexer.

class Lexer
{
public:
    Lexer(std::string_view text, const std::string &fileName) : m_Text(text), m_File(fileName)
    {
        if (m_Text.substr(0, 3) == "\xEF\xBB\xBF") // UTF-8 byte order mark: not part of line 1
            m_Index = 3;
    }

    // The next token; Kind::End (positioned at the end of the text) when none is left.
    Token next()
    {
        skipSpaceAndComments();
        if (atEnd())
            return punctuation(Token::Kind::End, 0);
        const char c = peek();
        if (isNameStart(c))
            return lexName();
        if (startsNumber())
            return lexNumber();
        if (c == '"')
            return lexString();
        return lexPunctuation();
    }

private:
    std::string_view m_Text;
    std::string m_File;
    std::size_t m_Index = 0;
    long m_Line = 1;
    long m_Column = 1;

    bool atEnd() const { return m_Index >= m_Text.size(); }

    // The byte `ahead` places on, or '\0' past the end.
    char peek(std::size_t ahead = 0) const { return m_Index + ahead < m_Text.size() ? m_Text[m_Index + ahead] : '\0'; }

    SourcePos here() const { return SourcePos{m_File, m_Line, m_Column}; }

    // Moves over one byte, keeping line and column up to date.
    void advance()
    {
        const char c = m_Text[m_Index++];
        if (c == '\n' || (c == '\r' && peek() != '\n')) { // the '\r' of CRLF is left to its '\n'
            ++m_Line;
            m_Column = 1;
        } else if (c != '\r' && !isContinuationByte(static_cast<unsigned char>(c))) {
            ++m_Column;
        }
    }

    void skipSpaceAndComments()
    {
        while (!atEnd()) {
            if (isSpace(peek()))
                advance();
            else if (peek() == '/' && peek(1) == '/')
                skipLineComment();
            else if (peek() == '/' && peek(1) == '*')
                skipBlockComment();
            else
                return;
        }
    }

    void skipLineComment()
    {
        while (!atEnd() && peek() != '\n' && peek() != '\r')
            advance();
    }

    void skipBlockComment()
    {
        const SourcePos start = here();
        advance(), advance(); // "/*"
        while (!(peek() == '*' && peek(1) == '/')) {
            if (atEnd())
                fail(start, {"unterminated comment: '/*' has no matching '*/'",
                             "コメントが閉じていません: '/*' に対応する '*/' がありません"});
            advance();
        }
        advance(), advance(); // "*/"
    }

    // Makes a token of the next `length` bytes, all of them ASCII punctuation.
    Token punctuation(Token::Kind kind, int length)
    {
        Token token;
        token.m_Kind = kind;
        token.m_Pos = here();
        for (int i = 0; i < length; ++i)
            advance();
        token.m_End = here();
        return token;
    }

    Token lexPunctuation()
    {
        switch (peek()) {
        case '{':
            return punctuation(Token::Kind::LBrace, 1);
        case '}':
            return punctuation(Token::Kind::RBrace, 1);
        case ';':
            return punctuation(Token::Kind::Semicolon, 1);
        case '=':
            return punctuation(Token::Kind::Equals, 1);
        case '(':
            return punctuation(Token::Kind::LParen, 1);
        case ')':
            return punctuation(Token::Kind::RParen, 1);
        case ',':
            return punctuation(Token::Kind::Comma, 1);
        default:
            break;
        }
        if (peek() == '*' && peek(1) == '/')
            fail(here(), {"unexpected '*/' with no comment open", "コメントが始まっていないのに '*/' があります"});
        if (static_cast<unsigned char>(peek()) >= 0x80)
            failOnNonAscii(here(), m_Text.substr(m_Index));
        failOnAsciiByte(here(), peek());
    }

    Token lexName()
    {
        Token token;
        token.m_Kind = Token::Kind::Name;
        token.m_Pos = here();
        while (!atEnd() && isNameChar(peek())) {
            token.m_Text += peek();
            advance();
        }
        token.m_End = here();
        return token;
    }

    // A number starts with a digit, or with a sign or '.' directly followed by one
    // (or a sign and ".digit", as in -.5).
    bool startsNumber() const
    {
        std::size_t i = 0;
        if (peek(i) == '+' || peek(i) == '-')
            ++i;
        if (peek(i) == '.')
            ++i;
        return isDigit(peek(i));
    }

    // Moves over digits; returns how many.
    int skipDigits()
    {
        int count = 0;
        for (; isDigit(peek()); ++count)
            advance();
        return count;
    }

    // number := [sign] (digits ['.' digits*] | '.' digits) [('e'|'E') [sign] digits]
    Token lexNumber()
    {
        Token token;
        token.m_Kind = Token::Kind::Number;
        token.m_Pos = here();
        const std::size_t begin = m_Index;
        if (peek() == '+' || peek() == '-')
            advance();
        skipDigits();
        if (peek() == '.') {
            advance();
            skipDigits();
        }
        const bool signedExponent = peek(1) == '+' || peek(1) == '-';
        if ((peek() == 'e' || peek() == 'E') && isDigit(peek(signedExponent ? 2 : 1))) {
            advance();
            if (signedExponent)
                advance();
            skipDigits();
        }
        failIfGlued(token.m_Pos, begin);
        token.m_Text = std::string(m_Text.substr(begin, m_Index - begin));
        token.m_Number = convertNumber(token.m_Text, token.m_Pos);
        token.m_End = here();
        return token;
    }

    // "1.2.3", "12abc", "1e": letters, digits or dots right after a number mean it
    // was not meant as one.
    void failIfGlued(const SourcePos &pos, std::size_t begin)
    {
        const char c = peek();
        if (!isNameChar(c) && c != '.')
            return;
        std::size_t end = m_Index;
        while (end < m_Text.size() &&
               (isNameChar(m_Text[end]) || m_Text[end] == '.' || m_Text[end] == '+' || m_Text[end] == '-'))
            ++end;
        failOnMalformedNumber(pos, std::string(m_Text.substr(begin, end - begin)));
    }

    double convertNumber(const std::string &text, const SourcePos &pos) const
    {
        // The lexer has checked the form ([sign] digits [. digits] [e [sign] digits]), so
        // no "inf", "nan" or hexadecimal gets here. fast_float (as std::from_chars) does
        // not take a leading '+', and ignores the locale, which we want. It rounds
        // correctly, like std::from_chars, but gives infinity for a number too large and
        // 0 for one too small instead of an error (newer versions do report it): both are
        // out of range here, on every platform alike.
        const char *first = text.data() + (text[0] == '+' ? 1 : 0);
        const char *last = text.data() + text.size();
        double value = 0;
        const fast_float::from_chars_result result = fast_float::from_chars(first, last, value);
        const bool outOfRange = result.ec == std::errc::result_out_of_range;
        if ((result.ec != std::errc() && !outOfRange) || result.ptr != last)
            failOnMalformedNumber(pos, text);
        if (outOfRange || std::isinf(value) || (value == 0 && hasNonZeroDigit(first, last)))
            fail(pos, {"number '{number}' is out of range", "数値 '{number}' は扱える範囲を超えています"},
                 {{"number", text}});
        return value;
    }

    [[noreturn]] static void failOnMalformedNumber(const SourcePos &pos, const std::string &text)
    {
        fail(pos, {"malformed number '{number}'", "数値 '{number}' の書き方が正しくありません"}, {{"number", text}});
    }

    // Whether the digits before the exponent of a number include one other than 0
    // (so that the number is not 0, whatever it was rounded to).
    static bool hasNonZeroDigit(const char *first, const char *last)
    {
        for (; first != last && *first != 'e' && *first != 'E'; ++first)
            if (*first >= '1' && *first <= '9')
                return true;
        return false;
    }

    // A string: '"' ... '"' on one line. Only \" (a quote) and \\ (a backslash) are
    // escapes; any other backslash is an ordinary character, so that a Windows path
    // such as "C:\models\bunny.obj" reads as written.
    Token lexString()
    {
        Token token;
        token.m_Kind = Token::Kind::String;
        token.m_Pos = here();
        advance();                 // opening quote
        bool escapedQuote = false; // a \" was read: perhaps meant as a path's last backslash
        while (peek() != '"') {
            if (atEnd() || peek() == '\n' || peek() == '\r')
                fail(token.m_Pos,
                     {"unterminated string: missing closing '\"' before the end of the line{hint}",
                      "文字列が閉じていません: 行の終わりまでに閉じる '\"' がありません{hint}"},
                     {{"hint", escapedQuote ? Worded(" (\\\" is a quote inside the string; write a backslash "
                                                     "just before the closing quote as \\\\)",
                                                     " (\\\" は文字列の中の引用符です。閉じる引用符の直前の"
                                                     "バックスラッシュは \\\\ と書いてください)")
                                            : Worded("")}});
            if (peek() == '\\' && (peek(1) == '"' || peek(1) == '\\')) {
                escapedQuote = escapedQuote || peek(1) == '"';
                advance(); // the backslash; the character it escapes follows
            }
            token.m_Text += peek();
            advance();
        }
        advance(); // closing quote
        token.m_End = here();
        return token;
    }
};

// ---------------------------------------------------------------------------
// The parser.

class Parser
{
public:
    Parser(std::string_view text, const std::string &fileName) : m_Lexer(text, fileName) {}

    std::vector<SceneStatement> parseFile() { return parseStatements(nullptr, 0); }

private:
    Lexer m_Lexer;
    std::optional<Token> m_Next; // one token of lookahead

    const Token &peek()
    {
        if (!m_Next)
            m_Next = m_Lexer.next();
        return *m_Next;
    }

    Token take()
    {
        Token token = peek();
        m_Next.reset();
        return token;
    }

    bool peekIs(Token::Kind kind) { return peek().m_Kind == kind; }

    // The block whose statements are being read, for the error when its '}' is missing.
    struct OpenBlock
    {
        std::string m_Name;
        long m_BraceLine = 0; // the line of its '{'
    };

    // Statements up to the end of the file (block == nullptr), or up to and
    // including the '}' that closes *block.
    std::vector<SceneStatement> parseStatements(const OpenBlock *block, int depth)
    {
        std::vector<SceneStatement> statements;
        for (;;) {
            if (peekIs(Token::Kind::End)) {
                if (block == nullptr)
                    return statements;
                fail(peek().m_Pos,
                     {"expected '}' to close block '{name}' opened at line {line}, found end of file",
                      "{line} 行目で開いたブロック '{name}' を閉じる '}' がないまま、ファイルが終わっています"},
                     {{"name", block->m_Name}, {"line", std::to_string(block->m_BraceLine)}});
            }
            if (peekIs(Token::Kind::RBrace)) {
                if (block == nullptr)
                    fail(peek().m_Pos,
                         {"unexpected '}' with no block open", "開いているブロックがないのに '}' があります"});
                take();
                return statements;
            }
            statements.push_back(parseStatement(depth));
        }
    }

    SceneStatement parseStatement(int depth)
    {
        if (!peekIs(Token::Kind::Name))
            fail(peek().m_Pos,
                 {"expected a name at the start of a statement, found {found}",
                  "文の始めには名前が必要ですが、{found}があります"},
                 {{"found", describe(peek())}});
        const Token name = take();
        SceneStatement statement;
        statement.m_Name = name.m_Text;
        statement.m_Pos = name.m_Pos;
        switch (peek().m_Kind) {
        case Token::Kind::LBrace:
            parseBlockRest(statement, depth + 1);
            break;
        case Token::Kind::Equals:
            parseAssignmentRest(statement);
            break;
        case Token::Kind::Semicolon:
            take();
            statement.m_Kind = SceneStatement::Kind::Bare;
            break;
        default:
            // Placed just after the name, where the missing '{', '=' or ';' belongs
            // (the token found may well be on a later line).
            fail(name.m_End,
                 {"expected '{', '=' or ';' after '{name}', found {found}",
                  "'{name}' の後には '{'、'=' または ';' が必要ですが、{found}があります"},
                 {{"name", name.m_Text}, {"found", describe(peek())}});
        }
        return statement;
    }

    // After the name of a block: '{' statements '}' [';']. depth counts this block.
    void parseBlockRest(SceneStatement &statement, int depth)
    {
        const Token open = take();
        if (depth > kMaxBlockDepth)
            fail(open.m_Pos,
                 {"blocks nested too deeply (limit {limit})", "ブロックの入れ子が深すぎます (上限 {limit})"},
                 {{"limit", std::to_string(kMaxBlockDepth)}});
        statement.m_Kind = SceneStatement::Kind::Block;
        const OpenBlock block{statement.m_Name, open.m_Pos.m_Line};
        statement.m_Children = parseStatements(&block, depth);
        if (peekIs(Token::Kind::Semicolon))
            take();
    }

    // After the name of an assignment: '=' value ';'.
    void parseAssignmentRest(SceneStatement &statement)
    {
        take(); // '='
        SourcePos valueEnd;
        statement.m_Kind = SceneStatement::Kind::Assignment;
        statement.m_Value = parseValue(statement.m_Name, valueEnd);
        if (!peekIs(Token::Kind::Semicolon))
            // Placed just after the value, where the ';' belongs.
            fail(valueEnd,
                 {"expected ';' after the value of '{key}', found {found}",
                  "'{key}' の値の後には ';' が必要ですが、{found}があります"},
                 {{"key", statement.m_Name}, {"found", describe(peek())}});
        take();
    }

    SceneValue parseValue(const std::string &key, SourcePos &end)
    {
        SceneValue value;
        value.m_Pos = peek().m_Pos;
        switch (peek().m_Kind) {
        case Token::Kind::Number:
            value.m_Kind = SceneValue::Kind::Number;
            break;
        case Token::Kind::String:
            value.m_Kind = SceneValue::Kind::String;
            break;
        case Token::Kind::Name:
            value.m_Kind = SceneValue::Kind::Identifier;
            break;
        case Token::Kind::LParen:
            value.m_Kind = SceneValue::Kind::Tuple;
            value.m_Tuple = parseTuple(end);
            return value;
        default:
            fail(peek().m_Pos,
                 {"expected a value after '=' for '{key}' (a number, \"string\", identifier or (tuple)), found {found}",
                  "'{key}' の '=' の後には値 (数値、\"文字列\"、名前、(タプル)) が必要ですが、{found}があります"},
                 {{"key", key}, {"found", describe(peek())}});
        }
        Token token = take();
        value.m_Number = token.m_Number;
        value.m_Text = std::move(token.m_Text);
        if (value.m_Kind == SceneValue::Kind::Number)
            value.m_Text.clear(); // m_Text is only for strings and identifiers
        end = token.m_End;
        return value;
    }

    // '(' number (',' number)* ')'
    std::vector<double> parseTuple(SourcePos &end)
    {
        take(); // '('
        std::vector<double> numbers;
        for (;;) {
            if (!peekIs(Token::Kind::Number))
                fail(peek().m_Pos,
                     {"expected a number in tuple, found {found}", "タプルには数値が必要ですが、{found}があります"},
                     {{"found", describe(peek())}});
            numbers.push_back(take().m_Number);
            if (peekIs(Token::Kind::RParen))
                break;
            if (!peekIs(Token::Kind::Comma))
                fail(peek().m_Pos,
                     {"expected ',' or ')' in tuple, found {found}",
                      "タプルには ',' か ')' が必要ですが、{found}があります"},
                     {{"found", describe(peek())}});
            take();
        }
        end = take().m_End; // ')'
        return numbers;
    }
};

} // namespace

SceneSyntax parseSceneText(std::string_view text, const std::string &fileName)
{
    SceneSyntax syntax;
    syntax.m_File = fileName;
    syntax.m_Statements = Parser(text, fileName).parseFile();
    return syntax;
}

SceneSyntax parseSceneFile(const std::string &path) { return parseSceneText(readWholeFile(path, "scene file"), path); }
