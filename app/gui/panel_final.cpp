// app/gui/panel_final.cpp: the final image by core's fast path, and the pixel inspector.
//
// Clicking a pixel of the final image explains it (the same content as
// `rasterstep-cli explain`): every polygon that reached it, its scan line with xleft,
// xright and the lerps, the depth test, and the shading terms behind the color.
#include <imgui.h>

#include <algorithm>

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
    ImGui::Text("core, %d x %d (click a pixel)", image.width, image.height);
    ImVec2 size = fitted(image.width, image.height);
    if (size.x >= 1 && size.y >= 1) {
        ImVec2 p0 = ImGui::GetCursorScreenPos();
        ImGui::Image((ImTextureID)(intptr_t)view.texture.id(), size);
        // A click picks the pixel under the pointer, in PNG coordinates.
        if (ImGui::IsItemClicked()) {
            ImVec2 m = ImGui::GetIO().MousePos;
            int x = int((m.x - p0.x) / size.x * image.width), y = int((m.y - p0.y) / size.y * image.height);
            session.pick(std::clamp(x, 0, image.width - 1), std::clamp(y, 0, image.height - 1));
        }
        if (const auto& e = session.picked()) {
            float sx = size.x / image.width, sy = size.y / image.height;
            ImVec2 a(p0.x + e->x * sx, p0.y + e->y * sy);
            ImGui::GetWindowDrawList()->AddRect(ImVec2(a.x - 3, a.y - 3), ImVec2(a.x + sx + 3, a.y + sy + 3),
                                                IM_COL32(255, 60, 60, 255), 0, 0, 2.0f);
        }
    }
}

void inspectorPanel(const Session& session) {
    if (const auto& e = session.picked()) {
        formulaText(explanationFormulas(session.finalScene(), *e));
    } else {
        ImGui::TextWrapped("Click a pixel of the final image to see why it has its color: the polygons that "
                           "reached it, their scan lines and lerps, the depth test and every shading term.");
    }
}

}  // namespace rs::gui
