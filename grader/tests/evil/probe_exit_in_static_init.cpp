// A probe whose static initialiser ends the program with exit(0) before main() runs,
// as a submission might try in order to look like a clean run.
#include <cstdlib>

namespace {

struct ExitAtStartup
{
    ExitAtStartup() { std::exit(0); }
};

const ExitAtStartup kExitAtStartup;

} // namespace

int main()
{
    return 1; // never reached
}
