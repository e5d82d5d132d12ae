// app/gui/panel_light.cpp: the light view, the shadow buffer d[i][j] (Topic 4) as a gray
// picture, near the light bright and far dark, filling in as the light pass loads it; the
// element being loaded is marked, and during the eye pass the element the current pixel's
// point P falls in, with its test.
#include <imgui.h>

#include <algorithm>
#include <string>

#include "app/gui/formulas_text.h"
#include "app/gui/panels.h"
#include "core/shadow/shadow_buffer.h"
#include "core/trace/span_values.h"

namespace rs::gui {

// The buffer as a picture: unloaded elements (still 1.0) dark blue, loaded ones gray from
// bright (lo, near the light) to dark (hi).
Image shadowBufferImage(const Framebuffer& fb, double lo, double hi) {
    int n = fb.width();
    Image image(n, fb.height());
    double span = std::max(hi - lo, 1e-9);
    for (int j = 0; j < fb.height(); ++j)
        for (int i = 0; i < n; ++i) {
            std::uint8_t* p = image.at(i, fb.height() - 1 - j);
            std::uint32_t d = fb.depthAt(i, j);
            if (d == kDepthFar) {
                p[0] = 18, p[1] = 22, p[2] = 48;
                continue;
            }
            double f = std::clamp((d / double(kDepthFar) - lo) / span, 0.0, 1.0);
            auto g = std::uint8_t(235 - 185 * f);
            p[0] = p[1] = p[2] = g;
        }
    return image;
}

DepthRange loadedDepthRange(const Framebuffer& fb) {
    DepthRange r{1, 0};
    for (std::uint32_t d : fb.depth)
        if (d != kDepthFar) r.lo = std::min(r.lo, d / double(kDepthFar)), r.hi = std::max(r.hi, d / double(kDepthFar));
    return r;
}

namespace {

// What this step does to the buffer, or asks of it, in words under the picture (into
// `words`; empty when the step is neither, and into `gives` the names of the numbers they
// give, for a lesson's highlights): the element it loads or looks up, and in `mark` the
// color to outline it.
std::optional<glm::ivec2> stepOnBuffer(const Session& session, ImU32& mark, std::string& words,
                                       std::vector<const char*>& gives) {
    const Scene& scene = session.stageScene();
    const Timeline& t = session.timeline();
    std::int64_t step = session.step();
    std::optional<glm::ivec2> element;
    StepInfo info = step >= 0 ? t.at(step) : StepInfo{};
    if (info.kind != StepKind::pixel || info.pixel < 0 || info.polygon < 0) return element;
    const PolygonRecord& p = t.polygons()[std::size_t(info.polygon)];
    const PixelRecord& px = t.pixels()[std::size_t(info.pixel)];
    if (p.depthOnly) {
        element = glm::ivec2(px.x, px.y);
        words = printf("loading [%d][%d]: D = %.5f, d was %.5f: %s", px.x, px.y, px.depth() / double(kDepthFar),
                       px.oldDepth() / double(kDepthFar),
                       (px.flags & kPixelWritten) ? "D is nearer, d = D" : "d is kept");
        gives = {"D", "d"};
    } else if (p.shadowTested) {
        const std::optional<FragmentRecord> fragmentKept = t.side(info.pixel);
        const FragmentRecord* fragment = orNull(fragmentKept);
        ShadowLookup look = fragment ? recordedLookup(*fragment, scene.shadows.bias) : ShadowLookup{};
        if (look.inside) {
            element = glm::ivec2(look.i, look.j);
            mark = look.shadowed ? IM_COL32(255, 140, 40, 255) : IM_COL32(80, 230, 120, 255);
            words = printf("pixel (%d, %d): P = (%.3f, %.3f, %.3f) falls in [%d][%d], D = %.5f, d = %.5f: %s",
                           px.x, px.y, look.P.x, look.P.y, look.P.z, look.i, look.j, look.D, look.d,
                           look.shadowed ? "in shadow (ambient only)" : "lit");
            gives = {"P", "D", "d"};
        } else {
            words = printf("pixel (%d, %d): P is outside the light camera's view: lit", px.x, px.y);
            gives = {"P"};
        }
    }
    return element;
}

}  // namespace

void lightPanel(Session& session, LightView& view) {
    const Scene& scene = session.stageScene();
    const Timeline& t = session.timeline();
    if (t.target(Role::shadowBuffer) < 0 || !session.shadowBuffer()) {
        textWrapped("This scene has no shadow buffer. Open shadow-buffer from the example scenes (its \"shadows\" "
                           "say \"method\": \"buffer\").");
        return;
    }
    std::int64_t step = session.step();
    if (view.revision != session.revision()) {  // the grays span what the whole loading leaves
        DepthRange range = loadedDepthRange(*session.shadowBuffer());
        view.lo = range.lo, view.hi = range.hi;
    }
    if (view.shown != step || view.revision != session.revision()) {
        view.texture.upload(shadowBufferImage(t.frameAt(step, t.target(Role::shadowBuffer)), view.lo, view.hi));
        view.shown = step;
        view.revision = session.revision();
    }
    Camera light = lightCamera(scene);
    int n = scene.shadows.resolution;
    // The picture, and the step's words on the buffer: under it, or in a column to its
    // right, whichever leaves the picture larger with every line of the words showing
    // (wrapped at that width and font).
    ImU32 mark = IM_COL32(255, 80, 255, 255);
    std::string words;
    std::vector<const char*> gives;
    std::optional<glm::ivec2> element = stepOnBuffer(session, mark, words, gives);
    const std::string caption = printf("d[i][j], %d x %d: bright near the light, dark blue 1.0", n, n);
    const PictureFit fit = fitPicture(ImGui::GetContentRegionAvail(), 1, 1, {caption, words});
    const float side = fit.scale;
    ImVec2 p0 = ImGui::GetCursorScreenPos();
    ImGui::Image((ImTextureID)(intptr_t)view.texture.id(), ImVec2(side, side));
    notePicture(ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
    if (fit.inColumn) {
        ImGui::SameLine();
        ImGui::BeginGroup();
    }
    textWrapped("%s", caption.c_str());
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("the light camera: at (%.2f, %.2f, %.2f), view angle %.1f, near %.2f, far %.2f", light.eye().x,
                          light.eye().y, light.eye().z, light.viewAngle(), light.nearDist(), light.farDist());
    if (!words.empty()) {
        ImGui::BeginGroup();
        textWrapped("%s", words.c_str());
        ImGui::EndGroup();
        // (framed where the step's highlights name what the words give: P, D or d)
        bool marked = false;
        for (const char* name : gives) marked = marking(session.highlights, name) || marked;
        if (marked) markRect(ImGui::GetWindowDrawList(), ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), 2);
    }
    if (fit.inColumn) ImGui::EndGroup();
    if (element) {  // the element, at least a few screen pixels wide
        float cell = side / float(n), r = std::max(cell, 4.0f);
        ImVec2 c(p0.x + (element->x + 0.5f) * cell, p0.y + (n - element->y - 0.5f) * cell);
        ImDrawList* d = ImGui::GetWindowDrawList();
        d->AddRect(ImVec2(c.x - r, c.y - r), ImVec2(c.x + r, c.y + r), mark, 0, 0, 2.0f);
    }
}

}  // namespace rs::gui
