// app/gui/panel_final.cpp: the final image by core's fast path, and the pixel inspector.
//
// Clicking a pixel of the final image explains it (the same content as
// `rasterstep-cli explain`): every polygon that reached it, its scan line with xleft,
// xright and the lerps, the depth test, and the shading terms behind the color.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "app/gui/formulas.h"
#include "app/gui/panels.h"

namespace rs::gui {

namespace {

// Where an image of `w` x `h` fits in the space left, keeping its shape.
ImVec2 fitted(int w, int h) {
    ImVec2 avail = ImGui::GetContentRegionAvail();
    float scale = std::min(avail.x / std::max(w, 1), avail.y / std::max(h, 1));
    return ImVec2(std::max(w * scale, 0.0f), std::max(h * scale, 0.0f));
}

}  // namespace

void finalPanel(Session& session, FinalView& view) {
    const Image& image = session.finalImage();
    if (view.shown != session.revision()) {
        view.texture.upload(image);
        view.shown = session.revision();
    }
    if (!presentingLesson()) textWrapped("core, %d x %d: click a pixel to inspect it", image.width, image.height);
    ImVec2 size = fitted(image.width, image.height);
    if (size.x >= 1 && size.y >= 1) {
        ImVec2 p0 = ImGui::GetCursorScreenPos();
        ImGui::Image((ImTextureID)(intptr_t)view.texture.id(), size);
        notePicture(ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
        // A click picks the pixel under the pointer, in PNG coordinates.
        if (ImGui::IsItemHovered()) {
            ImVec2 m = ImGui::GetIO().MousePos;
            int x = std::clamp(int((m.x - p0.x) / size.x * image.width), 0, image.width - 1);
            int y = std::clamp(int((m.y - p0.y) / size.y * image.height), 0, image.height - 1);
            ImGui::SetTooltip("pixel (x, ys) = (%d, %d) in window coordinates (y up); click to inspect it", x,
                              image.height - 1 - y);
        }
        if (ImGui::IsItemClicked()) {
            ImVec2 m = ImGui::GetIO().MousePos;
            int x = int((m.x - p0.x) / size.x * image.width), y = int((m.y - p0.y) / size.y * image.height);
            session.pick(std::clamp(x, 0, image.width - 1), std::clamp(y, 0, image.height - 1));
        }
        if (const auto& e = session.picked()) {
            float sx = size.x / image.width, sy = size.y / image.height;
            ImVec2 a(p0.x + e->x * sx, p0.y + e->y * sy);
            ImGui::GetWindowDrawList()->AddRect(ImVec2(a.x - 3, a.y - 3), ImVec2(a.x + sx + 3, a.y + sy + 3),
                                                IM_COL32(255, 80, 255, 255), 0, 0, 2.0f);
        }
    }
}

// "Go to the step that wrote it": the stage's pixel records at the inspected pixel, each
// a button that moves the timeline there.
void stageLinks(Session& session) {
    std::optional<glm::ivec2> s = session.pickedStagePixel();
    if (!s) return;
    const Timeline& t = session.timeline();
    if (session.stageAtFinalSize())
        textWrapped("In the stage view (outlined in magenta), this pixel was written %zu time(s):",
                           session.pickedSteps().size());
    else
        textWrapped("The stage is %d x %d, the image %d x %d: stage pixel (%d, %d) covers this pixel (outlined "
                           "in magenta), written %zu time(s). \"stage at final size\" over the stage view makes them one.",
                           session.stageScene().width, session.stageScene().height, session.finalScene().width,
                           session.finalScene().height, s->x, s->y, session.pickedSteps().size());
    const std::vector<std::int64_t>& steps = session.pickedSteps();
    for (std::size_t i = 0; i < steps.size() && i < 32; ++i) {
        StepInfo info = t.at(steps[i]);
        const PixelRecord& px = t.pixels()[info.pixel];
        char label[48];
        std::snprintf(label, sizeof label, "step %lld##%zu", (long long)steps[i], i);
        if (ImGui::SmallButton(label)) session.moveTo(steps[i]);
        tip("Move the timeline to this fragment: the stage view and the values panel show how the tiler found it");
        ImGui::SameLine();
        // (Records are counted from 0, as a lesson's places and the formulas' faces are.)
        textWrapped("polygon record %d, %s", info.polygon,
                           px.flags & kPixelWritten ? "written" : "failed the depth test");
    }
    if (steps.size() > 32) ImGui::TextDisabled("(and %zu more)", steps.size() - 32);
    ImGui::Separator();
}

void inspectorPanel(Session& session) {
    stageLinks(session);
    if (const auto& e = session.picked()) {
        formulaText(explanationFormulas(session.finalScene(), *e), &session.highlights);
    } else {
        textWrapped("Click a pixel of the final image to see why it has its color: the polygons that "
                           "reached it, their scan lines and lerps, the depth test and every shading term.");
    }
}

}  // namespace rs::gui
