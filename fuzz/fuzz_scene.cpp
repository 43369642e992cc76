// libFuzzer target: the scene parser reads any bytes into a syntax tree or refuses
// them with an InputError, and the scene builder turns any tree into a scene or
// refuses it with an InputError; neither crashes, hangs or runs out of memory.
//
// The scene lies (as far as the builder knows) in an empty folder, which is also the
// models folder, so every mesh or texture it names is "not found" and no file is
// read. A scene with a '/' in a string could name a file elsewhere: it is only parsed.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "core/InputError.h"
#include "scene/SceneBuilder.h"
#include "scene/SceneSyntax.h"

namespace {

bool anyPathLike(const std::vector<SceneStatement> &statements)
{
    for (const SceneStatement &s : statements) {
        if (s.m_Kind == SceneStatement::Kind::Assignment && s.m_Value.m_Kind == SceneValue::Kind::String &&
            s.m_Value.m_Text.find_first_of("/\\") != std::string::npos) // a backslash separates folders too
            return true;
        if (anyPathLike(s.m_Children))
            return true;
    }
    return false;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    setenv("RAYLAB_MODELS_DIR", FUZZ_EMPTY_DIR, 1);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    SceneSyntax syntax;
    try {
        syntax = parseSceneText(text, FUZZ_EMPTY_DIR "/fuzz.cfg");
    } catch (const InputError &) {
        return 0;
    }
    if (anyPathLike(syntax.m_Statements))
        return 0;
    try {
        buildScene(syntax);
    } catch (const InputError &) {
        // refused: fine
    }
    return 0;
}
