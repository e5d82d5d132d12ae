// app/gui/progress.h: a student's progress through the lessons, kept between runs.
//
// A small JSON file under the user's config folder ($XDG_CONFIG_HOME, else ~/.config):
// rasterstep/progress.json, { "lessons": { "tiler": { "step": 3, "done": true,
// "answered": ["ybott", "ytop"] } } }. A missing, broken or unreadable file never stops
// the app: it starts with no progress and says why once; saving writes a temporary file
// and renames it, so a crash never leaves half a file.
#pragma once

#include <map>
#include <set>
#include <string>

namespace rs::gui {

struct LessonProgress {
    int step = 0;                     // the last step seen (0-based)
    bool done = false;                // every step seen
    std::set<std::string> answered;   // questions answered right
};

struct Progress {
    std::map<std::string, LessonProgress> lessons;  // by lesson id
    std::string note;                               // why the file was not read ("" if it was, or was absent)
};

std::string progressPath();
Progress loadProgress(const std::string& path);
bool saveProgress(const std::string& path, const Progress& progress);  // false: not written (the app goes on)
// Whether lesson `id` is done: its own entry, matched exactly ("" or "e" match nothing).
bool lessonDone(const Progress& progress, const std::string& id);

}  // namespace rs::gui
