// Scene defaults and resizing (what `--size WxH` does).
#include <gtest/gtest.h>

#include <functional>
#include <set>

#include "core/scene/fingerprint.h"
#include "core/math/portable_math.h"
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

// The fingerprint names the browser's shipped OpenGL images (docs/web.md): a change to any
// field the pictures depend on must change it, and equal scenes must share it.
namespace rs {
namespace {

Scene fingerprinted() {
    Scene s;
    s.lights.push_back(Light{});
    Object o;
    o.mesh = makeCube();
    s.objects.push_back(o);
    Texture t;
    t.name = "checks";
    t.columns = t.rows = 2;
    t.texels = {{0, 0, 0}, {255, 255, 255}, {255, 255, 255}, {0, 0, 0}};
    s.textures.push_back(t);
    s.screenPolygons.push_back(ScreenPolygon{{{0, 0}, {4, 0}, {0, 4}}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}});
    return s;
}

TEST(Fingerprint, EqualScenesShareItAndEveryEditChangesIt) {
    const Scene base = fingerprinted();
    const std::uint64_t f = sceneFingerprint(base);
    EXPECT_EQ(sceneFingerprint(fingerprinted()), f);
    EXPECT_EQ(fingerprintName(0x1234abcdULL), "000000001234abcd");
    // Each edit below is one a lesson's slider, switch or the app's editor makes.
    std::vector<std::pair<const char*, std::function<void(Scene&)>>> edits = {
        {"width", [](Scene& s) { s.width = 641; }},
        {"shading", [](Scene& s) { s.shading = ShadingMode::phong; }},
        {"convention", [](Scene& s) { s.convention = Convention::textbook; }},
        {"renormalize", [](Scene& s) { s.renormalize = false; }},
        {"correctEvery", [](Scene& s) { s.correctEvery = 8; }},
        {"camera roll", [](Scene& s) { s.camera.roll(1); }},
        {"light", [](Scene& s) { s.lights[0].position.x = 0.5f; }},
        {"shininess", [](Scene& s) { s.materials[0].shininess = 2; }},
        {"spin", [](Scene& s) { s.yAngle = 1e-6f; }},
        {"shadow bias", [](Scene& s) { s.shadows.bias = 0.001f; }},
        {"resolution", [](Scene& s) { s.shadows.resolution = 512; }},
        {"one texel", [](Scene& s) { s.textures[0].texels[3].g = 1; }},
        {"a vertex", [](Scene& s) { s.objects[0].mesh.positions[5].z += 1e-6f; }},
        {"a face's order", [](Scene& s) { std::swap(s.objects[0].mesh.faces[0][0], s.objects[0].mesh.faces[0][1]); }},
        {"filter", [](Scene& s) { s.objects[0].texture.filter = TextureFilter::linear; }},
        {"a corner", [](Scene& s) { s.screenPolygons[0].vertices[1].x = 4.25f; }},
        {"a color", [](Scene& s) { s.screenPolygons[0].colors[2].b = 0.5f; }},
        {"another light", [](Scene& s) { s.lights.push_back(Light{}); }},
    };
    std::set<std::uint64_t> seen{f};
    for (const auto& [name, edit] : edits) {
        Scene s = base;
        edit(s);
        std::uint64_t g = sceneFingerprint(s);
        EXPECT_NE(g, f) << name;
        EXPECT_TRUE(seen.insert(g).second) << name << " collides with an earlier edit";
    }
    // -0 and +0 draw alike, so they fingerprint alike.
    Scene negative = base;
    negative.xAngle = -0.0f;
    EXPECT_EQ(sceneFingerprint(negative), f);
}

}  // namespace
}  // namespace rs

namespace rs {
namespace {

// portableRotate is glm::rotate with sines that agree across platforms: the same matrix
// to a float's rounding, and a quarter turn about z takes x to y exactly as worked by hand.
TEST(PortableMath, RotateIsGlmsRotation) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3));
    for (float degrees : {0.0f, 30.0f, -35.0f, 90.0f, 123.4f})
        for (glm::vec3 axis : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(1, 2, -2)}) {
            glm::mat4 ours = portableRotate(m, glm::radians(degrees), axis);
            glm::mat4 theirs = glm::rotate(m, glm::radians(degrees), axis);
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) EXPECT_NEAR(ours[c][r], theirs[c][r], 2e-6f) << degrees << " deg, column " << c << " row " << r;
        }
    glm::vec4 x = portableRotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 0, 1)) * glm::vec4(1, 0, 0, 1);
    EXPECT_NEAR(x.x, 0, 1e-7f);
    EXPECT_FLOAT_EQ(x.y, 1);
    EXPECT_FLOAT_EQ(portableSin(0), 0);
    EXPECT_FLOAT_EQ(portableCos(0), 1);
}

}  // namespace
}  // namespace rs
