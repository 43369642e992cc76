// raylab_regions: the assignment regions of a file (Regions.h), from the command line.
//
//   raylab_regions list FILE        one line per region: NAME BEGIN_LINE END_LINE
//   raylab_regions outside FILE     FILE without its regions' bodies (marker lines kept)
//   raylab_regions inside FILE      only the lines of its regions' bodies
//   raylab_regions splice [--only-changes] BASE BODIES OUT
//                                   writes OUT: BASE with the bodies of the regions in
//                                   BODIES (a bodies file: regions only) in place of its
//                                   own; --only-changes refuses a body equal to BASE's
//
// Exit status: 0 done, 1 a file is malformed ("file:line:column: error: ..." on
// stderr; OUT is then not written), 2 usage.
#include <cstdio>
#include <string>
#include <vector>

#include "Regions.h"
#include "core/AtomicWrite.h"
#include "core/Platform.h"

namespace {

int usage()
{
    std::fprintf(stderr, "usage: raylab_regions list|outside|inside FILE\n"
                         "       raylab_regions splice [--only-changes] BASE BODIES OUT\n");
    return 2;
}

void print(const std::string &text) { std::fwrite(text.data(), 1, text.size(), stdout); }

int run(const std::vector<std::string> &args)
{
    if (args.size() == 3 && (args[1] == "list" || args[1] == "outside" || args[1] == "inside")) {
        const regions::RegionFile file = regions::readRegionFile(args[2]);
        if (args[1] == "outside") {
            print(regions::outsideText(file));
        } else {
            for (const regions::Region &r : file.m_Regions) {
                if (args[1] == "list")
                    std::printf("%s %d %d\n", r.m_Name.c_str(), r.m_BeginLine, r.m_EndLine);
                else
                    print(r.m_Body);
            }
        }
        return 0;
    }
    if (args.size() >= 5 && args[1] == "splice") {
        const bool onlyChanges = args[2] == "--only-changes";
        if (args.size() != (onlyChanges ? 6u : 5u))
            return usage();
        const std::size_t at = onlyChanges ? 3 : 2;
        const regions::RegionFile base = regions::readRegionFile(args[at]);
        const regions::RegionFile bodies = regions::readBodiesFile(args[at + 1]);
        const std::string out =
            regions::splice(base, bodies, onlyChanges ? regions::Unchanged::Refuse : regions::Unchanged::Allow);
        std::string error;
        if (!writeTextFileAtomically(args[at + 2], out, error)) {
            std::fprintf(stderr, "%s: error: %s\n", args[at + 2].c_str(), error.c_str());
            return 1;
        }
        return 0;
    }
    return usage();
}

} // namespace

int main(int argc, char **argv)
{
    platform::useUtf8Console();
    try {
        return run(platform::utf8Arguments(argc, argv));
    } catch (const InputError &e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
}
