// core/io/scene_shadows.cpp: the method, its light, and each method's parameters.
#include "core/io/scene_shadows.h"

#include <string>

namespace rs {

void readShadows(const Json& value, const JsonPlace& place, Scene& scene) {
    FieldReader r(value, place);
    std::string method = r.choice("method", "none", {"none", "projected", "buffer"});
    bool projected = method == "projected";
    ShadowSettings& s = scene.shadows;
    s.method = projected ? ShadowMethod::projected : method == "buffer" ? ShadowMethod::buffer : ShadowMethod::none;
    s.offset = float(r.number("offset", s.offset, 0, 10));
    // The shadow buffer: its size, the two biases, and the light camera's near, far and angle.
    s.resolution = r.integer("resolution", s.resolution, 64, 4096);
    s.bias = float(r.number("bias", s.bias, 0, 1));
    s.slopeBias = float(r.number("slopeBias", s.slopeBias, 0, 100));
    s.nearDist = float(r.number("nearDist", s.nearDist, 1e-4, 1e5));
    s.farDist = float(r.number("farDist", s.farDist, 1e-4, 1e6));
    if (s.farDist <= s.nearDist) r.place("farDist").fail("expected farDist > nearDist (" + std::to_string(s.nearDist) + ")");
    s.viewAngle = float(r.number("viewAngle", s.viewAngle, 0, 170));
    if (r.has("light")) {
        int count = int(scene.lights.size());
        if (count == 0) r.place("light").fail("the scene has no lights to cast shadows");
        s.light = r.integer("light", 0, 0, count - 1);
    }
    r.finish();
    if (s.method == ShadowMethod::none) return;
    if (s.light >= int(scene.lights.size())) place.fail("shadows need a light (the scene has none)");
    if (scene.lights[std::size_t(s.light)].position.w == 0)
        place.field("light").fail("shadows need a point light (w = 1), not a direction (w = 0)");
    if (projected && s.receiver < 0)
        place.fail("projected shadows need an object that says \"receivesShadows\": true (the plane)");
}

}  // namespace rs
