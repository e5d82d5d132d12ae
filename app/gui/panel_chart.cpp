// app/gui/panel_chart.cpp: speed against accuracy (core/measure), drawn with ImDrawList.
//
// The same layout as the SVG chart (core/measure/chart.h): one family at a time, time per
// frame across and error up on log scales, a series per method, the Pareto front dashed.
// Hovering a point names its method, setting, time and error; clicking it opens its scene,
// so the final image shows that method at that setting and the OpenGL view its error
// against the exact reference. A measurement runs on a thread of its own, with progress.
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "app/gui/panels.h"
#include "core/io/files.h"
#include "core/io/scene_json.h"
#include "core/measure/chart.h"

namespace rs::gui {

namespace {

ImU32 color(int series, float alpha = 1.0f) {
    glm::vec3 c = seriesColor(series);
    return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, alpha));
}

// A dashed line from a to b (ImDrawList has none).
void dashed(ImDrawList* d, ImVec2 a, ImVec2 b, ImU32 c, float thickness) {
    float dx = b.x - a.x, dy = b.y - a.y, length = std::sqrt(dx * dx + dy * dy);
    for (float t = 0; t < length; t += 10) {
        float u = std::min(t + 6, length);
        d->AddLine(ImVec2(a.x + dx * t / length, a.y + dy * t / length), ImVec2(a.x + dx * u / length, a.y + dy * u / length),
                   c, thickness);
    }
}

std::string tick(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

void controls(ChartView& view) {
    bool running = view.job && !view.job->finished;
    if (running) {
        MeasureJob& job = *view.job;
        std::string what;
        {
            std::lock_guard<std::mutex> lock(job.mutex);
            what = job.what;
        }
        ImGui::ProgressBar(float(job.done) / float(std::max(1, int(job.total))), ImVec2(-1, 0),
                           (std::to_string(job.done) + " / " + std::to_string(job.total)).c_str());
        textWrapped("measuring %s", what.c_str());
        if (ImGui::SmallButton("stop")) job.cancel = true;
        tip("Stop after the point being measured; the points so far are kept");
        return;
    }
    if (ImGui::SmallButton("measure (quick)")) startMeasure(view, true);
    tip("Every method at a few settings, small images, 3 timed renders each: some seconds");
    sameLineIfFits(buttonWidth("measure (full)"));
    if (ImGui::SmallButton("measure (full)")) startMeasure(view, false);
    tip("Every setting at full size, 7 timed renders each: a few minutes (the committed chart, docs/images/speed-accuracy.svg)");
    const std::vector<std::string>& families = measureFamilies();
    for (int i = 0; i < int(families.size()); ++i) {
        if (i > 0) sameLineIfFits(radioWidth(families[std::size_t(i)].c_str()));
        ImGui::RadioButton(families[std::size_t(i)].c_str(), &view.family, i);
    }
    // The family's own failure, which RMSE alone can hide (Gouraud's RMSE near Phong's, its
    // highlight lost), plotted up instead of the error.
    std::string failure;
    for (const MeasurePoint& q : view.points)
        if (q.family == families[std::size_t(view.family)] && !q.failure.empty()) failure = q.failure;
    if (!failure.empty()) {
        sameLineIfFits(radioWidth(("plot " + failure).c_str()));
        ImGui::Checkbox(("plot " + failure).c_str(), &view.failure);
        tip("Up: the method's own failure instead of its RMSE, with that front");
    }
}

}  // namespace

bool collectMeasure(ChartView& view) {
    if (view.job && view.job->stepping && !view.job->finished) {  // (one thread: a point a frame)
        Measurement& m = *view.job->stepping;
        m.step();
        view.job->done = m.done(), view.job->total = m.total();
        view.job->what = m.next();
        if (m.finished() || view.job->cancel) {
            if (!m.finished()) markPareto(m.points());
            view.job->result = std::move(m.points());
            view.job->finished = true;
        }
    }
    if (!view.job || !view.job->finished) return false;
    {
        std::lock_guard<std::mutex> lock(view.job->mutex);
        view.points = std::move(view.job->result);
    }
    view.note = std::to_string(view.points.size()) + " points measured";
    view.picked = -1;
    if (view.job->thread.joinable()) view.job->thread.join();
    view.job.reset();
    return true;
}

bool showCommittedChart(ChartView& view, const std::string& csvPath) {
    try {
        MeasureOptions options;
        options.shadowScene = loadScene(assetsDirectory() + "/scenes/shadow-box.json");
        view.points = measuredPoints(readTextFile(csvPath, "chart"), options);
        view.note = "The committed chart (docs/speed-accuracy.csv), timed natively on a desktop; \"measure\" times "
                    "this browser.";
        return true;
    } catch (const std::exception& e) {
        view.note = std::string("no committed chart: ") + e.what();
        return false;
    }
}

void pickMeasured(Session& session, ChartView& view, int index) {
    if (index < 0 || index >= int(view.points.size())) return;
    const MeasurePoint& q = view.points[std::size_t(index)];
    view.picked = index;
    view.opened = "measured: " + q.method + ", " + q.setting;
    session.openMeasured(q.scene, view.opened, q.family);
    view.note = "open: " + q.method + ", " + q.setting + " (the OpenGL view shows its error against the exact reference)";
    view.family = int(std::find(measureFamilies().begin(), measureFamilies().end(), q.family) - measureFamilies().begin());
}

void startMeasure(ChartView& view, bool quick, int repeats) {
    if (view.job) return;
    view.job = std::make_unique<MeasureJob>();
    MeasureJob* job = view.job.get();
    MeasureOptions options;
    options.quick = quick;
    options.repeats = repeats;
    try {
        options.shadowScene = loadScene(assetsDirectory() + "/scenes/shadow-box.json");
    } catch (const std::exception&) {  // without its scene the shadows family is left out
    }
    options.progress = [job](int done, int total, const std::string& what) {
        job->done = done, job->total = total;
        std::lock_guard<std::mutex> lock(job->mutex);
        job->what = what;
    };
    options.cancelled = [job] { return bool(job->cancel); };
#ifdef __EMSCRIPTEN__
    job->stepping = std::make_unique<Measurement>(options);
    job->total = job->stepping->total();
    job->what = job->stepping->next();
    return;
#endif
    job->thread = std::thread([job, options] {
        std::vector<MeasurePoint> points = measure(options);
        markPareto(points);
        std::lock_guard<std::mutex> lock(job->mutex);
        job->result = std::move(points);
        job->finished = true;
    });
}

namespace {

// The legend (the methods' colors, then the front), where the panel has room for it over
// the plot; else a line saying hovering names a point.
void legend(const ChartPanel& panel) {
    ImDrawList* d = ImGui::GetWindowDrawList();
    float line = ImGui::GetTextLineHeightWithSpacing();
    bool room = ImGui::GetContentRegionAvail().y > 12 * line;
    if (!room) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        textWrapped("hover a point to name it");
        ImGui::PopStyleColor();
        return;
    }
    for (int m = 0; m < int(panel.methods.size()); ++m) {
        const char* name = panel.methods[std::size_t(m)].c_str();
        if (m > 0) sameLineIfFits(ImGui::CalcTextSize(name).x + line * 1.5f);
        ImVec2 c = ImGui::GetCursorScreenPos();
        d->AddRectFilled(ImVec2(c.x, c.y + line * 0.2f), ImVec2(c.x + line * 0.6f, c.y + line * 0.8f), color(m));
        ImGui::Dummy(ImVec2(line * 0.8f, line * 0.6f));
        ImGui::SameLine(0, 2);
        ImGui::TextUnformatted(name);
    }
    sameLineIfFits(ImGui::CalcTextSize("- - Pareto front").x + 8);
    ImGui::TextUnformatted("- - Pareto front");
}

// The plot's frame on screen: a (top left) to b (bottom right), and where a point goes.
struct PlotFrame {
    const ChartPanel* panel;
    ImVec2 a, b;
    ImVec2 at(double ms, double error) const {
        return ImVec2(a.x + float(panel->time.at(ms)) * (b.x - a.x), b.y - float(panel->error.at(error)) * (b.y - a.y));
    }
};

// The frame, its grid, the ticks and the axes' names.
void axes(const PlotFrame& f) {
    const ChartPanel& panel = *f.panel;
    ImDrawList* d = ImGui::GetWindowDrawList();
    float line = ImGui::GetTextLineHeightWithSpacing();
    ImU32 grid = IM_COL32(90, 90, 100, 255), text = ImGui::GetColorU32(ImGuiCol_Text);
    d->AddRect(f.a, f.b, grid);
    for (double t : panel.time.ticks) {
        ImVec2 q = f.at(t, panel.error.lo);
        d->AddLine(ImVec2(q.x, f.a.y), ImVec2(q.x, f.b.y), IM_COL32(60, 60, 70, 255));
        std::string label = tick(t);
        d->AddText(ImVec2(q.x - ImGui::CalcTextSize(label.c_str()).x / 2, f.b.y + 2), text, label.c_str());
    }
    for (double e : panel.error.ticks) {
        ImVec2 q = f.at(panel.time.lo, e);
        d->AddLine(ImVec2(f.a.x, q.y), ImVec2(f.b.x, q.y), IM_COL32(60, 60, 70, 255));
        std::string label = tick(e);
        d->AddText(ImVec2(f.a.x - 4 - ImGui::CalcTextSize(label.c_str()).x, q.y - line / 2), text, label.c_str());
    }
    // The error axis's name inside the plot's top right, where points are rare (slow and wrong).
    d->AddText(ImVec2(f.b.x - 6 - ImGui::CalcTextSize(panel.error.label.c_str()).x, f.a.y + 2), text, panel.error.label.c_str());
    const char* xLabel = panel.time.label.c_str();
    d->AddText(ImVec2((f.a.x + f.b.x - ImGui::CalcTextSize(xLabel).x) / 2, f.b.y + line + 2), text, xLabel);
    if (panel.zeroOnFloor) d->AddText(ImVec2(f.a.x + 4, f.b.y - line), IM_COL32(150, 150, 160, 255), "on the floor: error 0");
}

// The series, each joined in setting order; the index of the point nearest the pointer
// (-1: none near, or not hovering).
int series(const ChartView& view, const std::string& family, const PlotFrame& f, bool hovering) {
    ImDrawList* d = ImGui::GetWindowDrawList();
    int nearest = -1;
    float best = 10 * 10;
    ImVec2 mouse = ImGui::GetIO().MousePos;
    for (int m = 0; m < int(f.panel->methods.size()); ++m) {
        ImVec2 last;
        bool first = true;
        for (int i = 0; i < int(view.points.size()); ++i) {
            const MeasurePoint& q = view.points[std::size_t(i)];
            if (q.family != family || q.method != f.panel->methods[std::size_t(m)]) continue;
            ImVec2 c = f.at(q.ms, plotted(*f.panel, q));
            if (!first) d->AddLine(last, c, color(m, 0.7f), 1.5f);
            d->AddCircleFilled(c, 4, color(m));
            if (i == view.picked) d->AddCircle(c, 8, IM_COL32(255, 80, 255, 255), 0, 2);
            float dx = c.x - mouse.x, dy = c.y - mouse.y;
            if (hovering && dx * dx + dy * dy < best) best = dx * dx + dy * dy, nearest = i;
            last = c, first = false;
        }
    }
    return nearest;
}

// Each scene's Pareto front, fastest first, dashed.
void fronts(const ChartView& view, const std::string& family, const PlotFrame& f) {
    std::vector<std::string> groups;
    for (const MeasurePoint& q : view.points)
        if (q.family == family && std::find(groups.begin(), groups.end(), q.group) == groups.end()) groups.push_back(q.group);
    for (const std::string& g : groups) {
        std::vector<const MeasurePoint*> front;
        for (const MeasurePoint& q : view.points)
            if (q.family == family && q.group == g && onFront(*f.panel, q, view.points)) front.push_back(&q);
        std::sort(front.begin(), front.end(), [](auto* x, auto* y) { return x->ms < y->ms; });
        for (std::size_t i = 1; i < front.size(); ++i)
            dashed(ImGui::GetWindowDrawList(), f.at(front[i - 1]->ms, plotted(*f.panel, *front[i - 1])),
                   f.at(front[i]->ms, plotted(*f.panel, *front[i])), IM_COL32(240, 240, 240, 255), 2);
    }
}

// The family's panel the view shows (its failure's, else the family's error), or null.
const ChartPanel* shownPanel(const std::vector<ChartPanel>& panels, const ChartView& view, const std::string& family) {
    auto panel = std::find_if(panels.begin(), panels.end(), [&](const ChartPanel& p) { return p.family == family && p.failure == view.failure; });
    if (panel == panels.end())  // (a family with no failure of its own: its error)
        panel = std::find_if(panels.begin(), panels.end(), [&](const ChartPanel& p) { return p.family == family; });
    return panel == panels.end() ? nullptr : &*panel;
}

}  // namespace

void chartPanel(Session& session, ChartView& view) {
#ifdef __EMSCRIPTEN__
    // The browser's page: the committed chart at once, the first time the chart is shown.
    static bool committedShown = false;
    if (!committedShown && view.points.empty() && !view.job) showCommittedChart(view, assetsDirectory() + "/speed-accuracy.csv");
    committedShown = true;
#endif
    controls(view);
    const std::string& family = measureFamilies()[std::size_t(view.family)];
    std::vector<ChartPanel> panels = chartPanels(view.points);
    const ChartPanel* panel = shownPanel(panels, view, family);
    if (!panel) {
        textWrapped(view.points.empty() ? "Nothing measured yet: \"measure (quick)\" times every method and "
                                                 "compares it with an exact reference."
                                               : "This family was not measured.");
        return;
    }
    // (What the last run said: under the pointer, over the plot, unless it is a failure.)
    bool measured = view.note.find("points measured") != std::string::npos;
    if (!view.note.empty() && !measured) textWrapped("%s", view.note.c_str());
    // The legend first, so the plot takes what is left; where the panel is too short for
    // both, the plot keeps the room and hovering names a point.
    legend(*panel);
    // The plot: room for the error ticks at the left, the time ticks and label below.
    float line = ImGui::GetTextLineHeightWithSpacing();
    ImVec2 avail = ImGui::GetContentRegionAvail();
    float left = 6, bottom = 2 * line + 4;  // (room for the widest error tick, whole)
    for (double e : panel->error.ticks) left = std::max(left, ImGui::CalcTextSize(tick(e).c_str()).x + 10);
    ImVec2 p0 = ImGui::GetCursorScreenPos();
    ImVec2 size(std::max(avail.x, 60.0f), std::max(avail.y, 5 * line));
    ImGui::InvisibleButton("chart", size);
    notePicture(ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
    bool hovering = ImGui::IsItemHovered(), clicked = ImGui::IsItemClicked();
    float right = std::max(8.0f, ImGui::CalcTextSize(tick(panel->time.hi).c_str()).x / 2 + 4);  // (the last tick, whole)
    PlotFrame f{panel, ImVec2(p0.x + left, p0.y + 4), ImVec2(p0.x + size.x - right, p0.y + size.y - bottom)};
    axes(f);
    int nearest = series(view, family, f, hovering);
    fronts(view, family, f);
    if (nearest >= 0) {
        const MeasurePoint& q = view.points[std::size_t(nearest)];
        ImGui::SetTooltip("%s, %s\n%.3f ms a frame (median)\nerror: RMSE %.4g, max %.4g (%s)\n%s: %.4g%s\nclick: open it in the "
                          "final image, its error against the exact reference in the OpenGL view",
                          q.method.c_str(), q.setting.c_str(), q.ms, q.rmse, q.max, errorUnit(q.family).c_str(),
                          q.failure.c_str(), q.failureCount, q.pareto ? "\non the Pareto front" : "");
        if (clicked) pickMeasured(session, view, nearest);
    }
}

}  // namespace rs::gui
