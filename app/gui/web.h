// app/gui/web.h: what the browser's page adds to the app (docs/web.md). Built only with
// emscripten: the page calls each frame itself, passes files the student opens, keeps the
// address and the student's progress, and reads a small JSON hook for its tests.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/gui/layout.h"
#include "app/gui/panels.h"
#include "app/gui/session.h"
#include "app/gui/window.h"

namespace rs::gui::web {

// Runs the app's frames from the browser's animation frames, never returning. A frame is
// skipped while nothing happens (no input, nothing playing or measuring: `busy` false)
// once a few have settled, so an idle page costs nothing.
[[noreturn]] void runFrames(std::function<std::optional<int>()> frame, std::function<bool()> busy);

// The window the page resizes, and the report its tests read (the layout report's JSON).
void attach(Window* window, std::function<std::string()> report);

// Once a frame, before the panels: opens the files the page passed (a scene JSON, an OBJ,
// a PNG or BMP; a bad one leaves the open scene open and its error in the scene panel,
// brought forward), and keeps the page's address on what is open.
void update(Session& session, LessonView& lesson, std::vector<Panel>& reveal);

// After the progress file is written: the browser's copy of it (IndexedDB) follows.
void progressSaved();

}  // namespace rs::gui::web
