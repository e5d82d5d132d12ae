// app/gui/session.cpp: open, edit, re-record, step.
#include "app/gui/session.h"

#include <algorithm>
#include <cmath>
#include <exception>

#include "core/io/scene_json.h"
#include "core/pipeline/pipeline.h"

namespace rs::gui {

glm::ivec2 fitStageSize(glm::ivec2 scene) {
    if (scene.x <= kMaxStageSize.x && scene.y <= kMaxStageSize.y) return glm::max(scene, glm::ivec2(1));
    double scale = std::min(double(kMaxStageSize.x) / scene.x, double(kMaxStageSize.y) / scene.y);
    return glm::max(glm::ivec2(int(std::floor(scene.x * scale)), int(std::floor(scene.y * scale))),
                    glm::ivec2(1));
}

bool Session::open(const std::string& path) {
    // Parse into a new scene; the open one is replaced only if this one loads whole.
    Scene loaded;
    try {
        loaded = loadScene(path);
    } catch (const std::exception& e) {
        error_ = e.what();
        return false;
    }
    scene_ = std::move(loaded);
    path_ = path;
    error_.clear();
    step_ = -1;  // a new scene starts from its cleared frame
    pickedPixel_.reset();
    rebuild();
    pick(final_.width / 2, final_.height / 2);  // the inspector starts at the middle pixel
    return true;
}

bool Session::update() {
    if (!dirty_) return false;
    rebuild();
    return true;
}

void Session::rebuild() {
    dirty_ = false;
    ++revision_;
    glm::ivec2 own(scene_.width, scene_.height);

    // The stage scene, recorded step by step.
    glm::ivec2 stageSize = stageSizeWanted.value_or(fitStageSize(own));
    stage_ = scene_;
    resize(stage_, stageSize.x, stageSize.y);
    record(stage_, timeline_);
    recordingNote_ = timeline_.truncated()
                         ? "Only part of this scene is recorded: " + budgetMessage(stage_, timeline_) +
                               ". A smaller stage size records it all."
                         : "";

    // The final image, by the fast path.
    glm::ivec2 finalSize = finalSizeWanted.value_or(own);
    final_ = scene_;
    resize(final_, finalSize.x, finalSize.y);
    finalImage_ = render(final_);

    // Keep the step where it still exists, and the picked pixel if it is still inside.
    step_ = std::clamp<std::int64_t>(step_, -1, lastStep());
    frame_ = timeline_.frameAt(step_);
    ++frameRevision_;
    picked_.reset();
    if (pickedPixel_ && pickedPixel_->x < final_.width && pickedPixel_->y < final_.height)
        pick(pickedPixel_->x, pickedPixel_->y);
}

void Session::moveTo(std::int64_t step) {
    step = std::clamp<std::int64_t>(step, -1, lastStep());
    if (step == step_) return;
    timeline_.moveFrame(frame_, step_, step);
    step_ = step;
    ++frameRevision_;
}

void Session::pick(int x, int y) {
    if (x < 0 || y < 0 || x >= final_.width || y >= final_.height) return;
    pickedPixel_ = glm::ivec2(x, y);
    picked_ = explain(final_, x, y);
}

}  // namespace rs::gui
