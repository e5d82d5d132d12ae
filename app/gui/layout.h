// app/gui/layout.h: where each panel sits in the window.
//
// The panels tile the window, recomputed every frame from its size, so a projector's
// 1280 x 800 and a lecture hall's 1920 x 1080 both get a full layout and a resize never
// leaves a panel off screen. Three columns: the scene and the timeline on the left; the
// stage view over the values panel in the middle (the lesson); the final image and the
// OpenGL view side by side over the camera view and the pixel inspector on the right.
#pragma once

#include <glm/glm.hpp>

namespace rs::gui {

struct Rect {
    glm::vec2 position{0};  // top-left, in window pixels
    glm::vec2 size{0};      // never negative
};

struct Layout {
    Rect scene, timeline;      // left column
    Rect stage, values;        // middle column
    Rect final, opengl;        // right column, top row
    Rect camera, inspector;    // right column, below
};

// The layout for a window of `size` pixels (zero or negative sizes give empty rects).
Layout layoutFor(glm::vec2 size);

}  // namespace rs::gui
