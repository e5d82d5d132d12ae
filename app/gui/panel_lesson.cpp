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

#include "app/gui/panels.h"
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

void save(LessonView& view) {
    if (!view.progressFile.empty()) saveProgress(view.progressFile, view.progress);
}

// Every lesson as a line to click ("2. Flat shading and the tiler (Topic 2)  (done)"): the
// menu's entries, and the list itself when no lesson is open.
void lessonChoices(Session& session, LessonView& view) {
    for (std::size_t i = 0; i < view.list.size(); ++i) {
        const auto& [file, title] = view.list[i];
        bool done = false;
        for (const auto& [id, p] : view.progress.lessons)
            if (p.done && file.find(id) != std::string::npos) done = true;
        std::string label = std::to_string(i + 1) + ". " + title + (done ? "  (done)" : "");
        if (ImGui::Selectable(label.c_str())) openLesson(session, view, file);
    }
}

void lessonList(Session& session, LessonView& view) {
    if (view.list.empty())
        for (const std::string& file : lessonFiles()) {
            try {
                Lesson l = loadLesson(file);
                view.list.emplace_back(file, l.title + " (" + l.topic + ")");
            } catch (const std::exception& e) {
                view.list.emplace_back(file, std::string("(cannot open: ") + e.what() + ")");
            }
        }
    const char* current = view.lesson ? view.lesson->title.c_str() : "choose a lesson...";
    ImGui::SetNextItemWidth(-1);
    if (ImGui::BeginCombo("##lessons", current)) {
        lessonChoices(session, view);
        ImGui::EndCombo();
    }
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
    std::int64_t at = resolveStep(session.timeline(), step.at);
    session.moveTo(at >= -1 ? at : session.lastStep());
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
    if (!view.exportNote.empty()) ImGui::TextWrapped("%s", view.exportNote.c_str());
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

void lessonPanel(Session& session, LessonView& view) {
    lessonList(session, view);
    if (!view.error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.47f, 0.47f, 1));
        ImGui::TextWrapped("%s", view.error.c_str());
        ImGui::PopStyleColor();
    }
    if (!view.progress.note.empty()) ImGui::TextDisabled("%s", view.progress.note.c_str());
    if (!view.lesson) {  // the lesson list
        ImGui::TextWrapped("A lesson follows one topic of the notes on one scene, step by step, with questions core "
                           "answers. Choose one:");
        lessonChoices(session, view);
        return;
    }
    Lesson& l = *view.lesson;
    ImGui::TextWrapped("%s", l.title.c_str());
    ImGui::TextDisabled("%s", l.topic.c_str());
    ImGui::Separator();
    const LessonStep& step = l.steps[std::size_t(view.step)];
    ImGui::Text("step %d of %d", view.step + 1, int(l.steps.size()));
    sameLineIfFits(buttonWidth("back") + buttonWidth("next") + 8);
    ImGui::BeginDisabled(view.step == 0);
    if (ImGui::SmallButton("back")) goToLessonStep(session, view, view.step - 1);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(view.step + 1 >= int(l.steps.size()));
    if (ImGui::SmallButton("next")) goToLessonStep(session, view, view.step + 1);
    ImGui::EndDisabled();
    ImGui::TextWrapped("%s", step.text.c_str());
    if (!step.highlight.empty()) {
        std::string look = "look at (framed in amber):";
        for (const std::string& h : step.highlight) look += " " + h;
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.86f, 0.24f, 1));
        ImGui::TextWrapped("%s", look.c_str());
        ImGui::PopStyleColor();
    }
    if (!l.switches.empty()) {
        ImGui::Separator();
        ImGui::TextDisabled("break it");
        for (const LessonSwitch& sw : l.switches) {
            bool on = view.switchesOn.count(sw.name) != 0;
            if (ImGui::Checkbox(sw.name.c_str(), &on)) setLessonSwitch(session, view, sw.name, on);
            tip(sw.says.c_str());
            if (on) ImGui::TextWrapped("%s", sw.says.c_str());
        }
    }
    if (!l.parameters.empty()) {
        ImGui::Separator();
        ImGui::TextDisabled("change");
        for (const LessonParameter& p : l.parameters) {
            float value = float(parameterValue(session.scene(), p.field));
            ImGui::SetNextItemWidth(widthLeavingRoomFor(p.field.c_str()));
            if (ImGui::SliderFloat(p.field.c_str(), &value, float(p.lo), float(p.hi))) {
                setParameter(session.scene(), p, value);
                session.changed();
            }
        }
    }
    ImGui::Separator();
    if (ImGui::CollapsingHeader("export for slides")) exportBox(session, view);
    if (!l.questions.empty()) {
        ImGui::Separator();
        ImGui::TextDisabled("questions");
        for (const LessonQuestion& q : l.questions) {
            ImGui::PushID(q.id.c_str());
            bool right = view.progress.lessons[l.id].answered.count(q.id) != 0;
            ImGui::TextWrapped("%s%s", q.ask.c_str(), right ? "  (answered)" : "");
            ImGui::SetNextItemWidth(widthLeavingRoomFor("check"));
            ImGui::InputText("##answer", &view.typed[q.id]);
            ImGui::SameLine();
            if (ImGui::SmallButton("check")) {
                LessonAnswer a = answer(l, q);
                bool ok = accepts(q, a, numbers(view.typed[q.id]));
                view.verdict[q.id] = (ok ? "Right. " : "Not yet. ") + a.worked;  // core's answer, once a check
                if (ok) view.progress.lessons[l.id].answered.insert(q.id), save(view);
            }
            auto v = view.verdict.find(q.id);
            if (v != view.verdict.end()) {
                bool rightNow = v->second.rfind("Right", 0) == 0;
                ImGui::PushStyleColor(ImGuiCol_Text, rightNow ? ImVec4(0.4f, 0.9f, 0.5f, 1) : ImVec4(1, 0.6f, 0.3f, 1));
                ImGui::TextWrapped("%s", v->second.c_str());
                ImGui::PopStyleColor();
            }
            ImGui::PopID();
        }
    }
}

}  // namespace rs::gui
