// A probe that sends a well-formed answer header that claims no items at all,
// whatever was asked: "RLPA", version 1, the request's kind, count 0.
#include <unistd.h>

#include <cstdint>
#include <string>

namespace {

void putU32(std::string &out, uint32_t value)
{
    for (int i = 0; i < 4; i++)
        out.push_back(char((value >> (8 * i)) & 0xff));
}

} // namespace

int main()
{
    std::string request;
    char buffer[4096];
    ssize_t n;
    while ((n = read(0, buffer, sizeof buffer)) > 0)
        request.append(buffer, size_t(n));
    // The request starts with "RLPQ", the version, then the kind.
    const uint32_t kind = request.size() >= 12 ? uint32_t(uint8_t(request[8])) : 1;
    std::string answer = "RLPA";
    putU32(answer, 1);
    putU32(answer, kind);
    putU32(answer, 0);
    return write(3, answer.data(), answer.size()) == ssize_t(answer.size()) ? 0 : 1;
}
