// app/gui/groups.cpp: the layout's groups as windows, a tab for each panel when a group
// holds several, and the splitters between them.
//
// The windows tile the window, so none needs a background of its own: the clear color
// shows through (under llvmpipe a blended background over every pixel costs more than
// all the panels' contents). They never come to the front when clicked, so the
// splitters, drawn last, stay on top where they overlap a window's edge.
#include <imgui.h>

#include <algorithm>
#include <string>

#include "app/gui/panels.h"

namespace rs::gui {

namespace {

std::string groupTitle(const Group& g) {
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

}  // namespace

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
}

void markCircle(ImDrawList* d, ImVec2 center, float radius) { d->AddCircle(center, radius, kHighlight, 0, 3.0f); }

void markLine(ImDrawList* d, ImVec2 from, ImVec2 to) { d->AddLine(from, to, kHighlight, 8.0f); }

void drawGroups(const Layout& l, LayoutState& state, const std::function<void(Panel)>& draw,
                std::optional<Panel>& reveal, const std::set<Panel>& marked, std::map<Panel, PanelRect>* shown) {
    // A marked panel: a frame just inside its window (over its contents, on the
    // foreground), and one around its tab.
    auto frame = [&](Panel p) {
        ImVec2 a = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
        if (shown) (*shown)[p] = PanelRect{a, ImVec2(a.x + size.x, a.y + size.y)};
        if (!marked.count(p)) return;
        markRect(ImGui::GetForegroundDrawList(), ImVec2(a.x + 4, a.y + 4), ImVec2(a.x + size.x - 4, a.y + size.y - 4), 0);
    };
    for (const Group& g : l.groups) {
        ImGui::SetNextWindowPos(ImVec2(g.rect.position.x, g.rect.position.y), ImGuiCond_Always);
        ImGui::SetNextWindowSize(ImVec2(g.rect.size.x, g.rect.size.y), ImGuiCond_Always);
        bool revealHere = reveal && std::find(g.panels.begin(), g.panels.end(), *reveal) != g.panels.end();
        ImGui::SetNextWindowCollapsed(g.collapsed && !revealHere, ImGuiCond_Always);
        std::string title = groupTitle(g) + "###" + g.id;
        bool open = ImGui::Begin(title.c_str(), nullptr,
                                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoSavedSettings |
                                     ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoBringToFrontOnFocus);
        // The title bar's arrow collapses a group; the layout gives its room to the others.
        bool collapsed = ImGui::IsWindowCollapsed();
        if (collapsed != g.collapsed) state.collapsed[g.id] = collapsed;
        if (open && g.panels.size() == 1) {
            draw(g.panels[0]);
            frame(g.panels[0]);
        } else if (open && ImGui::BeginTabBar("tabs", ImGuiTabBarFlags_FittingPolicyScroll)) {
            for (Panel p : g.panels) {
                bool select = revealHere && p == *reveal;
                bool shown = ImGui::BeginTabItem(tabLabel(p), nullptr, select ? ImGuiTabItemFlags_SetSelected : 0);
                if (marked.count(p)) markRect(ImGui::GetWindowDrawList(), ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), 0);
                if (shown) {
                    draw(p);
                    frame(p);
                    ImGui::EndTabItem();
                }
            }
            ImGui::EndTabBar();
        }
        if (revealHere) reveal.reset();
        ImGui::End();
    }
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
