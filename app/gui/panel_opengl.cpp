// app/gui/panel_opengl.cpp: the same scene drawn by OpenGL (glref, fixed function, in
// the app's own context), beside core's final image; a toggle shows the difference
// heat map (equal pixels a dim copy of core's, differing ones red, brighter for more).
#include <imgui.h>

#include <algorithm>

#include "app/gui/panels.h"

namespace rs::gui {

namespace {

// A picture scaled to fit what is left of the panel, keeping its shape.
void fitted(const GlTexture& t, int width, int height) {
    ImVec2 avail = ImGui::GetContentRegionAvail();
    float scale = std::min(avail.x / std::max(width, 1), avail.y / std::max(height, 1));
    if (scale <= 0 || width <= 0) return;
    ImGui::Image((ImTextureID)(intptr_t)t.id(), ImVec2(width * scale, height * scale));
    notePicture(ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
}

// A scene opened from the chart: its error against the exact reference, by core, instead of
// OpenGL's picture when the box is ticked. Whether it was shown.
bool errorAgainstReference(const Session& session, OpenGLView& view) {
    const Image& error = session.errorMap();
    if (error.rgb.empty()) return false;
    if (view.errorShown != session.revision()) {
        view.errorMap.upload(error);
        view.errorShown = session.revision();
    }
    ImGui::Checkbox("error vs exact", &view.againstReference);
    tip("Instead of OpenGL: where core's image differs from the exact reference its method is measured against (the chart's error)");
    if (!view.againstReference) return false;
    bool shadows = session.measuredFamily() == "shadows";
    textWrapped("%s", shadows ? "Each visible pixel's verdict against rays cast to the light: gray agree "
                                "(dark in shadow), red acne (shadowed but lit), blue missed (lit but in shadow)."
                              : "Core's image against the exact reference (ray-traced): dim where equal, red "
                                "where not, brighter for more.");
    fitted(view.errorMap, error.width, error.height);
    return true;
}

// Why a scene's two pictures may differ by design (null: they should not).
const char* whyTheyDiffer(const Scene& scene) {
    if (scene.shading == ShadingMode::phong)
        return "OpenGL has no Phong shading: it draws GL_SMOOTH (Gouraud), so a highlight can differ.";
    if (scene.convention == Convention::textbook && scene.shading == ShadingMode::flat)
        return "Textbook flat shading fills a face with corner 1's color; OpenGL with the provoking vertex's (the "
               "last corner of each triangle), so faces whose corners differ in color differ.";
    if (scene.convention == Convention::textbook)
        return "A textbook scene: the notes' rules (r.v specular, screen-linear lerps, <= loops that fill a shared "
               "edge twice), where OpenGL draws by its own.";
    return nullptr;
}

}  // namespace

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
    if (errorAgainstReference(session, view)) return;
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
    if (const char* why = whyTheyDiffer(session.finalScene())) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        textWrapped("%s", why);
        ImGui::PopStyleColor();
    }
    const GlTexture& shown = view.heatMap ? view.heat : view.texture;
    fitted(shown, shown.width(), shown.height());
}

}  // namespace rs::gui
