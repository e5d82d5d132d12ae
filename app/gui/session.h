// app/gui/session.h: what the app has open, and where in its timeline it stands.
//
// The session holds the scene as the user edits it (sliders, the camera keys), and two
// renders derived from it: the stage scene, at a teaching resolution (a few thousand
// big pixels), recorded into a Timeline that the stage view plays; and the final scene,
// at full resolution, drawn by core's fast path. Every edit re-records the timeline and
// keeps the current step where it still exists. Nothing here draws: the panels read it.
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/pipeline/explain.h"
#include "core/scene/scene.h"
#include "core/scene/stage_size.h"
#include "core/pipeline/shadow_cache.h"
#include "core/trace/timeline.h"

namespace rs::gui {

class Session {
public:
    // Sizes the user asked for (command line or the scene panel); unset: the defaults.
    std::optional<glm::ivec2> stageSizeWanted;  // default fitStageSize(scene size)
    std::optional<glm::ivec2> finalSizeWanted;  // default the scene's own size
    // What the open lesson's step marks (its "highlight" names, core/lesson/lesson.h): each
    // panel that shows one draws it in kHighlight. Opening a scene forgets them.
    std::set<std::string> highlights;

    // Opens a scene file. On failure the scene that was open stays open, and error()
    // holds the one-line reason; returns whether it loaded.
    bool open(const std::string& path);
    // Opens a scene made in memory (a measured point of the chart), named `name` where a
    // path would be; its error against `family`'s exact reference is then kept as
    // errorMap() (core/measure/measure.h), redrawn with every rebuild. open() forgets it.
    void openMeasured(const Scene& scene, const std::string& name, const std::string& family);
    void openScene(const Scene& scene, const std::string& name) { openMeasured(scene, name, ""); }  // a lesson's
    const std::string& measuredFamily() const { return measuredFamily_; }
    const Image& errorMap() const { return errorMap_; }  // empty: none
    const std::string& error() const { return error_; }
    void clearError() { error_.clear(); }
    void setError(std::string e) { error_ = std::move(e); }
    const std::string& path() const { return path_; }
    const std::string& description() const { return scene_.description; }

    // The scene as edited. After changing it, call changed(); the next update() re-records.
    Scene& scene() { return scene_; }
    const Scene& scene() const { return scene_; }
    void changed() { dirty_ = true; }
    // Re-records and re-renders if anything changed; returns whether it did.
    bool update();
    // Bumped by every rebuild, so views that cache a texture know to refresh it.
    int revision() const { return revision_; }

    // The memory the stage recording may take (Timeline::budget). A scene that would take
    // more is recorded up to it, and recordingNote() says so.
    void setRecordingBudget(std::int64_t bytes) { timeline_.budget = bytes; }
    const std::string& recordingNote() const { return recordingNote_; }

    const Scene& stageScene() const { return stage_; }
    // The stage's shadow buffer as its light pass loaded it (null: the scene has none).
    const Framebuffer* shadowBuffer() const { return shadowBuffer_.depth.empty() ? nullptr : &shadowBuffer_; }
    const Scene& finalScene() const { return final_; }
    const Timeline& timeline() const { return timeline_; }
    const Image& finalImage() const { return finalImage_; }

    // The current step: -1 before the first, timeline().stepCount() - 1 after the last.
    std::int64_t step() const { return step_; }
    std::int64_t lastStep() const { return timeline_.stepCount() - 1; }
    void moveTo(std::int64_t step);
    // The stage framebuffer just after the current step; frameRevision() changes with it.
    const Framebuffer& stageFrame() const { return frame_; }
    std::int64_t frameRevision() const { return frameRevision_; }

    // The explanation of one final-image pixel (PNG coordinates), kept until the next
    // rebuild or the next pick.
    void pick(int x, int y);
    const std::optional<Explanation>& picked() const { return picked_; }
    // The picked pixel in window coordinates (y up, as the stage's ys), the stage pixel
    // that covers it (the same pixel when the stage runs at the final size), and the
    // steps of the stage's pixel records at that stage pixel, oldest first: every
    // fragment the tiler wrote there, for "go to the step that wrote it".
    std::optional<glm::ivec2> pickedWindowPixel() const;
    std::optional<glm::ivec2> pickedStagePixel() const { return pickedStage_; }
    const std::vector<std::int64_t>& pickedSteps() const { return pickedSteps_; }
    bool stageAtFinalSize() const { return stage_.width == final_.width && stage_.height == final_.height; }
    // Bumped by every pick the user makes (not by a rebuild re-explaining the same pixel).
    int pickRevision() const { return pickRevision_; }

    // The polygon editor, for scenes of screen polygons only: corners in stage pixels
    // (window coordinates), moved, added and removed in the scene, which is then
    // re-recorded at the next update(); the step stays where it still exists.
    bool editable() const { return scene_.objects.empty() && !scene_.screenPolygons.empty(); }
    glm::vec2 sceneToStage() const;  // stage pixels per scene pixel, each axis
    void moveCorner(int polygon, int corner, glm::vec2 stage);
    void insertCorner(int polygon, int after);  // a corner half way along edge after -> after + 1
    bool removeCorner(int polygon, int corner); // false: a polygon keeps at least 3 corners
    // Writes the scene as edited to a scene file (nothing half-written); false and
    // error() on failure.
    bool save(const std::string& path);

private:
    void rebuild();
    void findPickedSteps();
    void explainAt(int x, int y);

    Scene scene_;
    std::string path_, error_, recordingNote_;
    std::string measuredFamily_;
    Image errorMap_;
    bool dirty_ = false;
    int revision_ = 0;
    Scene stage_, final_;
    Framebuffer shadowBuffer_;  // the stage's, loaded (empty: none)
    ShadowCache shadowCache_;   // the final image's: loaded once while only the eye moves
    Timeline timeline_;
    Framebuffer frame_;
    std::int64_t step_ = -1;
    std::int64_t frameRevision_ = 0;
    Image finalImage_;
    std::optional<glm::ivec2> pickedPixel_;
    std::optional<Explanation> picked_;
    int pickRevision_ = 0;
    std::optional<glm::ivec2> pickedStage_;
    std::vector<std::int64_t> pickedSteps_;
};

}  // namespace rs::gui
