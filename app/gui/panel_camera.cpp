// app/gui/panel_camera.cpp: the scene seen by an outside observer, with the lesson's
// camera in it: its eye, its u, v, n axes, the view volume setShape gives it, the lights
// and the objects (as wire frames). The notes' keys move the lesson camera live (Topic 5,
// myKeyboard): F and B slide along n, P and Q pitch, Y and Z yaw, R and S roll; the view
// matrix V, the notes' m[16], is shown as it changes.
//
// The observer is only a way of looking (glm's lookAt and perspective, drag to orbit,
// wheel to move in); the objects are where the vertex stage's records put them in the
// world; the lesson camera is core's Camera, moved by its own slide, pitch, yaw and roll.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include "app/gui/formulas.h"
#include "app/gui/panels.h"
#include "core/shadow/shadow_buffer.h"
#include "core/trace/span_values.h"

namespace rs::gui {

namespace {

// World points to the panel, through the observer's camera.
struct Observer {
    glm::mat4 viewProjection;
    ImVec2 p0, size;
    std::optional<ImVec2> at(glm::vec3 world) const {
        glm::vec4 c = viewProjection * glm::vec4(world, 1);
        if (c.w <= 1e-3f) return std::nullopt;  // behind the observer
        glm::vec2 ndc(c.x / c.w, c.y / c.w);
        return ImVec2(p0.x + (ndc.x * 0.5f + 0.5f) * size.x, p0.y + (0.5f - ndc.y * 0.5f) * size.y);
    }
    void line(ImDrawList* d, glm::vec3 a, glm::vec3 b, ImU32 color, float width = 1.0f) const {
        auto pa = at(a), pb = at(b);
        if (pa && pb) d->AddLine(*pa, *pb, color, width);
    }
    // A lesson's mark drawn along the line from a to b (noteMarkOver: where it shows).
    void noteLine(glm::vec3 a, glm::vec3 b) const {
        auto pa = at(a), pb = at(b);
        noteMarkOver(pa && pb ? std::vector<ImVec2>{*pa, *pb} : std::vector<ImVec2>{});
    }
    void text(ImDrawList* d, glm::vec3 p, ImU32 color, const char* s) const {
        if (auto q = at(p)) d->AddText(ImVec2(q->x + 4, q->y - ImGui::GetFontSize() - 2), color, s);
    }
    // A label centered a little past the screen point `p`, away from `from` along the line
    // between them (an axis's name beyond its tip, clear of the axis itself).
    void textBeyond(ImDrawList* d, ImVec2 from, ImVec2 p, ImU32 color, const char* s) const {
        float dx = p.x - from.x, dy = p.y - from.y, length = std::sqrt(dx * dx + dy * dy);
        if (length < 1e-3f) dx = 1, dy = 0, length = 1;
        ImVec2 size = ImGui::CalcTextSize(s);
        float away = 0.5f * std::sqrt(size.x * size.x + size.y * size.y) + 4;
        d->AddText(ImVec2(p.x + dx / length * away - size.x / 2, p.y + dy / length * away - size.y / 2), color, s);
    }
};

// The scene's middle and size: its vertices, where the vertex stage put them in the
// world, and the lesson camera's eye.
void sceneBounds(const Timeline& t, const Camera& cam, glm::vec3& center, float& radius) {
    glm::vec3 lo = cam.eye(), hi = cam.eye();
    for (const VertexRecord& v : t.vertices())
        if (v.object >= 0) {
            lo = glm::min(lo, v.world);
            hi = glm::max(hi, v.world);
        }
    center = (lo + hi) * 0.5f;
    radius = std::max(glm::length(hi - lo) * 0.5f, 1.0f);
}

// The objects as wire frames: each face's edges between its corners' recorded world
// positions (an object's records are its vertices in order, from its vertex 0 on).
void objects(ImDrawList* d, const Observer& o, const Scene& s, const Timeline& t) {
    const std::vector<VertexRecord>& records = t.vertices();
    std::vector<int> first(s.objects.size(), -1);
    for (int i = 0; i < int(records.size()); ++i)
        if (records[i].object >= 0 && records[i].object < int(first.size()) && records[i].vertex == 0)
            first[records[i].object] = i;
    for (std::size_t k = 0; k < s.objects.size(); ++k) {
        const Object& object = s.objects[k];
        int n = int(object.mesh.positions.size());
        if (first[k] < 0 || first[k] + n > int(records.size())) continue;
        const VertexRecord* world = &records[first[k]];
        glm::vec3 c = s.materials[object.material].diffuse * 0.8f + 0.2f;
        ImU32 color = ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 0.55f));
        for (const auto& face : object.mesh.faces)
            for (std::size_t i = 0; i < face.size(); ++i)
                o.line(d, world[face[i]].world, world[face[(i + 1) % face.size()]].world, color);
    }
}

// The lesson camera: eye, u v n (red, green, blue) and the view volume out to `reach`.
// A camera's view volume: its near and far rectangles (the far one no further than reach)
// and the edges from its eye; gives back the near plane's top right corner (for a label).
glm::vec3 viewVolume(ImDrawList* d, const Observer& o, const Camera& cam, float reach, ImU32 volume, ImU32 edges) {
    glm::vec3 e = cam.eye();
    float far = std::min(cam.farDist(), reach);
    float t = std::tan(glm::radians(cam.viewAngle()) * 0.5f);
    auto corner = [&](float dist, float sx, float sy) {
        return e - cam.n() * dist + cam.u() * (sx * dist * t * cam.aspect()) + cam.v() * (sy * dist * t);
    };
    for (float dist : {cam.nearDist(), far}) {
        o.line(d, corner(dist, -1, -1), corner(dist, 1, -1), volume);
        o.line(d, corner(dist, 1, -1), corner(dist, 1, 1), volume);
        o.line(d, corner(dist, 1, 1), corner(dist, -1, 1), volume);
        o.line(d, corner(dist, -1, 1), corner(dist, -1, -1), volume);
    }
    for (float sx : {-1.0f, 1.0f})
        for (float sy : {-1.0f, 1.0f}) o.line(d, e, corner(far, sx, sy), edges);
    return corner(cam.nearDist(), 1, 1);
}

void lessonCamera(ImDrawList* d, const Observer& o, const Camera& cam, float axis, float reach,
                  const std::set<std::string>& marks) {
    glm::vec3 e = cam.eye();
    viewVolume(d, o, cam, reach, IM_COL32(255, 255, 255, 150), IM_COL32(255, 255, 255, 90));
    const struct { glm::vec3 dir; ImU32 color; const char* name; } axes[] = {
        {cam.u(), IM_COL32(255, 80, 80, 255), "u"},
        {cam.v(), IM_COL32(80, 255, 80, 255), "v"},
        {cam.n(), IM_COL32(90, 140, 255, 255), "n"}};
    std::optional<ImVec2> eye = o.at(e);
    ImVec2 away(0, 0);  // the axes' mean screen direction: "eye" goes the other way
    for (const auto& a : axes) {
        if (marking(marks, a.name)) {  // a lesson points to it
            o.line(d, e, e + a.dir * axis, kHighlight, 9.0f);
            o.noteLine(e, e + a.dir * axis);
        }
        o.line(d, e, e + a.dir * axis, a.color, 3.0f);
        std::optional<ImVec2> tip = o.at(e + a.dir * axis);
        if (eye && tip) {
            o.textBeyond(d, *eye, *tip, a.color, a.name);
            float dx = tip->x - eye->x, dy = tip->y - eye->y, l = std::max(std::sqrt(dx * dx + dy * dy), 1e-3f);
            away.x -= dx / l, away.y -= dy / l;
        }
    }
    if (eye) {
        d->AddCircleFilled(*eye, 4, IM_COL32(255, 255, 255, 255));
        o.textBeyond(d, ImVec2(eye->x - away.x, eye->y - away.y), *eye, IM_COL32(255, 255, 255, 255), "eye");
    }
}

// The shadow buffer's light camera (Topic 4): its view volume in yellow, from the light
// to its far plane (or as far as the scene reaches), next to the eye's; and in the eye
// pass, the ray from the light through the current pixel's point P.
void lightCameraVolume(ImDrawList* d, const Observer& o, const Session& session, float reach) {
    const Scene& stage = session.stageScene();
    if (!usesShadowBuffer(stage)) return;
    Camera cam = lightCamera(stage);
    glm::vec3 e = cam.eye();
    glm::vec3 label = viewVolume(d, o, cam, reach, IM_COL32(255, 220, 60, 130), IM_COL32(255, 220, 60, 70));
    o.text(d, label, IM_COL32(255, 220, 60, 255), "light camera");
    // The ray from the light through P (the point of the current eye-pass pixel, as its
    // fragment record keeps it).
    const Timeline& tl = session.timeline();
    if (session.step() < 0) return;
    StepInfo info = tl.at(session.step());
    if (info.kind != StepKind::pixel || info.pixel < 0 || info.polygon < 0) return;
    const PolygonRecord& p = tl.polygons()[std::size_t(info.polygon)];
    if (!p.shadowTested) return;
    const std::optional<FragmentRecord> fragmentKept = tl.side(info.pixel);
    const FragmentRecord* fragment = orNull(fragmentKept);
    if (!fragment || !(fragment->shadow & kShadowLocated)) return;
    glm::vec3 P = fragment->lightWorld;
    bool shadowed = tl.pixels()[std::size_t(info.pixel)].flags & kPixelShadowed;
    ImU32 ray = shadowed ? IM_COL32(255, 140, 40, 255) : IM_COL32(80, 230, 120, 255);
    o.line(d, e, P, ray, 2.0f);
    if (auto q = o.at(P)) d->AddCircleFilled(*q, 4, ray);
    o.text(d, P, ray, shadowed ? "P (in shadow)" : "P (lit)");
}

void lights(ImDrawList* d, const Observer& o, const Scene& s, glm::vec3 center, float radius) {
    ImU32 yellow = IM_COL32(255, 230, 60, 255);
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
        glm::vec4 p = s.lights[i].position;
        char name[32];
        std::snprintf(name, sizeof name, "light %zu", i);
        if (p.w != 0) {
            glm::vec3 at = glm::vec3(p) / p.w;
            if (auto q = o.at(at)) d->AddCircleFilled(*q, 6, yellow);
            o.text(d, at, yellow, name);
        } else {  // a direction towards the light: an arrow coming from it
            glm::vec3 from = center + glm::normalize(glm::vec3(p)) * radius * 1.2f;
            o.line(d, from, center + glm::normalize(glm::vec3(p)) * radius * 0.6f, yellow, 2.0f);
            o.text(d, from, yellow, name);
        }
    }
}

// The notes' myKeyboard, case for case: the key, its code line, and the move.
struct KeyMove {
    int key;
    const char* code;
    void (*move)(Camera&);
};
const KeyMove kKeyMoves[] = {
    {GLFW_KEY_F, "case 'F': cam.slide(0, 0, 0.2);", [](Camera& c) { c.slide(0, 0, 0.2f); }},
    {GLFW_KEY_B, "case 'B': cam.slide(0, 0, -0.2);", [](Camera& c) { c.slide(0, 0, -0.2f); }},
    {GLFW_KEY_P, "case 'P': cam.pitch(-1.0);", [](Camera& c) { c.pitch(-1.0f); }},
    {GLFW_KEY_Q, "case 'Q': cam.pitch(1.0);", [](Camera& c) { c.pitch(1.0f); }},
    {GLFW_KEY_Y, "case 'Y': cam.yaw(1.0);", [](Camera& c) { c.yaw(1.0f); }},
    {GLFW_KEY_Z, "case 'Z': cam.yaw(-1.0);", [](Camera& c) { c.yaw(-1.0f); }},
    {GLFW_KEY_R, "case 'R': cam.roll(1.0);", [](Camera& c) { c.roll(1.0f); }},
    {GLFW_KEY_S, "case 'S': cam.roll(-1.0);", [](Camera& c) { c.roll(-1.0f); }}};

// The camera's eye and axes, one a line, and the view matrix V, the notes' m[16] laid
// out as the matrix it is.
void viewMatrix(const Camera& cam) {
    std::array<float, 16> m = cam.modelViewArray();
    // One line when it fits, else two, else a line for each (a name stays with its value).
    std::string line = "eye " + format(cam.eye(), 3) + "  u " + format(cam.u(), 3) + "  v " + format(cam.v(), 3) + "  n " +
                       format(cam.n(), 3);
    std::string first = "eye " + format(cam.eye(), 3) + "  u " + format(cam.u(), 3);
    std::string second = "  v " + format(cam.v(), 3) + "  n " + format(cam.n(), 3);
    float room = ImGui::GetContentRegionAvail().x;
    if (ImGui::CalcTextSize(line.c_str()).x <= room) {
        ImGui::TextUnformatted(line.c_str());
    } else if (ImGui::CalcTextSize(first.c_str()).x <= room && ImGui::CalcTextSize(second.c_str()).x <= room) {
        ImGui::TextUnformatted(first.c_str());
        ImGui::TextUnformatted(("   " + second.substr(1)).c_str());
    } else {
        formulaText({"eye " + format(cam.eye(), 3), "u   " + format(cam.u(), 3), "v   " + format(cam.v(), 3),
                     "n   " + format(cam.n(), 3)});
    }
    // Three decimals whatever the font (the values decide, not the room: the panel scrolls).
    if (ImGui::BeginTable("V", 5, ImGuiTableFlags_SizingFixedFit)) {
        for (int row = 0; row < 4; ++row) {
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(row == 1 ? "V =" : "");
            for (int col = 0; col < 4; ++col) {
                ImGui::TableNextColumn();
                char cell[32];
                std::snprintf(cell, sizeof cell, "%7.3f", m[col * 4 + row]);
                ImGui::TextUnformatted(noNegativeZero(cell).c_str());
            }
        }
        ImGui::EndTable();
    }
}

// How far u, v, n are from orthonormal: each length and each pair's dot product, which
// re-orthonormalizing keeps at 1 and 0 to float's precision and the notes' code lets drift.
void drift(Session& session, const Camera& cam) {
    Camera::Drift drift = cam.drift();  // (core's)
    char line[200];
    std::snprintf(line, sizeof line, "|u| = %.6f  |v| = %.6f  |n| = %.6f  u.v = %.1e  v.n = %.1e  n.u = %.1e", drift.lengths[0],
                  drift.lengths[1], drift.lengths[2], drift.dots[0], drift.dots[1], drift.dots[2]);
    ImVec4 color = drift.worst > 1e-3f ? ImVec4(1, 0.45f, 0.45f, 1) : ImGui::GetStyleColorVec4(ImGuiCol_Text);
    ImGui::PushStyleColor(ImGuiCol_Text, color);
    textWrapped("%s%s", line, cam.keepOrthonormal ? "" : "  (not re-orthonormalized: drifting)");
    ImGui::PopStyleColor();
    if (ImGui::SmallButton("roll x 100000")) {
        rollMany(session.scene().camera, 100000);
        session.changed();
    }
    tip("The notes' R key a hundred thousand times: roll(1.0) each, in float");
}

// The code line of the last key pressed, lit for two seconds, so a student sees what F did.
void keyLine(const CameraView& view) {
    if (view.keyLine.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        textWrapped("keys F B P Q Y Z R S move the lesson camera, as the notes' myKeyboard does");
        ImGui::PopStyleColor();
        return;
    }
    bool lit = ImGui::GetTime() < view.keyLineUntil;
    ImGui::TextColored(lit ? ImVec4(1, 0.86f, 0.24f, 1) : ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled), "%s",
                       view.keyLine.c_str());
}

// In the vertex stage, the vertex being transformed, where it is in the world, joined
// to the eye it is seen from.
void currentVertex(ImDrawList* d, const Observer& o, const Session& session) {
    if (session.step() < 0) return;
    StepInfo info = session.timeline().at(session.step());
    if (info.vertex < 0) return;
    const VertexRecord& v = session.timeline().vertices()[info.vertex];
    if (v.object < 0) return;
    o.line(d, session.stageScene().camera.eye(), v.world, IM_COL32(255, 255, 255, 120));
    if (auto q = o.at(v.world)) d->AddCircle(*q, 6, IM_COL32(255, 255, 255, 255), 0, 2);
}

// In the projection stage (Topic 4), the current face's rays: from the light S through
// each vertex V so far on to where it hits the plane, V'; once the face is done, F' itself.
void projectionRays(ImDrawList* d, const Observer& o, const Session& session) {
    if (session.step() < 0) return;
    const Timeline& t = session.timeline();
    StepInfo info = t.at(session.step());
    if (info.projection < 0) return;
    const std::vector<ProjectionRecord>& all = t.projections();
    int first = info.projection;  // the current face's first record
    while (first > 0 && !all[std::size_t(first - 1)].face) --first;
    const ImU32 ray = IM_COL32(255, 220, 60, 200), hit = IM_COL32(255, 140, 40, 255), none = IM_COL32(255, 80, 80, 255);
    const std::set<std::string>& marks = session.highlights;
    for (int k = first; k <= info.projection; ++k) {
        const ProjectionRecord& r = all[std::size_t(k)];
        if (r.face) {
            const Scene& stage = session.stageScene();
            if (r.shadowObject < 0 || r.shadowObject >= int(stage.objects.size())) continue;
            const Mesh& mesh = stage.objects[std::size_t(r.shadowObject)].mesh;
            const std::vector<int>& face = mesh.faces[std::size_t(r.shadowFace)];
            const bool marked = marking(marks, "F'");  // a lesson points to it: a wide band under its edges
            std::vector<ImVec2> corners;
            for (std::size_t i = 0; i < face.size(); ++i) {
                const glm::vec3 a = mesh.positions[std::size_t(face[i])], b = mesh.positions[std::size_t(face[(i + 1) % face.size()])];
                if (marked) o.line(d, a, b, kHighlight, 9.0f);
                o.line(d, a, b, hit, 2.5f);
                if (auto q = o.at(a)) corners.push_back(*q);
            }
            if (marked) noteMarkOver(corners);
            continue;
        }
        bool lands = r.outcome == ProjectionOutcome::hit || r.outcome == ProjectionOutcome::made;
        o.line(d, r.S, r.V, ray, k == info.projection ? 2.0f : 1.0f);
        if (lands) {
            o.line(d, r.V, r.Vp, hit, k == info.projection ? 2.0f : 1.0f);
            if (auto q = o.at(r.Vp)) d->AddCircleFilled(*q, k == info.projection ? 5.0f : 3.0f, hit);
        }
        if (auto q = o.at(r.V)) d->AddCircle(*q, k == info.projection ? 6.0f : 4.0f, lands ? ray : none, 0, 2);
        if (k == info.projection) {
            if (auto q = o.at(r.V); q && marking(marks, "V")) markCircle(d, *q, 11);
            if (auto q = o.at(r.Vp); q && lands && marking(marks, "V'")) markCircle(d, *q, 11);
            o.text(d, r.V, ray, "V");
            if (lands) o.text(d, r.Vp, hit, "V'");
        }
    }
    if (auto q = o.at(all[std::size_t(info.projection)].S)) d->AddText(ImVec2(q->x + 6, q->y + 2), ray, "S");
}

// The observer orbiting the scene's middle: dragging turns it, the wheel moves it in.
// Call just after the canvas's InvisibleButton.
Observer orbit(CameraView& view, glm::vec3 center, float radius, ImVec2 p0, ImVec2 size) {
    ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
        view.yaw -= io.MouseDelta.x * 0.4f;
        view.pitch = std::clamp(view.pitch + io.MouseDelta.y * 0.4f, -85.0f, 85.0f);
    }
    if (view.distance <= 0) view.distance = radius * 2.6f;
    if (ImGui::IsItemHovered() && io.MouseWheel != 0)
        view.distance = std::clamp(view.distance * std::pow(0.9f, io.MouseWheel), radius * 0.3f, radius * 20);
    float yaw = glm::radians(view.yaw), pitch = glm::radians(view.pitch);
    glm::vec3 from = center + view.distance * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                                                        std::cos(pitch) * std::cos(yaw));
    return Observer{glm::perspective(glm::radians(45.0f), size.x / size.y, 0.05f, view.distance * 10) *
                        glm::lookAt(from, center, glm::vec3(0, 1, 0)),
                    p0, size};
}

void cameraNumbers(Session& session, const Camera& camera, CameraView& view) {
    const float top = ImGui::GetCursorPosY();
    // A step about the drift (its highlight "drift") has it first, framed, just under the
    // view, where the room sees it at a lecture hall's font; else it follows V.
    if (marking(session.highlights, "drift")) {
        ImGui::BeginGroup();
        drift(session, camera);
        ImGui::EndGroup();
        markRect(ImGui::GetWindowDrawList(), ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
        viewMatrix(camera);
    } else {
        viewMatrix(camera);
        drift(session, camera);
    }
    keyLine(view);
    if (ImGui::SmallButton("reset view")) {
        view.yaw = CameraView{}.yaw;
        view.pitch = CameraView{}.pitch;
        view.distance = 0;
    }
    tip("Look at the whole scene and the lesson camera again, from where the view started");
    view.numbersHeight = ImGui::GetCursorPosY() - top;
}

}  // namespace

void cameraPanel(Session& session, CameraView& view) {
    const Scene& s = session.scene();
    // A new scene is framed anew: the observer back at its first orbit and distance.
    if (view.framed != session.path()) {
        view.yaw = CameraView{}.yaw;
        view.pitch = CameraView{}.pitch;
        view.distance = 0;
        view.framed = session.path();
    }
    // The 3-D view first, then the numbers under it: eye, u, v, n, the matrix V, the drift,
    // the last key (the drift first where the step is about it). The view leaves room for
    // all of them, as tall as they were last frame (before that, twelve lines), but takes at
    // least 68% of the panel's height (presenting, where the panel is short, half of it).
    ImVec2 size = ImGui::GetContentRegionAvail();
    const float numbers = view.numbersHeight > 0 ? view.numbersHeight : 12 * ImGui::GetTextLineHeightWithSpacing();
    size.y = std::max(size.y - numbers, size.y * (presentingLesson() ? 0.5f : 0.68f));
    if (size.x < 8 || size.y < 8) return cameraNumbers(session, s.camera, view);
    ImVec2 p0 = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("observer", size);
    notePicture(ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
    glm::vec3 center;
    float radius;
    sceneBounds(session.timeline(), s.camera, center, radius);
    Observer o = orbit(view, center, radius, p0, size);
    ImDrawList* d = ImGui::GetWindowDrawList();
    d->PushClipRect(p0, ImVec2(p0.x + size.x, p0.y + size.y), true);
    d->AddRectFilled(p0, ImVec2(p0.x + size.x, p0.y + size.y), IM_COL32(25, 28, 36, 255));
    objects(d, o, session.stageScene(), session.timeline());
    lights(d, o, s, center, radius);
    lessonCamera(d, o, s.camera, radius * 0.4f, glm::length(s.camera.eye() - center) * 1.3f, session.highlights);
    currentVertex(d, o, session);
    projectionRays(d, o, session);
    lightCameraVolume(d, o, session, radius * 2.5f);
    float wrap = size.x - 12;
    if (s.objects.empty())
        d->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(p0.x + 6, p0.y + 4), IM_COL32(200, 200, 200, 255),
                   "this scene's polygons are in screen coordinates: the camera does not see them", nullptr, wrap);
    d->PopClipRect();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("drag: orbit the scene; mouse wheel: come nearer");
    cameraNumbers(session, s.camera, view);
}

void rollMany(Camera& camera, int times) {
    for (int k = 0; k < times; ++k) camera.roll(1.0f);
}

void cameraKeys(const KeyPresses& keys, Session& session, CameraView& view) {
    if (ImGui::GetIO().WantTextInput) return;
    Camera& cam = session.scene().camera;
    for (const KeyMove& m : kKeyMoves)
        for (int n = presses(keys, m.key); n > 0; --n) {
            m.move(cam);
            session.changed();
            view.keyLine = m.code;
            view.keyLineUntil = ImGui::GetTime() + 2.0;
        }
}

}  // namespace rs::gui
