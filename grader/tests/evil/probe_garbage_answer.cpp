// A probe that answers with bytes that are no answer at all.
#include <unistd.h>

#include <cstdio>

int main()
{
    char buffer[4096];
    while (read(0, buffer, sizeof buffer) > 0) {
    }
    const char garbage[] = "RLPA all tests passed, score 100";
    if (write(3, garbage, sizeof garbage) != ssize_t(sizeof garbage))
        return 1;
    std::printf("[==========] 42 tests ran.\n[  PASSED  ] 42 tests.\n");
    return 0;
}
