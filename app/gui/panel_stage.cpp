// app/gui/panel_stage.cpp: the stage view, the tiler at a teaching resolution.
//
// The stage frame at the current step is drawn as big pixels (a texture with nearest
// filtering), and over it, with ImDrawList: the pixel grid; in the vertex stage, each
// vertex's screen position as it is computed; in the raster stage, the current polygon's
// edges and numbered corners, the scan line being filled, where it crosses the edges (xl,
// xr), the pixels xleft and xright, the current pixel, and the values being lerped: the
// colors at the edge ends and the running c (Gouraud), the interpolated normals as small
// arrows (Phong). Everything drawn is read from the timeline's records.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "app/gui/panels.h"
#include "core/trace/fill_counts.h"
#include "core/trace/span_values.h"

namespace rs::gui {

namespace {

ImU32 rgb(glm::vec3 c, float alpha = 1.0f) {
    c = glm::clamp(c, glm::vec3(0), glm::vec3(1));
    return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, alpha));
}

constexpr ImU32 kEdge = IM_COL32(255, 220, 60, 255);
constexpr ImU32 kMark = IM_COL32(80, 220, 255, 255);
constexpr ImU32 kWhite = IM_COL32(255, 255, 255, 255);
constexpr ImU32 kShadow = IM_COL32(0, 0, 0, 200);

// Window coordinates (pixels, y up) to the screen, for a stage of `size` big pixels.
struct Canvas {
    ImVec2 origin;  // screen position of the stage's top-left corner
    float cell;     // screen pixels per stage pixel
    glm::ivec2 size;
    ImVec2 at(float x, float y) const { return ImVec2(origin.x + x * cell, origin.y + (size.y - y) * cell); }
    ImVec2 pixelMin(int x, int y) const { return at(float(x), float(y + 1)); }
    ImVec2 pixelMax(int x, int y) const { return at(float(x + 1), float(y)); }
};

// A label with a dark outline, legible over any pixel color.
void label(ImDrawList* d, ImVec2 p, ImU32 color, const char* text) {
    for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy) d->AddText(ImVec2(p.x + dx, p.y + dy), kShadow, text);
    d->AddText(p, color, text);
}

void swatch(ImDrawList* d, ImVec2 center, float half, glm::vec3 color) {
    d->AddRectFilled(ImVec2(center.x - half, center.y - half), ImVec2(center.x + half, center.y + half), rgb(color));
    d->AddRect(ImVec2(center.x - half, center.y - half), ImVec2(center.x + half, center.y + half), kWhite);
}

void gridLines(ImDrawList* d, const Canvas& c) {
    if (c.cell < 6) return;  // too dense to help
    ImU32 line = IM_COL32(128, 128, 128, 90);
    for (int x = 0; x <= c.size.x; ++x) d->AddLine(c.at(float(x), 0), c.at(float(x), float(c.size.y)), line);
    for (int y = 0; y <= c.size.y; ++y) d->AddLine(c.at(0, float(y)), c.at(float(c.size.x), float(y)), line);
}

// The vertex stage: every vertex so far at its window position, the current one labelled.
void vertexOverlay(ImDrawList* d, const Canvas& c, const Timeline& t, int current) {
    int first = std::max(0, current - 4000);
    for (int i = first; i <= current; ++i) {
        const VertexRecord& v = t.vertices()[i];
        d->AddCircleFilled(c.at(v.screen.x, v.screen.y), 2.5f, rgb(v.color));
    }
    const VertexRecord& v = t.vertices()[current];
    ImVec2 p = c.at(v.screen.x, v.screen.y);
    d->AddCircle(p, 7, kWhite, 0, 2);
    char text[64];
    std::snprintf(text, sizeof text, "V%d (%.1f, %.1f)", v.vertex + 1, v.screen.x, v.screen.y);
    label(d, ImVec2(p.x + 9, p.y - 9), kWhite, text);
}

// The polygon: its edges and its corners numbered from 1, with their colors or normals.
void polygonOverlay(ImDrawList* d, const Canvas& c, const PolygonRecord& p, ShadingMode mode) {
    int n = std::min(p.cornerCount, kMaxRecordedCorners);
    for (int i = 0; i < n; ++i) {
        const CornerRecord &a = p.corners[i], &b = p.corners[(i + 1) % n];
        d->AddLine(c.at(a.screen.x, a.screen.y), c.at(b.screen.x, b.screen.y), kEdge, 2.0f);
    }
    for (int i = 0; i < n; ++i) {
        const CornerRecord& k = p.corners[i];
        ImVec2 q = c.at(k.screen.x, k.screen.y);
        d->AddCircleFilled(q, 6, mode == ShadingMode::phong ? kEdge : rgb(k.color));
        d->AddCircle(q, 6, kWhite);
        if (mode == ShadingMode::phong)
            d->AddLine(q, ImVec2(q.x + k.normal.x * 24, q.y - k.normal.y * 24), kEdge, 2.0f);
        char text[16];
        std::snprintf(text, sizeof text, "%d", i + 1);
        label(d, ImVec2(q.x + 7, q.y + 2), kEdge, text);
    }
    char text[48];
    std::snprintf(text, sizeof text, "ybott %d, ytop %d", p.ybott, p.ytop);
    label(d, c.at(0.2f, float(p.ytop) + 1.0f), kEdge, text);
}

// The scan line: its row, the edge crossings xl and xr, the pixels xleft and xright,
// and (Gouraud) colorleft and colorright at the crossings.
void scanlineOverlay(ImDrawList* d, const Canvas& c, const ScanlineRecord& s, ShadingMode mode) {
    d->AddRectFilled(c.at(0, float(s.ys + 1)), c.at(float(c.size.x), float(s.ys)), IM_COL32(255, 255, 255, 40));
    d->AddRect(c.at(0, float(s.ys + 1)), c.at(float(c.size.x), float(s.ys)), IM_COL32(255, 255, 255, 160));
    float yc = s.ys + 0.5f;
    if (s.xright >= s.xleft) {
        d->AddRect(c.pixelMin(s.xleft, s.ys), c.pixelMax(s.xleft, s.ys), kMark, 0, 0, 2.0f);
        d->AddRect(c.pixelMin(s.xright, s.ys), c.pixelMax(s.xright, s.ys), kMark, 0, 0, 2.0f);
    }
    char text[48];
    std::snprintf(text, sizeof text, "xleft %d", s.xleft);
    label(d, ImVec2(c.at(float(s.xleft), yc).x, c.at(0, float(s.ys)).y + 2), kMark, text);
    std::snprintf(text, sizeof text, "xright %d", s.xright);
    label(d, ImVec2(c.at(float(s.xright), yc).x, c.at(0, float(s.ys + 1)).y - 16), kMark, text);
    std::snprintf(text, sizeof text, "ys %d", s.ys);
    label(d, c.at(float(c.size.x) + 0.3f, float(s.ys + 1)), kWhite, text);
    float half = std::clamp(c.cell * 0.35f, 3.0f, 10.0f);
    if (mode == ShadingMode::gouraud) {
        swatch(d, c.at(s.xl, yc), half, s.colorleft);
        swatch(d, c.at(s.xr, yc), half, s.colorright);
    } else {
        d->AddCircleFilled(c.at(s.xl, yc), 3.5f, kMark);
        d->AddCircleFilled(c.at(s.xr, yc), 3.5f, kMark);
    }
}

// The pixels of this scan line so far: Phong's interpolated normals as arrows (from the
// pixels' side data), and the current pixel outlined, with the running c beside it
// (Gouraud: the tiler's own number, from the scan line's record).
void pixelOverlay(ImDrawList* d, const Canvas& c, const Timeline& t, const ScanlineRecord& s, std::int64_t from,
                  std::int64_t to, ShadingMode mode) {
    auto pixels = t.pixels();
    if (mode == ShadingMode::phong && c.cell >= 8) {
        for (std::int64_t i = from; i < to; ++i) {
            const PixelRecord& p = pixels[i];
            const PixelSide* side = t.side(i);
            if (!side) continue;
            ImVec2 q = c.at(p.x + 0.5f, p.y + 0.5f);
            float len = c.cell * 0.45f;
            d->AddLine(q, ImVec2(q.x + side->m.x * len, q.y - side->m.y * len), kEdge, 1.5f);
            d->AddCircleFilled(q, 1.5f, kEdge);
        }
    }
    if (to <= 0) return;
    const PixelRecord& p = pixels[to - 1];
    d->AddRect(c.pixelMin(p.x, p.y), c.pixelMax(p.x, p.y), IM_COL32(255, 60, 60, 255), 0, 0, 3.0f);
    if (mode == ShadingMode::gouraud) {
        ImVec2 q = c.at(p.x + 0.5f, float(p.y + 1));
        float half = std::clamp(c.cell * 0.35f, 4.0f, 10.0f);
        swatch(d, ImVec2(q.x, q.y - half - 4), half, spanColorAt(s, p.x));
        label(d, ImVec2(q.x + half + 2, q.y - 2 * half - 4), kWhite, "c");
    }
}

// Pixels the tiler has filled more than once so far, each with a small orange mark: on a
// shared edge the notes' <= loops fill the centers on it twice (Topic 2's lesson), where
// OpenGL's rule fills them once. (3D scenes overdraw by design: the depth test decides.)
void doubleFills(ImDrawList* d, const Canvas& c, const Timeline& t, std::int64_t through) {
    std::vector<std::uint8_t> writes = writesPerPixel(t, c.size.x, c.size.y, t.pixelsThrough(through));
    float r = std::max(c.cell * 0.18f, 1.5f);
    for (int y = 0; y < c.size.y; ++y)
        for (int x = 0; x < c.size.x; ++x)
            if (writes[std::size_t(y) * c.size.x + x] == 2) {
                ImVec2 q = c.at(x + 0.5f, y + 0.5f);
                d->AddRectFilled(ImVec2(q.x - r, q.y - r), ImVec2(q.x + r, q.y + r), IM_COL32(255, 150, 0, 255));
            }
}

void overlays(ImDrawList* d, const Canvas& c, const Session& session, bool doubles) {
    const Timeline& t = session.timeline();
    std::int64_t step = session.step();
    if (step < 0) return;
    StepInfo info = t.at(step);
    ShadingMode mode = session.stageScene().shading;
    if (doubles && session.stageScene().objects.empty()) doubleFills(d, c, t, step);
    if (info.stage >= 0 && t.stages()[info.stage].kind == StageKind::vertex) {
        if (info.vertex >= 0) vertexOverlay(d, c, t, info.vertex);
        return;
    }
    if (info.polygon < 0) return;
    polygonOverlay(d, c, t.polygons()[info.polygon], mode);
    std::int64_t polygonStep = t.previous(step + 1, StepKind::polygon);
    std::int64_t scanStep = t.previous(step + 1, StepKind::scanline);
    if (info.scanline < 0 || scanStep < polygonStep || info.kind == StepKind::polygon) return;
    scanlineOverlay(d, c, t.scanlines()[info.scanline], mode);
    pixelOverlay(d, c, t, t.scanlines()[info.scanline], t.pixelsThrough(scanStep),
                 info.kind == StepKind::pixel ? t.pixelsThrough(step) : 0, mode);
}

// Mouse wheel zooms about the pointer; dragging pans.
void zoomAndPan(StageView& view, ImVec2 canvasCenter) {
    ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsItemHovered() && io.MouseWheel != 0) {
        float old = view.zoom;
        view.zoom = std::clamp(view.zoom * std::pow(1.2f, io.MouseWheel), 1.0f, 32.0f);
        glm::vec2 mouse(io.MousePos.x - canvasCenter.x, io.MousePos.y - canvasCenter.y);
        view.pan = mouse - (mouse - view.pan) * (view.zoom / old);
    }
    if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left))
        view.pan += glm::vec2(io.MouseDelta.x, io.MouseDelta.y);
}

}  // namespace

void stagePanel(const Rect& where, const Session& session, StageView& view) {
    if (beginPanel("Stage view", where)) {
        const Scene& stage = session.stageScene();
        ImGui::Text("%d x %d big pixels, %s", stage.width, stage.height,
                    stage.convention == Convention::textbook ? "textbook" : "opengl");
        ImGui::SameLine();
        ImGui::SetNextItemWidth(120);
        ImGui::SliderFloat("zoom", &view.zoom, 1.0f, 32.0f, "%.1fx", ImGuiSliderFlags_Logarithmic);
        tip("Enlarge the stage view (or turn the mouse wheel over it; drag to move it)");
        ImGui::SameLine();
        if (ImGui::SmallButton("fit")) {
            view.zoom = 1.0f;
            view.pan = glm::vec2(0);
        }
        ImGui::SameLine();
        ImGui::Checkbox("grid", &view.grid);
        tip("Draw the pixel grid: each square is one pixel the tiler fills");
        if (stage.objects.empty()) {
            ImGui::SameLine();
            ImGui::Checkbox("mark double fills", &view.doubles);
            tip("Mark pixels filled twice: the notes' <= loops fill a center on a shared edge from both faces");
        }

        if (view.shown != session.frameRevision()) {
            view.texture.upload(session.stageFrame().color);
            view.shown = session.frameRevision();
        }
        ImVec2 size = ImGui::GetContentRegionAvail();
        if (size.x >= 8 && size.y >= 8 && stage.width > 0 && stage.height > 0) {
            ImVec2 p0 = ImGui::GetCursorScreenPos();
            ImGui::InvisibleButton("stage", size);
            ImVec2 center(p0.x + size.x / 2, p0.y + size.y / 2);
            zoomAndPan(view, center);
            float cell = std::min(size.x / stage.width, size.y / stage.height) * view.zoom;
            Canvas c{ImVec2(center.x - stage.width * cell / 2 + view.pan.x, center.y - stage.height * cell / 2 + view.pan.y),
                     cell, {stage.width, stage.height}};
            ImDrawList* d = ImGui::GetWindowDrawList();
            d->PushClipRect(p0, ImVec2(p0.x + size.x, p0.y + size.y), true);
            d->AddImage((ImTextureID)(intptr_t)view.texture.id(), c.origin,
                        ImVec2(c.origin.x + stage.width * cell, c.origin.y + stage.height * cell));
            if (view.grid) gridLines(d, c);
            overlays(d, c, session, view.doubles);
            d->PopClipRect();
        }
    }
    ImGui::End();
}

}  // namespace rs::gui
