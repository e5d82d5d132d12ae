// The shading model (Topic 1, Topic 6): every term against numbers worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "core/shading/shading.h"

namespace rs {
namespace {

// A light infinitely far along direction d (w = 0), white diffuse and specular.
Light remote(glm::vec3 d) {
    Light light;
    light.position = glm::vec4(d, 0);
    return light;
}

TEST(Shading, AchromaticChannelIsTheNotesSum) {
    // I = Ia rho_a + Id rho_d lambert + Isp rho_s phong^f
    //   = 0.2 * 0.5 + 1 * 0.6 * 0.5 + 1 * 0.4 * 0.25 = 0.1 + 0.3 + 0.1
    EXPECT_FLOAT_EQ(shadeChannel(0.2f, 0.5f, 1, 0.6f, 1, 0.4f, 0.5f, 0.25f), 0.5f);
}

TEST(Shading, LambertIsCosineOfAngleBetweenSAndM) {
    Material m;
    Light light = remote({0, std::sqrt(3.0f), 1});  // 60 degrees from the normal (0, 0, 1)
    Shading s = shade(Convention::textbook, {0, 0, -5}, {0, 0, 2}, m, &light, 1, glm::vec3(0));
    EXPECT_NEAR(s.lights[0].lambert, 0.5f, 1e-6f);  // cos 60
    // diffuse = Id rho_d lambert = 1 * 0.8 * 0.5
    EXPECT_NEAR(s.lights[0].diffuse.g, 0.4f, 1e-6f);
}

TEST(Shading, FacetTurnedAwayGetsNoDiffuse) {
    Material m;
    Light light = remote({0, 0, -1});
    Shading s = shade(Convention::textbook, {0, 0, -5}, {0, 0, 1}, m, &light, 1, glm::vec3(0));
    EXPECT_EQ(s.lights[0].lambert, 0.0f);
    EXPECT_EQ(s.color, glm::vec3(0));
}

TEST(Shading, TextbookPhongUsesMirrorDirection) {
    Material m;
    m.specular = glm::vec3(1);
    m.shininess = 2;
    // s at 45 degrees in the x-z plane; P straight ahead so v = (0, 0, 1).
    Light light = remote({1, 0, 1});
    Shading s = shade(Convention::textbook, {0, 0, -5}, {0, 0, 1}, m, &light, 1, glm::vec3(0));
    const LightTerms& t = s.lights[0];
    // r = 2 (s.m) m - s = (-1, 0, 1)/sqrt 2; r.v = cos 45 = 0.70711; phong^2 = 0.5.
    EXPECT_NEAR(t.r.x, -std::sqrt(0.5f), 1e-6f);
    EXPECT_NEAR(t.r.z, std::sqrt(0.5f), 1e-6f);
    EXPECT_NEAR(t.phong, std::sqrt(0.5f), 1e-6f);
    EXPECT_NEAR(t.phongf, 0.5f, 1e-6f);
    EXPECT_NEAR(t.specular.r, 0.5f, 1e-6f);
}

TEST(Shading, OpenGLUsesBlinnHalfwayVector) {
    Material m;
    m.specular = glm::vec3(1);
    m.shininess = 2;
    Light light = remote({1, 0, 1});
    Shading s = shade(Convention::opengl, {3, 1, -5}, {0, 0, 1}, m, &light, 1, glm::vec3(0));
    const LightTerms& t = s.lights[0];
    // Non-local viewer: v = (0, 0, 1) wherever P is; h halfway between s and v is
    // 22.5 degrees from m: m.h = cos 22.5 = 0.92388, squared 0.85355.
    EXPECT_EQ(t.v, glm::vec3(0, 0, 1));
    EXPECT_NEAR(t.phong, 0.92388f, 1e-5f);
    EXPECT_NEAR(t.phongf, 0.85355f, 1e-5f);
}

TEST(Shading, NoHighlightFromLightBehindFace) {
    Material m;
    m.specular = glm::vec3(1);
    // s.m < 0, yet h = normalize(s + v) still leans towards m: OpenGL gives no specular.
    Light light = remote({0.9f, 0, -0.1f});
    for (Convention c : {Convention::opengl, Convention::textbook}) {
        Shading s = shade(c, {0, 0, -5}, {0, 0, 1}, m, &light, 1, glm::vec3(0));
        EXPECT_EQ(s.lights[0].phongf, 0.0f);
        EXPECT_EQ(s.lights[0].specular, glm::vec3(0));
    }
}

TEST(Shading, NotesTopic6ColorBlueByHand) {
    // GL_LIGHT0 of Topic 6 (amb0, diff0, spec0); colorBlue as GL_AMBIENT_AND_DIFFUSE.
    Light light;
    light.position = {0, 0, 10, 1};  // straight in front of P along m: lambert = 1 at P = 0
    light.ambient = {0.2f, 0.4f, 0.6f};
    light.diffuse = {0.8f, 0.9f, 0.5f};
    light.specular = {1.0f, 0.8f, 1.0f};
    Material blue;
    blue.ambient = blue.diffuse = {0, 0, 1};
    blue.specular = glm::vec3(0);
    Light tilted = light;
    tilted.position = {0, std::sqrt(3.0f) * 5, 5, 1};  // 60 degrees off: lambert 0.5
    // Textbook: blue = Ia rho_a + Id rho_d lambert = 0.6 + 0.5 * 0.5 = 0.85; red = green = 0.
    Shading t = shade(Convention::textbook, {0, 0, 0}, {0, 0, 1}, blue, &tilted, 1, glm::vec3(0));
    EXPECT_NEAR(t.color.b, 0.85f, 1e-6f);
    EXPECT_EQ(t.color.r, 0.0f);
    EXPECT_EQ(t.color.g, 0.0f);
    // OpenGL adds the global ambient 0.2 * rho_a: 0.2 + 0.6 + 0.25 = 1.05, clamped to 1.
    Shading g = shade(Convention::opengl, {0, 0, 0}, {0, 0, 1}, blue, &tilted, 1, glm::vec3(0.2f));
    EXPECT_NEAR(g.sum.b, 1.05f, 1e-6f);
    EXPECT_EQ(g.color.b, 1.0f);
    EXPECT_NEAR(g.globalAmbient.b, 0.2f, 1e-7f);
}

TEST(Shading, OpenGLAttenuatesPointLightsOnly) {
    Material m;
    Light point;
    point.position = {0, 0, 2, 1};  // d = 2 from P = 0
    point.constantAttenuation = 1;
    point.linearAttenuation = 0.5f;
    point.quadraticAttenuation = 0.25f;
    Shading s = shade(Convention::opengl, {0, 0, 0}, {0, 0, 1}, m, &point, 1, glm::vec3(0));
    // 1 / (1 + 0.5 * 2 + 0.25 * 4) = 1/3; diffuse = 1/3 * 1 * 0.8 * 1
    EXPECT_NEAR(s.lights[0].attenuation, 1.0f / 3, 1e-6f);
    EXPECT_NEAR(s.lights[0].diffuse.r, 0.8f / 3, 1e-6f);
    Light far = point;
    far.position.w = 0;  // the same numbers as a direction: no attenuation
    EXPECT_EQ(shade(Convention::opengl, {0, 0, 0}, {0, 0, 1}, m, &far, 1, glm::vec3(0)).lights[0].attenuation, 1.0f);
    // The textbook has no attenuation at all.
    EXPECT_EQ(shade(Convention::textbook, {0, 0, 0}, {0, 0, 1}, m, &point, 1, glm::vec3(0)).lights[0].attenuation, 1.0f);
}

TEST(Shading, EmissionOnlyInOpenGL) {
    Material m;
    m.emission = {0.25f, 0, 0};
    Shading g = shade(Convention::opengl, {0, 0, -1}, {0, 0, 1}, m, nullptr, 0, glm::vec3(0));
    Shading t = shade(Convention::textbook, {0, 0, -1}, {0, 0, 1}, m, nullptr, 0, glm::vec3(0));
    EXPECT_FLOAT_EQ(g.color.r, 0.25f);
    EXPECT_FLOAT_EQ(t.color.r, 0.0f);
}

TEST(Shading, SumOverEightLightsIsClampedPerChannel) {
    Material m;  // diffuse 0.8
    std::array<Light, kMaxLights> lights;
    lights.fill(remote({0, 0, 1}));
    Shading s = shade(Convention::opengl, {0, 0, -1}, {0, 0, 1}, m, lights.data(), kMaxLights, glm::vec3(0));
    EXPECT_EQ(s.lightCount, 8);
    EXPECT_NEAR(s.sum.r, 8 * 0.8f, 1e-5f);  // every light adds Id rho_d lambert = 0.8
    EXPECT_EQ(s.color, glm::vec3(1));
}

TEST(Shading, LightMovesIntoEyeSpaceLikeGlLightfv) {
    glm::mat4 V(1.0f);
    V[3] = glm::vec4(1, 2, 3, 1);  // a translation by (1, 2, 3)
    Light point;
    point.position = {3, 6, 5, 1};
    EXPECT_EQ(toEyeSpace(point, V).position, glm::vec4(4, 8, 8, 1));
    Light direction;
    direction.position = {3, 6, 5, 0};  // directions ignore the translation
    EXPECT_EQ(toEyeSpace(direction, V).position, glm::vec4(3, 6, 5, 0));
}

TEST(Shading, LightAtThePointOrZeroNormalGivesNoNaN) {
    // Where the method fails: s = (L - P)/|L - P| with L = P, and a zero normal.
    Material m;
    m.specular = glm::vec3(1);
    Light point;
    point.position = {1, 2, -3, 1};
    for (Convention c : {Convention::opengl, Convention::textbook}) {
        Shading atLight = shade(c, {1, 2, -3}, {0, 0, 1}, m, &point, 1, glm::vec3(0.2f));
        Shading noNormal = shade(c, {0, 0, -3}, {0, 0, 0}, m, &point, 1, glm::vec3(0.2f));
        Shading atEye = shade(c, {0, 0, 0}, {0, 0, 1}, m, &point, 1, glm::vec3(0.2f));
        // s = -v exactly: the light straight behind, where h = normalize(s + v) has no direction.
        Light behind;
        behind.position = {0, 0, -1, 0};
        Shading opposite = shade(c, {0, 0, -3}, {0, 0, -1}, m, &behind, 1, glm::vec3(0.2f));
        for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(opposite.lights[0].r[k]));
        for (const Shading* s : {&atLight, &noNormal, &atEye}) {
            for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(s->color[k]));
            EXPECT_EQ(s->lights[0].diffuse, glm::vec3(0));
        }
        // What is left is the ambient: rho_a (0.2) times Ia (0) and the global 0.2.
        EXPECT_NEAR(atLight.color.r, 0.04f, 1e-6f);
    }
}

TEST(Shading, BlinnsHalfwayVectorIsGivenInBothConventions) {
    // P = (0, 0, -5), the eye at the origin: v = (0, 0, 1). A light at (5, 0, -5): s = (1, 0, 0).
    // h = normalize(s + v) = (0.7071, 0, 0.7071), whichever convention shades.
    Light light;
    light.position = glm::vec4(5, 0, -5, 1);
    Material m;
    for (Convention c : {Convention::textbook, Convention::opengl}) {
        Shading sh = shade(c, glm::vec3(0, 0, -5), glm::vec3(0, 0, 1), m, &light, 1, glm::vec3(0));
        EXPECT_NEAR(sh.lights[0].h.x, std::sqrt(0.5f), 1e-6f);
        EXPECT_NEAR(sh.lights[0].h.y, 0, 1e-6f);
        EXPECT_NEAR(sh.lights[0].h.z, std::sqrt(0.5f), 1e-6f);
        EXPECT_NEAR(sh.lights[0].blinn, std::sqrt(0.5f), 1e-6f);  // m = (0, 0, 1): m.h = 0.7071
    }
}

}  // namespace
}  // namespace rs
