// Scene defaults and resizing (what `--size WxH` does).
#include <gtest/gtest.h>

#include "core/scene/scene.h"

namespace rs {
namespace {

TEST(Scene, DefaultCameraIsTheNotesCamera) {
    Camera cam = defaultCamera(64.0f / 48.0f);  // cam.setShape(30, 64/48, 0.5, 50)
    EXPECT_EQ(cam.eye(), glm::vec3(4, 4, 4));
    EXPECT_FLOAT_EQ(cam.viewAngle(), 30);
    EXPECT_FLOAT_EQ(cam.nearDist(), 0.5f);
    EXPECT_FLOAT_EQ(cam.farDist(), 50);
}

TEST(Scene, ResizeScalesScreenPolygonsWithTheImage) {
    Scene scene;
    scene.width = 64;
    scene.height = 48;
    scene.screenPolygons.push_back({{{8, 6}, {56, 6}, {32, 42}}, std::vector<glm::vec3>(3, glm::vec3(1))});
    resize(scene, 128, 24);  // x doubles, y halves
    EXPECT_EQ(scene.screenPolygons[0].vertices[0], glm::vec2(16, 3));
    EXPECT_EQ(scene.screenPolygons[0].vertices[2], glm::vec2(64, 21));
    EXPECT_EQ(scene.width, 128);
    EXPECT_FLOAT_EQ(scene.camera.aspect(), 128.0f / 24.0f);  // follows the image
}

TEST(Scene, ResizeKeepsAnAspectTheSceneFixed) {
    Scene scene;
    scene.camera.setShape(30, 2.0f, 0.5f, 50);
    scene.aspectFromImage = false;
    resize(scene, 100, 100);
    EXPECT_FLOAT_EQ(scene.camera.aspect(), 2.0f);
}

}  // namespace
}  // namespace rs
