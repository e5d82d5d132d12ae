// app/gui/panel_stage.cpp: the stage view, the tiler at a teaching resolution.
//
// The stage frame at the current step is drawn as big pixels (a texture with nearest
// filtering), and over it, with ImDrawList: the pixel grid; in the vertex stage, each
// vertex's screen position as it is computed; in the raster stage, the current polygon's
// edges and numbered corners, the scan line being filled, where it crosses the edges (xl,
// xr), the pixels xleft and xright, the current pixel, and the values being lerped: the
// colors at the edge ends and the running c (Gouraud), the interpolated normals as small
// arrows (Phong). Everything drawn is read from the timeline's records. The labels are
// placed so that none sits on another or on a corner; one with no free place is left out
// and named in the view's tooltip. The inspector's pixel is outlined in magenta. Scenes of
// screen polygons can be edited here: drag a corner, click a "+" to add one, right-click
// a corner to remove it; the tiler re-records at once, and a polygon that is not convex
// is said to be so, with the rows where one span is not enough marked.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/gui/panels.h"
#include "core/pipeline/vertex_stage.h"
#include "core/raster/polygon_shape.h"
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
void outlined(ImDrawList* d, ImVec2 p, ImU32 color, const char* text) {
    for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy) d->AddText(ImVec2(p.x + dx, p.y + dy), kShadow, text);
    d->AddText(p, color, text);
}

// The overlay's labels, placed once all are known: each at the first of a few places
// around its anchor that keeps half a character clear of every label placed before it and
// of every marker (corners, the current pixel), and, if it can, of the lines drawn (edges,
// the scan line); in the order asked, so the most important come first. One with no free
// place is dropped, and its text kept for the tooltip. What was placed is checked again
// for overlaps, and any counted in the frame's report.
struct Labels {
    struct Box { ImVec2 min, max; };
    struct Wanted { ImVec2 anchor; ImU32 color; std::string text; };
    std::vector<Box> taken, lines, placed;
    std::vector<Wanted> wanted;
    std::vector<std::string> dropped;

    void marker(ImVec2 center, float radius) {
        taken.push_back({ImVec2(center.x - radius, center.y - radius), ImVec2(center.x + radius, center.y + radius)});
    }
    // A line from a to b, as small boxes along it: labels keep off it where they can, or
    // always when it is `hard` (what the step is about, F').
    void line(ImVec2 a, ImVec2 b, float width = 2, bool hard = false) {
        float length = std::hypot(b.x - a.x, b.y - a.y);
        int n = std::clamp(int(length / 6), 1, 400);
        for (int k = 0; k <= n; ++k) {
            ImVec2 p(a.x + (b.x - a.x) * k / n, a.y + (b.y - a.y) * k / n);
            (hard ? taken : lines).push_back({ImVec2(p.x - width, p.y - width), ImVec2(p.x + width, p.y + width)});
        }
    }
    void add(ImVec2 anchor, ImU32 color, std::string text) { wanted.push_back({anchor, color, std::move(text)}); }

    static bool overlaps(const Box& a, const Box& b, float gap = 0) {
        return a.min.x - gap < b.max.x && b.min.x - gap < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
    }
    static bool clear(const Box& b, const std::vector<Box>& of, float gap) {
        for (const Box& t : of)
            if (overlaps(b, t, gap)) return false;
        return true;
    }
    void draw(ImDrawList* d, ImVec2 clipMin, ImVec2 clipMax) {
        float gap = charWidth(ImGui::GetFontSize()) * 0.5f;  // labels never touch: "ytop 58" and "4" read "ytop 584"
        for (const Wanted& w : wanted) {
            ImVec2 size = ImGui::CalcTextSize(w.text.c_str());
            float g = 7;  // the gap from the anchor
            const ImVec2 places[] = {{g, 2},           {g, -size.y - 2},          {-size.x - g, 2},
                                     {-size.x - g, -size.y - 2}, {-size.x / 2, g + 2}, {-size.x / 2, -size.y - g - 2},
                                     {g, -size.y / 2}, {-size.x - g, -size.y / 2}};
            std::optional<Box> chosen;
            for (int pass = 0; pass < 2 && !chosen; ++pass)  // off the lines too, then only off labels and markers
                for (ImVec2 o : places) {
                    Box b{ImVec2(w.anchor.x + o.x, w.anchor.y + o.y), ImVec2(w.anchor.x + o.x + size.x, w.anchor.y + o.y + size.y)};
                    if (b.min.x < clipMin.x || b.min.y < clipMin.y || b.max.x > clipMax.x || b.max.y > clipMax.y) continue;
                    if (!clear(b, taken, gap) || (pass == 0 && !clear(b, lines, 0))) continue;
                    chosen = b;
                    break;
                }
            if (!chosen) {
                dropped.push_back(w.text);
                continue;
            }
            taken.push_back(*chosen);
            placed.push_back(*chosen);
            outlined(d, chosen->min, w.color, w.text.c_str());
        }
        // (By construction none overlaps; the report says so, or what did.)
        for (std::size_t i = 0; i < placed.size(); ++i)
            for (std::size_t j = i + 1; j < placed.size(); ++j)
                if (overlaps(placed[i], placed[j], gap * 0.99f)) {
                    ++frameReport().labelOverlaps;
                    frameReport().notes.push_back("stage labels overlap");
                }
    }
};

void swatch(ImDrawList* d, ImVec2 center, float half, glm::vec3 color) {
    d->AddRectFilled(ImVec2(center.x - half, center.y - half), ImVec2(center.x + half, center.y + half), rgb(color));
    d->AddRect(ImVec2(center.x - half, center.y - half), ImVec2(center.x + half, center.y + half), kWhite);
}

void gridLines(ImDrawList* d, const Canvas& c) {
    if (c.cell < 5) return;  // too dense to help
    ImU32 line = IM_COL32(128, 128, 128, 90);
    for (int x = 0; x <= c.size.x; ++x) d->AddLine(c.at(float(x), 0), c.at(float(x), float(c.size.y)), line);
    for (int y = 0; y <= c.size.y; ++y) d->AddLine(c.at(0, float(y)), c.at(float(c.size.x), float(y)), line);
}

// The vertex stage: every vertex so far at its window position, the current one labelled.
void vertexOverlay(ImDrawList* d, const Canvas& c, const Timeline& t, int current, Labels& labels) {
    int first = std::max(0, current - 4000);
    for (int i = first; i <= current; ++i) {
        const VertexRecord& v = t.vertices()[i];
        d->AddCircleFilled(c.at(v.screen.x, v.screen.y), 2.5f, rgb(v.color));
    }
    const VertexRecord& v = t.vertices()[current];
    ImVec2 p = c.at(v.screen.x, v.screen.y);
    d->AddCircle(p, 7, kWhite, 0, 2);
    labels.marker(p, 7);
    char text[64];
    std::snprintf(text, sizeof text, "V%d (%.1f, %.1f)", v.vertex + 1, v.screen.x, v.screen.y);
    labels.add(p, kWhite, text);
}

// The polygon: its edges and its corners, named as the face numbers them, with their
// colors or normals.
void polygonOverlay(ImDrawList* d, const Canvas& c, const PolygonRecord& p, ShadingMode mode, Labels& labels,
                    const std::set<std::string>& marks) {
    int n = std::min(p.cornerCount, kMaxRecordedCorners);
    for (int i = 0; i < n; ++i) {
        const CornerRecord &a = p.corners[i], &b = p.corners[(i + 1) % n];
        d->AddLine(c.at(a.screen.x, a.screen.y), c.at(b.screen.x, b.screen.y), kEdge, 2.0f);
        labels.line(c.at(a.screen.x, a.screen.y), c.at(b.screen.x, b.screen.y));
    }
    for (int i = 0; i < n; ++i) {
        const CornerRecord& k = p.corners[i];
        ImVec2 q = c.at(k.screen.x, k.screen.y);
        d->AddCircleFilled(q, 6, mode == ShadingMode::phong ? kEdge : rgb(k.color));
        d->AddCircle(q, 6, kWhite);
        if (markingAny(marks, {"texcoords", "corners"})) markCircle(d, q, 10);
        labels.marker(q, 7);
        if (mode == ShadingMode::phong)
            d->AddLine(q, ImVec2(q.x + k.normal.x * 24, q.y - k.normal.y * 24), kEdge, 2.0f);
    }
    for (int i = 0; i < n; ++i) {
        const CornerRecord& k = p.corners[i];
        labels.add(c.at(k.screen.x, k.screen.y), kEdge, cornerLabel(p, i));
    }
}

// ybott and ytop, at the polygon's lowest and highest rows (asked after the scan line's
// labels, which matter more).
void rowLabels(ImDrawList* d, const Canvas& c, const PolygonRecord& p, Labels& labels, const std::set<std::string>& marks) {
    if (p.ytop < p.ybott) return;
    for (const auto& [name, row] : {std::pair<const char*, int>{"ybott", p.ybott}, {"ytop", p.ytop}})
        if (marking(marks, name)) markRect(d, c.at(0, float(row + 1)), c.at(float(c.size.x), float(row)), 1);
    labels.add(c.at(0.2f, float(p.ybott) + 0.5f), kEdge, "ybott " + std::to_string(p.ybott));
    labels.add(c.at(0.2f, float(p.ytop) + 0.5f), kEdge, "ytop " + std::to_string(p.ytop));
}

// The scan line: its row, the edge crossings xl and xr, the pixels xleft and xright,
// and (Gouraud) colorleft and colorright at the crossings.
void scanlineOverlay(ImDrawList* d, const Canvas& c, const PolygonRecord& p, const ScanlineRecord& s, ShadingMode mode,
                     Labels& labels, const std::set<std::string>& marks) {
    d->AddRectFilled(c.at(0, float(s.ys + 1)), c.at(float(c.size.x), float(s.ys)), IM_COL32(255, 255, 255, 40));
    d->AddRect(c.at(0, float(s.ys + 1)), c.at(float(c.size.x), float(s.ys)), IM_COL32(255, 255, 255, 160));
    labels.line(c.at(0, float(s.ys + 1)), c.at(float(c.size.x), float(s.ys + 1)), 1);
    labels.line(c.at(0, float(s.ys)), c.at(float(c.size.x), float(s.ys)), 1);
    float yc = s.ys + 0.5f;
    if (s.xright >= s.xleft) {
        d->AddRect(c.pixelMin(s.xleft, s.ys), c.pixelMax(s.xleft, s.ys), kMark, 0, 0, 2.0f);
        d->AddRect(c.pixelMin(s.xright, s.ys), c.pixelMax(s.xright, s.ys), kMark, 0, 0, 2.0f);
        if (marking(marks, "xleft")) markRect(d, c.pixelMin(s.xleft, s.ys), c.pixelMax(s.xleft, s.ys), 4);
        if (marking(marks, "xright")) markRect(d, c.pixelMin(s.xright, s.ys), c.pixelMax(s.xright, s.ys), 4);
    }
    float half = std::clamp(c.cell * 0.35f, 3.0f, 10.0f);
    if (mode == ShadingMode::gouraud) {
        swatch(d, c.at(s.xl, yc), half, s.colorleft);
        swatch(d, c.at(s.xr, yc), half, s.colorright);
    } else {
        d->AddCircleFilled(c.at(s.xl, yc), 3.5f, kMark);
        d->AddCircleFilled(c.at(s.xr, yc), 3.5f, kMark);
    }
    // fleft, fright: the part of each edge from its lower end up to the crossing, f of its height
    auto edgePart = [&](const char* name, int lower, float x) {
        if (lower < 0 || lower >= std::min(p.cornerCount, kMaxRecordedCorners) || !marking(marks, name)) return;
        const glm::vec2 from = p.corners[std::size_t(lower)].screen;
        markLine(d, c.at(from.x, from.y), c.at(x, yc));
    };
    edgePart("fleft", s.leftLower, s.xl);
    edgePart("fright", s.rightLower, s.xr);
    // st: (s, t) is lerped along the edges to the crossings (stleft at xl, stright at xr)
    if (marking(marks, "st")) markCircle(d, c.at(s.xl, yc), half + 9), markCircle(d, c.at(s.xr, yc), half + 9);
    if (markingAny(marks, {"colorleft", "xl"})) markCircle(d, c.at(s.xl, yc), half + 5);
    if (markingAny(marks, {"colorright", "xr"})) markCircle(d, c.at(s.xr, yc), half + 5);
    labels.marker(c.at(s.xl, yc), half);
    labels.marker(c.at(s.xr, yc), half);
    labels.add(c.at(float(s.xleft) + 0.5f, yc), kMark, "xleft " + std::to_string(s.xleft));
    labels.add(c.at(float(s.xright) + 0.5f, yc), kMark, "xright " + std::to_string(s.xright));
    labels.add(c.at(float(c.size.x), yc), kWhite, "ys " + std::to_string(s.ys));
}

// The pixels of this scan line so far: Phong's interpolated normals as arrows (from the
// pixels' side data), and the current pixel outlined, with the running c beside it
// (Gouraud: the tiler's own number, from the scan line's record).
void pixelOverlay(ImDrawList* d, const Canvas& c, const Timeline& t, const ScanlineRecord& s, std::int64_t from,
                  std::int64_t to, ShadingMode mode, Labels& labels, const std::set<std::string>& marks) {
    auto pixels = t.pixels();
    if (mode == ShadingMode::phong && c.cell >= 8) {
        for (std::int64_t i = from; i < to; ++i) {
            const PixelRecord& p = pixels[i];
            const std::optional<FragmentRecord> sideKept = t.side(i);
            const FragmentRecord* side = orNull(sideKept);
            if (!side) continue;
            ImVec2 q = c.at(p.x + 0.5f, p.y + 0.5f);
            float len = c.cell * 0.45f;
            d->AddLine(q, ImVec2(q.x + side->m.x * len, q.y - side->m.y * len), kEdge, 1.5f);
            d->AddCircleFilled(q, 1.5f, kEdge);
        }
    }
    if (to <= 0) return;
    const PixelRecord& p = pixels[to - 1];
    if (mode == ShadingMode::phong) {  // m: the current pixel's normal, where a lesson points to it (at any zoom)
        const std::optional<FragmentRecord> side = t.side(to - 1);
        if (side && marking(marks, "m")) {
            ImVec2 q = c.at(p.x + 0.5f, p.y + 0.5f);
            float len = std::max(c.cell * 0.45f, 16.0f);
            ImVec2 tip(q.x + side->m.x * len, q.y - side->m.y * len);
            markLine(d, q, tip);
            d->AddLine(q, tip, kEdge, 2.0f);
        }
    }
    d->AddRect(c.pixelMin(p.x, p.y), c.pixelMax(p.x, p.y), IM_COL32(255, 60, 60, 255), 0, 0, 3.0f);
    if (markingAny(marks, {"pixel", "c"})) markRect(d, c.pixelMin(p.x, p.y), c.pixelMax(p.x, p.y), 5);
    // g: the fraction of the span so far, a band along the row from where g is 0 (xl in the
    // opengl convention, xleft's center in the textbook's: g0 = 0 there) to this pixel's center
    if (s.ginc > 0 && marking(marks, "g")) {
        const float yc = p.y + 0.5f, start = float(s.xleft) + 0.5f - s.g0 / s.ginc;
        markLine(d, c.at(start, yc), c.at(p.x + 0.5f, yc));
    }
    labels.marker(c.at(p.x + 0.5f, p.y + 0.5f), c.cell * 0.5f + 2);
    if (mode == ShadingMode::gouraud) {
        ImVec2 q = c.at(p.x + 0.5f, float(p.y + 1));
        float half = std::clamp(c.cell * 0.35f, 4.0f, 10.0f);
        ImVec2 at(q.x, q.y - half - 4);
        swatch(d, at, half, spanColorAt(s, p.x));
        if (markingAny(marks, {"colorinc", "c"})) markRect(d, ImVec2(at.x - half, at.y - half), ImVec2(at.x + half, at.y + half), 4);
        labels.marker(at, half + 1);
        labels.add(ImVec2(at.x + half, at.y - half), kWhite, "c");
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

// The projection stage (Topic 4): the current face's vertices V and where they land, V',
// seen through the stage's camera, and F' once the face is done.
void projectionOverlay(ImDrawList* d, const Canvas& c, const Session& session, int current, Labels& labels) {
    const std::set<std::string>& marks = session.highlights;
    const Scene& stage = session.stageScene();
    const std::vector<ProjectionRecord>& all = session.timeline().projections();
    glm::mat4 PV = stage.camera.projectionMatrix() * stage.camera.viewMatrix();
    auto at = [&](glm::vec3 world) -> std::optional<ImVec2> {
        glm::vec4 clip = PV * glm::vec4(world, 1);
        if (clip.w <= 0) return std::nullopt;
        glm::vec3 w = toWindow(clip, stage.width, stage.height);
        return c.at(w.x, w.y);
    };
    const ImU32 vColor = IM_COL32(120, 200, 255, 255), hit = IM_COL32(255, 140, 40, 255);
    int first = current;
    while (first > 0 && !all[std::size_t(first - 1)].face) --first;
    for (int k = first; k <= current; ++k) {
        const ProjectionRecord& r = all[std::size_t(k)];
        if (r.face) {
            if (r.shadowObject < 0 || r.shadowObject >= int(stage.objects.size())) continue;
            const Mesh& mesh = stage.objects[std::size_t(r.shadowObject)].mesh;
            const std::vector<int>& face = mesh.faces[std::size_t(r.shadowFace)];
            for (std::size_t i = 0; i < face.size(); ++i) {
                auto a = at(mesh.positions[std::size_t(face[i])]), b = at(mesh.positions[std::size_t(face[(i + 1) % face.size()])]);
                if (a && b && marking(marks, "F'")) markLine(d, *a, *b);
                if (a && b) d->AddLine(*a, *b, hit, 2.5f), labels.line(*a, *b, 4, true);
            }
            continue;
        }
        bool lands = r.outcome == ProjectionOutcome::hit || r.outcome == ProjectionOutcome::made;
        auto v = at(r.V);
        auto vp = lands ? at(r.Vp) : std::nullopt;
        if (v && vp) d->AddLine(*v, *vp, IM_COL32(255, 220, 60, 160), 1.5f);
        if (v) d->AddCircle(*v, 5, vColor, 0, 2);
        if (vp) d->AddCircleFilled(*vp, 4, hit);
        if (k == current) {
            if (v && marking(marks, "V")) markCircle(d, *v, 10);
            if (vp && marking(marks, "V'")) markCircle(d, *vp, 10);
            if (v) labels.add(*v, vColor, "V");
            if (vp) labels.add(*vp, hit, "V'");
        }
    }
}

void overlays(ImDrawList* d, const Canvas& c, const Session& session, bool doubles, Labels& labels) {
    const Timeline& t = session.timeline();
    std::int64_t step = session.step();
    if (step < 0) return;
    StepInfo info = t.at(step);
    ShadingMode mode = session.stageScene().shading;
    if (doubles && session.stageScene().objects.empty()) doubleFills(d, c, t, step);
    if (info.projection >= 0) {
        projectionOverlay(d, c, session, info.projection, labels);
        return;
    }
    if (info.stage >= 0 && t.stages()[info.stage].kind == StageKind::vertex) {
        if (info.vertex >= 0) vertexOverlay(d, c, t, info.vertex, labels);
        return;
    }
    if (info.polygon < 0) return;
    const PolygonRecord& polygon = t.polygons()[info.polygon];
    const std::set<std::string>& marks = session.highlights;
    polygonOverlay(d, c, polygon, mode, labels, marks);
    std::int64_t polygonStep = t.previous(step + 1, StepKind::polygon);
    std::int64_t scanStep = t.previous(step + 1, StepKind::scanline);
    if (info.scanline >= 0 && scanStep >= polygonStep && info.kind != StepKind::polygon) {
        pixelOverlay(d, c, t, t.scanlines()[info.scanline], t.pixelsThrough(scanStep),
                     info.kind == StepKind::pixel ? t.pixelsThrough(step) : 0, mode, labels, marks);
        scanlineOverlay(d, c, polygon, t.scanlines()[info.scanline], mode, labels, marks);
    }
    rowLabels(d, c, polygon, labels, marks);
}

// A lesson's "profile" (Topic 2's Mach bands): the intensity along one row of the stage
// frame, drawn as a curve over the stage above that row: the inspected pixel's row (click
// the final image to move it), or the middle row's. Flat shading gives a staircase, steps
// with flat treads; the bands the eye sees at each step are not in it.
void intensityProfile(ImDrawList* d, const Canvas& c, const Session& session, Labels& labels) {
    const Image& frame = session.stageFrame().color;
    if (frame.width != c.size.x || frame.height != c.size.y || frame.width < 2) return;
    std::optional<glm::ivec2> picked = session.pickedStagePixel();
    int row = std::clamp(picked ? picked->y : c.size.y / 2, 0, c.size.y - 1);
    const std::uint8_t* px = &frame.rgb[std::size_t(frame.height - 1 - row) * std::size_t(frame.width) * 3];
    float base = c.at(0, float(row + 1)).y, height = c.cell * float(c.size.y) * 0.3f;
    std::vector<ImVec2> curve;
    for (int x = 0; x < frame.width; ++x) {
        float lum = (0.299f * px[3 * x] + 0.587f * px[3 * x + 1] + 0.114f * px[3 * x + 2]) / 255.0f;
        curve.push_back(ImVec2(c.at(float(x), 0).x, base - lum * height));
        curve.push_back(ImVec2(c.at(float(x + 1), 0).x, base - lum * height));  // one tread a pixel
    }
    d->AddLine(ImVec2(c.at(0, 0).x, base), ImVec2(c.at(float(c.size.x), 0).x, base), IM_COL32(255, 255, 255, 120), 1);
    d->AddPolyline(curve.data(), int(curve.size()), kHighlight, 0, 5.0f);
    noteMarkOver(curve);
    d->AddPolyline(curve.data(), int(curve.size()), kWhite, 0, 1.5f);
    labels.add(ImVec2(c.at(0, 0).x, base - height), kWhite, "intensity along ys = " + std::to_string(row));
}

// The inspector's pixel, outlined in magenta where the stage holds it.
void pickedPixel(ImDrawList* d, const Canvas& c, const Session& session, Labels& labels) {
    std::optional<glm::ivec2> p = session.pickedStagePixel();
    if (!p) return;
    ImVec2 a = c.pixelMin(p->x, p->y), b = c.pixelMax(p->x, p->y);
    d->AddRect(ImVec2(a.x - 2, a.y - 2), ImVec2(b.x + 2, b.y + 2), IM_COL32(255, 80, 255, 255), 0, 0, 2.0f);
    labels.marker(c.at(p->x + 0.5f, p->y + 0.5f), c.cell * 0.5f + 3);
    labels.add(c.at(p->x + 1.0f, p->y + 0.5f), IM_COL32(255, 80, 255, 255), "inspected");
}

// The polygon editor's handles: every corner of every screen polygon (from the scene,
// scaled to the stage), and a "+" half way along each edge.
struct Handle {
    int polygon, corner;  // corner: the corner, or for a "+" the edge's first corner
    bool add;
    ImVec2 at;
};

std::vector<Handle> handles(const Canvas& c, const Session& session) {
    std::vector<Handle> out;
    glm::vec2 scale = session.sceneToStage();
    const auto& polygons = session.scene().screenPolygons;
    for (int k = 0; k < int(polygons.size()); ++k) {
        const auto& v = polygons[k].vertices;
        for (int i = 0; i < int(v.size()); ++i) {
            glm::vec2 p = v[i] * scale, q = v[(i + 1) % v.size()] * scale, m = (p + q) * 0.5f;
            out.push_back(Handle{k, i, false, c.at(p.x, p.y)});
            out.push_back(Handle{k, i, true, c.at(m.x, m.y)});
        }
    }
    return out;
}

// The polygons the notes' tiler cannot fill as drawn (not convex, or no area), each with
// its corners in stage pixels and what goes wrong, in words.
struct ShapeNote {
    std::vector<glm::vec2> corners;
    bool degenerate;
    std::string text;
};

std::vector<ShapeNote> shapeNotes(const Session& session) {
    std::vector<ShapeNote> notes;
    glm::vec2 scale = session.sceneToStage();
    const auto& polygons = session.scene().screenPolygons;
    int height = session.stageScene().height;
    for (std::size_t k = 0; k < polygons.size(); ++k) {
        std::vector<glm::vec2> v;
        for (glm::vec2 p : polygons[k].vertices) v.push_back(p * scale);
        PolygonShape shape = shapeOf(v);
        if (shape == PolygonShape::convex) continue;
        std::string name = "polygon " + std::to_string(k);
        if (shape == PolygonShape::degenerate) {
            notes.push_back({v, true, name + " has no area (its corners are on one line): nothing to fill"});
            continue;
        }
        int rows = 0;
        for (int y = 0; y < height; ++y) rows += crossings(v, y) > 2;
        std::string rowsText = std::to_string(rows) + " rows (marked red at the left) cross more than two edges";
        if (session.stageScene().convention == Convention::textbook)
            notes.push_back({v, false, name + " is not convex: the notes' tiler takes one left and one right edge per "
                                       "scan line, so it fills only the pixels inside every edge and leaves out what "
                                       "lies past the dent; " + rowsText});
        else
            notes.push_back({v, false, name + " is not convex: OpenGL cuts a polygon into a fan of triangles from its "
                                       "corner 1, as if it were convex, so the triangles overlap and cover the dent "
                                       "(orange: filled twice); " + rowsText});
    }
    return notes;
}

// Over the stage: such a polygon as it was drawn (red), and its rows that need more than one span.
void shapeMarks(ImDrawList* d, const Canvas& c, const std::vector<ShapeNote>& notes) {
    for (const ShapeNote& n : notes) {
        const auto& v = n.corners;
        for (std::size_t i = 0; i < v.size(); ++i) {
            glm::vec2 a = v[i], b = v[(i + 1) % v.size()];
            d->AddLine(c.at(a.x, a.y), c.at(b.x, b.y), IM_COL32(255, 80, 80, 255), 2.0f);
        }
        if (n.degenerate) continue;
        for (int y = 0; y < c.size.y; ++y)
            if (crossings(v, y) > 2)
                d->AddRectFilled(c.at(-0.6f, float(y + 1)), c.at(-0.1f, float(y)), IM_COL32(255, 80, 80, 255));
    }
}

// Dragging a corner moves it; a click on a "+" adds a corner there; a right click on a
// corner removes it. Returns whether the pointer is on a handle (so the drag is not a pan).
bool editCorners(ImDrawList* d, const Canvas& c, Session& session, StageView& view) {
    ImGuiIO& io = ImGui::GetIO();
    std::vector<Handle> hs = handles(c, session);
    const Handle* hot = nullptr;
    float best = 10;
    for (const Handle& h : hs) {
        float dist = std::hypot(io.MousePos.x - h.at.x, io.MousePos.y - h.at.y);
        if (dist < best) best = dist, hot = &h;
    }
    for (const Handle& h : hs) {
        bool lit = hot == &h;
        if (h.add) {
            d->AddCircleFilled(h.at, 7, lit ? IM_COL32(80, 220, 255, 255) : IM_COL32(30, 30, 30, 230));
            d->AddCircle(h.at, 7, kWhite, 0, 1.5f);
            d->AddLine(ImVec2(h.at.x - 4, h.at.y), ImVec2(h.at.x + 4, h.at.y), kWhite, 2.0f);
            d->AddLine(ImVec2(h.at.x, h.at.y - 4), ImVec2(h.at.x, h.at.y + 4), kWhite, 2.0f);
        } else {
            d->AddRect(ImVec2(h.at.x - 7, h.at.y - 7), ImVec2(h.at.x + 7, h.at.y + 7),
                       lit ? IM_COL32(80, 220, 255, 255) : kWhite, 0, 0, 2.0f);
        }
    }
    bool hovered = ImGui::IsItemHovered();
    if (hovered && hot && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        if (hot->add) {
            session.insertCorner(hot->polygon, hot->corner);
        } else {
            view.dragPolygon = hot->polygon;
            view.dragCorner = hot->corner;
        }
    }
    if (hovered && hot && !hot->add && ImGui::IsMouseClicked(ImGuiMouseButton_Right))
        session.removeCorner(hot->polygon, hot->corner);
    if (view.dragPolygon >= 0) {
        if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
            glm::vec2 stage((io.MousePos.x - c.origin.x) / c.cell, c.size.y - (io.MousePos.y - c.origin.y) / c.cell);
            session.moveCorner(view.dragPolygon, view.dragCorner, stage);
        } else {
            view.dragPolygon = view.dragCorner = -1;
        }
    }
    if (hovered && hot)
        ImGui::SetTooltip("%s", hot->add ? "click: add a corner here" : "drag: move this corner; right click: remove it");
    return hot != nullptr || view.dragPolygon >= 0;
}

// Mouse wheel zooms about the pointer; dragging pans (unless it drags a corner).
void zoomAndPan(StageView& view, ImVec2 canvasCenter, bool onHandle) {
    ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsItemHovered() && io.MouseWheel != 0) {
        float old = view.zoom;
        view.zoom = std::clamp(view.zoom * std::pow(1.2f, io.MouseWheel), 1.0f, 32.0f);
        glm::vec2 mouse(io.MousePos.x - canvasCenter.x, io.MousePos.y - canvasCenter.y);
        view.pan = mouse - (mouse - view.pan) * (view.zoom / old);
    }
    if (!onHandle && ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left))
        view.pan += glm::vec2(io.MouseDelta.x, io.MouseDelta.y);
}


// The row of controls over the stage, flowing onto more lines at a large font.
void stageControls(Session& session, StageView& view) {
    const Scene& stage = session.stageScene();
    ImGui::Text("%d x %d big pixels, %s", stage.width, stage.height,
                stage.convention == Convention::textbook ? "textbook" : "opengl");
    tip("Window coordinates, as the notes' loops use them: x to the right, y (ys) up from 0 at the bottom row");
    float slider = ImGui::GetFontSize() * 6;
    sameLineIfFits(slider + ImGui::CalcTextSize("zoom").x + ImGui::GetStyle().ItemInnerSpacing.x);
    ImGui::SetNextItemWidth(slider);
    ImGui::SliderFloat("zoom", &view.zoom, 1.0f, 32.0f, "%.1fx", ImGuiSliderFlags_Logarithmic);
    tip("Enlarge the stage view (or turn the mouse wheel over it; drag to move it)");
    sameLineIfFits(buttonWidth("fit"));
    if (ImGui::SmallButton("fit")) {
        view.zoom = 1.0f;
        view.pan = glm::vec2(0);
    }
    tip("Show the whole stage again");
    sameLineIfFits(radioWidth("grid"));
    ImGui::Checkbox("grid", &view.grid);
    tip("Draw the pixel grid: each square is one pixel the tiler fills");
    if (stage.objects.empty()) {
        sameLineIfFits(radioWidth("mark double fills"));
        ImGui::Checkbox("mark double fills", &view.doubles);
        tip("Mark pixels filled twice: the notes' <= loops fill a center on a shared edge from both faces");
    }
    if (!session.stageAtFinalSize()) {
        sameLineIfFits(buttonWidth("stage at final size"));
        if (ImGui::SmallButton("stage at final size")) {
            session.stageSizeWanted = glm::ivec2(session.finalScene().width, session.finalScene().height);
            session.changed();
        }
        tip("Record the tiler at the final image's own size, so each stage pixel is one pixel of the final image "
            "(a large image takes longer and more memory)");
    }
    if (session.editable()) {
        sameLineIfFits(radioWidth("edit corners"));
        ImGui::Checkbox("edit corners", &view.edit);
        tip("Drag a corner of a polygon, click a + to add a corner, right-click a corner to remove it; "
            "the tiler re-records at once");
    }
    if (view.edit && session.editable()) {
        sameLineIfFits(buttonWidth("save as..."));
        if (ImGui::SmallButton("save as...")) ImGui::OpenPopup("save");
        tip("Write the edited polygons as a scene file (JSON), to open again or to give to rasterstep-cli");
        if (ImGui::BeginPopup("save")) {
            if (view.savePath.empty()) view.savePath = "edited-scene.json";
            ImGui::TextUnformatted("scene file to write:");
            ImGui::SetNextItemWidth(ImGui::GetFontSize() * 20);
            bool enter = ImGui::InputText("##save", &view.savePath, ImGuiInputTextFlags_EnterReturnsTrue);
            ImGui::SameLine();
            if (ImGui::Button("save") || enter)
                view.saved = session.save(view.savePath) ? "saved " + view.savePath : session.error();
            if (!view.saved.empty()) ImGui::TextUnformatted(view.saved.c_str());
            ImGui::EndPopup();
        }
    }
}

}  // namespace

namespace {

// What the stage shows now, uploaded where it changed: during the light pass (Topic 4) the
// tiler fills the shadow buffer, not the image, so the stage shows the buffer as it loads,
// in its own elements [i][j] (lightPass), and the records over it. Its size in cells.
glm::ivec2 shownFrame(Session& session, StageView& view, bool& lightPass) {
    const Scene& stage = session.stageScene();
    const Timeline& t = session.timeline();
    std::int64_t step = session.step();
    int stageIndex = step >= 0 ? t.at(step).stage : -1;
    lightPass = stageIndex >= 0 && t.stages()[std::size_t(stageIndex)].role == Role::shadowBuffer && session.shadowBuffer();
    glm::ivec2 shape(stage.width, stage.height);
    if (lightPass) {
        shape = glm::ivec2(session.shadowBuffer()->width(), session.shadowBuffer()->height());
        if (view.lightShown != step || view.lightRevision != session.revision()) {
            DepthRange range = loadedDepthRange(*session.shadowBuffer());
            view.lightFrame = t.frameAt(step, t.target(Role::shadowBuffer));
            view.lightTexture.upload(shadowBufferImage(view.lightFrame, range.lo, range.hi));
            view.lightShown = step;
            view.lightRevision = session.revision();
        }
        textWrapped("The light pass: the tiler loads the shadow buffer d[i][j], %d x %d, as the light camera sees "
                           "the scene (bright: near the light; dark blue: still 1.0).", shape.x, shape.y);
    } else if (view.shown != session.frameRevision()) {
        view.texture.upload(session.stageFrame().color);
        view.shown = session.frameRevision();
    }
    return shape;
}

// Hovering names the pixel (or element) under the pointer, and any label left out.
void hoverTip(const Canvas& c, const StageView& view, const Labels& labels, bool lightPass) {
    ImGuiIO& io = ImGui::GetIO();
    int x = int(std::floor((io.MousePos.x - c.origin.x) / c.cell));
    int y = int(std::floor(c.size.y - (io.MousePos.y - c.origin.y) / c.cell));
    if (x < 0 || y < 0 || x >= c.size.x || y >= c.size.y) return;
    std::string text = lightPass ? "element [i][j] = [" + std::to_string(x) + "][" + std::to_string(y) + "], d = " +
                                       std::to_string(view.lightFrame.depthAt(x, y) / double(kDepthFar))
                                 : "pixel (x, ys) = (" + std::to_string(x) + ", " + std::to_string(y) + ")";
    if (!labels.dropped.empty()) {
        text += "\nlabels left out where they would cover another:";
        for (const std::string& l : labels.dropped) text += " " + l + ";";
    }
    ImGui::SetTooltip("%s", text.c_str());
}

}  // namespace

void stagePanel(Session& session, StageView& view) {
    if (!presentingLesson()) stageControls(session, view);  // (presenting: the stage alone, at its largest)
    if (view.edit && !session.editable()) view.edit = false;
    std::vector<ShapeNote> notes;
    if (view.edit) notes = shapeNotes(session);
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.47f, 0.47f, 1));
    for (const ShapeNote& n : notes) textWrapped("%s", n.text.c_str());
    ImGui::PopStyleColor();

    bool lightPass = false;
    glm::ivec2 shape = shownFrame(session, view, lightPass);
    ImVec2 size = ImGui::GetContentRegionAvail();
    if (size.x < 8 || size.y < 8 || shape.x <= 0 || shape.y <= 0) return;
    ImVec2 p0 = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("stage", size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    ImVec2 center(p0.x + size.x / 2, p0.y + size.y / 2);
    // The stage leaves a margin for the row labels at its left and right.
    // (Only where the height limits the stage anyway: else the labels go over the image.)
    float margin = std::clamp((size.x - size.y * float(shape.x) / float(shape.y)) / 2, 0.0f, ImGui::CalcTextSize("ys 00").x + 4);
    float cell = std::min((size.x - 2 * margin) / shape.x, size.y / shape.y);
    cell = std::max(cell, 1e-3f) * view.zoom;
    Canvas c{ImVec2(center.x - shape.x * cell / 2 + view.pan.x, center.y - shape.y * cell / 2 + view.pan.y), cell, shape};
    ImDrawList* d = ImGui::GetWindowDrawList();
    ImVec2 p1(p0.x + size.x, p0.y + size.y);
    d->PushClipRect(p0, p1, true);
    d->AddImage((ImTextureID)(intptr_t)(lightPass ? view.lightTexture.id() : view.texture.id()), c.origin,
                ImVec2(c.origin.x + shape.x * cell, c.origin.y + shape.y * cell));
    if (view.grid) gridLines(d, c);
    notePicture(c.origin, ImVec2(c.origin.x + shape.x * cell, c.origin.y + shape.y * cell));
    Labels labels;
    bool onHandle = false;
    if (view.edit) {
        shapeMarks(d, c, notes);
        onHandle = editCorners(d, c, session, view);
    }
    // (The overlay keeps to the image, a few pixels round it: a clipped face's edges run on
    // far past it, and would cross the panel's controls. The labels may use the margin.)
    d->PushClipRect(ImVec2(c.origin.x - 12, c.origin.y - 12),
                    ImVec2(c.origin.x + shape.x * cell + 12, c.origin.y + shape.y * cell + 12), true);
    overlays(d, c, session, view.doubles, labels);
    if (!lightPass && marking(session.highlights, "profile")) intensityProfile(d, c, session, labels);
    if (!lightPass) pickedPixel(d, c, session, labels);
    d->PopClipRect();
    labels.draw(d, p0, p1);
    d->PopClipRect();
    zoomAndPan(view, center, onHandle);
    view.hiddenLabels = labels.dropped;
    if (ImGui::IsItemHovered() && !onHandle) hoverTip(c, view, labels, lightPass);
}

}  // namespace rs::gui
