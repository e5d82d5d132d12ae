// app/gui/panel_values.cpp: the current step's numbers, in the notes' own formulas.
//
// Above them, the notes' tiler loop with the line the current step is on marked, so a
// student sees where in the algorithm the numbers come from.
#include <imgui.h>

#include <algorithm>
#include <optional>

#include "app/gui/formulas.h"
#include "app/gui/panels.h"
#include "core/trace/span_values.h"

namespace rs::gui {

namespace {

// The notes' loop (Topic 2), with the line for this kind of step marked; in the
// projection stage, Topic 4's recipe for shadows as texture.
void notesLoop(StepKind kind, bool vertexStage, bool projectionStage, bool faceDone) {
    const char* tiler[] = {
        "for each vertex: world = M*model, eye = V*world, clip = P*eye; light it",
        "for each polygon: ybott, ytop = its lowest and highest scan lines",
        "  for (ys = ybott; ys <= ytop; ys++) { find xleft, xright, colorleft, colorright",
        "    for (x = xleft; x <= xright; x++) { find c; put c into pixel (x, ys) } }",
    };
    const char* shadows[] = {
        "draw the plane with ambient, diffuse and specular light",
        "for each face F of the box: for each vertex V of F:",
        "    V' = S + (V - S) * n.(A - S) / n.(V - S)   (where the ray from S through V hits the plane)",
        "  draw F' = (V'...) on the plane with ambient light only; finally draw the box",
    };
    const char* const* lines = projectionStage ? shadows : tiler;
    int marked = projectionStage ? (kind == StepKind::stage ? 0 : faceDone ? 3 : 2)
                 : vertexStage   ? 0
                 : kind == StepKind::polygon ? 1 : kind == StepKind::scanline ? 2 : 3;
    // The whole loop when each line fits on one; else only the line this step is on, so
    // that the numbers below stay in view.
    bool fits = true;
    for (int i = 0; i < 4; ++i)
        fits = fits && ImGui::CalcTextSize((std::string("> ") + lines[i]).c_str()).x <= ImGui::GetContentRegionAvail().x;
    for (int i = 0; i < 4; ++i) {
        if (!fits && i != marked) continue;
        if (i == marked) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.86f, 0.24f, 1));
        else ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        formulaText({std::string(i == marked ? "> " : "  ") + lines[i]});
        ImGui::PopStyleColor();
    }
    ImGui::Separator();
}

// A section's heading: what record the lines under it come from.
void heading(const std::string& text) { ImGui::TextColored(ImVec4(0.55f, 0.85f, 1.0f, 1), "%s", text.c_str()); }

// Phong shading: the terms at the current pixel, from the normal and the point its
// record's side data keeps, by core's shade() (pixelShading), as the tiler shaded them.
Lines phongTerms(const Scene& scene, const PolygonRecord& polygon, const FragmentRecord* side) {
    Lines out;
    if (!side || polygon.object < 0 || !polygon.lit) return out;
    out.push_back("shaded at P = " + format(side->vec3(Slot::eye), 3) + " with m = " + format(side->m, 3));
    for (std::string& line : shadingFormulas(scene.convention, pixelShading(scene, polygon, *side)))
        out.push_back(std::move(line));
    return out;
}

}  // namespace

// Whether a formula line shows one of `marks`: its first word, or a word just before one
// of its " =" ("s", "m" and "v" of "light 0: s = (...)  m = (...)  v = (...)"), is a mark,
// or a mark of two letters or more with "left" or "right" after it ("st" marks "stleft =
// ..."; "f", the Phong exponent as often as the edge fraction, marks only "f").
bool showsMark(const std::string& line, const std::set<std::string>& marks) {
    auto named = [&](const std::string& word) {
        for (const std::string& m : marks)
            if (word == m || (m.size() > 1 && (word == m + "left" || word == m + "right"))) return true;
        return false;
    };
    std::size_t start = line.find_first_not_of(' ');
    if (start == std::string::npos) return false;
    std::size_t firstEnd = line.find_first_of(" :", start);
    if (named(line.substr(start, firstEnd == std::string::npos ? std::string::npos : firstEnd - start))) return true;
    for (std::size_t eq = line.find(" ="); eq != std::string::npos; eq = line.find(" =", eq + 2)) {
        std::size_t end = line.find_last_not_of(' ', eq);
        if (end == std::string::npos) continue;
        std::size_t space = line.find_last_of(' ', end);
        std::size_t begin = space == std::string::npos ? 0 : space + 1;
        if (named(line.substr(begin, end + 1 - begin))) return true;
    }
    return false;
}

void formulaText(const Lines& lines, const std::set<std::string>* marks) {
    float width = std::max(ImGui::GetContentRegionAvail().x, 1.0f);
    auto measure = [](const std::string& text) { return ImGui::CalcTextSize(text.c_str()).x; };
    for (const std::string& line : lines) {
        bool marked = false;  // (each mark this line shows, noted as drawn)
        if (marks)
            for (const std::string& m : *marks)
                if (showsMark(line, {m})) marked = marking(*marks, m) || marked;
        ImVec2 top = ImGui::GetCursorScreenPos();
        for (const std::string& part : wrapFormula(line, width, measure)) ImGui::TextUnformatted(part.c_str());
        if (marked) {  // framed, with a wash behind it
            ImVec2 min(top.x - 3, top.y - 1), max(top.x + width - 1, ImGui::GetItemRectMax().y + 1);
            ImDrawList* d = ImGui::GetWindowDrawList();
            d->AddRectFilled(min, max, IM_COL32(255, 170, 0, 40));
            markRect(d, min, max, 0);
        }
    }
}

// The current step's record first, then the records it belongs to (its scan line, its
// polygon), so the formula of the step just taken is always at the top, in view.
void valuesPanel(const Session& session) {
    const Timeline& t = session.timeline();
    const Scene& scene = session.stageScene();
    std::int64_t step = session.step();
    StepInfo info = step >= 0 ? t.at(step) : StepInfo{};
    StageKind stage = step >= 0 && info.stage >= 0 ? t.stages()[info.stage].kind : StageKind::vertex;
    const ProjectionRecord* projection = info.projection >= 0 ? &t.projections()[std::size_t(info.projection)] : nullptr;
    notesLoop(info.kind, step >= 0 && stage == StageKind::vertex, step >= 0 && stage == StageKind::projection,
              projection && projection->face);
    if (step < 0) {
        formulaText({"Before the first step. Press space to play, or the right arrow to take one step."});
        return;
    }
    if (projection) {
        heading(projection->face ? "this step: a projected face F' is made" : "this step: a vertex projected from the light");
        formulaText(projectionFormulas(*projection), &session.highlights);
        return;
    }
    if (info.vertex >= 0) {
        heading("this step: a vertex through the vertex stage");
        formulaText(vertexFormulas(scene, t.vertices()[info.vertex]), &session.highlights);
        return;
    }
    if (info.polygon < 0) {
        formulaText({"the stage begins"});
        return;
    }
    const PolygonRecord& p = t.polygons()[info.polygon];
    bool onLine = info.kind != StepKind::polygon && info.scanline >= 0;
    if (onLine && info.pixel >= 0 && info.kind == StepKind::pixel) {
        const PixelRecord& px = t.pixels()[info.pixel];
        heading("this step: a pixel is filled");
        const ScanlineRecord& line = t.scanlines()[info.scanline];
        const std::optional<FragmentRecord> fragmentKept = t.side(info.pixel);
        const FragmentRecord* fragment = orNull(fragmentKept);
        std::optional<ShadowLookup> shadow;  // the shadow buffer's test, as the pixel's record keeps it
        if (p.shadowTested && fragment) shadow = recordedLookup(*fragment, scene.shadows.bias);
        formulaText(pixelFormulas(scene, p, line, px, fragment, shadow ? &*shadow : nullptr), &session.highlights);
        formulaText(phongTerms(scene, p, fragment), &session.highlights);
        ImGui::Separator();
    }
    if (onLine) {
        heading(info.kind == StepKind::scanline ? "this step: a scan line begins" : "on the scan line");
        formulaText(scanlineFormulas(scene, p, t.scanlines()[info.scanline]), &session.highlights);
        ImGui::Separator();
    }
    heading(info.kind == StepKind::polygon ? "this step: a polygon begins" : "of the polygon");
    formulaText(polygonFormulas(scene, p), &session.highlights);
}

}  // namespace rs::gui
