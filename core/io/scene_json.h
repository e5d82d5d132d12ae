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

// The same for JSON text; file names the source in messages and anchors mesh paths.
Scene parseScene(const std::string& text, const std::string& file);

// A scene file's "description", read without loading the scene (its meshes): for lists
// of example scenes. Empty if the file cannot be read or has none.
std::string sceneDescription(const std::string& path);

// Where the shipped assets live: $RASTERSTEP_ASSETS, else dataDirectory() (core/io/files.h).
std::string assetsDirectory();

}  // namespace rs
