// core/io/lesson_json.h: lessons from JSON files (lessons/*.json, docs/lesson-format.md).
//
// The same one-line errors as scenes: malformed JSON, an unknown field, a wrong type, a
// number out of the range it is used in, a place or question kind that does not exist,
// each named with the file and the field path. A lesson's scene is a file of
// assets/scenes (or a path relative to the lesson) or a scene written inline.
#pragma once

#include <string>
#include <vector>

#include "core/lesson/lesson.h"

namespace rs {

Lesson loadLesson(const std::string& path);
Lesson parseLesson(const std::string& text, const std::string& file);

// Where the lessons live ($RASTERSTEP_LESSONS, else dataDirectory()/lessons), and its
// lesson files, in order (their names start with the lesson's number).
std::string lessonsDirectory();
std::vector<std::string> lessonFiles();
// The file of the lesson whose id is `id` (or whose file name, without .json, is), or
// throws LoadError naming the ids there are.
std::string findLesson(const std::string& id);

}  // namespace rs
