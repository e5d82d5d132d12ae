// app/gui/panel_opengl.cpp: the same scene drawn by OpenGL (glref, fixed function, in
// the app's own context), beside core's final image; a toggle shows the difference
// heat map (equal pixels a dim copy of core's, differing ones red, brighter for more).
#include <imgui.h>

#include <algorithm>

#include "app/gui/panels.h"

namespace rs::gui {

void openglPanel(const Session& session, OpenGLView& view) {
    // Draw once per revision: glref into the framebuffer object, then compare.
    if (view.shown != session.revision()) {
        Image gl = view.target.draw(session.finalScene());
        if (gl.width == 0) gl = Image(session.finalImage().width, session.finalImage().height);  // (none shipped: web)
        view.comparison = compare(session.finalImage(), gl);
        view.texture.upload(gl);
        view.heat.upload(heatMap(session.finalImage(), gl));
        view.shown = session.revision();
    }
    // A scene opened from the chart: its error against the exact reference, by core.
    const Image& error = session.errorMap();
    if (!error.rgb.empty()) {
        if (view.errorShown != session.revision()) {
            view.errorMap.upload(error);
            view.errorShown = session.revision();
        }
        ImGui::Checkbox("error vs exact", &view.againstReference);
        tip("Instead of OpenGL: where core's image differs from the exact reference its method is measured against (the chart's error)");
        if (view.againstReference) {
            bool shadows = session.measuredFamily() == "shadows";
            textWrapped("%s", shadows ? "Each visible pixel's verdict against rays cast to the light: gray agree "
                                               "(dark in shadow), red acne (shadowed but lit), blue missed (lit but in shadow)."
                                             : "Core's image against the exact reference (ray-traced): dim where equal, red "
                                               "where not, brighter for more.");
            ImVec2 avail = ImGui::GetContentRegionAvail();
            float scale = std::min(avail.x / std::max(error.width, 1), avail.y / std::max(error.height, 1));
            if (scale > 0) {
                ImGui::Image((ImTextureID)(intptr_t)view.errorMap.id(), ImVec2(error.width * scale, error.height * scale));
                notePicture(ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
            }
            return;
        }
    }
#ifdef __EMSCRIPTEN__
    // The browser has no OpenGL 1.x: the picture is glref's, made by the desktop build of
    // this very scene, or there is none (docs/web.md).
    if (!view.target.shipped()) {
        textWrapped("No OpenGL picture of this scene: a browser has no OpenGL 1.x fixed function to draw it. The page "
                    "carries the pictures the desktop build's OpenGL (Mesa, glref) made of every shipped scene and "
                    "lesson step, and this scene, as it is now, is not one of them (it was edited, or opened from a "
                    "file). The desktop app draws it: rasterstep --scene FILE.");
        return;
    }
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    textWrapped("OpenGL's picture as the desktop build drew it (Mesa's llvmpipe, glref) of this same scene; the "
                "browser compares it with core's.");
    ImGui::PopStyleColor();
#endif
    ImGui::Checkbox("difference heat map", &view.heatMap);
    tip("Show where core's image and OpenGL's differ, brighter where they differ more");
    const Comparison& c = view.comparison;
    textWrapped("%lld of %lld pixels differ, max %d", (long long)c.differing, (long long)c.pixels, c.max);
    const Scene& scene = session.finalScene();
    const char* why = nullptr;
    if (scene.shading == ShadingMode::phong)
        why = "OpenGL has no Phong shading: it draws GL_SMOOTH (Gouraud), so a highlight can differ.";
    else if (scene.convention == Convention::textbook && scene.shading == ShadingMode::flat)
        why = "Textbook flat shading fills a face with corner 1's color; OpenGL with the provoking vertex's (the "
              "last corner of each triangle), so faces whose corners differ in color differ.";
    else if (scene.convention == Convention::textbook)
        why = "A textbook scene: the notes' rules (r.v specular, screen-linear lerps, <= loops that fill a shared "
              "edge twice), where OpenGL draws by its own.";
    if (why) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        textWrapped("%s", why);
        ImGui::PopStyleColor();
    }
    ImVec2 avail = ImGui::GetContentRegionAvail();
    const GlTexture& shown = view.heatMap ? view.heat : view.texture;
    float scale = std::min(avail.x / std::max(shown.width(), 1), avail.y / std::max(shown.height(), 1));
    if (scale > 0 && shown.width() > 0) {
        ImGui::Image((ImTextureID)(intptr_t)shown.id(), ImVec2(shown.width() * scale, shown.height() * scale));
        notePicture(ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
    }
}

}  // namespace rs::gui
