// app/gui/panel_values.cpp: the current step's numbers, in the notes' own formulas.
//
// Above them, the notes' tiler loop with the line the current step is on marked, so a
// student sees where in the algorithm the numbers come from.
#include <imgui.h>

#include "app/gui/formulas.h"
#include "app/gui/panels.h"

namespace rs::gui {

namespace {

// The notes' loop (Topic 2), with the line for this kind of step marked.
void notesLoop(StepKind kind, bool vertexStage) {
    const char* lines[] = {
        "for each vertex: world = M*model, eye = V*world, clip = P*eye; light it",
        "for each polygon: ybott, ytop = its lowest and highest scan lines",
        "  for (ys = ybott; ys <= ytop; ys++) { find xleft, xright, colorleft, colorright",
        "    for (x = xleft; x <= xright; x++) { find c; put c into pixel (x, ys) } }",
    };
    int marked = vertexStage ? 0 : kind == StepKind::polygon ? 1 : kind == StepKind::scanline ? 2 : 3;
    for (int i = 0; i < 4; ++i) {
        if (i == marked) ImGui::TextColored(ImVec4(1, 0.86f, 0.24f, 1), "> %s", lines[i]);
        else ImGui::TextDisabled("  %s", lines[i]);
    }
    ImGui::Separator();
}

void show(const Lines& lines) {
    for (const std::string& line : lines) ImGui::TextWrapped("%s", line.c_str());
}

// Phong shading: the terms at the current pixel, from the normal and the point its
// record's side data keeps, by core's shade() (pixelShading), as the tiler shaded them.
Lines phongTerms(const Scene& scene, const PolygonRecord& polygon, const PixelSide* side) {
    Lines out;
    if (!side || polygon.object < 0 || !polygon.lit) return out;
    out.push_back("shaded at P = " + format(side->P, 3) + " with m = " + format(side->m, 3));
    for (std::string& line : shadingFormulas(scene.convention, pixelShading(scene, polygon, *side)))
        out.push_back(std::move(line));
    return out;
}

}  // namespace

void valuesPanel(const Rect& where, const Session& session) {
    if (beginPanel("Values", where)) {
        const Timeline& t = session.timeline();
        const Scene& scene = session.stageScene();
        std::int64_t step = session.step();
        StepInfo info = step >= 0 ? t.at(step) : StepInfo{};
        notesLoop(info.kind, step >= 0 && info.stage >= 0 && t.stages()[info.stage].kind == StageKind::vertex);
        if (step < 0) {
            ImGui::TextWrapped("Before the first step. Press space to play, or the right arrow to take one step.");
        } else if (info.vertex >= 0) {
            show(vertexFormulas(scene, t.vertices()[info.vertex]));
        } else if (info.polygon >= 0) {
            const PolygonRecord& p = t.polygons()[info.polygon];
            show(polygonFormulas(scene, p));
            bool onLine = info.kind != StepKind::polygon && info.scanline >= 0;
            if (onLine) {
                ImGui::Separator();
                show(scanlineFormulas(scene, p, t.scanlines()[info.scanline]));
            }
            if (onLine && info.pixel >= 0) {
                ImGui::Separator();
                const PixelRecord& px = t.pixels()[info.pixel];
                show(pixelFormulas(scene, p, t.scanlines()[info.scanline], px, t.side(info.pixel)));
                show(phongTerms(scene, p, t.side(info.pixel)));
            }
        } else {
            ImGui::TextUnformatted("the stage begins");
        }
    }
    ImGui::End();
}

}  // namespace rs::gui
