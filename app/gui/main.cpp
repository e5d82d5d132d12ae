// app/gui/main.cpp: `rasterstep`, the window app: the pipeline's stages animated next to
// the final image, OpenGL's image and the camera's u-v-n axes.
//
//   rasterstep [--scene FILE] [--play]                 the app, on a scene (paused at step 0)
//   rasterstep --scene FILE --screenshot OUT.png [--frames N] [--play-to STEP]
//                                                      N frames, then the window to a PNG
//   rasterstep --scene FILE --bench-frames N           frame times while playing
//
// The loop is Dear ImGui's example loop: poll input, update the session (re-record after
// edits, advance playback), draw every panel, render, present; then wait, so that an idle
// app sleeps and a playing one runs at 60 frames a second, not flat out (Xvfb ignores
// swap intervals).
#include <CLI/CLI.hpp>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <ctime>
#include <iostream>
#include <map>
#include <optional>
#include <thread>
#include <tuple>
#include <vector>

#include "app/gui/panels.h"
#ifdef __EMSCRIPTEN__
#include "app/gui/web.h"
#else
#include "app/gui/soak.h"
#endif
#include "app/gui/window.h"
#include "app/version/version.h"
#include "core/io/files.h"
#include "core/io/image_io.h"
#include "core/io/lesson_json.h"
#include "core/io/scene_json.h"
#include "core/scene/fingerprint.h"

namespace rs::gui {

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
    std::string scene = assetsDirectory() + "/scenes/tiler-quad.json";  // Topic 2, the first lesson
    std::string screenshot;      // write the window here after `frames` frames, then exit
    int frames = 5;
    long long playTo = 0;        // start paused at this step (-1: before the first)
    bool play = false;           // start playing instead
    bool edit = false;           // start with the stage view's polygon editor on
    bool present = false;        // start in presentation mode
    int benchFrames = 0;         // > 0: measure this many frames, print the figures, exit
    double soakSeconds = 0;      // > 0: play, reopen and resize this long, report memory (soak.h)
    std::string windowSize = "1280x800", stageSize, finalSize;
    int recordBudgetMB = int(kDefaultRecordingBudget >> 20);  // the stage recording's memory budget
    double rate = 240;           // steps per second when playing
    std::string openLater;       // after the first frame, open this as the Open box does
    float fontScale = 1.0f;      // the lecture hall's font size
    std::string lesson;          // open this lesson (its id or file name)
    std::string openLessonLater; // after the first frame, open this lesson as the lesson list does
    int lessonStep = 0;          // at this step (1-based; 0: where the student's progress left off, else the first)
    std::vector<std::string> switches;  // with --lesson: these "break it" switches on
    std::string panel;           // --screenshot and --export-frames write this panel only, not the window
    std::string layoutReport;    // with --screenshot: what the frame showed, as JSON (panels, pictures, overlaps)
    std::string steps;           // with --export-frames: only steps A-B (1-based), not all
    std::string exportFrames;    // with --lesson: every step's window as DIR/step-NN.png
    std::string gif;             // and those frames joined into this animated GIF (ImageMagick)
    std::vector<int> pick;       // after the first frame, click this final-image pixel (PNG x, y)
    int rolls = 0;               // after the first frame, roll the scene's camera this many times (the R key)
    bool chart = false;          // start a quick measurement and show the chart
    int chartPick = -1;          // once measured, open this point as a click would
    std::string glSet;           // write glref's picture of every shipped scene and lesson step here, then exit
};

// "A-B" (or "A") as the 1-based steps of a lesson of n steps, or a UsageError naming the option.
std::pair<int, int> parseSteps(const std::string& text, int n) {
    int a = 0, b = 0;
    char dash = 0, extra = 0;
    int got = std::sscanf(text.c_str(), "%d%c%d%c", &a, &dash, &b, &extra);
    if (got == 1) b = a;
    bool ok = (got == 1 || (got == 3 && dash == '-')) && a >= 1 && a <= b && b <= n;
    if (!ok)
        throw std::runtime_error("--steps: expected A-B with 1 <= A <= B <= " + std::to_string(n) +
                                 " (the lesson's steps), got \"" + text + "\"");
    return {a, b};
}

// "WxH" as a size, or a UsageError naming the option.
glm::ivec2 parseSize(const std::string& text, const char* option) {
    glm::ivec2 size;
    if (!rs::parseSize(text, size))
        throw CLI::ValidationError(std::string(option) + ": expected WxH such as 160x120, each side from 1 to " +
                                   std::to_string(kMaxImageSide) + ", got \"" + text + "\"");
    return size;
}

struct Views {
    SceneForm form;
    Comfort comfort;
    Playback playback;
    StageView stage;
    FinalView final;
    CameraView camera;
    OpenGLView opengl;
    TextureView texture;
    LightView light;
    ChartView chart;
    LessonView lesson;
    ShadingView shading;
    std::vector<Panel> reveal;    // panels to bring into view next frame (each group: the first it holds)
    std::optional<Panel> keepShown;  // an export's panel: its tab stays selected (once the lesson's are shown)
    std::string focusedFor;       // the lesson step the layout last brought its panels forward for
    std::map<Panel, PanelRect> shown;  // the panels drawn last frame, and where
    int pickShown = -1;           // the session's pick revision last seen
    std::string opened;           // the scene last opened (a textured one shows its texture view)
    LayoutMode mode = LayoutMode::wide;  // the layout drawn last frame, and its focus (the report's)
    std::vector<Panel> focus;
};

// The panels of a lesson's step, as the layout takes them (the first in front).
LessonFocus lessonFocus(const Views& v, const Session& session, float width) {
    LessonFocus focus;
    if (!v.lesson.lesson) return focus;
    const Lesson& l = *v.lesson.lesson;
    std::vector<std::string> names;  // (the focus's panels by name)
    for (const std::string& name : stepFocus(l, l.steps[std::size_t(v.lesson.step)]))
        for (const auto& [n, p] : exportablePanels())
            if (n == name) focus.panels.push_back(p), names.push_back(n);
    focus.presentPair = names.size() > 1 && session.highlights.count(names[1]) != 0;
    focus.captionHeight = lessonCaptionHeight(v.lesson, width);
    focus.bandContent = v.lesson.contentHeight;
    // The focus's picture's shape: the stage's, the final image's, a square buffer or texture.
    if (!focus.panels.empty()) {
        Panel p = focus.panels[0];
        const Scene& stage = session.stageScene();
        const Scene& whole = session.finalScene();
        if (p == Panel::stage) focus.aspect = float(stage.width) / float(std::max(stage.height, 1));
        if (p == Panel::final || p == Panel::opengl) focus.aspect = float(whole.width) / float(std::max(whole.height, 1));
        if (p == Panel::light) focus.aspect = 1;
        if (p == Panel::texture && !stage.textures.empty())
            focus.aspect = float(stage.textures[0].columns) / float(std::max(stage.textures[0].rows, 1));
        // (Wide, or text: the caption under it. The Model view's sliders and bars want the width.)
        if (p == Panel::camera || p == Panel::chart || p == Panel::shading || p == Panel::values || p == Panel::inspector ||
            p == Panel::scene || p == Panel::timeline)
            focus.aspect = 2;
    }
    return focus;
}

// The frame's keys, to the lesson, the timeline, the camera and the comfort settings.
// (Presenting a lesson, the arrows step the lesson, not the timeline.)
void handleKeys(const KeyPresses& keys, Session& session, Views& v, bool presenting) {
    lessonKeys(keys, session, v.lesson, presenting);
    KeyPresses timelineKeyPresses;
    for (const KeyPress& k : keys)
        if (!presenting || (k.key != GLFW_KEY_LEFT && k.key != GLFW_KEY_RIGHT && k.key != GLFW_KEY_UP && k.key != GLFW_KEY_DOWN))
            timelineKeyPresses.push_back(k);
    timelineKeys(timelineKeyPresses, session, v.playback);
    cameraKeys(keys, session, v.camera);
    comfortKeys(keys, session, v.comfort);
}

// The panels that come forward by themselves: the inspector after a new pick (in the
// narrow layout it is a tab); a newly opened scene's texture or light view; a lesson's
// step's panels (measuring the chart first, quickly, if its step is about it).
void revealPanels(Session& session, Views& v, const LessonFocus& focus) {
    if (session.pickRevision() != v.pickShown) {
        if (v.pickShown >= 0) v.reveal.push_back(Panel::inspector);
        v.pickShown = session.pickRevision();
    }
    if (session.path() != v.opened) {
        v.opened = session.path();
        v.form.path = shownPath(session.path());
        if (session.path() == v.chart.opened) {
            v.reveal.push_back(Panel::opengl);  // picked on the chart: show its error, and leave the chart's tab alone
        } else if (!v.lesson.lesson || session.path().rfind("lesson ", 0) != 0) {
            if (!session.scene().textures.empty()) v.reveal.push_back(Panel::texture);
            if (session.scene().shadows.method == ShadowMethod::buffer) v.reveal.insert(v.reveal.begin(), Panel::light);
        }
    }
    // A lesson's step (or a change of layout): the panels it is about, in front.
    std::string key = v.lesson.lesson ? v.lesson.lesson->id + " " + std::to_string(v.lesson.step) + " " + session.path() + " " +
                                            std::to_string(int(v.comfort.layout.presentation)) +
                                            std::to_string(int(v.comfort.layout.freeLayout))
                                      : "";
    if (key != v.focusedFor) {
        v.focusedFor = key;
        // (In the browser, where measuring takes a while on one thread: the committed chart.)
        if (!focus.panels.empty() && focus.panels[0] == Panel::chart && v.chart.points.empty() && !v.chart.job) {
#ifdef __EMSCRIPTEN__
            showCommittedChart(v.chart, assetsDirectory() + "/speed-accuracy.csv");
#else
            startMeasure(v.chart, true, 1);
#endif
            v.chart.family = 0;
        }
        v.reveal.insert(v.reveal.end(), focus.panels.begin(), focus.panels.end());
        v.reveal.push_back(Panel::lesson);
    }
    if (v.reveal.empty() && v.keepShown) v.reveal.push_back(*v.keepShown);
}

// One panel's contents.
void drawPanel(Panel p, Session& session, Views& v) {
    switch (p) {
        case Panel::scene: return scenePanel(session, v.form, v.comfort);
        case Panel::timeline: return timelinePanel(session, v.playback);
        case Panel::stage: return stagePanel(session, v.stage);
        case Panel::values: return valuesPanel(session);
        case Panel::final: return finalPanel(session, v.final);
        case Panel::opengl: return openglPanel(session, v.opengl);
        case Panel::camera: return cameraPanel(session, v.camera);
        case Panel::inspector: return inspectorPanel(session);
        case Panel::texture: return texturePanel(session, v.texture);
        case Panel::light: return lightPanel(session, v.light);
        case Panel::chart: return chartPanel(session, v.chart);
        case Panel::lesson: return lessonPanel(session, v.lesson, v.comfort.layout);
        case Panel::shading: return shadingPanel(session, v.shading);
    }
}

// One frame's panels, laid out for the window's size and the font's.
void drawPanels(const KeyPresses& keys, Session& session, Views& v) {
    // (Presenting a lesson: the layout below is lessonPresentation, and the panels leave out
    // their controls.)
    bool presenting = v.lesson.lesson && v.comfort.layout.presentation && !v.comfort.layout.freeLayout;
    presentingLesson() = presenting;
    handleKeys(keys, session, v, presenting);
    ImGuiIO& io = ImGui::GetIO();
    LessonFocus focus = lessonFocus(v, session, io.DisplaySize.x);
    revealPanels(session, v, focus);
    std::set<Panel> marked;  // the panels the lesson's step points to
    for (const auto& [n, p] : exportablePanels())
        if (session.highlights.count(n)) marked.insert(p);
    Layout l = layoutFor({io.DisplaySize.x, io.DisplaySize.y}, ImGui::GetFontSize(), v.comfort.layout, focus);
    v.mode = l.mode;
    v.focus = focus.panels;
    drawGroups(l, v.comfort.layout, [&](Panel p) { drawPanel(p, session, v); }, v.reveal, marked, &v.shown);
    drawSplitters(l, v.comfort.layout);
}

// Whether the OpenGL view has OpenGL's picture of this scene: always on the desktop (glref
// draws it); in the browser, when the desktop build made one of it (--gl-set).
bool glPictureShipped([[maybe_unused]] const Scene& scene) {
#ifdef __EMSCRIPTEN__
    std::error_code ec;
    return std::filesystem::exists(shippedPicturePath(scene), ec);
#else
    return true;
#endif
}

// The layout report (--layout-report): what the room sees in this frame, as JSON.
std::string layoutReport(const Views& v, const Session& session) {
    const FrameReport& r = frameReport();
    ImGuiIO& io = ImGui::GetIO();
    static const char* modes[] = {"wide", "narrow", "presentation", "lesson", "lessonPresentation"};
    auto rect = [](const PanelRect& p) { return nlohmann::json::array({p.min.x, p.min.y, p.max.x, p.max.y}); };
    auto name = [](Panel p) {
        for (const auto& [n, q] : exportablePanels())
            if (q == p) return n;
        return std::string("?");
    };
    nlohmann::json out = {{"window", {int(io.DisplaySize.x), int(io.DisplaySize.y)}},
                          {"font", ImGui::GetFontSize()},
                          {"mode", modes[int(v.mode)]},
                          {"lesson", v.lesson.lesson ? v.lesson.lesson->id : ""},
                          {"step", v.lesson.step + 1},
                          {"scene", session.path()},
                          {"focus", nlohmann::json::array()},
                          {"panels", nlohmann::json::object()},
                          {"labelOverlaps", r.labelOverlaps},
                          {"brokenNumbers", r.brokenNumbers},
                          {"notes", r.notes},
                          {"highlighted", r.highlighted},
                          {"marksOutOfSight", r.marksOutOfSight},
                          {"error", session.error()},
                          {"lessonError", v.lesson.error},
                          {"timelineStep", session.step()},
                          {"stageSize", {session.stageScene().width, session.stageScene().height}},
                          {"chart", {{"points", v.chart.points.size()},
                                     {"measuring", bool(v.chart.job)},
                                     {"done", v.chart.job ? int(v.chart.job->done) : 0},
                                     {"total", v.chart.job ? int(v.chart.job->total) : 0}}},
                          {"playing", v.playback.playing},
                          {"fingerprint", fingerprintName(sceneFingerprint(session.finalScene()))},
                          {"glShipped", glPictureShipped(session.finalScene())}};
    for (Panel p : v.focus) out["focus"].push_back(name(p));
    for (const auto& [p, shown] : r.panels) {
        nlohmann::json& j = out["panels"][name(p)];
        j = {{"window", rect(shown.window)}, {"front", shown.front}, {"scrollMaxY", shown.scrollMaxY}};
        if (shown.picture) j["picture"] = rect(*shown.picture);
    }
    return out.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

// The picture to save: the window, or only the panel asked for (its window's rectangle, in
// framebuffer pixels); the window if that panel is not on screen.
Image picture(const Window& window, const Views& v) {
    Image whole = window.screenshot();
    if (!v.keepShown) return whole;
    auto it = v.shown.find(*v.keepShown);
    if (it == v.shown.end()) return whole;
    ImVec2 k = ImGui::GetIO().DisplayFramebufferScale;
    int x0 = std::clamp(int(it->second.min.x * k.x), 0, whole.width), y0 = std::clamp(int(it->second.min.y * k.y), 0, whole.height);
    int x1 = std::clamp(int(it->second.max.x * k.x), x0, whole.width), y1 = std::clamp(int(it->second.max.y * k.y), y0, whole.height);
    if (x1 - x0 < 1 || y1 - y0 < 1) return whole;
    Image part(x1 - x0, y1 - y0);
    for (int y = y0; y < y1; ++y)
        std::copy(whole.at(x0, y), whole.at(x0, y) + 3 * (x1 - x0), part.at(0, y - y0));
    return part;
}

double processSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + t.tv_nsec * 1e-9;
}

double percentile(std::vector<double> values, double p) {
    std::sort(values.begin(), values.end());
    std::size_t i = std::min(values.size() - 1, std::size_t(p * double(values.size() - 1) + 0.5));
    return values[i];
}

// The scene of --scene; a bad one stops a headless run, and the app shows its error over
// the first lesson instead.
void openFirstScene(Session& session, const Options& o, bool headless) {
    session.setRecordingBudget(std::int64_t(o.recordBudgetMB) << 20);
    if (!o.stageSize.empty()) session.stageSizeWanted = parseSize(o.stageSize, "--stage-size");
    if (!o.finalSize.empty()) session.finalSizeWanted = parseSize(o.finalSize, "--final-size");
    if (session.open(o.scene)) return;
    if (headless) throw std::runtime_error(session.error());
    std::string why = session.error();
    session.open(Options{}.scene);
    session.setError(why);
}

// After a frame: 60 frames a second while playing (fewer when the next step is further
// off than a frame); when paused, a few more frames after any input (ImGui settles hover
// and layout over a frame or two), then a sleep until the next input.
struct Pacer {
    int settleFrames = 3;  // frames still to draw at 60 a second before sleeping

    void wait(Window& window, const Playback& playback, Clock::time_point start, bool headless, bool busy) {
        if (headless || busy || playback.playing || settleFrames > 0)
            std::this_thread::sleep_until(start + std::chrono::microseconds(16667));
        if (headless || busy) return window.waitEvents(0);  // (busy: an export draws its steps)
        if (playback.playing) {
            settleFrames = 3;
            double due = playback.secondsToNextStep() - 1.0 / 60;
            return window.waitEvents(due > 0 ? due : 0);
        }
        if (settleFrames > 0) {
            --settleFrames;
            return window.waitEvents(0);
        }
        Clock::time_point before = Clock::now();
        window.waitEvents(5.0);
        if (Clock::now() - before < std::chrono::milliseconds(4900)) settleFrames = 3;  // input woke it
    }
};

void printBench(const Options& o, const Session& session, const Window& window, const std::vector<double>& cpu,
                const std::vector<double>& wall) {
    std::printf("frames %d, window %d x %d, stage %d x %d, final %d x %d, %s\n", o.benchFrames,
                window.framebufferWidth(), window.framebufferHeight(), session.stageScene().width,
                session.stageScene().height, session.finalScene().width, session.finalScene().height, o.scene.c_str());
    std::printf("frame CPU time (process, all threads): median %.2f ms, p95 %.2f ms\n", percentile(cpu, 0.5),
                percentile(cpu, 0.95));
    std::printf("frame wall time:                       median %.2f ms, p95 %.2f ms\n", percentile(wall, 0.5),
                percentile(wall, 0.95));
}

// The exported frames as one animated GIF, two seconds a step, by ImageMagick; the GIF is
// written beside its name and renamed, so a failure leaves nothing half-written.
bool writeGif(const std::string& dir, int first, int last, const std::string& gif, std::string& said) {
    std::string partial = gif + ".partial.gif";
    std::string command = "convert -delay 200 -loop 0";
    int frames = last - first + 1;
    for (int k = first; k <= last; ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "/step-%02d.png", k);
        command += " '" + dir + name + "'";
    }
    command += " '" + partial + "'";
    if (gif.find('\'') != std::string::npos || dir.find('\'') != std::string::npos || std::system(command.c_str()) != 0) {
        std::remove(partial.c_str());
        said = "ImageMagick's convert could not write " + gif;
        return false;
    }
    std::rename(partial.c_str(), gif.c_str());
    said = "wrote " + gif + " (" + std::to_string(frames) + " frames)";
    return true;
}

// One frame of an export under way: once its step has settled, the step's picture, then
// the next step (or, after the last, the GIF). Returns whether the export ended this
// frame; `failed` then says whether it failed.
bool exportFrame(Session& session, Views& v, const Window& window, bool& failed) {
    LessonExport& e = *v.lesson.exporting;
    v.keepShown = e.panel;
    if (!v.reveal.empty() || v.chart.job || e.settle-- > 0) return false;  // (a step's chart measures first)
    char name[32];
    std::snprintf(name, sizeof name, "/step-%02d.png", e.at + 1);
    std::string why;
    try {
        writePng(e.dir + name, picture(window, v));
        if (e.report) writeTextFile(e.dir + std::string(name).replace(std::strlen(name) - 4, 4, ".json"), layoutReport(v, session));
    } catch (const std::exception& error) {
        failed = true, why = error.what();
    }
    ++e.at;
    std::fprintf(stderr, "\rrasterstep: exporting [%-20s] %d/%d", std::string(std::size_t(20 * e.written() / e.count()), '#').c_str(),
                 e.written(), e.count());
    if (!failed && e.at <= e.last) {
        goToLessonStep(session, v.lesson, e.at);
        e.settle = e.framesPerStep;
        return false;
    }
    std::fprintf(stderr, "\n");
    std::string said = failed ? why
                              : "wrote " + std::to_string(e.count()) + " frames to " + e.dir + " (lesson " + v.lesson.lesson->id +
                                    ", steps " + std::to_string(e.first + 1) + "-" + std::to_string(e.last + 1) + ")";
    std::string gifSaid;
    if (!failed && !e.gif.empty()) {
        failed = !writeGif(e.dir, e.first + 1, e.last + 1, e.gif, gifSaid);
        said += "; " + gifSaid;
    }
    (failed ? std::cerr : std::cout) << "rasterstep: " << said << "\n";
    v.lesson.exportNote = said;
    v.lesson.exporting.reset();
    v.keepShown.reset();
    return true;
}

#ifndef __EMSCRIPTEN__
// --gl-set DIR: glref's picture of every shipped scene and of every lesson's step, each
// "break it" switch on alone too, as DIR/FINGERPRINT.png (the scene's fingerprint, the one
// the session's final scene has in the browser's page, which reads them: docs/web.md).
int writeGlSet(Session& session, Views& v, const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (!std::filesystem::is_directory(dir)) throw std::runtime_error("--gl-set: cannot make the folder " + dir);
    std::set<std::string> written;
    long long bytes = 0;
    auto draw = [&] {
        session.update();
        std::string name = fingerprintName(sceneFingerprint(session.finalScene()));
        if (!written.insert(name).second) return;
        std::string file = dir + "/" + name + ".png";
        writePng(file, v.opengl.target.draw(session.finalScene()));
        bytes += (long long)std::filesystem::file_size(file, ec);
    };
    std::vector<std::string> scenes;
    for (const char* folder : {"/scenes", "/scenes/failures"})
        for (const auto& e : std::filesystem::directory_iterator(assetsDirectory() + folder))
            if (e.path().extension() == ".json") scenes.push_back(e.path().string());
    std::sort(scenes.begin(), scenes.end());
    for (const std::string& file : scenes) {
        if (!session.open(file)) throw std::runtime_error("--gl-set: " + session.error());
        draw();
    }
    int steps = 0;
    for (const std::string& file : lessonFiles()) {
        if (!openLesson(session, v.lesson, file, 0)) throw std::runtime_error("--gl-set: " + v.lesson.error);
        for (int k = 0; k < int(v.lesson.lesson->steps.size()); ++k, ++steps) {
            goToLessonStep(session, v.lesson, k);
            draw();
            for (const LessonSwitch& sw : v.lesson.lesson->switches) {
                setLessonSwitch(session, v.lesson, sw.name, true);
                draw();
                setLessonSwitch(session, v.lesson, sw.name, false);
            }
        }
    }
    std::printf("rasterstep: wrote %zu OpenGL pictures to %s (%zu scenes, %d lesson steps with each switch; %.1f MB)\n",
                written.size(), dir.c_str(), scenes.size(), steps, double(bytes) / 1e6);
    return 0;
}
#endif

// The options that only make sense together, checked before a window opens; the export's
// folder made.
void checkOptions(const Options& o) {
    if (!o.exportFrames.empty() && o.lesson.empty()) throw std::runtime_error("--export-frames: needs --lesson (its steps are the frames)");
    if (!o.steps.empty() && o.exportFrames.empty()) throw std::runtime_error("--steps: needs --export-frames DIR (the steps it writes)");
    if (!o.gif.empty() && o.exportFrames.empty()) throw std::runtime_error("--gif: needs --export-frames DIR (the frames it joins)");
    if (!o.exportFrames.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(o.exportFrames, ec);
        if (!std::filesystem::is_directory(o.exportFrames)) throw std::runtime_error("--export-frames: cannot make the folder " + o.exportFrames);
    }
}

// --lesson and its --switch es (headless, a failure ends the run; in the window, the lesson
// panel says it).
void openAskedLesson(const Options& o, Session& session, Views& views, bool headless) {
    std::string file;
    try {
        file = findLesson(o.lesson);
    } catch (const std::exception& e) {
        if (headless) throw;
        views.lesson.error = e.what();
    }
    if (!file.empty() && !openLesson(session, views.lesson, file, o.lessonStep - 1) && headless)
        throw std::runtime_error(views.lesson.error);
    for (const std::string& name : o.switches)
        if (!setLessonSwitch(session, views.lesson, name, true)) {
            std::string why = "--switch: lesson " + o.lesson + " has no switch \"" + name + "\"";
            if (headless) throw std::runtime_error(why);
            views.lesson.error = why;
        }
}

// --panel (one panel kept in view) and --export-frames (the steps asked for, all by
// default, from the first).
void setUpPanelAndExport(const Options& o, Session& session, Views& views) {
    if (!o.panel.empty()) {
        std::string names;
        for (const auto& [n, p] : exportablePanels()) {
            if (n == o.panel) views.keepShown = p;
            names += (names.empty() ? "" : ", ") + n;
        }
        if (!views.keepShown) throw std::runtime_error("--panel: no panel \"" + o.panel + "\" (there are: " + names + ")");
    }
    if (!o.exportFrames.empty() && views.lesson.lesson) {
        LessonExport e;
        int first = 1, last = int(views.lesson.lesson->steps.size());
        if (!o.steps.empty()) std::tie(first, last) = parseSteps(o.steps, last);
        e.dir = o.exportFrames, e.panel = views.keepShown, e.first = first - 1, e.last = last - 1, e.at = first - 1;
        e.gif = o.gif, e.framesPerStep = e.settle = o.frames;
        e.report = !o.layoutReport.empty();
        views.lesson.exporting = e;
        goToLessonStep(session, views.lesson, e.first);
    }
}

// The views as the options set them up, and the first frame's step: a lecturer's first
// frame is step 0, paused, unless asked to play (a lesson starts at its step's place).
void setUpViews(const Options& o, Session& session, Views& views, bool headless) {
    views.form.path = shownPath(session.path());
    views.playback.stepsPerSecond = o.rate;
    views.stage.edit = o.edit;
    views.playback.loop = o.benchFrames > 0 || o.soakSeconds > 0;
    views.lesson.progressFile = std::getenv("RASTERSTEP_NO_PROGRESS") ? "" : progressPath();
    if (!views.lesson.progressFile.empty()) views.lesson.progress = loadProgress(views.lesson.progressFile);
    if (!o.lesson.empty()) openAskedLesson(o, session, views, headless);
    if (o.chart) {
        startMeasure(views.chart, true, 1);
        views.reveal.push_back(Panel::chart);
    }
    views.comfort.fontScale = o.fontScale;
    views.comfort.layout.presentation = o.present;
    setUpPanelAndExport(o, session, views);
    if (!views.lesson.lesson) session.moveTo(o.playTo);
    views.playback.playing = o.play || o.benchFrames > 0 || o.soakSeconds > 0;
}

// What the options ask of the second frame, once the window is up: a scene or a lesson
// opened then (as a user would), a pixel picked, the camera rolled.
void secondFrame(const Options& o, Session& session, Views& views) {
    if (!o.openLater.empty() && !session.open(o.openLater)) std::cerr << "rasterstep: " << session.error() << "\n";
    if (o.pick.size() == 2) {
        if (o.pick[0] >= session.finalScene().width || o.pick[1] >= session.finalScene().height)
            throw std::runtime_error("--pick: (" + std::to_string(o.pick[0]) + ", " + std::to_string(o.pick[1]) +
                                     ") is outside the final image, " + std::to_string(session.finalScene().width) +
                                     " x " + std::to_string(session.finalScene().height));
        session.pick(o.pick[0], o.pick[1]);
    }
    if (!o.openLessonLater.empty()) {
        views.reveal.push_back(Panel::lesson);
        std::string file;
        try {
            file = findLesson(o.openLessonLater);
        } catch (const std::exception& e) {
            views.lesson.error = e.what();
        }
        if (!file.empty()) openLesson(session, views.lesson, file, o.lessonStep - 1);
        if (!views.lesson.error.empty()) std::cerr << "rasterstep: " << views.lesson.error << "\n";
    }
    if (o.rolls > 0) {
        rollMany(session.scene().camera, o.rolls);
        session.changed();
    }
}

// A run's frames, one at a time: input, update, draw, present. Each gives an exit code
// once the program is done (a screenshot written, an export or a bench ended).
struct Frames {
    const Options& o;
    Session& session;
    Window& window;
    Views& views;
    bool headless;
#ifndef __EMSCRIPTEN__
    std::optional<Soak> soak;
#endif
    std::vector<double> cpu, wall;
    Pacer pacer;
    Clock::time_point last = Clock::now();
    int frame = 0;  // frames counted towards --frames (not while a --chart measurement runs or panels come forward)

    Frames(const Options& o, Session& session, Window& window, Views& views, bool headless)
        : o(o), session(session), window(window), views(views), headless(headless) {}

    // Update: the second frame's actions, re-record after edits, then play.
    void update(double dt) {
        if (frame == 2) secondFrame(o, session, views);
#ifdef __EMSCRIPTEN__
        web::update(session, views.lesson, views.reveal);  // the page's own: files opened, the address, the test hook
#endif
        if (collectMeasure(views.chart) && o.chartPick >= 0) pickMeasured(session, views.chart, o.chartPick);
        session.update();
        views.playback.advance(session, std::min(dt, 0.1));
        if (views.comfort.fullscreen != window.fullscreen()) window.setFullscreen(views.comfort.fullscreen);
    }

    // After drawing: an export's step (the lesson panel's, or --export-frames), or the
    // screenshot once its frames are drawn.
    std::optional<int> output() {
        bool failed = false;
        if (views.lesson.exporting && exportFrame(session, views, window, failed) && !o.exportFrames.empty())
            return failed ? 1 : 0;
        if (o.screenshot.empty() || frame < o.frames) return std::nullopt;
        Image shot = picture(window, views);
        writePng(o.screenshot, shot);
        if (!o.layoutReport.empty()) writeTextFile(o.layoutReport, layoutReport(views, session));
        std::printf("rasterstep: wrote %s (%d x %d, step %lld of %lld, scene %s)\n", o.screenshot.c_str(), shot.width,
                    shot.height, (long long)session.step(), (long long)session.lastStep(), session.path().c_str());
        return 0;
    }

    // --bench-frames: the frame's times (and the report after the last); otherwise the wait.
    std::optional<int> measureOrWait(Clock::time_point start, double cpuStart) {
        if (o.benchFrames > 0) {
            cpu.push_back((processSeconds() - cpuStart) * 1e3);
            wall.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
            if (int(cpu.size()) == o.benchFrames) {
                printBench(o, session, window, cpu, wall);
                return 0;
            }
            window.waitEvents(0);
        } else {
#ifndef __EMSCRIPTEN__  // (the browser calls each frame itself: web::runFrames)
            pacer.wait(window, views.playback, start, headless, views.lesson.exporting.has_value());
#endif
        }
        return std::nullopt;
    }

    std::optional<int> one() {
        // (Frames count once the panels asked for are in view: they come forward in a frame.)
        if (!views.chart.job && views.reveal.empty()) ++frame;
        Clock::time_point start = Clock::now();
        double cpuStart = processSeconds();
        double dt = o.benchFrames > 0 ? 1.0 / 60 : std::chrono::duration<double>(start - last).count();
        last = start;
        update(dt);
        // Draw. (A screenshot shows no tooltip of wherever Xvfb's pointer happens to be.)
        window.beginFrame(views.comfort.fontScale, o.screenshot.empty() && !views.lesson.exporting);
        drawPanels(window.takeKeyPresses(), session, views);
        window.endFrame();
        if (std::optional<int> done = output()) return done;
        window.present();
#ifndef __EMSCRIPTEN__
        if (soak && !soak->step(session, window)) return soak->report() ? 0 : 1;
#endif
        return measureOrWait(start, cpuStart);
    }
};

int run(const Options& o) {
    bool headless = !o.screenshot.empty() || o.benchFrames > 0 || o.soakSeconds > 0 || !o.exportFrames.empty();
    checkOptions(o);
    glm::ivec2 windowSize = parseSize(o.windowSize, "--window-size");
    Session session;
    openFirstScene(session, o, headless);
    Window window(windowSize.x, windowSize.y, "rasterstep");
    Views views;
#ifndef __EMSCRIPTEN__
    if (!o.glSet.empty()) return writeGlSet(session, views, o.glSet);
#endif
    setUpViews(o, session, views, headless);
    Frames frames(o, session, window, views, headless);
#ifndef __EMSCRIPTEN__
    if (o.soakSeconds > 0) {
        std::string scenes = assetsDirectory() + "/scenes/";
        frames.soak.emplace(o.soakSeconds, std::vector<std::string>{scenes + "lit-sphere.json", scenes + "teapot.json",
                                                                    scenes + "tiler-quad.json", scenes + "shared-edge.json",
                                                                    scenes + "cube-directional.json"});
    }
#endif
#ifdef __EMSCRIPTEN__
    web::attach(&window, [&] { return layoutReport(views, session); });
    web::runFrames([&] { return frames.one(); }, [&] { return views.playback.playing || views.chart.job || !views.reveal.empty(); });
#endif
    while (!window.shouldClose())
        if (std::optional<int> done = frames.one()) return *done;
    return 0;
}

// The command line (docs/app.md): each option into o.
void addOptions(CLI::App& app, Options& o) {
    app.set_version_flag("--version", rs::versionLine("rasterstep"), "print the version and the commit it was built from");
    app.add_option("--scene", o.scene, "scene file (JSON, docs/scene-format.md; or an OBJ model or a PNG/BMP image)");
    app.add_option("--screenshot", o.screenshot, "after --frames frames, write the window to this PNG and exit");
    app.add_option("--frames", o.frames, "frames to draw before the screenshot")->check(CLI::Range(1, 100000));
    app.add_option("--play-to", o.playTo, "start paused at this step (default 0, the first; -1: before it)")
        ->check(CLI::Range(-1LL, 1LL << 40));
    app.add_flag("--play", o.play, "start playing (from the --play-to step) instead of paused");
    app.add_flag("--edit", o.edit, "start with the polygon editor on (scenes of screen polygons)");
    app.add_flag("--present", o.present, "start in presentation mode (the stage view and the values only; F5)");
    app.add_option("--soak", o.soakSeconds, "play the example scenes this many seconds, reopening one and resizing "
                   "the window every 3 s; print resident memory (exit 1 if it grew by more than 64 MB)")
        ->check(CLI::Range(1.0, 86400.0));
    app.add_option("--bench-frames", o.benchFrames, "play N frames as fast as possible; print median and p95 frame time")
        ->check(CLI::Range(1, 1000000));
    app.add_option("--open", o.openLater, "after the first frame, open this scene as the Open box does");
    app.add_option("--font-scale", o.fontScale, "font size, 1 the default (Ctrl + and Ctrl - in the app)")
        ->check(CLI::Range(0.75f, 2.5f));
    app.add_option("--window-size", o.windowSize, "window size WxH (default 1280x800)");
    app.add_option("--stage-size", o.stageSize, "stage view resolution WxH (default: the scene's, at most 160x120)");
    app.add_option("--record-budget", o.recordBudgetMB, "memory the stage recording may take, in MB (default 2048)")
        ->check(CLI::Range(1, 1 << 20));
    app.add_option("--final-size", o.finalSize, "final image resolution WxH (default: the scene's)");
    app.add_option("--lesson", o.lesson, "open this lesson (its id, such as tiler, or file name; lessons/)");
    app.add_option("--open-lesson", o.openLessonLater, "after the first frame, open this lesson as the lesson list does "
                   "(a bad one is shown in the lesson panel; the app stays up)");
    app.add_option("--switch", o.switches, "with --lesson: turn on this \"break it\" switch (repeatable)");
    app.add_option("--step", o.lessonStep, "with --lesson: at this step (1-based; default: where the student left off, else 1)")->check(CLI::Range(1, 1000));
    app.add_option("--panel", o.panel, "--screenshot and --export-frames write only this panel (stage, values, final, "
                   "opengl, camera, inspector, texture, light, chart, shading, timeline, scene, lesson), not the window");
    app.add_option("--layout-report", o.layoutReport, "with --screenshot: also write what the frame showed as JSON (each "
                   "panel's window, whether it is in front, its picture; the lesson's focus; label overlaps, broken numbers); "
                   "with --export-frames, DIR/step-NN.json beside each step's PNG instead (any value turns it on)");
    app.add_option("--steps", o.steps, "with --export-frames: only steps A-B of the lesson (1-based), for a GIF of a range");
    app.add_option("--export-frames", o.exportFrames, "with --lesson: write each step's window as DIR/step-NN.png, then exit");
    app.add_option("--gif", o.gif, "with --export-frames: also join the frames into this animated GIF (ImageMagick's convert)");
    app.add_option("--pick", o.pick, "after the first frame, click this pixel of the final image (x y, PNG coordinates: "
                   "0 0 the top left), as the inspector and the model view's P do")
        ->expected(2)->check(CLI::Range(0, 1 << 20));
    app.add_option("--roll", o.rolls, "after the first frame, roll the scene's camera N times by 1 degree, as the notes' R "
                   "key does (the camera lesson's drift)")->check(CLI::Range(1, 10000000));
    app.add_flag("--chart", o.chart, "start a quick measurement of every method (speed against accuracy) and show the chart");
    app.add_option("--chart-pick", o.chartPick, "with --chart: once measured, open point N as clicking it does")
        ->check(CLI::Range(0, 100000));
    app.add_option("--gl-set", o.glSet, "write OpenGL's (glref's) picture of every shipped scene and lesson step "
                   "(each switch on too) to DIR/FINGERPRINT.png, then exit: the browser build's OpenGL view (docs/web.md)");
    app.add_option("--rate", o.rate, "playing rate, steps per second")->check(CLI::Range(kSlowestRate, kFastestRate));
}

}  // namespace

}  // namespace rs::gui

int main(int argc, char** argv) {
    rs::gui::Options o;
    CLI::App app{"rasterstep: step through the rendering pipeline, stage by stage"};
    rs::gui::addOptions(app, o);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        return rs::gui::run(o);
    } catch (const CLI::ValidationError& e) {
        std::cerr << "rasterstep: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "rasterstep: " << e.what() << "\n";
        return 1;
    }
}
