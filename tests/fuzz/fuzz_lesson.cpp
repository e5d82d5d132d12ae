// The lesson loader under libFuzzer: any bytes as a lesson file. A finding is a crash, a
// sanitizer report, a hang, or an exception other than LoadError (every bad lesson must
// come back as one clear LoadError line, as a bad scene does). A scene it names is looked
// for beside "fuzz.json" and in assets/scenes, as for a real lesson.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/io/lesson_json.h"
#include "core/io/load_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        rs::Lesson lesson = rs::parseLesson(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
        (void)lesson;
    } catch (const rs::LoadError&) {
        // A refused lesson: what should happen to most inputs.
    }
    return 0;
}
