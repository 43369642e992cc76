// Gives meaning to a scene file: turns its syntax tree into a Scene.
#pragma once

#include <string>

#include "scene/Scene.h"
#include "scene/SceneSyntax.h"

// Reads and builds the scene in path (UTF-8). Mesh and texture paths resolve relative
// to the scene file's folder, then to the models folder (RAYLAB_MODELS_DIR in the
// environment, else the lab's models/). In every path a scene gives (mesh, texture,
// image output) a backslash separates folders as '/' does, on every platform. Throws
// InputError (file:line:column) on any unknown name, wrong value, missing file or
// malformed mesh.
Scene loadScene(const std::string &path);

// Builds a scene from an already parsed file.
Scene buildScene(const SceneSyntax &syntax);

// Changes the image size and sets the camera up again for the new aspect ratio.
void setImageSize(Scene &scene, int width, int height);
