// core/io/scene_writer.h: writing a scene file (the app's polygon editor saves with it).
#pragma once

#include <string>

#include "core/scene/scene.h"

namespace rs {

// A scene of screen polygons only (the app's polygon editor) as the JSON text of a scene
// file that loadScene reads back to the same scene: size, background, shading,
// convention, interpolation, description and each polygon's corners and colors. Throws
// std::invalid_argument if the scene has objects, lights or textures of its own.
std::string screenSceneJson(const Scene& scene);

}  // namespace rs
