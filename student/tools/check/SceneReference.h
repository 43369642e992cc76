// Which reference image the self-check compares a scene with. Each scene NAME.cfg of the
// lab has its rendering in references/NAME.png, beside it. A student may change a scene
// into another of the lab's scenes: the handout's last step switches mesh_test.cfg to
// smooth shading, which makes it mesh_test_smooth.cfg (only the comments differ). Such a
// scene is compared with the reference of the scene it now is, not with the one its
// name had before. What each reference was rendered from is recorded beside them
// (kReferenceContents), since the scene file itself may have changed since.
#pragma once

#include <filesystem>
#include <string>

// What a scene file says, for comparing two scenes: its syntax tree as the framework's
// scene parser reads it, without comments, layout or positions, written out as text.
// Empty when the file cannot be read or parsed (the raytracer then says why).
std::string sceneContent(const std::filesystem::path &scene);

// The file beside the reference images that records, per image, the sceneContent it
// was rendered from: one line per image, "<image name><TAB><content>" (tools/references.sh
// writes it with raylab_check --scene-content, and its freshness test checks it).
constexpr const char *kReferenceContents = "scenes.txt";

// The reference image of scene: in scene's folder's references/, the image recorded as
// rendered from scene's content, its own <stem>.png first; else its own <stem>.png
// (which may name no file). sameAs is set to the other image's scene (its name with
// .cfg), or cleared when it is the scene's own.
std::filesystem::path referenceFor(const std::filesystem::path &scene, std::string &sameAs);
