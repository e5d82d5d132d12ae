// app/gui/layout.h: where each panel sits in the window, for the window's size and the
// font's.
//
// The panels tile the window, recomputed every frame, so a resize never leaves a panel
// off screen. How they tile follows the font, so that a projector's large text never
// cuts a line:
//   - wide (three columns fit at the font's size): the scene and the timeline on the
//     left; the stage view over the values panel in the middle (the lesson); the final
//     image and the OpenGL view side by side over the camera view and the pixel
//     inspector on the right;
//   - narrow (1280 x 800 at font scale 2, say): two columns; the controls as tabs of
//     one window (timeline, scene, texture) over the views as tabs of another (final,
//     OpenGL, pixel inspector, camera) on the left, and the lesson on the right;
//   - presentation (one key, F5): the stage view and the values panel only, side by side.
//   - lesson (a lesson is open): the step decides. The panel the step is about (its
//     focus) takes the main area, in front, with the panels it names next as tabs beside
//     it (or, where the window has room, in a row under it) and every other panel a tab
//     further along; the lesson's text, switches and question are a band down the right
//     that never needs scrolling. In presentation mode the focus fills the window over
//     the lesson's text as a caption.
// A group is one window: one panel, or several as tabs. The user moves the splitters
// between groups and collapses groups to their title bar; LayoutState keeps what they
// chose, as shares of the space, so a resize or a font change keeps it.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace rs::gui {

struct Rect {
    glm::vec2 position{0};  // top-left, in window pixels
    glm::vec2 size{0};      // never negative
};

enum class Panel { scene, timeline, stage, values, final, opengl, camera, inspector, texture, light, chart, lesson, shading };
constexpr int kPanelCount = 13;
const char* panelTitle(Panel p);  // "Stage view", ...

// One window: the panels it holds as tabs (the first is the one shown at first).
struct Group {
    std::string id;  // stable across frames: the layout's name for this place
    Rect rect;
    std::vector<Panel> panels;
    bool collapsed = false;  // shown as its title bar only
    std::string title;       // the window's title ("": one made from the panels it holds)
};

// A bar between two neighbouring groups (or columns) that the user drags.
struct Splitter {
    std::string shares;  // the LayoutState::shares entry it moves
    int index = 0;       // it moves the boundary between shares[index] and shares[index + 1]
    bool vertical = true;  // a vertical bar moves a column boundary left or right
    Rect rect;           // where it can be grabbed
    float extent = 0;    // pixels that the shares divide (to turn a drag into a share)
};

enum class LayoutMode { wide, narrow, presentation, lesson, lessonPresentation };

struct LayoutState {
    bool presentation = false;
    bool freeLayout = false;  // with a lesson open: the usual columns instead of the step's layout
    // Shares of a column's height or of the window's width, by name ("wide.columns",
    // "wide.left", ...); a missing entry takes the default for the font.
    std::map<std::string, std::vector<float>> shares;
    std::map<std::string, bool> collapsed;  // by Group::id
};

struct Layout {
    LayoutMode mode = LayoutMode::wide;
    std::vector<Group> groups;
    std::vector<Splitter> splitters;
    std::map<std::string, std::vector<float>> shares;  // the shares each set had here
    const Group* find(Panel p) const;  // the group holding p, or null (hidden in presentation)
};

// What an open lesson asks of the layout: the panels its step is about, the first the
// focus (none: no lesson, the usual columns), and in presentation the caption's height.
struct LessonFocus {
    std::vector<Panel> panels;
    float captionHeight = 0;  // pixels the step's text takes under the focus when presenting
    float bandContent = 0;    // pixels the lesson band's contents took last frame (0: not known yet)
    float aspect = 4.0f / 3;  // the focus's picture, width over height (presenting: text beside a square one)
    // The step's highlights name its second panel too ("compare with OpenGL"): presenting,
    // it stands beside the first, each half the width, the caption under the two.
    bool presentPair = false;
};

// The layout for a window of `size` pixels with text `fontSize` pixels high (ImGui's
// GetFontSize); zero or negative sizes give empty rects, never negative ones.
Layout layoutFor(glm::vec2 size, float fontSize, const LayoutState& state = {}, const LessonFocus& focus = {});

// The lesson band's width for a window `width` pixels wide: at least kBandChars characters
// of the font, at most 45% of the window.
constexpr float kBandChars = 34;
float bandWidth(float width, float fontSize);
// The picture of a focus panel takes at least this share of the window's area (the layout
// gives its row the height for it, the panels draw their picture first).
constexpr float kFocusShare = 0.36f;
// The panels as the layout orders their tabs: every panel but the lesson.
const std::vector<Panel>& tabOrder();

// The narrowest each column may be, in characters of the font: below this its lines
// would be cut, so the layout changes mode instead.
constexpr float kLeftColumnChars = 36, kLessonColumnChars = 60, kRightColumnChars = 44;
// Width of one character of ImGui's default font (ProggyClean, 7 px at 13 px high).
inline float charWidth(float fontSize) { return fontSize * 7.0f / 13.0f; }

// Moves splitter `s` of layout `l` by `delta` pixels (a drag), keeping both groups it
// divides at least `minimum` pixels; the state's shares start from the layout's.
void dragSplitter(LayoutState& state, const Layout& l, const Splitter& s, float delta, float minimum);

}  // namespace rs::gui
