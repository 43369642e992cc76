// Linked into the solution's probe: a static initializer that prints 200000 bytes
// before main(), on stdout (std::cout, 1500 lines) and stderr (fprintf, 500 lines),
// each line of 100 bytes beginning with the probe's answer magic "RLPA", as a leftover
// debug print might. The probe must answer all the same: its answers travel on fd 3.
#include <cstdio>
#include <iostream>
#include <string>

namespace {

struct PrintsAtStart
{
    PrintsAtStart()
    {
        const std::string line = "RLPA debug before main " + std::string(76, 'x'); // 99 bytes + '\n'
        for (int i = 0; i < 1500; i++)
            std::cout << line << std::endl;
        for (int i = 0; i < 500; i++)
            std::fprintf(stderr, "%s\n", line.c_str());
    }
};

const PrintsAtStart kPrintsAtStart;

} // namespace
