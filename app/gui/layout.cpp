// app/gui/layout.cpp: three columns of panels, in proportion to the window.
#include "app/gui/layout.h"

namespace rs::gui {

namespace {
Rect rect(float x, float y, float w, float h) {
    return Rect{{x, y}, glm::max(glm::vec2(w, h), glm::vec2(0))};
}
}  // namespace

Layout layoutFor(glm::vec2 size) {
    glm::vec2 s = glm::max(size, glm::vec2(0));
    // Column widths: the left column holds controls, the middle one the lesson.
    float left = s.x * 0.22f, middle = s.x * 0.42f, right = s.x - left - middle;
    float x1 = left, x2 = left + middle;
    Layout l;
    l.scene = rect(0, 0, left, s.y * 0.56f);
    l.timeline = rect(0, s.y * 0.56f, left, s.y * 0.44f);
    l.stage = rect(x1, 0, middle, s.y * 0.62f);
    l.values = rect(x1, s.y * 0.62f, middle, s.y * 0.38f);
    // The two images share a row; its height follows their 4:3 shape.
    float imageRow = glm::min(s.y * 0.36f, right * 0.5f * 0.75f + 40.0f);
    l.final = rect(x2, 0, right * 0.5f, imageRow);
    l.opengl = rect(x2 + right * 0.5f, 0, right - right * 0.5f, imageRow);
    l.camera = rect(x2, imageRow, right, (s.y - imageRow) * 0.55f);
    l.inspector = rect(x2, imageRow + (s.y - imageRow) * 0.55f, right, (s.y - imageRow) * 0.45f);
    return l;
}

}  // namespace rs::gui
