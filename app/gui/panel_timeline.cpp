// app/gui/panel_timeline.cpp: play, pause, the rate, stepping by pixel, scan line,
// polygon and stage, a scrub slider, Home and End, and their keys.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "app/gui/panels.h"

namespace rs::gui {

namespace {

const char* stageTitle(const StageRecord& s) {
    if (s.role == Role::shadowBuffer)  // the shadow buffer's light pass (Topic 4)
        return s.kind == StageKind::vertex ? "vertex stage, from the light" : "loading d[i][j], the shadow buffer";
    return s.kind == StageKind::vertex       ? "vertex stage"
           : s.kind == StageKind::projection ? "projection stage (V -> V')"
                                             : "raster stage (the tiler)";
}

// "step 1234 of 5678: raster stage, polygon 3, scan line 20, pixel (30, 20)"
void whereWeAre(const Session& session) {
    const Timeline& t = session.timeline();
    std::int64_t step = session.step();
    ImGui::Text("step %lld of %lld", (long long)step, (long long)session.lastStep());
    if (!session.recordingNote().empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.8f, 0.3f, 1));
        textWrapped("%s", session.recordingNote().c_str());
        ImGui::PopStyleColor();
    }
    if (step < 0) {
        ImGui::TextDisabled("before the first step: the cleared frame");
        return;
    }
    StepInfo info = t.at(step);
    if (info.stage >= 0) textWrapped("%s", stageTitle(t.stages()[info.stage]));
    if (info.vertex >= 0) {
        const VertexRecord& v = t.vertices()[info.vertex];
        ImGui::Text("vertex %d of object %d", v.vertex + 1, v.object);
    }
    if (info.polygon >= 0) ImGui::Text("polygon record %d (of %zu, from 0)", info.polygon, t.polygons().size());
    if (info.scanline >= 0 && info.kind != StepKind::polygon)  // (a polygon's own step has none yet)
        ImGui::Text("scan line ys = %d", t.scanlines().head(std::size_t(info.scanline)).ys);
    if (info.pixel >= 0) {
        const PixelRecord& p = t.pixels()[info.pixel];
        ImGui::Text("pixel (%d, %d)", p.x, p.y);
    }
}

// A row of back and forward buttons for one kind of step.
void stepRow(Session& session, const char* name, StepKind kind) {
    ImGui::PushID(name);
    if (ImGui::Button("<")) stepBy(session, kind, -1);
    tip("Back to the previous step of this kind");
    ImGui::SameLine();
    if (ImGui::Button(">")) stepBy(session, kind, +1);
    tip("On to the next step of this kind: the notes' loop runs until it gets there");
    ImGui::SameLine();
    textWrapped("%s", name);
    ImGui::PopID();
}

}  // namespace

void timelinePanel(Session& session, Playback& playback) {
    ImGui::PushStyleColor(ImGuiCol_Text, playback.playing ? ImVec4(0.5f, 1, 0.5f, 1) : ImVec4(1, 0.86f, 0.24f, 1));
    textWrapped(playback.playing ? "playing: space pauses" : "paused: space plays, right arrow steps");
    ImGui::PopStyleColor();
    whereWeAre(session);
    ImGui::Separator();
    if (ImGui::Button("|<")) session.moveTo(-1);
    tip("Go back to before the first step: the cleared frame (Home)");
    ImGui::SameLine();
    if (ImGui::Button(playback.playing ? "pause" : "play", ImVec2(buttonWidth("pause"), 0))) playback.playing = !playback.playing;
    tip("Play or pause the recording, step after step (space)");
    ImGui::SameLine();
    if (ImGui::Button(">|")) session.moveTo(session.lastStep());
    tip("Go to the last step: the finished image (End)");
    sameLineIfFits(radioWidth("loop"));
    ImGui::Checkbox("loop", &playback.loop);
    tip("Start again from the first step after the last");

    float rate = float(playback.stepsPerSecond);
    ImGui::SetNextItemWidth(widthLeavingRoomFor("steps/s"));
    if (ImGui::SliderFloat("steps/s", &rate, float(kSlowestRate), float(kFastestRate), "%.1f",
                           ImGuiSliderFlags_Logarithmic))
        playback.stepsPerSecond = rate;
    tip("How many steps a second playing takes: slow it to one pixel a second to follow c += colorinc, or run a "
        "whole polygon in a blink");
    long long step = session.step(), first = -1, last = session.lastStep();
    ImGui::SetNextItemWidth(widthLeavingRoomFor("steps/s"));
    if (ImGui::SliderScalar("scrub", ImGuiDataType_S64, &step, &first, &last)) session.moveTo(step);
    tip("Drag to any step of the recording: the stage view shows the frame just after it, the values panel its numbers");

    stepRow(session, "pixel (left, right)", StepKind::pixel);
    stepRow(session, "scan line (shift + left, right)", StepKind::scanline);
    stepRow(session, "polygon (up, down)", StepKind::polygon);
    stepRow(session, "stage (shift + up, down)", StepKind::stage);
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    textWrapped("space play/pause, Home/End; camera: F B P Q Y Z R S; M flat/smooth; F5 presentation");
    ImGui::PopStyleColor();
}

void timelineKeys(const KeyPresses& keys, Session& session, Playback& playback) {
    if (ImGui::GetIO().WantTextInput) return;
    if (presses(keys, GLFW_KEY_SPACE) % 2) playback.playing = !playback.playing;
    if (presses(keys, GLFW_KEY_HOME)) session.moveTo(-1);
    if (presses(keys, GLFW_KEY_END)) session.moveTo(session.lastStep());
    // Arrows: pixel and polygon; with Shift, scan line and stage. Each press is one step.
    const struct { int key, shift, direction; StepKind kind; } arrows[] = {
        {GLFW_KEY_RIGHT, 0, +1, StepKind::pixel},   {GLFW_KEY_LEFT, 0, -1, StepKind::pixel},
        {GLFW_KEY_RIGHT, 1, +1, StepKind::scanline}, {GLFW_KEY_LEFT, 1, -1, StepKind::scanline},
        {GLFW_KEY_DOWN, 0, +1, StepKind::polygon},  {GLFW_KEY_UP, 0, -1, StepKind::polygon},
        {GLFW_KEY_DOWN, 1, +1, StepKind::stage},    {GLFW_KEY_UP, 1, -1, StepKind::stage}};
    for (const auto& a : arrows)
        for (int n = presses(keys, a.key, a.shift); n > 0; --n) stepBy(session, a.kind, a.direction);
}

}  // namespace rs::gui
