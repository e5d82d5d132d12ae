// The specular kept apart (the notes' modulate, I = texture(s, t) * [Ia rho_a + Id rho_d
// lambert] + Isp rho_s phong^f; OpenGL's GL_SEPARATE_SPECULAR_COLOR), worked by hand on a
// face seen head-on under a light straight behind the eye, where every term is 0 or 1.
#include <gtest/gtest.h>

#include "core/pipeline/pipeline.h"
#include "core/trace/span_values.h"
#include "core/trace/timeline.h"

namespace rs {
namespace {

// A 1 x 1 texture of bytes (128, 64, 255) on a square facing the eye, lit by a directional
// light along +z (towards the eye): s = m = v = h = (0, 0, 1), so lambert = 1 and phong = 1
// at every pixel, in both conventions (the textbook's r = s there). The material: rho_a 0,
// rho_d 0.8, rho_s 0.4, the light's specular 0.5, so primary = 0.8 and specular = 0.2.
Scene headOn(Convention convention, ShadingMode shading) {
    Scene s;
    s.width = 64;
    s.height = 48;
    s.background = glm::vec3(0);
    s.convention = convention;
    s.shading = shading;
    s.globalAmbient = glm::vec3(0);
    s.camera.set({0, 0, 0}, {0, 0, -1}, {0, 1, 0});
    s.camera.setShape(60, 64.0f / 48.0f, 0.5f, 50);
    Texture t;
    t.name = "one texel";
    t.columns = t.rows = 1;
    t.texels = {glm::u8vec3(128, 64, 255)};
    s.textures.push_back(t);
    Light light;
    light.position = glm::vec4(0, 0, 1, 0);
    light.specular = glm::vec3(0.5f);
    s.lights.push_back(light);
    Material m;
    m.ambient = glm::vec3(0);
    m.diffuse = glm::vec3(0.8f);
    m.specular = glm::vec3(0.4f);
    m.shininess = 1;
    s.materials = {m};
    Object o;
    o.mesh.positions = {{-1, -1, -2}, {1, -1, -2}, {1, 1, -2}, {-1, 1, -2}};
    o.mesh.normals.assign(4, glm::vec3(0, 0, 1));
    o.mesh.texcoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    o.mesh.faces = {{0, 1, 2, 3}};
    o.texture.texture = 0;
    o.texture.mode = TextureMode::modulate;
    s.objects.push_back(o);
    return s;
}

glm::ivec3 centerPixel(const Scene& s) {
    Image image = render(s);
    std::size_t i = 3 * (std::size_t(s.height / 2) * std::size_t(s.width) + std::size_t(s.width / 2));
    return {image.rgb[i], image.rgb[i + 1], image.rgb[i + 2]};
}

// Separate: c = texture * 0.8 + 0.2 = (128/255 * 0.8 + 0.2, 64/255 * 0.8 + 0.2, 1 * 0.8 + 0.2)
//             = (0.6016, 0.4008, 1.0) -> bytes (153, 102, 255).
// Single:   c = texture * (0.8 + 0.2) = the texture itself -> (128, 64, 255).
TEST(Specular, KeptApartItIsAddedAfterTheTextureWorkedByHand) {
    for (ShadingMode shading : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong}) {
        Scene s = headOn(Convention::opengl, shading);
        s.specular = SpecularColor::separate;
        s.specularGiven = true;
        EXPECT_EQ(centerPixel(s), glm::ivec3(153, 102, 255)) << int(shading);
        s.specular = SpecularColor::single;
        EXPECT_EQ(centerPixel(s), glm::ivec3(128, 64, 255)) << int(shading);
    }
}

// The textbook convention keeps it apart by default (the notes' formula), OpenGL does not
// (GL_SINGLE_COLOR is its default). Textbook Phong at the center: v is (0, 0, 1) there.
TEST(Specular, TheTextbookKeepsItApartByDefaultOpenGLDoesNot) {
    Scene textbook = headOn(Convention::textbook, ShadingMode::phong);
    EXPECT_EQ(specularColor(textbook), SpecularColor::separate);
    EXPECT_EQ(centerPixel(textbook), glm::ivec3(153, 102, 255));
    Scene opengl = headOn(Convention::opengl, ShadingMode::phong);
    EXPECT_EQ(specularColor(opengl), SpecularColor::single);
    EXPECT_EQ(centerPixel(opengl), glm::ivec3(128, 64, 255));
    // Textbook faces with no texture to modulate keep one color (the notes' Gouraud lerps one).
    textbook.objects[0].texture.mode = TextureMode::decal;
    EXPECT_FALSE(splitsSpecular(textbook, textbook.objects[0]));
}

// The records keep both parts: each vertex's color is the primary, 0.8, and its specular
// 0.2; the scan line's specular at a pixel (spanValuesAt, its specular slot) is 0.2, and the pixel's bytes
// are texture * color + specular, as the values panel prints them.
TEST(Specular, TheRecordsKeepBothParts) {
    Scene s = headOn(Convention::opengl, ShadingMode::gouraud);
    s.specular = SpecularColor::separate;
    s.specularGiven = true;
    Timeline t = record(s);
    ASSERT_EQ(t.vertices().size(), 4u);
    for (const VertexRecord& v : t.vertices()) {
        EXPECT_TRUE(v.splitSpecular);
        EXPECT_NEAR(v.color.r, 0.8f, 1e-6);
        EXPECT_NEAR(v.specular.r, 0.2f, 1e-6);
    }
    ASSERT_FALSE(t.polygons().empty());
    for (const PolygonRecord& p : t.polygons()) EXPECT_TRUE(p.splitSpecular);
    int checked = 0;
    for (const ScanlineRecord& line : t.scanlines())
        for (int x = line.xleft; x <= line.xright; ++x, ++checked) {
            EXPECT_NEAR(spanColorAt(line, x).g, 0.8f, 1e-5);
            EXPECT_NEAR(spanValuesAt(line, x).vec3(line.layout, Slot::specular).g, 0.2f, 1e-5);
        }
    EXPECT_GT(checked, 100);
    for (const PixelRecord& px : t.pixels()) EXPECT_EQ(px.newColor[1], 102);
}

}  // namespace
}  // namespace rs
