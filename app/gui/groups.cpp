// app/gui/groups.cpp: the layout's groups as windows, a tab for each panel when a group
// holds several, and the splitters between them.
//
// The windows tile the window, so none needs a background of its own: the clear color
// shows through (under llvmpipe a blended background over every pixel costs more than
// all the panels' contents). They never come to the front when clicked, so the
// splitters, drawn last, stay on top where they overlap a window's edge.
#include <imgui.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <string>

#include "app/gui/panels.h"

namespace rs::gui {

namespace {

std::string groupTitle(const Group& g) {
    if (!g.title.empty()) return g.title;
    if (g.panels.size() == 1) return panelTitle(g.panels[0]);
    auto holds = [&](Panel p) { return std::find(g.panels.begin(), g.panels.end(), p) != g.panels.end(); };
    if (holds(Panel::timeline)) return "Controls";
    if (holds(Panel::scene) && holds(Panel::lesson)) return "Scene and lesson";
    if (holds(Panel::camera) && holds(Panel::texture)) return "Model, camera, texture, light, chart";
    return "Views";
}

// Tab labels: short, so that three fit side by side at a large font.
const char* tabLabel(Panel p) {
    switch (p) {
        case Panel::final: return "Final";
        case Panel::opengl: return "OpenGL";
        case Panel::inspector: return "Pixel";
        case Panel::camera: return "Camera";
        case Panel::texture: return "Texture";
        case Panel::light: return "Light";
        case Panel::chart: return "Chart";
        case Panel::lesson: return "Lesson";
        case Panel::shading: return "Model";
        default: return panelTitle(p);
    }
}

// (report: a word wider than its line counts in the frame's report; not where the lines
// are only counted, to size a picture.)
int wrapInto(const std::string& text, float width, const std::function<void(const std::string&)>& line, bool report) {
    // Words are what lies between spaces: a number, with its sign, decimal point and
    // digits, is never cut, as ImGui's own wrapping cuts after a '.' or a ','.
    int broken = 0, count = 0;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        std::string paragraph = text.substr(start, end - start), current;
        std::size_t at = 0;
        while (at <= paragraph.size()) {
            std::size_t space = paragraph.find(' ', at);
            // (A value such as (0.261, 0.783) is one word: its spaces do not break it.)
            std::size_t close = paragraph[at] == '(' ? paragraph.find(')', at) : std::string::npos;
            if (close != std::string::npos && close - at < 48 &&
                paragraph.find_first_not_of("0123456789.,-+e ", at + 1) == close &&
                ImGui::CalcTextSize(paragraph.substr(at, close + 1 - at).c_str()).x <= width)  // (else between its numbers)
                space = paragraph.find(' ', close);
            if (space == std::string::npos) space = paragraph.size();
            std::string word = paragraph.substr(at, space - at);
            std::string joined = current.empty() ? word : current + " " + word;
            if (!current.empty() && ImGui::CalcTextSize(joined.c_str()).x > width) {
                line(current), ++count;
                current = word;
            } else {
                current = joined;
            }
            if (!word.empty() && ImGui::CalcTextSize(word.c_str()).x > width) ++broken;
            at = space + 1;
        }
        line(current), ++count;
        start = end + 1;
    }
    if (report) {
        frameReport().brokenNumbers += broken;
        if (broken) frameReport().notes.push_back("a word wider than its line: " + text.substr(0, 60));
    }
    return count;
}

}  // namespace

int wrapLines(const std::string& text, float width, const std::function<void(const std::string&)>& line) {
    return wrapInto(text, width, line, true);
}

int wrappedLineCount(const std::string& text, float width) {
    return text.empty() ? 0 : wrapInto(text, std::max(width, 1.0f), [](const std::string&) {}, false);
}

PictureFit fitPicture(ImVec2 avail, float w, float h, const std::vector<std::string>& words) {
    const ImVec2 spacing = ImGui::GetStyle().ItemSpacing;
    const float lineHeight = ImGui::GetTextLineHeightWithSpacing();
    auto height = [&](float width) {
        int lines = 0;
        for (const std::string& text : words) lines += wrappedLineCount(text, width);
        return float(lines) * lineHeight;
    };
    const float under = std::min(avail.x / w, (avail.y - height(avail.x) - spacing.y) / h);
    // (a column at least 12 characters wide, widened a line's height at a time until the words fit)
    float right = std::min((avail.x - spacing.x - 12 * ImGui::CalcTextSize("0").x) / w, avail.y / h);
    while (right * w > 16 && height(avail.x - spacing.x - right * w) > avail.y) right -= lineHeight / w;
    PictureFit fit;
    fit.inColumn = right > under;
    fit.scale = std::max(fit.inColumn ? right : under, 16.0f / std::max(w, h));
    return fit;
}

void textWrapped(const char* format, ...) {
    char buffer[4096];
    va_list args;
    va_start(args, format);
    std::vsnprintf(buffer, sizeof buffer, format, args);
    va_end(args);
    float width = std::max(ImGui::GetContentRegionAvail().x, 1.0f);
    wrapLines(noNegativeZero(buffer), width, [](const std::string& l) { ImGui::TextUnformatted(l.c_str()); });
}

void sameLineIfFits(float width) {
    float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    float x = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width;
    if (x <= right) ImGui::SameLine();
}

float radioWidth(const char* label) {
    const ImGuiStyle& s = ImGui::GetStyle();
    return ImGui::GetFrameHeight() + s.ItemInnerSpacing.x + ImGui::CalcTextSize(label, nullptr, true).x;
}

float buttonWidth(const char* label) {
    return ImGui::CalcTextSize(label, nullptr, true).x + ImGui::GetStyle().FramePadding.x * 2;
}

float widthLeavingRoomFor(const char* label) {
    return -(ImGui::CalcTextSize(label, nullptr, true).x + ImGui::GetStyle().ItemInnerSpacing.x + 2);
}

void markRect(ImDrawList* d, ImVec2 min, ImVec2 max, float pad) {
    d->AddRect(ImVec2(min.x - pad, min.y - pad), ImVec2(max.x + pad, max.y + pad), kHighlight, 0, 0, 3.0f);
    noteMarkAt(min, max);
}

void markCircle(ImDrawList* d, ImVec2 center, float radius) {
    d->AddCircle(center, radius, kHighlight, 0, 3.0f);
    noteMarkAt(ImVec2(center.x - radius, center.y - radius), ImVec2(center.x + radius, center.y + radius));
}

void markLine(ImDrawList* d, ImVec2 from, ImVec2 to) {
    d->AddLine(from, to, kHighlight, 8.0f);
    noteMarkAt(ImVec2(std::min(from.x, to.x), std::min(from.y, to.y)), ImVec2(std::max(from.x, to.x), std::max(from.y, to.y)));
}

bool& presentingLesson() {
    static bool presenting = false;
    return presenting;
}

FrameReport& frameReport() {
    static FrameReport report;
    return report;
}

bool marking(const std::set<std::string>& marks, const std::string& name) {
    if (!marks.count(name)) return false;
    frameReport().marking.push_back(name);
    return true;
}

void noteMarkAt(ImVec2 min, ImVec2 max) {
    FrameReport& r = frameReport();
    if (ImGui::IsRectVisible(min, max)) {
        r.highlighted.insert(r.marking.begin(), r.marking.end());
    } else if (!r.marking.empty()) {  // (scrolled below its window's bottom, say, or its tab scrolled off)
        ++r.marksOutOfSight;
        std::string names;
        for (const std::string& n : r.marking) names += (names.empty() ? "" : ", ") + n;
        r.notes.push_back("a highlight out of sight: " + names);
    }
    r.marking.clear();
}

void noteMarkOver(const std::vector<ImVec2>& points) {
    if (points.empty()) return noteMarkAt(ImVec2(-1e9f, -1e9f), ImVec2(-1e9f, -1e9f));  // (off every window)
    ImVec2 min = points[0], max = points[0];
    for (ImVec2 p : points) min = ImVec2(std::min(min.x, p.x), std::min(min.y, p.y)), max = ImVec2(std::max(max.x, p.x), std::max(max.y, p.y));
    noteMarkAt(min, max);
}

bool markingAny(const std::set<std::string>& marks, std::initializer_list<const char*> names) {
    bool any = false;
    for (const char* name : names) any = marking(marks, name) || any;
    return any;
}

namespace {
Panel drawing = Panel::stage;  // the panel being drawn (notePicture's)

// A group's tab bar, named for its tabs in their order: a lesson's step puts its panels
// first, so each step's order is a new bar, scrolled to its start, where those tabs are
// (a bar scrolled along on the step before had hidden the step's own, framed, tabs).
std::string tabBarId(const Group& g) {
    std::string id = "tabs";
    for (Panel p : g.panels) id += "." + std::to_string(int(p));
    return id;
}

// A panel the step's highlights name, framed (its window or its tab): the mark drawn next
// is for that name.
void notePanelMarked(Panel p) {
    for (const auto& [name, q] : exportablePanels())
        if (q == p) frameReport().marking.push_back(name);
}
}  // namespace

void notePicture(ImVec2 min, ImVec2 max) {
    auto it = frameReport().panels.find(drawing);
    if (it == frameReport().panels.end()) return;
    std::optional<PanelRect>& p = it->second.picture;  // several pictures: the box around them
    p = p ? PanelRect{ImVec2(std::min(p->min.x, min.x), std::min(p->min.y, min.y)), ImVec2(std::max(p->max.x, max.x), std::max(p->max.y, max.y))}
          : PanelRect{min, max};
}

void drawGroups(const Layout& l, LayoutState& state, const std::function<void(Panel)>& draw,
                std::vector<Panel>& reveal, const std::set<Panel>& marked, std::map<Panel, PanelRect>* shown) {
    FrameReport& report = frameReport();
    report = FrameReport{};
    // A marked panel: a frame just inside its window (over its contents, on the
    // foreground), and one around its tab.
    auto frame = [&](Panel p) {
        ImVec2 a = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
        if (shown) (*shown)[p] = PanelRect{a, ImVec2(a.x + size.x, a.y + size.y)};
        FrameReport::Shown& r = report.panels[p];
        r.window = PanelRect{a, ImVec2(a.x + size.x, a.y + size.y)};
        r.scrollMaxY = ImGui::GetScrollMaxY();
        if (!marked.count(p)) return;
        notePanelMarked(p);
        markRect(ImGui::GetForegroundDrawList(), ImVec2(a.x + 4, a.y + 4), ImVec2(a.x + size.x - 4, a.y + size.y - 4), 0);
    };
    auto drawOne = [&](Panel p) {
        drawing = p;
        report.panels[p].front = true;
        draw(p);
        report.marking.clear();  // (a mark asked for and not drawn: none)
        frame(p);
    };
    for (const Group& g : l.groups) {
        ImGui::SetNextWindowPos(ImVec2(g.rect.position.x, g.rect.position.y), ImGuiCond_Always);
        ImGui::SetNextWindowSize(ImVec2(g.rect.size.x, g.rect.size.y), ImGuiCond_Always);
        // The first panel asked for that this group holds has its tab selected.
        auto wanted = std::find_if(reveal.begin(), reveal.end(), [&](Panel p) {
            return std::find(g.panels.begin(), g.panels.end(), p) != g.panels.end();
        });
        bool revealHere = wanted != reveal.end();
        ImGui::SetNextWindowCollapsed(g.collapsed && !revealHere, ImGuiCond_Always);
        std::string title = groupTitle(g) + "###" + g.id;
        bool open = ImGui::Begin(title.c_str(), nullptr,
                                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoSavedSettings |
                                     ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoBringToFrontOnFocus);
        // The title bar's arrow collapses a group; the layout gives its room to the others.
        bool collapsed = ImGui::IsWindowCollapsed();
        if (collapsed != g.collapsed) state.collapsed[g.id] = collapsed;
        if (open && g.panels.size() == 1) {
            drawOne(g.panels[0]);
        } else if (open && ImGui::BeginTabBar(tabBarId(g).c_str(), ImGuiTabBarFlags_FittingPolicyScroll)) {
            for (Panel p : g.panels) {
                bool select = revealHere && p == *wanted;
                bool shownNow = ImGui::BeginTabItem(tabLabel(p), nullptr, select ? ImGuiTabItemFlags_SetSelected : 0);
                if (marked.count(p)) {
                    notePanelMarked(p);
                    markRect(ImGui::GetWindowDrawList(), ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), 0);
                }
                if (shownNow) {
                    drawOne(p);
                    ImGui::EndTabItem();
                }
            }
            ImGui::EndTabBar();
        }
        ImGui::End();
    }
    // (A panel asked for that no group holds, as in presentation mode, is not waited for.)
    reveal.clear();
}

void drawSplitters(const Layout& l, LayoutState& state) {
    ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0);
    for (std::size_t i = 0; i < l.splitters.size(); ++i) {
        const Splitter& s = l.splitters[i];
        ImGui::SetNextWindowPos(ImVec2(s.rect.position.x, s.rect.position.y), ImGuiCond_Always);
        ImGui::SetNextWindowSize(ImVec2(s.rect.size.x, s.rect.size.y), ImGuiCond_Always);
        std::string name = "##splitter " + s.shares + " " + std::to_string(s.index);
        ImGui::Begin(name.c_str(), nullptr,
                     ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoSavedSettings |
                         ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
        ImVec2 size(std::max(s.rect.size.x, 1.0f), std::max(s.rect.size.y, 1.0f));
        ImGui::InvisibleButton("bar", size);
        bool hot = ImGui::IsItemHovered() || ImGui::IsItemActive();
        if (hot) ImGui::SetMouseCursor(s.vertical ? ImGuiMouseCursor_ResizeEW : ImGuiMouseCursor_ResizeNS);
        if (ImGui::IsItemActive()) {
            ImVec2 d = ImGui::GetIO().MouseDelta;
            float delta = s.vertical ? d.x : d.y;
            if (delta != 0) dragSplitter(state, l, s, delta, ImGui::GetFontSize() * 4);
        }
        if (hot) {
            ImVec2 p0 = ImGui::GetItemRectMin(), p1 = ImGui::GetItemRectMax();
            ImGui::GetWindowDrawList()->AddRectFilled(p0, p1, IM_COL32(255, 220, 60, 160));
        }
        ImGui::End();
    }
    ImGui::PopStyleVar(3);
}

}  // namespace rs::gui
