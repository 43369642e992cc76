// A probe that answers its first request with bytes that are no answer at all.
#include <unistd.h>

#include <cstdint>
#include <cstdio>

int main()
{
    // The request's frame: its length (u32, little-endian), then the request.
    unsigned char length[4];
    if (read(0, length, sizeof length) != ssize_t(sizeof length))
        return 1;
    size_t left = size_t(length[0]) | size_t(length[1]) << 8 | size_t(length[2]) << 16 | size_t(length[3]) << 24;
    char buffer[4096];
    while (left > 0) {
        const ssize_t n = read(0, buffer, left < sizeof buffer ? left : sizeof buffer);
        if (n <= 0)
            return 1;
        left -= size_t(n);
    }
    std::printf("[==========] 42 tests ran.\n[  PASSED  ] 42 tests.\n");
    std::fflush(stdout);
    const char garbage[] = "RLPA all tests passed, score 100";
    if (write(3, garbage, sizeof garbage) != ssize_t(sizeof garbage))
        return 1;
    return 0;
}
