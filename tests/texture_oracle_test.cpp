// Textures against real OpenGL (glref under OSMesa, llvmpipe): the notes' cube at several
// angles, nearest and bilinear, decal and modulate under a light, repeat and clamp; the
// notes' printed right face with its repeated vertex.
#include <gtest/gtest.h>

#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "core/image/compare.h"
#include "core/io/scene_json.h"
#include "core/pipeline/pipeline.h"
#include "tests/oracle.h"

namespace rs {
namespace {

// The cube turned by xAngle about x, then yAngle about y (the notes' glRotated pair).
Scene cubeAt(float xAngle, float yAngle) {
    Scene s = loadScene(kScenes + "textured-cube.json");
    s.xAngle = xAngle;
    s.yAngle = yAngle;
    return s;
}

TEST(TextureOracle, TheNotesCubeWithNearestTexelsMatchesOpenGL) {
    for (auto [x, y] : {std::pair{30.0f, -35.0f}, {0.0f, 0.0f}, {-20.0f, 60.0f}, {75.0f, 10.0f}, {45.0f, 45.0f}})
        expectAgrees(cubeAt(x, y), "cube at " + std::to_string(int(x)) + ", " + std::to_string(int(y)), 0.999, 0, 0.001);
}

// Topic 3's scene: the notes' glTexCoord2f quad, a repeated texture, and a floor seen at
// a grazing angle (where affine stepping would bend its checks; OpenGL, and core in its
// convention, step hyperbolically).
TEST(TextureOracle, TopicThreesQuadRepeatedTextureAndGrazingFloorMatchOpenGL) {
    Scene s = loadScene(kScenes + "topic3-textures.json");
    expectAgrees(s, "topic 3, nearest", 0.999, 0, 0.001);
    for (Object& o : s.objects) o.texture.filter = TextureFilter::linear;
    expectAgrees(s, "topic 3, bilinear", 0.0, 2, 0.001);
}

TEST(TextureOracle, BilinearIsWithinTwoInsideFaces) {
    for (auto [x, y] : {std::pair{30.0f, -35.0f}, {-20.0f, 60.0f}}) {
        Scene s = cubeAt(x, y);
        for (Object& o : s.objects) o.texture.filter = TextureFilter::linear;
        expectAgrees(s, "bilinear cube at " + std::to_string(int(x)), 0.0, 2, 0.001);
    }
}

TEST(TextureOracle, ModulateUnderALightAndClampMatchOpenGL) {
    Scene s = cubeAt(30, -35);
    Light light;
    light.position = glm::vec4(2, 3, 5, 1);
    s.lights.push_back(light);
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
        s.objects[i].texture.mode = TextureMode::modulate;
        s.objects[i].texture.wrap = i % 2 ? TextureWrap::clamp : TextureWrap::repeat;
    }
    expectAgrees(s, "modulate, lit, Gouraud", 0.999, 1, 0.001);
    s.shading = ShadingMode::flat;
    expectAgrees(s, "modulate, lit, flat", 0.999, 1, 0.001);
}

// The notes' modulate, I = texture(s, t) * [ambient + diffuse] + specular: OpenGL's
// GL_SEPARATE_SPECULAR_COLOR. A shiny material, so highlights saturate at some corners
// and lerping the two parts apart differs from lerping their clamped sum; and an
// untextured object beside the cube, which OpenGL keeps apart too.
TEST(TextureOracle, SeparateSpecularMatchesOpenGL) {
    Scene s = cubeAt(30, -35);
    Light light;
    light.position = glm::vec4(1, 2, 6, 1);
    s.lights.push_back(light);
    Material shiny;
    shiny.specular = glm::vec3(0.9f);
    shiny.shininess = 8;
    s.materials.push_back(shiny);
    for (Object& o : s.objects) o.texture.mode = TextureMode::modulate, o.material = int(s.materials.size()) - 1;
    Object plain = s.objects[0];
    plain.texture = TextureUse{};
    plain.transform = glm::translate(glm::mat4(1), glm::vec3(-2.5f, 0, 0)) * glm::scale(glm::mat4(1), glm::vec3(0.5f));
    s.objects.push_back(plain);
    s.specular = SpecularColor::separate;
    s.specularGiven = true;
    Image single = [&] { Scene one = s; one.specular = SpecularColor::single; return render(one); }();
    Difference apart = differ(render(s), single, 0);
    EXPECT_GT(apart.differing, 1000) << "keeping the specular apart changes the cube";
    expectAgrees(s, "separate specular, Gouraud", 0.999, 1, 0.001);
    s.shading = ShadingMode::flat;
    expectAgrees(s, "separate specular, flat", 0.999, 1, 0.001);
}

// The notes' right face as printed: glVertex3f(1, -1, -1) twice, so the quad is the
// triangle of its other three corners, and the texture corner (0, 2) given with the
// repeated vertex is lost (the first of the two wins). OpenGL draws it so too; core
// fills the same pixels, about half of the mended face's.
TEST(TextureOracle, TheNotesPrintedRightFaceDrawsATriangle) {
    Scene mended = cubeAt(30, -35);
    Object right = mended.objects[1];
    mended.objects = {right};
    Scene printed = mended;
    printed.objects[0].mesh.positions[0] = glm::vec3(1, -1, -1);  // as printed: vertex 1 repeats vertex 2
    Image a = render(mended), b = render(printed);
    auto covered = [&](const Image& image) {
        std::int64_t n = 0;
        for (std::size_t i = 0; i < image.rgb.size(); i += 3) n += image.rgb[i] != 255 || image.rgb[i + 1] != 255 || image.rgb[i + 2] != 255;
        return n;
    };
    std::int64_t full = covered(a), triangle = covered(b);
    EXPECT_GT(full, 1000);
    EXPECT_NEAR(double(triangle) / double(full), 0.5, 0.1) << full << " then " << triangle;
    expectAgrees(printed, "the printed right face", 0.999, 0, 0.001);
}

}  // namespace
}  // namespace rs
