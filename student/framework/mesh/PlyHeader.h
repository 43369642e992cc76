// The header of a PLY file: format, elements and their properties, as declared.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

enum class PlyType : unsigned char { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

// Size in bytes of one value in binary encodings.
inline size_t plyTypeSize(PlyType type)
{
    switch (type) {
    case PlyType::Int8:
    case PlyType::UInt8:
        return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
        return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
        return 4;
    case PlyType::Float64:
        return 8;
    }
    return 1;
}

inline bool plyTypeIsInteger(PlyType type) { return type != PlyType::Float32 && type != PlyType::Float64; }

// The short spelling ("uchar", "float", ...).
const char *plyTypeName(PlyType type);

struct PlyProperty
{
    std::string m_Name;
    PlyType m_Type = PlyType::Float32; // the value type; for a list, the type of its items
    bool m_IsList = false;
    PlyType m_CountType = PlyType::UInt8; // lists only
    long m_Line = 0;
    long m_NameColumn = 0;
};

struct PlyElement
{
    std::string m_Name;
    uint64_t m_Count = 0; // as declared; not yet checked against the file size
    std::vector<PlyProperty> m_Properties;
    long m_Line = 0;
    long m_NameColumn = 0;
    long m_CountColumn = 0;
};

struct PlyHeader
{
    PlyFormat m_Format = PlyFormat::Ascii;
    std::vector<PlyElement> m_Elements;
    size_t m_BodyOffset = 0; // first byte after the end_header line
    long m_BodyLine = 0;     // line number of that byte (meaningful for ascii bodies)
};

// Parses the header at the start of bytes. Throws InputError with line:column on a
// malformed header: a missing "ply" magic line or "format" line, an unknown keyword
// or type name, a property before any element, a negative or non-numeric count,
// a float list count type, or no end_header.
PlyHeader parsePlyHeader(std::string_view bytes, const std::string &fileName);
