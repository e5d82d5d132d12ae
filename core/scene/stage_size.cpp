// core/scene/stage_size.cpp: the teaching resolution a scene is staged at.
#include "core/scene/stage_size.h"

#include <algorithm>
#include <cmath>

namespace rs {

glm::ivec2 fitStageSize(glm::ivec2 scene) {
    if (scene.x <= kMaxStageSize.x && scene.y <= kMaxStageSize.y) return glm::max(scene, glm::ivec2(1));
    double scale = std::min(double(kMaxStageSize.x) / scene.x, double(kMaxStageSize.y) / scene.y);
    return glm::max(glm::ivec2(int(std::floor(scene.x * scale)), int(std::floor(scene.y * scale))), glm::ivec2(1));
}

Scene stagedScene(const Scene& scene, std::optional<glm::ivec2> size) {
    glm::ivec2 s = size.value_or(fitStageSize(glm::ivec2(scene.width, scene.height)));
    Scene staged = scene;
    resize(staged, s.x, s.y);
    // The stage's shadow buffer is loaded step by step too: a coarser one keeps its steps few.
    staged.shadows.resolution = std::min(staged.shadows.resolution, kStageShadowResolution);
    return staged;
}

}  // namespace rs
