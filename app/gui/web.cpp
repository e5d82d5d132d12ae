// app/gui/web.cpp: the page's side of the app (emscripten only; docs/web.md).
#include "app/gui/web.h"

#include <emscripten.h>
#include <emscripten/html5.h>

#include <algorithm>
#include <chrono>
#include <deque>

#include "core/io/scene_json.h"
#include "core/pipeline/pipeline.h"

namespace rs::gui::web {

namespace {

std::function<std::optional<int>()> theFrame;
std::function<bool()> isBusy;
std::function<std::string()> theReport;
Window* theWindow = nullptr;
std::deque<std::string> toOpen;  // files the page wrote into the file system, to open
std::string shownAddress;        // the address last put in the location bar
std::string state;               // the last report handed to the page
int settle = 4;                  // frames still to draw after the last input

void frame() {
    // Input (a key, the pointer, a resize; counted by the page) or work under way: draw.
    bool input = EM_ASM_INT({ var n = Module.rsInput | 0; Module.rsInput = 0; return n; }) > 0;
    if (input || !toOpen.empty()) settle = 4;
    if (isBusy() || settle > 0) {
        if (settle > 0) --settle;
        try {
            theFrame();
        } catch (const std::exception& e) {  // (the app's own errors are shown in it; this is a last resort)
            EM_ASM({ console.error("rasterstep: " + UTF8ToString($0)); }, e.what());
        }
    }
}

// "?lesson=tiler&step=3" for what is open (a lesson's step, or a shipped scene).
std::string address(const Session& session, const LessonView& lesson) {
    if (lesson.lesson) return "?lesson=" + lesson.lesson->id + "&step=" + std::to_string(lesson.step + 1);
    std::string scenes = assetsDirectory() + "/scenes/";
    const std::string& p = session.path();
    if (p.rfind(scenes, 0) == 0 && p.size() > 5 && p.compare(p.size() - 5, 5, ".json") == 0)
        return "?scene=" + p.substr(scenes.size(), p.size() - scenes.size() - 5);
    return "";
}

}  // namespace

void runFrames(std::function<std::optional<int>()> f, std::function<bool()> busy) {
    theFrame = std::move(f);
    isBusy = std::move(busy);
    emscripten_set_main_loop(frame, 0, true);  // (true: never returns; run()'s locals stay)
    __builtin_unreachable();
}

void attach(Window* window, std::function<std::string()> report) {
    theWindow = window;
    theReport = std::move(report);
}

void update(Session& session, LessonView& lesson, std::vector<Panel>& reveal) {
    while (!toOpen.empty()) {
        std::string path = toOpen.front();
        toOpen.pop_front();
        if (session.open(path)) {
            lesson.lesson.reset();  // a file of the student's own: the lesson steps aside
            session.highlights.clear();
        } else {
            reveal.push_back(Panel::scene);  // its error, in front
        }
        EM_ASM({ console.log("rasterstep: opened " + UTF8ToString($0) + ": " + UTF8ToString($1)); }, path.c_str(),
               session.error().empty() ? "ok" : session.error().c_str());
    }
    std::string a = address(session, lesson);
    if (a != shownAddress) {
        shownAddress = a;
        EM_ASM({ if (Module.rsAddress) Module.rsAddress(UTF8ToString($0)); }, a.c_str());
    }
}

void progressSaved() {
    EM_ASM({ if (Module.rsSaveProgress) Module.rsSaveProgress(); });
}

}  // namespace rs::gui::web

// Called by the page (app/web/index.html).
extern "C" {

EMSCRIPTEN_KEEPALIVE void rs_web_open(const char* path) { rs::gui::web::toOpen.emplace_back(path); }

EMSCRIPTEN_KEEPALIVE void rs_web_resize(int width, int height) {
    if (rs::gui::web::theWindow) rs::gui::web::theWindow->setSize(width, height);
    rs::gui::web::settle = 4;
}

// docs/web.md's figure: the median time of core's fast path on a scene at a size, in ms
// (the same frames `rasterstep-cli bench` times natively); -1 if the scene does not load.
EMSCRIPTEN_KEEPALIVE double rs_web_bench(const char* path, int width, int height, int frames) {
    try {
        rs::Scene scene = rs::loadScene(path);
        rs::resize(scene, width, height);
        rs::render(scene, 1);
        rs::render(scene, 1);  // (warm-up, as the CLI's bench)
        std::vector<double> ms;
        for (int i = 0; i < frames; ++i) {
            auto start = std::chrono::steady_clock::now();
            rs::render(scene, 1);
            ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        }
        std::sort(ms.begin(), ms.end());
        return ms.empty() ? -1 : ms[ms.size() / 2];
    } catch (const std::exception&) {
        return -1;
    }
}

// The last frame's layout report (app/gui/main.cpp): what the page's tests read.
EMSCRIPTEN_KEEPALIVE const char* rs_web_state() {
    rs::gui::web::state = rs::gui::web::theReport ? rs::gui::web::theReport() : "{}";
    return rs::gui::web::state.c_str();
}

}
