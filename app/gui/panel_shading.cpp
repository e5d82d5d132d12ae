// app/gui/panel_shading.cpp: Topic 1's shading-model view, one point P on a surface.
//
// A cross-section through P: the surface, its normal m, s towards the light, v towards the
// eye, r (s mirrored about m) and Blinn's h, drawn as arrows with their angles; the Phong
// lobe max(0, cos)^f about r as a polar curve; and the sum as bars per channel, ambient,
// diffuse and specular, with the nine coefficients and the light's nine intensities
// editable. Every number comes from core's shade() (core/shading/shading.h), in the
// textbook convention (the notes' model, with a local viewer).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/gui/panels.h"
#include "core/shading/shading.h"

namespace rs::gui {

namespace {

// The point P and the eye and light around it, in P's plane of incidence (x along the
// surface, y along m); the eye at the origin of eye space, as shade() wants it.
Shading shadeAt(const ShadingView& view) {
    glm::vec3 e(std::sin(glm::radians(view.eyeAngle)), std::cos(glm::radians(view.eyeAngle)), 0);
    glm::vec3 l(std::sin(glm::radians(view.lightAngle)), std::cos(glm::radians(view.lightAngle)), 0);
    glm::vec3 P = -5.0f * e;  // the eye 5 units from P, along e
    Light light = view.light;
    light.position = glm::vec4(P + 5.0f * l, 1);
    Material m = view.material;
    m.shininess = view.f;
    return shade(Convention::textbook, P, glm::vec3(0, 1, 0), m, &light, 1, glm::vec3(0));
}

float degrees(glm::vec3 a, glm::vec3 b) {
    float la = glm::length(a), lb = glm::length(b);
    return la > 0 && lb > 0 ? glm::degrees(std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0f, 1.0f))) : 0.0f;
}

// The terms at the picked pixel, as core's explanation keeps them: the pixel's own (Phong
// shading) or its face's first corner's (flat and Gouraud shade the corners); null if the
// pixel shows no lit object. `where` says which, `f` gets the material's shininess.
// (The scene's convention says what its terms hold: in opengl's, r is Blinn's h with the
// non-local viewer, and phong is m.h.)
const Shading* pickedTerms(const Session& session, std::string& where, float& f) {
    const auto& e = session.picked();
    if (!e || e->winner < 0) return nullptr;
    const Fragment& w = e->fragments[std::size_t(e->winner)];
    const Scene& scene = session.finalScene();
    if (w.polygon.object < 0 || w.polygon.object >= int(scene.objects.size())) return nullptr;
    int material = scene.objects[std::size_t(w.polygon.object)].material;
    if (material < 0 || material >= int(scene.materials.size())) return nullptr;
    f = scene.materials[std::size_t(material)].shininess;
    const Shading* sh = nullptr;
    if (e->pixelShaded) {
        sh = &e->shading;
        where = "P at pixel (" + std::to_string(e->x) + ", " + std::to_string(e->windowY) + "), Phong shading: its own terms";
    } else if (!e->corners.empty()) {
        sh = &e->corners[0].shading;
        where = "pixel (" + std::to_string(e->x) + ", " + std::to_string(e->windowY) + ") is " +
                (scene.shading == ShadingMode::flat ? "flat" : "Gouraud") + " shaded: P is its face's first corner";
    }
    return sh && sh->lightCount > 0 ? sh : nullptr;
}

void arrow(ImDrawList* d, ImVec2 from, glm::vec3 dir, float length, ImU32 c, const char* label,
           const std::set<std::string>& marks) {
    if (glm::length(glm::vec2(dir)) < 1e-3f) return;  // seen end on
    ImVec2 to(from.x + dir.x * length, from.y - dir.y * length);
    if (marking(marks, label)) markLine(d, from, to);  // a lesson points to it
    d->AddLine(from, to, c, 2.5f);
    glm::vec2 back = glm::normalize(glm::vec2(-dir.x, dir.y)) * 9.0f;
    glm::vec2 side(-back.y * 0.5f, back.x * 0.5f);
    d->AddTriangleFilled(to, ImVec2(to.x + back.x + side.x, to.y + back.y + side.y), ImVec2(to.x + back.x - side.x, to.y + back.y - side.y), c);
    d->AddText(ImVec2(to.x + 4, to.y - ImGui::GetFontSize()), c, label);
}

// The plane the cross-section draws: m up, and across it s's part along the surface (else
// v's); a vector out of that plane is drawn shorter, as seen from the side. A free point's
// plane is the picture's own.
struct DrawnPlane {
    glm::vec3 X{1, 0, 0}, Y{0, 1, 0};
    glm::vec3 in(glm::vec3 w) const { return glm::vec3(glm::dot(w, X), glm::dot(w, Y), 0); }
};
DrawnPlane drawnPlane(const LightTerms& t, bool picked) {
    DrawnPlane p;
    if (!picked) return p;
    p.Y = glm::length(t.m) > 0 ? glm::normalize(t.m) : glm::vec3(0, 1, 0);
    for (glm::vec3 w : {t.s, t.v}) {
        glm::vec3 across = w - glm::dot(w, p.Y) * p.Y;
        if (glm::length(across) > 1e-3f) {
            p.X = glm::normalize(across);
            break;
        }
    }
    return p;
}

// The controls: where the light and eye are, and f (a picked pixel has the scene's own).
void pointControls(ShadingView& view, bool picked, float f) {
    if (picked) {
        ImGui::Text("f = %.0f, the material's shininess", f);
        return;
    }
    ImGui::SetNextItemWidth(widthLeavingRoomFor("light angle"));
    ImGui::SliderFloat("light angle", &view.lightAngle, -89, 89, "%.0f deg");
    tip("The light's direction from P, measured from the normal m");
    ImGui::SetNextItemWidth(widthLeavingRoomFor("eye angle"));
    ImGui::SliderFloat("eye angle", &view.eyeAngle, -89, 89, "%.0f deg");
    ImGui::SetNextItemWidth(widthLeavingRoomFor("f"));
    ImGui::SliderFloat("f", &view.f, 1, 200, "%.0f", ImGuiSliderFlags_Logarithmic);
    tip("The specular exponent: large f, a small sharp highlight (the notes: between 1 and 200)");
}

// The readout, wrapped between values, never inside a number (formulaText).
void readout(const LightTerms& t, bool blinnsScene) {
    char text[320];
    if (blinnsScene)
        std::snprintf(text, sizeof text, "s.m = cos %.1f = %.3f (Lambert), m.h = cos %.1f = %.3f, (m.h)^f = %.4f "
                      "(OpenGL: Blinn's h with the non-local viewer, v = (0, 0, 1))", degrees(t.s, t.m), t.lambert,
                      degrees(t.r, t.m), t.phong, t.phongf);
    else
        std::snprintf(text, sizeof text, "s.m = cos %.1f = %.3f (Lambert), r.v = cos %.1f = %.3f, (r.v)^f = %.4f; "
                      "h is %.1f deg from m (Blinn's m.h = %.3f)", degrees(t.s, t.m), t.lambert, degrees(t.r, t.v), t.phong,
                      t.phongf, degrees(t.h, t.m), t.blinn);
    ImGui::BeginGroup();
    formulaText({text});
    ImGui::EndGroup();
}

// The cross-section through P: the surface, the arrows m, s, v, r and h, and the lobe: at
// each direction u above the surface, max(0, u.r)^f, drawn as a radius (the textbook's r; a
// scene in OpenGL's convention has no r, only h).
void crossSection(const LightTerms& t, const DrawnPlane& plane, float f, bool blinnsScene,
                  const std::set<std::string>& marks) {
    float line = ImGui::GetTextLineHeightWithSpacing();
    ImVec2 avail = ImGui::GetContentRegionAvail();
    // (The canvas takes 62% of the width, as tall as the panel allows under it six lines of
    // coefficients; the cross-section keeps its shape, `side` wide.)
    // Presenting, the canvas takes the panel's height (the coefficients scroll under it).
    float cw = std::max(avail.x * 0.62f, 6 * line);
    float ch = std::clamp(avail.y - (presentingLesson() ? 1 : 6) * line, 4 * line, cw * 0.75f);
    float side = std::min(cw, ch / 0.6f);
    ImVec2 p0 = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("model", ImVec2(cw, ch));
    notePicture(ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
    ImDrawList* d = ImGui::GetWindowDrawList();
    ImVec2 P(p0.x + cw / 2, p0.y + ch - side * 0.05f);
    float L = side * 0.4f;
    d->AddLine(ImVec2(P.x - side / 2 + 4, P.y), ImVec2(P.x + side / 2 - 4, P.y), IM_COL32(160, 160, 170, 255), 3);
    glm::vec3 r = glm::length(plane.in(t.r)) > 0 ? glm::normalize(plane.in(t.r)) : glm::vec3(0, 1, 0);
    std::vector<ImVec2> lobe;
    for (int k = 0; k <= 90 && !blinnsScene; ++k) {
        float a = glm::radians(-90.0f + 2.0f * k);
        glm::vec3 u(std::sin(a), std::cos(a), 0);
        float rho = std::pow(std::max(0.0f, glm::dot(u, r)), f) * L * 0.9f;
        lobe.push_back(ImVec2(P.x + u.x * rho, P.y - u.y * rho));
    }
    if (!lobe.empty() && marking(marks, "phong")) {
        d->AddPolyline(lobe.data(), int(lobe.size()), kHighlight, 0, 6.0f);
        noteMarkOver(lobe);
    }
    if (!lobe.empty()) d->AddPolyline(lobe.data(), int(lobe.size()), IM_COL32(255, 140, 200, 200), 0, 1.5f);
    arrow(d, P, plane.in(t.m), L, IM_COL32(230, 230, 230, 255), "m", marks);
    arrow(d, P, plane.in(t.s), L, IM_COL32(255, 220, 60, 255), "s", marks);
    arrow(d, P, plane.in(t.v), L, IM_COL32(120, 200, 255, 255), "v", marks);
    if (!blinnsScene) arrow(d, P, plane.in(t.r), L * 0.8f, IM_COL32(255, 140, 200, 255), "r", marks);
    arrow(d, P, plane.in(blinnsScene ? t.r : t.h), L * 0.6f, IM_COL32(120, 230, 140, 255), "h", marks);
    d->AddCircleFilled(P, 4, IM_COL32(255, 255, 255, 255));
    d->AddText(ImVec2(P.x + 6, P.y + 2), IM_COL32(255, 255, 255, 255), "P");
}

// The sum as bars, per channel: ambient, diffuse, specular stacked, 1.0 the full bar.
void channelBars(const LightTerms& t, const Shading& sh) {
    float line = ImGui::GetTextLineHeightWithSpacing();
    ImDrawList* d = ImGui::GetWindowDrawList();
    ImGui::BeginGroup();
    const char* names[3] = {"R", "G", "B"};
    for (int c = 0; c < 3; ++c) {
        ImVec2 q = ImGui::GetCursorScreenPos();
        float w = std::max(ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize("R 0.00").x - 2 * ImGui::GetStyle().ItemSpacing.x, 3 * line);
        float a = t.ambient[c], df = t.diffuse[c], sp = t.specular[c];
        d->AddRectFilled(ImVec2(q.x, q.y + 2), ImVec2(q.x + w * std::min(a, 1.0f), q.y + line - 2), IM_COL32(90, 90, 140, 255));
        d->AddRectFilled(ImVec2(q.x + w * std::min(a, 1.0f), q.y + 2), ImVec2(q.x + w * std::min(a + df, 1.0f), q.y + line - 2),
                         IM_COL32(220, 180, 60, 255));
        d->AddRectFilled(ImVec2(q.x + w * std::min(a + df, 1.0f), q.y + 2), ImVec2(q.x + w * std::min(a + df + sp, 1.0f), q.y + line - 2),
                         IM_COL32(255, 255, 255, 255));
        d->AddRect(ImVec2(q.x, q.y + 2), ImVec2(q.x + w, q.y + line - 2), IM_COL32(120, 120, 130, 255));
        ImGui::Dummy(ImVec2(w, line));
        ImGui::SameLine();
        ImGui::Text("%s %.2f", names[c], sh.color[c]);
    }
    ImGui::TextDisabled("ambient, diffuse, specular");
    ImGui::EndGroup();
}

// The nine coefficients and the light's nine intensities: a picked pixel's products, as
// core found them from the scene's own material and light; a free point's, editable.
void coefficients(Session& session, ShadingView& view, const LightTerms& t, const Shading& sh, bool picked, float f) {
    if (picked) {
        formulaText({"Ia*rho_a = " + format(t.ambient, 3), "Id*rho_d*lambert = " + format(t.diffuse, 3),
                     "Isp*rho_s*phong^f = " + format(t.specular, 3) + " (f = " + std::to_string(int(std::lround(f))) + ")",
                     "I = " + format(sh.sum, 3) + " (all lights), clamped: " + format(sh.color, 3)},
                    &session.highlights);
        return;
    }
    ImGui::ColorEdit3("rho_a", &view.material.ambient.x, ImGuiColorEditFlags_Float);
    ImGui::ColorEdit3("rho_d", &view.material.diffuse.x, ImGuiColorEditFlags_Float);
    ImGui::ColorEdit3("rho_s", &view.material.specular.x, ImGuiColorEditFlags_Float);
    ImGui::ColorEdit3("Ia", &view.light.ambient.x, ImGuiColorEditFlags_Float);
    ImGui::ColorEdit3("Id", &view.light.diffuse.x, ImGuiColorEditFlags_Float);
    ImGui::ColorEdit3("Isp", &view.light.specular.x, ImGuiColorEditFlags_Float);
    textWrapped("I = Ia rho_a + Id rho_d lambert + Isp rho_s phong^f = (%.3f, %.3f, %.3f), each channel clamped to 1",
                sh.color.r, sh.color.g, sh.color.b);
}

}  // namespace

void shadingPanel(Session& session, ShadingView& view) {
    if (session.pickRevision() != view.pickSeen) view.pickSeen = session.pickRevision(), view.fromPixel = true;
    std::string where;
    float pickedF = view.f;
    const Shading* picked = view.fromPixel ? pickedTerms(session, where, pickedF) : nullptr;
    Shading sh = picked ? *picked : shadeAt(view);
    const LightTerms& t = sh.lights[0];
    float f = picked ? pickedF : view.f;
    bool blinnsScene = picked && session.finalScene().convention == Convention::opengl;  // t.r is h, phong is m.h
    if (picked) {
        textWrapped("%s (light 0; click another pixel, or)", where.c_str());
        sameLineIfFits(buttonWidth("free point"));
        if (ImGui::SmallButton("free point")) view.fromPixel = false;
        tip("Leave the picked pixel: place the light and the eye around P yourself");
    }
    const std::set<std::string>& marks = session.highlights;
    pointControls(view, picked, f);
    if (marking(marks, "f")) markRect(ImGui::GetWindowDrawList(), ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), 2);
    readout(t, blinnsScene);
    if (marking(marks, "lambert")) markRect(ImGui::GetWindowDrawList(), ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), 2);
    crossSection(t, drawnPlane(t, picked != nullptr), f, blinnsScene, marks);
    ImGui::SameLine();
    channelBars(t, sh);
    coefficients(session, view, t, sh, picked != nullptr, f);
}

}  // namespace rs::gui
