// libFuzzer target: the PLY reader reads any bytes (ascii or binary) into a valid mesh
// or refuses them with an InputError; it never crashes, hangs or runs out of memory.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "MeshCheck.h"
#include "core/InputError.h"
#include "mesh/PlyReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string_view bytes(reinterpret_cast<const char *>(data), size);
    try {
        checkMesh(parsePly(bytes, "fuzz.ply"));
    } catch (const InputError &) {
        // refused: fine
    }
    return 0;
}
