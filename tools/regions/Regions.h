// The assignment regions of the files students edit: the parts between
//
//   // BEGIN ASSIGNMENT <name>
//   ...                           <- the region's body
//   // END ASSIGNMENT <name>
//
// in student/assignment/*.cpp and solution/*.cpp. One parser for everything that reads
// them: the skeleton drift test, the corpus (its entries are region bodies spliced into
// the solution), the handout check (no line of the solution's bodies may leave the lab).
//
// A marker stands alone on its line (indentation before it, nothing after the name).
// Regions do not nest, each name appears once per file, and every BEGIN has its END.
// A line that looks like a marker but is not one ("// BEGIN ASSIGNMNT x",
// "// end assignment x", "x = 1; // BEGIN ASSIGNMENT x") is an error, so that a typo
// never silently turns a region into ordinary code. Errors are InputError, with the
// file, line and column (in bytes, from 1) of the faulty marker.
//
// Text is handled as bytes and lines are split at '\n' only, so whatever the files
// hold (UTF-8 comments, '\r') comes out exactly as it went in.
#pragma once

#include <string>
#include <vector>

#include "core/InputError.h"

namespace regions {

struct Region
{
    std::string m_Name;
    int m_BeginLine = 0; // 1-based line of the BEGIN marker
    int m_EndLine = 0;   // 1-based line of the END marker
    std::string m_Body;  // the lines between the markers, each with its '\n'
};

// A file cut at its markers.
struct RegionFile
{
    std::string m_Path;               // as given, for messages
    std::vector<std::string> m_Lines; // the whole text split at '\n' (the last piece may be "")
    std::vector<Region> m_Regions;    // in the order they appear

    // The region called name, or nullptr.
    const Region *find(const std::string &name) const;
    // The names, in order.
    std::vector<std::string> names() const;
};

// Cuts text at its markers; path names it in errors. Throws InputError.
RegionFile parseRegions(const std::string &text, const std::string &path);

// Reads and parses a file. Throws InputError (also when it cannot be read).
RegionFile readRegionFile(const std::string &path);

// A line of a file, with its 1-based number.
struct NumberedLine
{
    int m_Number = 0;
    std::string m_Text;
};

// The file without its regions' bodies (the marker lines kept): what must be the same
// in the skeleton and the solution.
std::vector<NumberedLine> outsideLines(const RegionFile &file);
// The same, as text ("\n" between the lines).
std::string outsideText(const RegionFile &file);

// A bodies file holds nothing but regions (and blank lines between them): the bodies
// that replace a base file's. Throws InputError where it holds anything else.
RegionFile parseBodies(const std::string &text, const std::string &path);

// Reads and parses a bodies file. Throws InputError (also when it cannot be read).
RegionFile readBodiesFile(const std::string &path);

enum class Unchanged { Allow, Refuse };

// base with the body of each region of bodies put in place of the base's region of the
// same name; base's marker lines and everything outside its regions stay as they are.
// Throws InputError, at the bodies file's marker, for a region base lacks, and with
// Unchanged::Refuse for a body that equals the base's (it would change nothing).
std::string splice(const RegionFile &base, const RegionFile &bodies, Unchanged unchanged = Unchanged::Allow);

} // namespace regions
