// Probes that never answer, one per way of not answering, chosen at compile time:
// PROBE_SPINS (burns CPU), PROBE_ALLOCATES (asks for 8 GiB), PROBE_FLOODS (prints
// without end).
#include <cstdio>
#include <cstring>

int main()
{
#if defined(PROBE_SPINS)
    volatile unsigned long counter = 0;
    for (;;)
        counter = counter + 1;
#elif defined(PROBE_ALLOCATES)
    const size_t bytes = size_t(8) << 30;
    char *volatile block = new char[bytes]; // volatile: the allocation must happen
    std::memset(block, 1, bytes);
    return block[12345] == 1 ? 3 : 4;
#elif defined(PROBE_FLOODS)
    for (;;)
        std::printf("debug: still here, still printing\n");
#else
#error "define PROBE_SPINS, PROBE_ALLOCATES or PROBE_FLOODS"
#endif
}
