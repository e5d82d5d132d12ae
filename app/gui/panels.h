// app/gui/panels.h: one panel per concept, each a function drawing one ImGui window.
//
// A panel reads the session every frame and keeps only view state of its own (zoom,
// the observer's orbit, a texture and the revision it shows): Dear ImGui's "minimize
// state storage on user side". The structs below are that view state.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/gui/gl_image.h"
#include "app/gui/keys.h"
#include "app/gui/layout.h"
#include "app/gui/playback.h"
#include "app/gui/session.h"
#include "core/image/compare.h"

namespace rs::gui {

// Settings for the lecture hall.
struct Comfort {
    float fontScale = 1.0f;   // ImGui's global font scale (Ctrl + and Ctrl -)
    bool fullscreen = false;  // F11
};

struct StageView {
    float zoom = 1.0f;         // 1: the whole stage fits the panel; more: magnified
    glm::vec2 pan{0};          // offset of the stage's top-left from centered, in screen pixels
    bool grid = true;          // pixel grid lines, once a pixel is big enough
    bool doubles = true;       // mark pixels filled more than once so far (screen polygons)
    GlTexture texture;         // the stage frame at the current step
    std::int64_t shown = -1;   // the frame revision the texture holds
};

struct FinalView {
    GlTexture texture;
    int shown = -1;  // the session revision the texture holds
};

struct CameraView {
    float yaw = 35;       // the observer's orbit around the scene, degrees
    float pitch = 25;
    float distance = 0;   // 0: far enough to see the objects and the lesson camera
};

struct OpenGLView {
    GlrefTarget target;
    GlTexture texture, heat;
    bool heatMap = false;  // show where core's final image and OpenGL's differ
    int shown = -1;        // the session revision drawn
    Comparison comparison;
};

struct SceneForm {
    std::string path;  // the path being typed in the open box
    // The example scenes (assets/scenes), each with its file and its description's first
    // words (its topic), read once when the list is first opened.
    std::vector<std::pair<std::string, std::string>> examples;
};

// A tooltip on the control just drawn: what it changes, in the notes' words.
void tip(const char* text);

// Begins a panel window at its layout place; returns false when it is collapsed away.
bool beginPanel(const char* title, const Rect& where);

void scenePanel(const Rect& where, Session& session, SceneForm& form, Comfort& comfort);
void timelinePanel(const Rect& where, Session& session, Playback& playback);
void stagePanel(const Rect& where, const Session& session, StageView& view);
void valuesPanel(const Rect& where, const Session& session);
void finalPanel(const Rect& where, Session& session, FinalView& view);
void inspectorPanel(const Rect& where, const Session& session);
void cameraPanel(const Rect& where, Session& session, CameraView& view);
void openglPanel(const Rect& where, const Session& session, OpenGLView& view);

// Keyboard shortcuts, when no text box has the keyboard: the timeline's (space, arrows,
// shift-arrows, Home, End), the notes' camera keys (F B P Q Y Z R S), M for flat and
// smooth shading, Ctrl +/- for the font, F11 for full screen.
void timelineKeys(const KeyPresses& keys, Session& session, Playback& playback);
void cameraKeys(const KeyPresses& keys, Session& session);
void comfortKeys(const KeyPresses& keys, Session& session, Comfort& comfort);

}  // namespace rs::gui
