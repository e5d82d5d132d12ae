// The scene loader under libFuzzer: any bytes as a scene file. A finding is a crash, a
// sanitizer report, a hang, or an exception other than LoadError (every bad scene must
// come back as one clear LoadError line). Build and run: tools/fuzz (docs/fuzzing.md).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/io/load_error.h"
#include "core/io/scene_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        rs::Scene scene = rs::parseScene(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
        (void)scene;
    } catch (const rs::LoadError&) {
        // A refused scene: what should happen to most inputs.
    }
    return 0;
}
