// Similarity over what students wrote: every pair of submissions compared by Dolos
// (@dodona/dolos-lib, installed by `sh tools/install-deps.sh similarity`) over their
// assignment regions (StudentCode.h), the skeleton's regions and assignment functions
// being the template that never counts. Writes OUT/similarity.csv and
// OUT/similarity.html (SimilarityReport.h).
#pragma once

#include <string>
#include <vector>

namespace similarity {

struct Options
{
    std::string m_ClassDir;    // the submissions: every folder and archive in it
    std::string m_PastDir;     // "" or past terms' submissions: compared, never graded
    std::string m_OutDir;      // similarity.csv and similarity.html go here
    std::string m_SourceDir;   // the lab's tree (student/assignment/, the driver script)
    std::string m_NodeModules; // where npm installed dolos-lib
    int m_TopPairs = 20;       // pairs shown side by side in similarity.html
};

// One submission's code as compared.
struct Entry
{
    std::string m_Name;   // the submission's name; "past/<name>" for a past term's
    std::string m_Source; // its pieces as one C++ file (piecesAsSource)
    // Where the template's k-grams lie in m_Source (0-based rows, inclusive), for the
    // entries of the top pairs.
    std::vector<std::pair<int, int>> m_TemplateRows;
};

// One pair, as Dolos scored it. Rows are 0-based lines of the entries' m_Source.
struct Pair
{
    std::size_t m_First = 0, m_Second = 0; // indices into Outcome::m_Entries
    double m_Similarity = 0;               // the share of both sides' code that matches
    long m_Longest = 0;                    // the longest fragment, in k-grams
    long m_Overlap = 0;                    // k-grams shared
    long m_FirstCovered = 0, m_SecondCovered = 0, m_FirstTotal = 0, m_SecondTotal = 0;
    struct Fragment
    {
        int m_FirstBegin, m_FirstEnd, m_SecondBegin, m_SecondEnd; // rows, inclusive
    };
    std::vector<Fragment> m_Fragments; // only for the top pairs
};

struct Outcome
{
    bool m_Done = false;
    std::string m_Line; // what to tell the instructor: where the files are, or why there are none
    std::vector<Entry> m_Entries;
    std::string m_Template;
    std::vector<Pair> m_Pairs;              // most similar first; past-with-past pairs left out
    std::vector<std::string> m_NotCompared; // "name: reason"
};

// Compares the class (and past terms) and writes OUT/similarity.csv and
// OUT/similarity.html. Without Node.js or Dolos, or when Dolos fails, writes neither
// (and removes old ones) and says why in m_Line. Throws std::runtime_error only when the
// output cannot be written.
Outcome compareClass(const Options &options);

} // namespace similarity
