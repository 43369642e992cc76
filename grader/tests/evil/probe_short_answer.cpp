// A probe that answers every request with a well-formed answer header that claims no
// items at all, whatever was asked: "RLPA", the protocol's version, the request's kind,
// count 0 (right only for a request without queries). Before each answer it prints
// "request N", N counting the requests this process has answered.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace {

constexpr uint32_t kVersion = 2; // kProbeProtocolVersion, probe/ProbeProtocol.h

void putU32(std::string &out, uint32_t value)
{
    for (int i = 0; i < 4; i++)
        out.push_back(char((value >> (8 * i)) & 0xff));
}

bool readAll(std::string &bytes, size_t size)
{
    bytes.clear();
    char buffer[4096];
    while (bytes.size() < size) {
        const size_t want = size - bytes.size() < sizeof buffer ? size - bytes.size() : sizeof buffer;
        const ssize_t n = read(0, buffer, want);
        if (n <= 0)
            return false;
        bytes.append(buffer, size_t(n));
    }
    return true;
}

} // namespace

int main()
{
    // Each request's frame: its length (u32, little-endian), then "RLPQ", the version,
    // the kind, and the rest.
    std::string length, request;
    for (int n = 1; readAll(length, 4); n++) {
        const size_t size = size_t(uint8_t(length[0])) | size_t(uint8_t(length[1])) << 8 |
                            size_t(uint8_t(length[2])) << 16 | size_t(uint8_t(length[3])) << 24;
        if (!readAll(request, size) || size < 12)
            return 1;
        std::string answer = "RLPA";
        putU32(answer, kVersion);
        putU32(answer, uint32_t(uint8_t(request[8])));
        putU32(answer, 0);
        std::printf("request %d\n", n);
        std::fflush(stdout);
        if (write(3, answer.data(), answer.size()) != ssize_t(answer.size()))
            return 1;
    }
    return 0;
}
