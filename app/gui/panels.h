// app/gui/panels.h: one panel per concept, each a function drawing one ImGui window.
//
// A panel reads the session every frame and keeps only view state of its own (zoom,
// the observer's orbit, a texture and the revision it shows): Dear ImGui's "minimize
// state storage on user side". The structs below are that view state.
#pragma once

#include <imgui.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <string>
#include <vector>

#include "app/gui/formulas.h"
#include "app/gui/gl_image.h"
#include "app/gui/keys.h"
#include "app/gui/layout.h"
#include "app/gui/playback.h"
#include "app/gui/progress.h"
#include "app/gui/session.h"
#include "core/image/compare.h"
#include "core/lesson/lesson.h"
#include "core/measure/measure.h"

namespace rs::gui {

// Settings for the lecture hall.
struct Comfort {
    float fontScale = 1.0f;   // ImGui's global font scale (Ctrl + and Ctrl -)
    bool fullscreen = false;  // F11
    LayoutState layout;       // splitters moved, groups collapsed, presentation mode (F5)
};

struct StageView {
    float zoom = 1.0f;         // 1: the whole stage fits the panel; more: magnified
    glm::vec2 pan{0};          // offset of the stage's top-left from centered, in screen pixels
    bool grid = true;          // pixel grid lines, once a pixel is big enough
    bool doubles = true;       // mark pixels filled more than once so far (screen polygons)
    GlTexture texture;         // the stage frame at the current step
    std::int64_t shown = -1;   // the frame revision the texture holds
    GlTexture lightTexture;    // during the light pass: the shadow buffer at the current step
    Framebuffer lightFrame;    // that buffer
    std::int64_t lightShown = -2;  // the step it holds
    int lightRevision = -1;    // the session revision it was made at
    bool edit = false;         // the polygon editor (scenes of screen polygons)
    int dragPolygon = -1, dragCorner = -1;  // the corner being dragged
    std::string savePath;      // where "save as" writes the edited scene
    std::string saved;         // the last save's one-line result
    std::vector<std::string> hiddenLabels;  // labels dropped where they would overlap, last frame
};

struct TextureView {
    GlTexture texture;  // the texture shown
    int shown = -1;     // which of the scene's textures it holds
    int revision = -1;  // the session revision it was uploaded at
};

// The light view: the shadow buffer d[i][j] at the current step, as a gray picture.
struct LightView {
    GlTexture texture;
    std::int64_t shown = -2;  // the step it shows
    int revision = -1;        // the session revision
    double lo = 0, hi = 1;    // the pseudodepths the grays span
};

struct FinalView {
    GlTexture texture;
    int shown = -1;  // the session revision the texture holds
};

struct CameraView {
    float yaw = 35;       // the observer's orbit around the scene, degrees
    float pitch = 25;
    float distance = 0;   // 0: far enough to see the objects and the lesson camera
    std::string framed;   // the scene the view was last framed for (a new one is framed anew)
    // The notes' myKeyboard: the code line of the last camera key pressed, lit for a while.
    std::string keyLine;
    double keyLineUntil = 0;  // ImGui::GetTime() when it stops being lit
    float numbersHeight = 0;  // how tall the numbers under the view were last frame (0: not yet drawn)
};

struct OpenGLView {
    GlrefTarget target;
    GlTexture texture, heat;
    bool heatMap = false;  // show where core's final image and OpenGL's differ
    bool againstReference = true;  // a measured scene: its error against the exact reference instead
    GlTexture errorMap;    // that error, as the session holds it
    int errorShown = -1;   // the session revision it holds
    int shown = -1;        // the session revision drawn
    Comparison comparison;
};

// A measurement running on a thread of its own (core/measure), so the app keeps drawing.
struct MeasureJob {
    std::thread thread;
    std::atomic<int> done{0}, total{1};
    std::atomic<bool> cancel{false}, finished{false};
    std::mutex mutex;                 // guards what and result
    std::string what;                 // the point being measured
    std::vector<MeasurePoint> result;
    std::unique_ptr<Measurement> stepping;  // the browser's page: no thread, a point between frames
    ~MeasureJob() {
        cancel = true;  // the point under way finishes, then it stops
        if (thread.joinable()) thread.join();
    }
};

// The speed-against-accuracy chart: the last measurement, one family shown at a time.
struct ChartView {
    std::vector<MeasurePoint> points;
    int family = 0;                    // index into measureFamilies()
    bool failure = false;              // plot the family's own failure up, not its RMSE
    int picked = -1;                   // the point whose scene is open (index into points)
    std::unique_ptr<MeasureJob> job;   // null: none running
    std::string note;                  // what the last run or pick said
    std::string opened;                // the session path of the scene the last pick opened
};

// Starts a measurement (quick or full) on its own thread, unless one is running;
// collectMeasure takes its points once it has finished (each frame; true when it did).
void startMeasure(ChartView& view, bool quick, int repeats = 0);
bool collectMeasure(ChartView& view);
// The committed measurement (docs/speed-accuracy.csv, as the browser's page ships it),
// shown before anything is measured here; false, and the reason in the view's note, if
// the file cannot be read.
bool showCommittedChart(ChartView& view, const std::string& csvPath);
// Opens point `index`'s scene, as clicking it does: the final image shows that method and
// setting, the OpenGL view its error against the exact reference.
void pickMeasured(Session& session, ChartView& view, int index);

// Topic 1's shading-model view: one point P, the light and eye around it, f, the material
// and the light (its own copies, edited in the view).
struct ShadingView {
    float lightAngle = 40, eyeAngle = -25, f = 20;
    // A pixel picked in the final image sets P there: the view then shows core's terms at
    // that pixel (Phong shading) or at its face's first corner (flat, Gouraud), until "free
    // point" gives the model back.
    bool fromPixel = false;
    int pickSeen = 0;  // the session's pick revision last followed
    Material material{{0.2f, 0.1f, 0.1f}, {0.7f, 0.2f, 0.2f}, {0.8f, 0.8f, 0.8f}, {0, 0, 0}, 20};
    Light light{{0, 1, 0, 0}, {0.3f, 0.3f, 0.3f}, {0.9f, 0.9f, 0.9f}, {1, 1, 1}};
};

// Exporting a lesson's steps for slides, one step every few frames, by the main loop: the
// lesson panel's export box and --export-frames alike. Each step's window (or one panel's)
// goes to DIR/step-NN.png, then, if asked, all of them to an animated GIF.
struct LessonExport {
    std::string dir;
    std::optional<Panel> panel;  // none: the whole window
    int first = 0, last = 0;     // the steps, 0-based, inclusive
    int at = 0;                  // the step being drawn now
    int settle = 5;              // frames still to draw before its picture
    int framesPerStep = 5;
    std::string gif;             // "": none
    bool report = false;         // and DIR/step-NN.json, the frame's layout report, beside each picture
    int written() const { return at - first; }
    int count() const { return last - first + 1; }
};

// A lesson open in the app: where in it the student is, what they typed, what is on.
struct LessonView {
    std::optional<Lesson> lesson;
    int step = 0;                                 // 0-based
    std::string shownScene;                       // the session path of the scene the step shows
    std::map<std::string, std::string> typed;     // question id -> the numbers typed
    std::map<std::string, std::string> verdict;   // question id -> "Right. ", a hint, or core's worked answer, after Check
    std::map<std::string, int> tries;             // question id -> wrong answers so far (the second shows the answer)
    int question = 0;                             // the question shown (one at a time)
    float contentHeight = 0;                      // the height its panel's contents took last frame
    bool showExport = false;                      // the export box shown (from the lesson menu)
    std::set<std::string> switchesOn;
    std::vector<std::pair<std::string, std::string>> list;  // lesson files and titles, read once
    std::vector<std::string> ids;                 // and each one's id ("": it did not load)
    Progress progress;
    std::string progressFile;                     // "" : progress is not kept
    std::string error;                            // a lesson that failed to open, in one line
    std::optional<LessonExport> exporting;        // an export under way
    std::string exportDir;                        // the export box: the folder,
    int exportPanel = 0;                          // the window (0) or a panel (exportablePanels()[i - 1]),
    bool exportGif = false;                       // and a GIF too
    std::string exportNote;                       // what the last export wrote, or why it could not
};

// The panels an export may write alone, with the names --panel takes.
const std::vector<std::pair<std::string, Panel>>& exportablePanels();

// Opens lesson `file` at step 0 (or the one its progress remembers); false and view.error
// on failure, the open scene left as it was.
bool openLesson(Session& session, LessonView& view, const std::string& file, int step = -1);
// Moves to step k of the open lesson: its scene, and its place in the timeline.
void goToLessonStep(Session& session, LessonView& view, int k);
// Turns one of the open lesson's "break it" switches on or off (false: it has none of that name).
bool setLessonSwitch(Session& session, LessonView& view, const std::string& name, bool on);

struct SceneForm {
    std::string path;  // the path being typed in the open box
    // The example scenes (assets/scenes), each with its file and its description's first
    // words (its topic), read once when the list is first opened.
    std::vector<std::pair<std::string, std::string>> examples;
};

// Formula lines, wrapped to the panel's width without splitting a value (wrapFormula).
// A line whose leading name (the word before its " =") is in `marks` is highlighted.
void formulaText(const Lines& lines, const std::set<std::string>* marks = nullptr);

// A lesson step's highlights (Session::highlights): an amber no other mark uses, drawn
// opaque, so that a screenshot can be checked for it. markRect frames a box (outset by
// `pad`), markCircle rings a point, markLine lays a wide band under a line or arrow.
constexpr ImU32 kHighlight = IM_COL32(255, 170, 0, 255);
void markRect(ImDrawList* d, ImVec2 min, ImVec2 max, float pad = 3);
void markCircle(ImDrawList* d, ImVec2 center, float radius);
void markLine(ImDrawList* d, ImVec2 from, ImVec2 to);

// Text wrapped at spaces only (ImGui's TextWrapped also breaks after '.' and ',', inside a
// number): printf's format. wrapLines gives each line of `text` at `width` pixels to
// `line` and returns how many; a word wider than the line counts as a broken number in
// the frame's report.
void textWrapped(const char* format, ...) IM_FMTARGS(1);
int wrapLines(const std::string& text, float width, const std::function<void(const std::string&)>& line);
int wrappedLineCount(const std::string& text, float width);  // (counted only: nothing drawn or reported)
// A picture of w x h (in its own pixels) and the words that go with it, in `avail`: the
// scale that leaves every line of the words in sight (wrapped at that width and font),
// under the picture or in a column at least 12 characters wide to its right (inColumn:
// SameLine and a group), whichever leaves the picture larger.
struct PictureFit {
    float scale = 1;
    bool inColumn = false;
};
PictureFit fitPicture(ImVec2 avail, float w, float h, const std::vector<std::string>& words);

// Flowing controls: the next one goes on the same line as the last if `width` more
// pixels fit in the window, else on a line of its own (so nothing is cut at a large font).
void sameLineIfFits(float width);
float radioWidth(const char* label);   // a radio button or checkbox with its label
float buttonWidth(const char* label);  // a button sized to its label
// The width to give a control so that its label, `label`, fits to its right.
float widthLeavingRoomFor(const char* label);

// A path as the open box shows it: relative to the working folder when inside it.
std::string shownPath(const std::string& path);

// A tooltip on the control just drawn: what it changes, in the notes' words.
void tip(const char* text);

// Each panel draws its contents into the current window; drawGroups (groups.cpp) makes
// the windows, one per layout group, with a tab for each panel a group holds.
void scenePanel(Session& session, SceneForm& form, Comfort& comfort);
void timelinePanel(Session& session, Playback& playback);
void stagePanel(Session& session, StageView& view);
void valuesPanel(const Session& session);
void finalPanel(Session& session, FinalView& view);
void inspectorPanel(Session& session);
void cameraPanel(Session& session, CameraView& view);
void openglPanel(const Session& session, OpenGLView& view);
void texturePanel(Session& session, TextureView& view);
void lightPanel(Session& session, LightView& view);
void chartPanel(Session& session, ChartView& view);
void lessonPanel(Session& session, LessonView& view, LayoutState& layout);
// The lesson's keys: Page Down / Page Up step it, and in presentation mode the arrows too
// (what a presenter's clicker sends).
void lessonKeys(const KeyPresses& keys, Session& session, LessonView& view, bool presenting);
// The height the step's caption takes at `width` pixels (presentation mode).
float lessonCaptionHeight(const LessonView& view, float width);
void shadingPanel(Session& session, ShadingView& view);

// The shadow buffer as a picture: unloaded elements (still 1.0) dark blue, loaded ones gray
// from bright (lo, near the light) to dark (hi). The light view and, during the light
// pass, the stage view show it.
Image shadowBufferImage(const Framebuffer& fb, double lo, double hi);
struct DepthRange { double lo, hi; };
DepthRange loadedDepthRange(const Framebuffer& fb);  // the loaded elements' smallest and largest d

// The layout's groups as windows; `draw` fills a panel's contents. Each group holding a
// panel of `reveal` has the first such panel's tab selected (and the group opened) this
// frame; then reveal is cleared, a panel no group holds included.
// A panel in `marked` (a lesson step's highlight names a panel) is framed in kHighlight,
// its tab too.
// `shown`, if given, gets each panel drawn this frame and its window's rectangle (screen
// pixels: min, max), for exporting one panel.
struct PanelRect { ImVec2 min, max; };
void drawGroups(const Layout& l, LayoutState& state, const std::function<void(Panel)>& draw,
                std::vector<Panel>& reveal, const std::set<Panel>& marked = {},
                std::map<Panel, PanelRect>* shown = nullptr);

// What the room sees this frame, as the app reports it (--layout-report): each panel drawn
// (in front: its window shown, its tab selected), the picture it drew, whether its window
// needs scrolling; the labels that would have overlapped; the numbers a line broke.
struct FrameReport {
    struct Shown {
        PanelRect window{};
        bool front = false;
        std::optional<PanelRect> picture;  // the image or canvas it drew (notePicture)
        float scrollMaxY = 0;              // > 0: some of it is below the window's bottom
    };
    std::map<Panel, Shown> panels;
    int labelOverlaps = 0;                 // labels placed over another label or a line
    int brokenNumbers = 0;                 // words (numbers) wider than the line they are on
    std::vector<std::string> notes;        // what overlapped or broke, for the report
    std::set<std::string> highlighted;     // the lesson step's highlights drawn where the room sees them (marking)
    int marksOutOfSight = 0;               // highlights drawn where their window does not show them
    std::vector<std::string> marking;      // the names of the mark being drawn (marking, then a mark's noteMarkAt)
};
FrameReport& frameReport();                // this frame's; drawGroups starts it anew
// Whether the lesson step's highlights `marks` name `name` (a panel draws its mark for it
// then). The mark drawn next (markRect, markCircle, markLine, or noteMarkAt for one drawn
// otherwise) notes it as drawn this frame where its window shows it
// (FrameReport::highlighted), else as out of sight.
bool marking(const std::set<std::string>& marks, const std::string& name);
void noteMarkAt(ImVec2 min, ImVec2 max);  // a mark for the names marking gave, drawn over [min, max]
void noteMarkOver(const std::vector<ImVec2>& points);  // the same, drawn through these points (none: not drawn)
bool markingAny(const std::set<std::string>& marks, std::initializer_list<const char*> names);  // any of them (each noted)
// Whether this frame presents a lesson (its panels then leave out their controls).
bool& presentingLesson();
void notePicture(ImVec2 min, ImVec2 max);  // the panel being drawn drew its picture there

// The bars between groups, which the user drags to share the room differently.
void drawSplitters(const Layout& l, LayoutState& state);

// Keyboard shortcuts, when no text box has the keyboard: the timeline's (space, arrows,
// shift-arrows, Home, End), the notes' camera keys (F B P Q Y Z R S), M for flat and
// smooth shading, Ctrl +/- for the font, F11 for full screen, F5 for presentation mode.
void timelineKeys(const KeyPresses& keys, Session& session, Playback& playback);
void cameraKeys(const KeyPresses& keys, Session& session, CameraView& view);
// The notes' R key `times` times: roll(1.0) each (the camera view's "roll x 100000", --roll).
void rollMany(Camera& camera, int times);
void comfortKeys(const KeyPresses& keys, Session& session, Comfort& comfort);

}  // namespace rs::gui
