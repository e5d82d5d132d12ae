// Projected shadows against real OpenGL: glref draws each caster again through the classic
// shadow matrix onto the same lifted plane, under ambient light only, after the floor.
#include <gtest/gtest.h>

#include "core/io/scene_json.h"
#include "tests/oracle.h"

namespace rs {
namespace {

TEST(ShadowOracle, TheNotesBoxOnTheFloorMatchesOpenGL) {
    Scene s = loadScene(kScenes + "shadow-box.json");
    for (ShadingMode shading : {ShadingMode::gouraud, ShadingMode::flat}) {
        s.shading = shading;
        expectAgrees(s, shading == ShadingMode::flat ? "shadow box, flat" : "shadow box, Gouraud", 0.999, 1, 0.001);
    }
    // The light moved: the same agreement, and the shadow really moved (the images differ).
    Scene moved = loadScene(kScenes + "shadow-box.json");
    moved.lights[0].position = glm::vec4(-1.5f, 3, 2, 1);
    expectAgrees(moved, "shadow box, light moved", 0.999, 1, 0.001);
    EXPECT_GT(differ(render(s), render(moved), 0).differing, 1000);
}

}  // namespace
}  // namespace rs
