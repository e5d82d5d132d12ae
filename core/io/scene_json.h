// core/io/scene_json.h: scenes from JSON files (the format is docs/scene-format.md).
//
// Every field has a default, so a scene says only what its lesson needs. Anything
// wrong (malformed JSON, an unknown field, a wrong type, a value out of range, a
// missing mesh file) throws LoadError with one line naming the file and field path.
#pragma once

#include <string>

#include "core/scene/scene.h"

namespace rs {

// Reads and checks a scene file. Mesh files are found relative to the scene's folder.
Scene loadScene(const std::string& path);

// What the app's Open box and the browser's file picker open: a scene file, or a model or
// an image made into a scene of its own. An OBJ file (.obj) becomes its mesh, centred and
// scaled to a radius of 1, Gouraud shaded under one point light, seen by the notes'
// camera; an image (.png, .bmp) a square of its shape textured with it (decal, nearest)
// facing the camera. By the file's extension, any case; anything else is read as a scene.
// Errors are the loaders' own lines, naming the file.
Scene loadSceneOrModel(const std::string& path);

// The same for JSON text; file names the source in messages and anchors mesh paths.
Scene parseScene(const std::string& text, const std::string& file);

// A scene file's "description", read without loading the scene (its meshes): for lists
// of example scenes. Empty if the file cannot be read or has none.
std::string sceneDescription(const std::string& path);

// Where the shipped assets live: $RASTERSTEP_ASSETS, else dataDirectory() (core/io/files.h).
std::string assetsDirectory();

}  // namespace rs
