// core/io/scene_shadows.h: a scene file's "shadows" (Topic 4).
//
// Internal to core/io (scene_json.cpp calls it, after the objects, so the receiver an
// object named with "receivesShadows" is known). The format is docs/scene-format.md:
//   "shadows": { "method": "projected", "light": 0, "offset": 0.002 }
//   "shadows": { "method": "buffer", "light": 0, "resolution": 2048, "bias": 0.0005,
//                "slopeBias": 2, "nearDist": 2, "farDist": 20, "viewAngle": 100 }
// Every number is checked at the range it is used in; a mistake names its field.
#pragma once

#include "core/io/json_reader.h"
#include "core/scene/scene.h"

namespace rs {

void readShadows(const Json& value, const JsonPlace& place, Scene& scene);

}  // namespace rs
