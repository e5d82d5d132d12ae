// core/io/model_scene.h: a file the app opens, made into a scene: a scene file as it is,
// or a model or an image given a scene of its own (the Open box, the browser's picker).
#pragma once

#include <string>

#include "core/scene/scene.h"

namespace rs {

// What the app's Open box and the browser's file picker open: a scene file, or a model or
// an image made into a scene of its own. An OBJ file (.obj) becomes its mesh, centred and
// scaled to a radius of 1, Gouraud shaded under one point light, seen by the notes'
// camera; an image (.png, .bmp) a square of its shape textured with it (decal, nearest)
// facing the camera. By the file's extension, any case; anything else is read as a scene.
// Errors are the loaders' own lines, naming the file.
Scene loadSceneOrModel(const std::string& path);

}  // namespace rs
