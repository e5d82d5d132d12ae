// app/gui/panel_scene.cpp: open a scene; shading, convention, lights and materials as
// sliders; the error line of a scene that failed; the lecture-hall comfort settings.
// Every edit marks the session changed, and the next frame re-records the timeline.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "app/gui/panels.h"
#include "core/io/scene_json.h"

namespace rs::gui {

void tip(const char* text) {
    if (!ImGui::IsItemHovered()) return;
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28);  // about 50 characters a line
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
}

std::string shownPath(const std::string& path) {
    std::error_code ec;
    std::string r = std::filesystem::proximate(path, ec).string();
    return ec || r.empty() || r.rfind("..", 0) == 0 ? path : r;
}

namespace {

// The error of the last scene that failed to load, in red, until dismissed.
void errorBox(Session& session) {
    if (session.error().empty()) return;
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    textWrapped("Error: %s", session.error().c_str());
    ImGui::PopStyleColor();
    ImGui::TextDisabled("The scene that was open stays open.");
    if (ImGui::SmallButton("Dismiss")) session.clearError();
    ImGui::Separator();
}

// The example scenes of assets/scenes and its folders (failures/), sorted, each labelled
// with its file and the first words of its description ("tiler-quad: Topic 2's convex
// quadrilateral ...", "failures/mach-bands: Where flat shading fails ...").
std::vector<std::pair<std::string, std::string>> exampleScenes() {
    std::filesystem::path folder = std::filesystem::path(assetsDirectory()) / "scenes";
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(folder, ec))
        if (entry.path().extension() == ".json") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& p : files) {
        std::string about = sceneDescription(p.string());
        if (about.size() > 48) about = about.substr(0, about.rfind(' ', 48)) + " ...";
        std::string name = std::filesystem::relative(p, folder, ec).replace_extension().generic_string();
        out.emplace_back(p.string(), (name.empty() ? p.stem().string() : name) + (about.empty() ? "" : ": " + about));
    }
    return out;
}

// The path box and the example scenes of assets/scenes.
void openControls(Session& session, SceneForm& form) {
    ImGui::SetNextItemWidth(-1);
    bool enter = ImGui::InputText("##path", &form.path, ImGuiInputTextFlags_EnterReturnsTrue);
    tip("The scene file to open (JSON, docs/scene-format.md); Enter or Open opens it");
    if (ImGui::Button("Open") || enter) session.open(form.path);
    tip("Open the scene file typed in the box; a bad one shows its error and the open scene stays");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    bool listOpen = ImGui::BeginCombo("##examples", "example scenes...");
    tip("The scenes that come with rasterstep, one for each topic of the unit (assets/scenes)");
    if (listOpen) {
        if (form.examples.empty()) form.examples = exampleScenes();
        for (const auto& [path, label] : form.examples) {
            if (ImGui::Selectable(label.c_str()) && session.open(path)) form.path = shownPath(path);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", path.c_str());
        }
        ImGui::EndCombo();
    }
}

template <class E>
bool radio(const char* label, E& value, E choice) {
    bool pressed = ImGui::RadioButton(label, value == choice);
    if (pressed) value = choice;
    return pressed;
}

// Shading, convention, interpolation, and the stage's resolution.
bool methodControls(Session& session) {
    Scene& s = session.scene();
    bool changed = false;
    ImGui::TextUnformatted("shading");
    sameLineIfFits(radioWidth("flat"));
    changed |= radio("flat", s.shading, ShadingMode::flat);
    tip("Flat shading: one color for the whole face, found before the loops (the color of one of the vertices)");
    sameLineIfFits(radioWidth("Gouraud"));
    changed |= radio("Gouraud", s.shading, ShadingMode::gouraud);
    tip("Gouraud shading: colorleft and colorright lerped along the edges, c += colorinc across each scan line");
    sameLineIfFits(radioWidth("Phong"));
    changed |= radio("Phong", s.shading, ShadingMode::phong);
    tip("Phong shading: the normals m lerped like the colors, and the shading model applied at every pixel");
    ImGui::TextUnformatted("convention");
    sameLineIfFits(radioWidth("textbook"));
    changed |= radio("textbook", s.convention, Convention::textbook);
    tip("The notes' rules: Phong's r.v specular, screen-linear lerps, <= loops that fill a shared edge twice");
    sameLineIfFits(radioWidth("opengl"));
    changed |= radio("opengl", s.convention, Convention::opengl);
    tip("OpenGL's rules, as Mesa draws them: Blinn's h, perspective-correct values, each shared edge filled once");
    const char* interpolations[] = {"by convention", "screen (affine)", "perspective"};
    int i = int(s.interpolation);
    ImGui::SetNextItemWidth(widthLeavingRoomFor("interpolation"));
    bool interpolationChanged = ImGui::Combo("interpolation", &i, interpolations, 3);
    tip("How values are lerped across a face: as the convention says, linear in screen space (the notes), or perspective-correct (OpenGL)");
    if (interpolationChanged) {
        s.interpolation = Interpolation(i);
        changed = true;
    }
    if (!s.objects.empty()) {
        changed |= ImGui::SliderFloat("xAngle", &s.xAngle, -180, 180, "%.0f");
        tip("The notes' Topic 7 spin: every object turned by glRotated(xAngle, 1, 0, 0), then by yAngle");
        changed |= ImGui::SliderFloat("yAngle", &s.yAngle, -180, 180, "%.0f");
        tip("The notes' Topic 7 spin: then glRotated(yAngle, 0, 1, 0), before each object's own transform");
    }
    if (s.shading == ShadingMode::phong) {
        changed |= ImGui::Checkbox("renormalize m at each pixel", &s.renormalize);
        tip("Make the lerped normal unit length again at each pixel, as the notes say it must be before shading");
    }

    // The stage's resolution: the scene's (at most 160 x 120) or a teaching size.
    const glm::ivec2 sizes[] = {{0, 0}, {32, 24}, {64, 48}, {80, 60}, {160, 120}};
    const char* names[] = {"fit", "32 x 24", "64 x 48", "80 x 60", "160 x 120"};
    int chosen = 0;
    for (int k = 1; k < 5; ++k)
        if (session.stageSizeWanted == sizes[k]) chosen = k;
    ImGui::SetNextItemWidth(widthLeavingRoomFor("interpolation"));
    bool sizeChanged = ImGui::Combo("stage size", &chosen, names, 5);
    tip("How many big pixels the stage view has: the tiler is recorded at this size (fit: the scene's own size, "
        "or the largest of its shape within 160 x 120)");
    if (sizeChanged) {
        session.stageSizeWanted = chosen == 0 ? std::nullopt : std::optional<glm::ivec2>(sizes[chosen]);
        changed = true;
    }
    return changed;
}

// A control with its label on its left, in a column as wide as the longest label, so
// the control's numbers get the rest of the panel's width.
void labelLeft(const char* label) {
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted(label);
    ImGui::SameLine(ImGui::CalcTextSize("position  ").x + ImGui::GetStyle().IndentSpacing);
    ImGui::SetNextItemWidth(-1);
}

// One color row: its label on the left, the three numbers, and what it is.
bool colorRow(const char* label, glm::vec3& color, const char* what) {
    labelLeft(label);
    bool changed = ImGui::ColorEdit3((std::string("##") + label).c_str(), &color.x, ImGuiColorEditFlags_Float);
    tip(what);
    return changed;
}

// Each light's position and intensities, each material's reflection coefficients.
bool lightingControls(Scene& s) {
    bool changed = false;
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
        Light& l = s.lights[i];
        ImGui::PushID(int(i));
        if (ImGui::TreeNodeEx("light", ImGuiTreeNodeFlags_DefaultOpen, "light %zu (%s)", i,
                              l.position.w == 0 ? "directional" : "point")) {
            labelLeft("position");
            changed |= ImGui::DragFloat4("##position", &l.position.x, 0.05f);
            tip("The light's position: (x, y, z, 1) a local source, (x, y, z, 0) a remote one in that direction (GL_POSITION)");
            changed |= colorRow("Ia", l.ambient, "Ia: the ambient light this source adds (GL_AMBIENT)");
            changed |= colorRow("Id", l.diffuse, "Id: the diffuse light, times rho_d and lambert (GL_DIFFUSE)");
            changed |= colorRow("Isp", l.specular, "Isp: the specular light, times rho_s and phong^f (GL_SPECULAR)");
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
    float fmax = maxShininess(s.convention);
    for (std::size_t i = 0; i < s.materials.size(); ++i) {
        Material& m = s.materials[i];
        ImGui::PushID(int(100 + i));
        if (ImGui::TreeNodeEx("material", ImGuiTreeNodeFlags_DefaultOpen, "material %zu", i)) {
            changed |= colorRow("rho_a", m.ambient, "rho_a: the ambient reflection coefficients, one per channel");
            changed |= colorRow("rho_d", m.diffuse, "rho_d: the diffuse reflection coefficients, one per channel");
            changed |= colorRow("rho_s", m.specular, "rho_s: the specular reflection coefficients, one per channel");
            labelLeft("f");
            changed |= ImGui::SliderFloat("##f", &m.shininess, 1.0f, fmax, "%.0f");
            tip("f: the Phong exponent of phong^f; the notes: usually between 1 and 200 (OpenGL stops at 128)");
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
    if (!s.lights.empty()) {
        changed |= ImGui::ColorEdit3("global ambient", &s.globalAmbient.x, ImGuiColorEditFlags_Float);
        tip("OpenGL's GL_LIGHT_MODEL_AMBIENT, times each material's rho_a (0.2 by default; the notes have none)");
    }
    return changed;
}

}  // namespace

void scenePanel(Session& session, SceneForm& form, Comfort& comfort) {
    errorBox(session);
    openControls(session, form);
    if (!session.description().empty()) textWrapped("%s", session.description().c_str());
    ImGui::Separator();
    // Every control leaves room for the longest label to its right.
    ImGui::PushItemWidth(widthLeavingRoomFor("global ambient"));
    if (methodControls(session)) session.changed();
    if (lightingControls(session.scene())) session.changed();
    ImGui::Separator();
    ImGui::SliderFloat("font scale", &comfort.fontScale, 0.75f, 2.5f, "%.2f");
    tip("The size of every text in the app, for a projector (Ctrl + and Ctrl -)");
    ImGui::Checkbox("full screen (F11)", &comfort.fullscreen);
    tip("Fill the screen with the app (F11)");
    ImGui::Checkbox("presentation (F5)", &comfort.layout.presentation);
    tip("Show only the stage view and the values panel, large, for a lecture (F5 again brings the rest back)");
    ImGui::PopItemWidth();
}

void comfortKeys(const KeyPresses& keys, Session& session, Comfort& comfort) {
    if (ImGui::GetIO().WantTextInput) return;
    if (presses(keys, GLFW_KEY_F11) % 2) comfort.fullscreen = !comfort.fullscreen;
    if (presses(keys, GLFW_KEY_F5) % 2) comfort.layout.presentation = !comfort.layout.presentation;
    for (const KeyPress& k : keys) {
        if (!k.ctrl) continue;
        if (k.key == GLFW_KEY_EQUAL || k.key == GLFW_KEY_KP_ADD) comfort.fontScale = std::min(comfort.fontScale + 0.25f, 2.5f);
        if (k.key == GLFW_KEY_MINUS || k.key == GLFW_KEY_KP_SUBTRACT)
            comfort.fontScale = std::max(comfort.fontScale - 0.25f, 0.75f);
    }
    // The notes' Topic 6: a key that switches between flat and smooth shading.
    if (presses(keys, GLFW_KEY_M) % 2) {
        Scene& s = session.scene();
        s.shading = s.shading == ShadingMode::flat ? ShadingMode::gouraud : ShadingMode::flat;
        session.changed();
    }
}

}  // namespace rs::gui
