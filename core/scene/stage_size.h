// core/scene/stage_size.h: the teaching resolution a scene is staged at.
//
// The app's stage view records a scene at a few thousand big pixels, not at its own size;
// a lesson's places ("polygon 128", "pixel 47 59") are looked up in that recording, so the
// app, rasterstep-cli lesson and the tests stage a scene by this one rule.
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "core/scene/scene.h"

namespace rs {

// The largest teaching resolution; a scene smaller than this is staged at its own size.
constexpr glm::ivec2 kMaxStageSize{160, 120};
// The largest shadow buffer the stage records (the final image keeps the scene's own).
inline constexpr int kStageShadowResolution = 128;

// The stage size for a scene of size `scene`: the scene's own size if it fits in
// kMaxStageSize, else the largest size with its aspect that fits (never below 1 x 1).
glm::ivec2 fitStageSize(glm::ivec2 scene);

// The scene as the stage records it: resized to `size` (default fitStageSize of its own),
// its shadow buffer at most kStageShadowResolution.
Scene stagedScene(const Scene& scene, std::optional<glm::ivec2> size = std::nullopt);

}  // namespace rs
