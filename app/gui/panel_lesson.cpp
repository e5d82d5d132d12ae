// app/gui/panel_lesson.cpp: a lesson of the unit (lessons/*.json) in the app.
//
// The step's text, back and next (each moves the timeline to the step's place, in the
// step's scene), what to look at, the "break it" switches, the parameters a student may
// change, and the questions: numbers typed, checked against core's answer within the
// lesson's tolerance, the worked answer shown after an attempt. Progress (steps seen,
// questions answered) is saved to the user's config folder after each change.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include <GLFW/glfw3.h>

#include "app/gui/panels.h"
#ifdef __EMSCRIPTEN__
#include "app/gui/web.h"
#endif
#include "core/io/lesson_json.h"
#include "core/io/load_error.h"

namespace rs::gui {

namespace {

std::vector<double> numbers(const std::string& text) {
    std::vector<double> out;
    std::string cleaned = text;
    for (char& c : cleaned)
        if (c == ',' || c == '(' || c == ')' || c == '[' || c == ']') c = ' ';
    std::istringstream in(cleaned);
    double v;
    while (in >> v) out.push_back(v);
    return out;
}

// The lesson's scene (or the step's), with the switches that are on.
Scene sceneFor(const LessonView& view, const LessonStep& step) {
    Scene s = stepScene(*view.lesson, step);
    for (const std::string& name : view.switchesOn) s = broken(s, name);
    return s;
}

// (A save that fails, a read-only or full disk, is said in the band; the lesson goes on.)
void save(LessonView& view) {
    if (view.progressFile.empty()) return;
    bool saved = saveProgress(view.progressFile, view.progress);
    std::string failed = view.progressFile + ": progress not saved (is the folder writable, the disk full?)";
#ifdef __EMSCRIPTEN__
    if (saved) web::progressSaved();
#endif
    if (!saved) view.progress.note = failed;
    else if (view.progress.note == failed) view.progress.note.clear();
}

// Every lesson as a line to click ("2. Flat shading and the tiler (Topic 2)  (done)"): the
// menu's entries, and the list itself when no lesson is open.
void lessonChoices(Session& session, LessonView& view) {
    for (std::size_t i = 0; i < view.list.size(); ++i) {
        const auto& [file, title] = view.list[i];
        // (Done by the lesson's own id, exactly: "texture" is not "rendering-textures".)
        bool done = i < view.ids.size() && lessonDone(view.progress, view.ids[i]);
        std::string label = std::to_string(i + 1) + ". " + title + (done ? "  (done)" : "");
        if (ImGui::Selectable(label.c_str())) openLesson(session, view, file);
    }
}

void lessonList(Session& session, LessonView& view, LayoutState& layout) {
    if (view.list.empty())
        for (const std::string& file : lessonFiles()) {
            try {
                Lesson l = loadLesson(file);
                view.list.emplace_back(file, l.title + " (" + l.topic + ")");
                view.ids.push_back(l.id);
            } catch (const std::exception& e) {
                view.list.emplace_back(file, std::string("(cannot open: ") + std::string(e.what()).substr(0, 200) + ")");
                view.ids.push_back("");
            }
        }
    const char* current = view.lesson ? view.lesson->title.c_str() : "choose a lesson...";
    ImGui::SetNextItemWidth(-1);
    if (ImGui::BeginCombo("##lessons", current)) {
        lessonChoices(session, view);
        if (view.lesson) {  // the lesson's own commands, at the menu's end
            ImGui::Separator();
            if (ImGui::Selectable(layout.freeLayout ? "the step's layout (its panel in front, the lesson beside it)"
                                                    : "all panels (the usual columns; the step's stay framed in amber)"))
                layout.freeLayout = !layout.freeLayout;
#ifndef __EMSCRIPTEN__  // (the browser's page has nowhere to write the PNGs: docs/web.md)
            if (ImGui::Selectable(view.showExport ? "hide the export for slides" : "export for slides...")) view.showExport = !view.showExport;
#endif
        }
        ImGui::EndCombo();
    }
    if (ImGui::IsItemHovered() && view.lesson)
        ImGui::SetTooltip("%s: %s\nthe menu: every lesson, all panels, export for slides", view.lesson->title.c_str(),
                          view.lesson->topic.c_str());
}

}  // namespace

bool openLesson(Session& session, LessonView& view, const std::string& file, int step) {
    Lesson loaded;
    try {
        loaded = loadLesson(file);
    } catch (const std::exception& e) {
        view.error = e.what();
        return false;
    }
    if (step >= int(loaded.steps.size())) {
        view.error = "lesson " + loaded.id + " has " + std::to_string(loaded.steps.size()) + " steps: step " +
                     std::to_string(step + 1) + " is past its end";
        return false;
    }
    view.lesson = std::move(loaded);
    view.error.clear();
    view.typed.clear(), view.verdict.clear(), view.switchesOn.clear(), view.shownScene.clear();
    int remembered = view.progress.lessons.count(view.lesson->id) ? view.progress.lessons[view.lesson->id].step : 0;
    goToLessonStep(session, view, step >= 0 ? step : remembered);
    return true;
}

void goToLessonStep(Session& session, LessonView& view, int k) {
    if (!view.lesson) return;
    const Lesson& l = *view.lesson;
    view.step = std::clamp(k, 0, int(l.steps.size()) - 1);
    const LessonStep& step = l.steps[std::size_t(view.step)];
    std::string name = "lesson " + l.id + (step.scene ? ": " + step.sceneFile : std::string());
    if (session.path() != name) {
        session.openScene(sceneFor(view, step), name);
        view.shownScene = name;
    }
    session.highlights = std::set<std::string>(step.highlight.begin(), step.highlight.end());
    // (A place that points nowhere in this scene's timeline: the step's start, and why.)
    std::int64_t at = resolveStep(session.timeline(), step.at);
    if (view.error.find("is no place in this scene's timeline") != std::string::npos) view.error.clear();
    if (at < -1)
        view.error = "step " + std::to_string(view.step + 1) + ": \"" + step.at.substr(0, 60) +
                     "\" is no place in this scene's timeline; shown from its start";
    session.moveTo(at >= -1 ? at : -1);
    LessonProgress& p = view.progress.lessons[l.id];
    p.step = view.step;
    if (view.step + 1 == int(l.steps.size())) p.done = true;
    save(view);
}

const std::vector<std::pair<std::string, Panel>>& exportablePanels() {
    static const std::vector<std::pair<std::string, Panel>> byName{
        {"stage", Panel::stage}, {"values", Panel::values}, {"final", Panel::final}, {"opengl", Panel::opengl},
        {"camera", Panel::camera}, {"inspector", Panel::inspector}, {"texture", Panel::texture},
        {"light", Panel::light}, {"chart", Panel::chart}, {"shading", Panel::shading}, {"timeline", Panel::timeline},
        {"scene", Panel::scene}, {"lesson", Panel::lesson}};
    return byName;
}

namespace {

// The export box: where, the window or one panel, this step or all, a GIF; then a progress
// bar while the main loop draws and writes the steps.
void exportBox(Session& session, LessonView& view) {
    const Lesson& l = *view.lesson;
    if (view.exporting) {
        const LessonExport& e = *view.exporting;
        ImGui::ProgressBar(float(e.written()) / float(e.count()), ImVec2(-1, 0),
                           (std::to_string(e.written()) + " of " + std::to_string(e.count()) + " steps").c_str());
        if (ImGui::SmallButton("stop")) view.exporting.reset(), view.exportNote = "export stopped";
        return;
    }
    if (view.exportDir.empty()) view.exportDir = "out/lesson-" + l.id;
    ImGui::SetNextItemWidth(widthLeavingRoomFor("folder"));
    ImGui::InputText("folder", &view.exportDir);
    tip("Where the pictures go: step-NN.png, one a step (and lesson.gif)");
    std::string current = view.exportPanel == 0 ? "the window" : exportablePanels()[std::size_t(view.exportPanel - 1)].first;
    ImGui::SetNextItemWidth(widthLeavingRoomFor("picture"));
    if (ImGui::BeginCombo("picture", current.c_str())) {
        if (ImGui::Selectable("the window", view.exportPanel == 0)) view.exportPanel = 0;
        for (std::size_t i = 0; i < exportablePanels().size(); ++i)
            if (ImGui::Selectable(exportablePanels()[i].first.c_str(), view.exportPanel == int(i) + 1)) view.exportPanel = int(i) + 1;
        ImGui::EndCombo();
    }
    tip("The whole window, or only one panel's window, at the window's present size");
    ImGui::Checkbox("and a GIF", &view.exportGif);
    tip("Join the pictures into an animated GIF, two seconds a step (ImageMagick's convert)");
    auto start = [&](int first, int last) {
        std::error_code ec;
        std::filesystem::create_directories(view.exportDir, ec);
        if (!std::filesystem::is_directory(view.exportDir)) {
            view.exportNote = "cannot make the folder " + view.exportDir;
            return;
        }
        LessonExport e;
        e.dir = view.exportDir;
        if (view.exportPanel > 0) e.panel = exportablePanels()[std::size_t(view.exportPanel - 1)].second;
        e.first = first, e.last = last, e.at = first;
        if (view.exportGif) e.gif = (std::filesystem::path(view.exportDir) / "lesson.gif").string();
        view.exporting = e;
        view.exportNote.clear();
        goToLessonStep(session, view, first);
    };
    sameLineIfFits(buttonWidth("this step") + buttonWidth("all steps") + 8);
    if (ImGui::SmallButton("this step")) start(view.step, view.step);
    ImGui::SameLine();
    if (ImGui::SmallButton("all steps")) start(0, int(l.steps.size()) - 1);
    if (!view.exportNote.empty()) textWrapped("%s", view.exportNote.c_str());
}

}  // namespace

bool setLessonSwitch(Session& session, LessonView& view, const std::string& name, bool on) {
    if (!view.lesson) return false;
    const auto& all = view.lesson->switches;
    if (std::none_of(all.begin(), all.end(), [&](const LessonSwitch& s) { return s.name == name; })) return false;
    if (on) view.switchesOn.insert(name);
    else view.switchesOn.erase(name);
    session.scene() = sceneFor(view, view.lesson->steps[std::size_t(view.step)]);
    session.changed();
    return true;
}

namespace {

// The step's line: where in the lesson, back and next.
void stepLine(Session& session, LessonView& view) {
    const Lesson& l = *view.lesson;
    ImGui::Text("step %d of %d", view.step + 1, int(l.steps.size()));
    sameLineIfFits(buttonWidth("back") + buttonWidth("next") + 8);
    ImGui::BeginDisabled(view.step == 0);
    if (ImGui::SmallButton("back")) goToLessonStep(session, view, view.step - 1);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(view.step + 1 >= int(l.steps.size()));
    if (ImGui::SmallButton("next")) goToLessonStep(session, view, view.step + 1);
    ImGui::EndDisabled();
    tip("Page Down / Page Up step the lesson too (and the arrow keys in presentation mode, F5)");
}

void lookAt(const LessonStep& step) {
    if (step.highlight.empty()) return;
    std::string look = "look at:";
    for (std::size_t i = 0; i < step.highlight.size(); ++i) look += (i ? ", " : " ") + step.highlight[i];
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.86f, 0.24f, 1));
    textWrapped("%s", look.c_str());
    ImGui::PopStyleColor();
    tip("What the step is about, framed in amber where it is drawn");
}

void switchesAndParameters(Session& session, LessonView& view) {
    const Lesson& l = *view.lesson;
    if (!l.switches.empty()) {
        ImGui::Separator();
        ImGui::TextDisabled("break it:");
        for (const LessonSwitch& sw : l.switches) {
            sameLineIfFits(radioWidth(sw.name.c_str()));
            bool on = view.switchesOn.count(sw.name) != 0;
            if (ImGui::Checkbox(sw.name.c_str(), &on)) setLessonSwitch(session, view, sw.name, on);
            tip(sw.says.c_str());
            if (on) textWrapped("%s", sw.says.c_str());
        }
    }
    // (The parameters fold away, so that the band never needs scrolling.)
    if (!l.parameters.empty() && ImGui::CollapsingHeader(("change (" + std::to_string(l.parameters.size()) + ")").c_str())) {
        for (const LessonParameter& p : l.parameters) {
            float value = float(parameterValue(session.scene(), p.field));
            ImGui::SetNextItemWidth(widthLeavingRoomFor(p.field.c_str()));
            bool whole = p.field == "resolution" || p.field == "correctEvery";  // counts: no decimals
            if (ImGui::SliderFloat(p.field.c_str(), &value, float(p.lo), float(p.hi), whole ? "%.0f" : "%.3f")) {
                setParameter(session.scene(), p, value);
                session.changed();
            }
        }
    }
}

// The question's words as shown ("(answered)" after a right answer), and the height it all
// takes: its line with the arrows, the words wrapped at the band's width, the answer box and
// the verdict.
std::string questionWords(const LessonView& view, const LessonQuestion& q) {
    auto at = view.progress.lessons.find(view.lesson->id);
    bool right = at != view.progress.lessons.end() && at->second.answered.count(q.id) != 0;
    return q.ask + (right ? "  (answered)" : "");
}
float questionHeight(const LessonView& view, const LessonQuestion& q) {
    const float width = std::max(ImGui::GetContentRegionAvail().x, 1.0f);
    auto v = view.verdict.find(q.id);
    const int lines = wrappedLineCount(questionWords(view, q), width) +
                      (v == view.verdict.end() ? 0 : wrappedLineCount(v->second, width));
    return ImGui::GetStyle().ItemSpacing.y + 1 + 2 * ImGui::GetFrameHeightWithSpacing() +
           float(lines) * ImGui::GetTextLineHeightWithSpacing();
}

// The answer typed, checked against core's: a wrong one gets a hint and another try, the
// worked answer after a second wrong try or when asked for; then the verdict.
void answerBox(LessonView& view, const LessonQuestion& q) {
    const Lesson& l = *view.lesson;
    ImGui::SetNextItemWidth(-(buttonWidth("check") + buttonWidth("answer") + 3 * ImGui::GetStyle().ItemSpacing.x));
    ImGui::InputText("##answer", &view.typed[q.id]);
    ImGui::SameLine();
    int& tries = view.tries[q.id];
    if (ImGui::SmallButton("check")) {
        LessonAnswer a = answer(l, q);
        bool ok = accepts(q, a, numbers(view.typed[q.id]));
        if (ok) {
            view.verdict[q.id] = "Right. " + a.worked;
            view.progress.lessons[l.id].answered.insert(q.id), save(view);
        } else if (++tries < 2) {
            view.verdict[q.id] = "Not yet. Hint: " + questionHint(q) + ". Try again.";
        } else {
            view.verdict[q.id] = "Not yet. " + a.worked;
        }
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("answer")) view.verdict[q.id] = "The answer: " + answer(l, q).worked;  // core's worked answer
    tip("Show core's worked answer");
    auto v = view.verdict.find(q.id);
    if (v != view.verdict.end()) {
        bool rightNow = v->second.rfind("Right", 0) == 0;
        ImGui::PushStyleColor(ImGuiCol_Text, rightNow ? ImVec4(0.4f, 0.9f, 0.5f, 1) : ImVec4(1, 0.6f, 0.3f, 1));
        textWrapped("%s", v->second.c_str());
        ImGui::PopStyleColor();
    }
}

// One question at a time, with its answer box (answerBox). Where the band has no room for it
// under the step (a "break it" switch's words take some, at a lecture hall's font), it
// folds to one line the student can open, so that the band never needs scrolling: the
// room is the window's bottom (the band's column's, in the step's layout, whatever panel
// shares it this frame, so that it does not stay folded once there is room again).
void question(LessonView& view, const LayoutState& layout) {
    const Lesson& l = *view.lesson;
    if (l.questions.empty()) return;
    int n = int(l.questions.size());
    view.question = std::clamp(view.question, 0, n - 1);
    const LessonQuestion& q = l.questions[std::size_t(view.question)];
    const float bottom = layout.freeLayout ? ImGui::GetWindowPos().y + ImGui::GetWindowHeight() : ImGui::GetIO().DisplaySize.y;
    const bool fits = ImGui::GetCursorScreenPos().y + questionHeight(view, q) + ImGui::GetStyle().WindowPadding.y <= bottom;
    ImGui::Separator();
    if (!fits) {
        const std::string head = "question " + std::to_string(view.question + 1) + " of " + std::to_string(n) + "##folded";
        const bool open = ImGui::CollapsingHeader(head.c_str());
        tip("Folded: the band has no room for it under the step. Open it to answer.");
        if (!open) return;
    }
    if (fits) ImGui::TextDisabled("question %d of %d", view.question + 1, n);  // (folded: the header says it)
    if (n > 1) {
        if (fits) ImGui::SameLine();
        if (ImGui::ArrowButton("##previous", ImGuiDir_Left)) view.question = (view.question + n - 1) % n;
        ImGui::SameLine();
        if (ImGui::ArrowButton("##next", ImGuiDir_Right)) view.question = (view.question + 1) % n;
    }
    ImGui::PushID(q.id.c_str());
    textWrapped("%s", questionWords(view, q).c_str());
    answerBox(view, q);
    ImGui::PopID();
}

// Presenting: the step's text under its panel, as a caption.
std::string captionHead(const LessonView& view) {
    const Lesson& l = *view.lesson;
    return l.title + ", step " + std::to_string(view.step + 1) + " of " + std::to_string(l.steps.size()) +
           "  (Page Down / Page Up, arrows: next and back; F5: all panels)";
}

void caption(const LessonView& view) {
    const LessonStep& step = view.lesson->steps[std::size_t(view.step)];
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    textWrapped("%s", captionHead(view).c_str());
    ImGui::PopStyleColor();
    textWrapped("%s", step.text.c_str());
    lookAt(step);
}

}  // namespace

float lessonCaptionHeight(const LessonView& view, float width) {
    if (!view.lesson) return 0;
    const LessonStep& step = view.lesson->steps[std::size_t(view.step)];
    float w = std::max(width - 2 * ImGui::GetStyle().WindowPadding.x - 8, 1.0f);
    auto none = [](const std::string&) {};
    int lines = wrapLines(captionHead(view), w, none) + wrapLines(step.text, w, none) + (step.highlight.empty() ? 0 : 1);
    return float(lines) * ImGui::GetTextLineHeightWithSpacing();
}

void lessonKeys(const KeyPresses& keys, Session& session, LessonView& view, bool presenting) {
    if (!view.lesson || ImGui::GetIO().WantTextInput) return;
    int next = presses(keys, GLFW_KEY_PAGE_DOWN), back = presses(keys, GLFW_KEY_PAGE_UP);
    if (presenting) {
        next += presses(keys, GLFW_KEY_RIGHT) + presses(keys, GLFW_KEY_DOWN);
        back += presses(keys, GLFW_KEY_LEFT) + presses(keys, GLFW_KEY_UP);
    }
    if (next != back) goToLessonStep(session, view, view.step + next - back);
}

void lessonPanel(Session& session, LessonView& view, LayoutState& layout) {
    if (view.lesson && layout.presentation && !layout.freeLayout) return caption(view);
    lessonList(session, view, layout);
    if (!view.error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.47f, 0.47f, 1));
        textWrapped("%s", view.error.c_str());
        ImGui::PopStyleColor();
    }
    if (!view.progress.note.empty()) textWrapped("%s", view.progress.note.c_str());
    if (!view.lesson) {  // the lesson list
        textWrapped("A lesson follows one topic of the notes on one scene, step by step, with questions core "
                    "answers. Choose one:");
        lessonChoices(session, view);
        return;
    }
    Lesson& l = *view.lesson;
    const LessonStep& step = l.steps[std::size_t(view.step)];
    stepLine(session, view);
    textWrapped("%s", step.text.c_str());
    lookAt(step);
    switchesAndParameters(session, view);
    question(view, layout);
    if (view.showExport) {  // (an export from the command line shows nothing here: its pictures are the lesson's)
        ImGui::Separator();
        ImGui::TextDisabled("export for slides");
        exportBox(session, view);
    }
    view.contentHeight = ImGui::GetCursorPosY();
}

}  // namespace rs::gui
