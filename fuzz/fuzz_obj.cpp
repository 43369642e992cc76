// libFuzzer target: the OBJ reader reads any bytes into a valid mesh or refuses them
// with an InputError; it never crashes, hangs or runs out of memory.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "MeshCheck.h"
#include "core/InputError.h"
#include "mesh/ObjReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    try {
        checkMesh(parseObj(text, "fuzz.obj"));
    } catch (const InputError &) {
        // refused: fine
    }
    return 0;
}
