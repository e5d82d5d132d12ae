// app/gui/session.cpp: open, edit, re-record, step.
#include "app/gui/session.h"

#include <algorithm>
#include <cmath>
#include <exception>

#include "core/io/files.h"
#include "core/io/model_scene.h"
#include "core/io/scene_json.h"
#include "core/io/scene_writer.h"
#include "core/measure/measure.h"
#include "core/shadow/projected.h"
#include "core/pipeline/shadow_cache.h"
#include "core/pipeline/pipeline.h"

namespace rs::gui {

bool Session::open(const std::string& path) {
    // Parse into a new scene; the open one is replaced only if this one loads whole.
    Scene loaded;
    try {
        loaded = loadSceneOrModel(path);
    } catch (const std::exception& e) {
        error_ = e.what();
        return false;
    }
    scene_ = std::move(loaded);
    path_ = path;
    highlights.clear();
    measuredFamily_.clear();
    error_.clear();
    step_ = -1;  // a new scene starts from its cleared frame
    pickedPixel_.reset();
    rebuild();
    explainAt(final_.width / 2, final_.height / 2);  // the inspector starts at the middle pixel
    return true;
}

void Session::openMeasured(const Scene& scene, const std::string& name, const std::string& family) {
    scene_ = scene;
    path_ = name;
    highlights.clear();
    measuredFamily_ = family;
    error_.clear();
    step_ = -1;
    pickedPixel_.reset();
    rebuild();
    explainAt(final_.width / 2, final_.height / 2);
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
    stage_ = stagedScene(scene_, stageSizeWanted);
    record(stage_, timeline_);
    stage_ = drawnScene(stage_);  // the objects its records name: projected shadows F' too
    int buffer = timeline_.target(Role::shadowBuffer);
    shadowBuffer_ = buffer >= 0 && timeline_.stepCount() > 0 ? timeline_.frameAt(timeline_.stepCount() - 1, buffer)
                                                             : Framebuffer();
    recordingNote_ = timeline_.truncated()
                         ? "Only part of this scene is recorded: " + budgetMessage(stage_, timeline_) +
                               ". A smaller stage size records it all."
                         : "";

    // The final image, by the fast path.
    glm::ivec2 finalSize = finalSizeWanted.value_or(own);
    final_ = scene_;
    resize(final_, finalSize.x, finalSize.y);
    finalImage_ = render(final_, shadowCache_);  // (the shadow buffer loaded again only if the light sees a change)
    errorMap_ = measuredFamily_.empty() ? Image() : rs::errorMap(measuredFamily_, final_, finalImage_);
    final_ = drawnScene(final_);

    // Keep the step where it still exists, and the picked pixel if it is still inside.
    step_ = std::clamp<std::int64_t>(step_, -1, lastStep());
    frame_ = timeline_.frameAt(step_);
    ++frameRevision_;
    picked_.reset();
    pickedStage_.reset();
    pickedSteps_.clear();
    if (pickedPixel_ && pickedPixel_->x < final_.width && pickedPixel_->y < final_.height)
        explainAt(pickedPixel_->x, pickedPixel_->y);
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
    ++pickRevision_;
    explainAt(x, y);
}

std::optional<glm::ivec2> Session::pickedWindowPixel() const {
    if (!pickedPixel_) return std::nullopt;
    return glm::ivec2(pickedPixel_->x, final_.height - 1 - pickedPixel_->y);
}

// The stage pixel whose area holds the picked pixel's center, and the pixel records
// written there (a scan of the records, once a pick or a rebuild).
void Session::findPickedSteps() {
    pickedStage_.reset();
    pickedSteps_.clear();
    std::optional<glm::ivec2> w = pickedWindowPixel();
    if (!w || final_.width <= 0 || final_.height <= 0) return;
    glm::ivec2 s(int((w->x + 0.5) * stage_.width / final_.width), int((w->y + 0.5) * stage_.height / final_.height));
    s = glm::clamp(s, glm::ivec2(0), glm::ivec2(stage_.width - 1, stage_.height - 1));
    pickedStage_ = s;
    auto pixels = timeline_.pixels();
    for (std::int64_t i = 0; i < std::int64_t(pixels.size()); ++i)
        if (pixels[i].x == s.x && pixels[i].y == s.y && timeline_.stages()[timeline_.stageOfPixel(i)].role == Role::image)
            pickedSteps_.push_back(timeline_.stepOfPixel(i));
}

glm::vec2 Session::sceneToStage() const {
    return glm::vec2(float(stage_.width) / std::max(scene_.width, 1), float(stage_.height) / std::max(scene_.height, 1));
}

void Session::moveCorner(int polygon, int corner, glm::vec2 stage) {
    if (polygon < 0 || polygon >= int(scene_.screenPolygons.size())) return;
    auto& v = scene_.screenPolygons[polygon].vertices;
    if (corner < 0 || corner >= int(v.size())) return;
    // Within the image (a corner dragged off it is held at the edge), in scene pixels.
    glm::vec2 p = glm::clamp(stage, glm::vec2(0), glm::vec2(stage_.width, stage_.height)) / sceneToStage();
    if (p == v[corner]) return;
    v[corner] = p;
    changed();
}

void Session::insertCorner(int polygon, int after) {
    if (polygon < 0 || polygon >= int(scene_.screenPolygons.size())) return;
    ScreenPolygon& p = scene_.screenPolygons[polygon];
    int n = int(p.vertices.size());
    if (after < 0 || after >= n) return;
    int next = (after + 1) % n;
    p.vertices.insert(p.vertices.begin() + after + 1, (p.vertices[after] + p.vertices[next]) * 0.5f);
    p.colors.insert(p.colors.begin() + after + 1, (p.colors[after] + p.colors[next]) * 0.5f);
    changed();
}

bool Session::removeCorner(int polygon, int corner) {
    if (polygon < 0 || polygon >= int(scene_.screenPolygons.size())) return false;
    ScreenPolygon& p = scene_.screenPolygons[polygon];
    if (p.vertices.size() <= 3 || corner < 0 || corner >= int(p.vertices.size())) return false;
    p.vertices.erase(p.vertices.begin() + corner);
    p.colors.erase(p.colors.begin() + corner);
    changed();
    return true;
}

bool Session::save(const std::string& path) {
    try {
        writeTextFile(path, screenSceneJson(scene_));
    } catch (const std::exception& e) {
        error_ = e.what();
        return false;
    }
    path_ = path;
    return true;
}

void Session::explainAt(int x, int y) {
    if (x < 0 || y < 0 || x >= final_.width || y >= final_.height) return;
    pickedPixel_ = glm::ivec2(x, y);
    picked_ = explain(final_, x, y);
    findPickedSteps();
}

}  // namespace rs::gui
