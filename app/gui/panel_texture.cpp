// app/gui/panel_texture.cpp: the texture view (Topics 3 and 7).
//
// The current polygon's texture itself, and over it what the tiler read on the current
// scan line: the line from (sleft, tleft) to (sright, tright) in texture space (the
// notes' line Lt, against the screen line Ls), each pixel's (s, t) so far as a dot, and
// the texel being read outlined. Equal steps on the screen become unequal steps here
// when the face is tilted and the stepping is hyperbolic. Under it, the notes' question
// "as f varies from 0 to 1, how exactly does g vary?" as a plot for this scan line:
// affine, the diagonal; hyperbolic, g = f qR / ((1 - f) qL + f qR); the current pixel on
// it. And the switches: stepping (affine, hyperbolic, corrected every N), filter, mode.
// Every number drawn comes from the records (spanTexcoordAt, faceFraction on the
// record's 1/w) and the scene's own texture.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/gui/formulas_text.h"
#include "app/gui/panels.h"
#include "core/trace/span_values.h"

namespace rs::gui {

namespace {

// The texture as an image for the screen (top row first: texel row R - 1 at the top).
Image textureImage(const Texture& t) {
    Image image(t.columns, t.rows);
    for (int r = 0; r < t.rows; ++r)
        for (int c = 0; c < t.columns; ++c) {
            glm::u8vec3 v = t.texel(c, r);
            std::uint8_t* p = image.at(c, t.rows - 1 - r);
            p[0] = v.r, p[1] = v.g, p[2] = v.b;
        }
    return image;
}

// The switches, for every textured object of the scene at once.
bool textureControls(Session& session) {
    Scene& s = session.scene();
    bool changed = false;
    TextureStepping stepping = textureStepping(s);
    ImGui::TextUnformatted("stepping");
    const struct { const char* name; TextureStepping value; const char* tip; } methods[] = {
        {"affine", TextureStepping::affine, "s += sinc across the span, between its exact ends: cheap, and it swims on a tilted face"},
        {"hyperbolic", TextureStepping::hyperbolic, "s/w, t/w and 1/w stepped, divided at each pixel: exact (OpenGL's GL_NICEST)"},
        {"corrected", TextureStepping::corrected, "exact every N pixels, affine between: what software renderers did"}};
    for (const auto& m : methods) {
        sameLineIfFits(radioWidth(m.name));
        if (ImGui::RadioButton(m.name, stepping == m.value)) {
            s.stepping = m.value;
            s.steppingGiven = changed = true;
        }
        tip(m.tip);
    }
    if (stepping == TextureStepping::corrected) {
        ImGui::SetNextItemWidth(widthLeavingRoomFor("N (pixels)"));
        changed |= ImGui::SliderInt("N (pixels)", &s.correctEvery, 2, 64);
        tip("Corrected stepping: a divide every N pixels (8, 16 or 32 in the renderers of the 1990s)");
    }
    TextureUse* first = nullptr;
    for (Object& o : s.objects)
        if (o.texture.texture >= 0 && !first) first = &o.texture;
    if (!first) return changed;
    bool linear = first->filter == TextureFilter::linear, decal = first->mode == TextureMode::decal;
    bool filterChanged = ImGui::Checkbox("bilinear", &linear);
    tip("GL_LINEAR: the four texels around (s, t), weighted; off: GL_NEAREST, the texel that holds it (the notes' setTexture)");
    sameLineIfFits(radioWidth("decal"));
    bool modeChanged = ImGui::Checkbox("decal", &decal);
    tip("Decal: I = texture(s, t); off: modulate, I = texture(s, t) * the lit color");
    if (!s.lights.empty() && !decal) {  // how the lit color meets the texture
        bool apart = specularColor(s) == SpecularColor::separate;
        if (ImGui::Checkbox("specular apart", &apart)) {
            s.specular = apart ? SpecularColor::separate : SpecularColor::single;
            s.specularGiven = changed = true;
        }
        tip("The notes' modulate: I = texture(s, t) * [ambient + diffuse] + specular, so the highlight stays the "
            "light's color (GL_SEPARATE_SPECULAR_COLOR); off: the texture scales the specular too (GL_SINGLE_COLOR)");
    }
    if (filterChanged || modeChanged) {
        for (Object& o : s.objects)
            if (o.texture.texture >= 0) {
                o.texture.filter = linear ? TextureFilter::linear : TextureFilter::nearest;
                o.texture.mode = decal ? TextureMode::decal : TextureMode::modulate;
            }
        changed = true;
    }
    return changed;
}

// The f-g plot of one scan line: the diagonal (affine) and the curve (hyperbolic) from the
// span's 1/w at its two ends, and the current pixel.
void fgPlot(ImDrawList* d, ImVec2 p0, float side, const ScanlineRecord& s, const PolygonRecord& p, int x,
            const std::set<std::string>& marks) {
    int n = s.xright - s.xleft;
    if (marking(marks, "g")) markRect(d, p0, ImVec2(p0.x + side, p0.y + side), 4);  // a lesson points to it
    double qL = s.start.q, qR = s.start.q + double(n) * s.inc.q;
    ImU32 axis = IM_COL32(160, 160, 160, 255);
    d->AddRectFilled(p0, ImVec2(p0.x + side, p0.y + side), IM_COL32(20, 22, 30, 255));
    d->AddRect(p0, ImVec2(p0.x + side, p0.y + side), axis);
    auto at = [&](double f, double g) { return ImVec2(p0.x + float(f) * side, p0.y + side - float(g) * side); };
    d->AddLine(at(0, 0), at(1, 1), IM_COL32(255, 150, 0, 255), 1.5f);
    for (int i = 0; i < 32; ++i)
        d->AddLine(at(i / 32.0, faceFraction(i / 32.0, qL, qR)), at((i + 1) / 32.0, faceFraction((i + 1) / 32.0, qL, qR)),
                   IM_COL32(80, 220, 255, 255), 2.0f);
    if (n > 0) {
        // The current pixel: g is how far its recorded (s, t) lies from the first pixel's
        // towards the last's, so the dot sits on the line its stepping really took.
        double f = double(x - s.xleft) / n;
        glm::dvec2 a(spanTexcoordAt(p, s, s.xleft)), b(spanTexcoordAt(p, s, s.xright)), c(spanTexcoordAt(p, s, x));
        double span = glm::dot(b - a, b - a);
        double g = span > 0 ? glm::dot(c - a, b - a) / span : f;
        d->AddCircleFilled(at(f, g), 4, IM_COL32(255, 60, 60, 255));
    }
    d->AddText(ImVec2(p0.x + 3, p0.y + 2), axis, "g");
    d->AddText(ImVec2(p0.x + side - 10, p0.y + side - ImGui::GetFontSize() - 2), axis, "f");
}

}  // namespace

namespace {

// The texture the panel shows: the current polygon's, else the scene's first (null: none),
// uploaded where it changed.
const Texture* shownTexture(const Session& session, TextureView& view, const PolygonRecord* p) {
    const Scene& scene = session.stageScene();
    int index = scene.textures.empty() ? -1 : 0;
    if (p && p->object >= 0 && scene.objects[std::size_t(p->object)].texture.texture >= 0)
        index = scene.objects[std::size_t(p->object)].texture.texture;
    if (index < 0) return nullptr;
    const Texture& texture = scene.textures[std::size_t(index)];
    if (view.shown != index || view.revision != session.revision()) {
        view.texture.upload(textureImage(texture));
        view.shown = index;
        view.revision = session.revision();
    }
    return &texture;
}

// Over the picture (at p0, `scale` screen pixels a texel): the scan line's (s, t) from edge
// to edge, the span's pixels so far as dots, each where its fragment record read, and the
// current pixel's texel in red. The last pixel drawn.
int samplesOnLine(const Timeline& t, const StepInfo& info, const ScanlineRecord& s, const Texture& texture, ImVec2 p0,
                  float scale, const std::set<std::string>& marks) {
    ImVec2 size(texture.columns * scale, texture.rows * scale);
    ImDrawList* d = ImGui::GetWindowDrawList();
    // Texture space (s, t) to the screen, wrapped into the picture (repeat shows the fraction).
    auto toScreen = [&](glm::vec2 st) {
        glm::vec2 f(repeatFraction(st.x), repeatFraction(st.y));
        return ImVec2(p0.x + f.x * size.x, p0.y + (1 - f.y) * size.y);
    };
    d->PushClipRect(p0, ImVec2(p0.x + size.x, p0.y + size.y), true);
    // Lt: from (sleft, tleft) to (sright, tright), drawn when it stays inside one copy
    // of the texture (a repeated texture's line crosses several: then only the dots).
    glm::vec2 stleft = s.left.vec2(s.layout, Slot::texcoord), stright = s.right.vec2(s.layout, Slot::texcoord);
    bool oneTile = std::floor(stleft.x) == std::floor(stright.x) && std::floor(stleft.y) == std::floor(stright.y);
    if (marking(marks, "st")) {  // a lesson points to (sleft, tleft) and (sright, tright), and the line between
        if (oneTile) markLine(d, toScreen(stleft), toScreen(stright));
        markCircle(d, toScreen(stleft), 7);
        markCircle(d, toScreen(stright), 7);
    }
    if (oneTile) d->AddLine(toScreen(stleft), toScreen(stright), IM_COL32(255, 220, 60, 200), 1.5f);
    int last = info.kind == StepKind::pixel && info.pixel >= 0 ? t.pixels()[std::size_t(info.pixel)].x : s.xleft - 1;
    // (A span's pixel records are consecutive, the current one last.)
    auto fragmentAt = [&](int x) { return t.side(info.pixel - (last - x)); };
    for (int x = s.xleft; x <= last; ++x)
        if (std::optional<FragmentRecord> f = fragmentAt(x)) d->AddCircleFilled(toScreen(f->vec2(Slot::texcoord)), 2.5f, IM_COL32(80, 220, 255, 255));
    std::optional<FragmentRecord> current = last >= s.xleft ? fragmentAt(last) : std::nullopt;
    if (current && current->texel.x >= 0) {
        glm::ivec2 texel(current->texel);
        ImVec2 a(p0.x + texel.x * scale, p0.y + (texture.rows - 1 - texel.y) * scale);
        d->AddRect(ImVec2(a.x - 2, a.y - 2), ImVec2(a.x + scale + 2, a.y + scale + 2), IM_COL32(255, 60, 60, 255), 0, 0, 2);
    }
    d->PopClipRect();
    return last;
}

}  // namespace

void texturePanel(Session& session, TextureView& view) {
    const Timeline& t = session.timeline();
    std::int64_t step = session.step();
    StepInfo info = step >= 0 ? t.at(step) : StepInfo{};
    const PolygonRecord* p = info.polygon >= 0 ? &t.polygons()[std::size_t(info.polygon)] : nullptr;
    const Texture* shown = shownTexture(session, view, p);
    if (!shown) {
        textWrapped("This scene has no textures. Open textured-cube or topic3-textures from the example scenes.");
        return;
    }
    const Texture& texture = *shown;
    // The picture, with the f-g plot beside or below it on a textured scan line.
    bool onLine = p && p->textured && info.scanline >= 0 && info.kind != StepKind::polygon;
    // The words under the picture (saying where the plot comes), and the controls' header
    // under them: the picture as large as leaves room for every line of the words, wrapped
    // at this width and font; off a scan line, the words in a column to its right where
    // that leaves it larger.
    const char* name = texture.name.c_str();
    const std::string caption =
        onLine ? printf("%s, %d x %d texels", name, texture.columns, texture.rows)
               : printf("%s, %d x %d texels; on a textured scan line: its samples, and the f-g plot", name, texture.columns,
                        texture.rows);
    ImVec2 avail = ImGui::GetContentRegionAvail();
    avail.y -= presentingLesson() ? 0.0f : ImGui::GetFrameHeightWithSpacing();
    const float columns = float(texture.columns), rows = float(texture.rows);
    float plot = -10.0f, scale = 0.01f;
    bool beside = false, inColumn = false;
    if (onLine) {
        // (a step under the picture and the plot, then the words)
        avail.y -= float(wrappedLineCount(caption, avail.x)) * ImGui::GetTextLineHeightWithSpacing() +
                   2 * ImGui::GetStyle().ItemSpacing.y + 1;
        plot = std::clamp(std::min(avail.x, avail.y) * 0.45f, 60.0f, 220.0f);
        beside = avail.x > avail.y;
        float room = beside ? avail.x - plot - 10 : avail.x;
        float roomY = beside ? avail.y : avail.y - plot - 10;
        scale = std::min(room / columns, roomY / rows);
    } else {
        const PictureFit fit = fitPicture(avail, columns, rows, {caption});
        scale = fit.scale, inColumn = fit.inColumn;
    }
    scale = std::max(scale, 0.01f);
    ImVec2 p0 = ImGui::GetCursorScreenPos(), size(texture.columns * scale, texture.rows * scale);
    ImGui::Image((ImTextureID)(intptr_t)view.texture.id(), size);
    notePicture(ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
    if (onLine) {
        const ScanlineRecord& s = t.scanlines()[std::size_t(info.scanline)];
        int last = samplesOnLine(t, info, s, texture, p0, scale, session.highlights);
        ImVec2 q0 = beside ? ImVec2(p0.x + size.x + 10, p0.y) : ImVec2(p0.x, p0.y + size.y + 10);
        fgPlot(ImGui::GetWindowDrawList(), q0, plot, s, *p, std::max(last, s.xleft), session.highlights);
        notePicture(q0, ImVec2(q0.x + plot, q0.y + plot));
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("dots: each pixel's (s, t) on this scan line so far; red: the texel read; line: (sleft, tleft) to (sright, tright)");
        // Under the picture and the plot, wherever the plot went.
        float bottom = beside ? std::max(size.y, plot) : size.y + 10 + plot;
        ImGui::SetCursorScreenPos(ImVec2(p0.x, p0.y + bottom + ImGui::GetStyle().ItemSpacing.y));
        ImGui::Dummy(ImVec2(1, 1));
    }
    if (inColumn) {
        ImGui::SameLine();
        ImGui::BeginGroup();
        textWrapped("%s", caption.c_str());
        ImGui::EndGroup();
    } else {
        textWrapped("%s", caption.c_str());
    }
    if (!presentingLesson() && ImGui::CollapsingHeader("stepping, filter, decal or modulate") && textureControls(session))
        session.changed();  // (presenting: the picture alone)
}

}  // namespace rs::gui
