// The oracle: core's shading function in the opengl convention against real OpenGL
// (glref under OSMesa, Mesa's llvmpipe) on flat-shaded tiles.
//
// Each scene is an 8 x 8 grid of tiles, each a quad with its own random unit normal,
// random material and random depth, lit by 1 to 8 random lights (directional, and
// positional with attenuation). Flat shading colors a quad by its last (provoking)
// vertex, so core shades that vertex and the tile's center pixel must equal it.
#include <gtest/gtest.h>

#include <random>

#include "app/glref/osmesa_context.h"
#include "core/image/image.h"
#include "core/scene/scene.h"
#include "core/shading/shading.h"

namespace rs {
namespace {

constexpr int kTiles = 8;       // tiles per side
constexpr int kTilePixels = 16;  // pixels per tile side
constexpr int kSide = kTiles * kTilePixels;

struct Random {
    std::mt19937 engine;
    float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(engine); }
    glm::vec3 color(float hi = 1) { return {uniform(0, hi), uniform(0, hi), uniform(0, hi)}; }
    glm::vec3 unitVector() {
        for (;;) {
            glm::vec3 p(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
            float length = glm::length(p);
            if (length > 0.1f && length <= 1) return p / length;
        }
    }
};

Light randomLight(Random& random) {
    Light light;
    if (random.uniform(0, 1) < 0.5f) {
        light.position = glm::vec4(random.unitVector(), 0);  // directional
    } else {
        light.position = glm::vec4(random.uniform(-6, 6), random.uniform(-6, 6), random.uniform(-9, 3), 1);
        light.constantAttenuation = random.uniform(0.5f, 1.5f);
        light.linearAttenuation = random.uniform(0, 0.3f);
        light.quadraticAttenuation = random.uniform(0, 0.1f);
    }
    light.ambient = random.color(0.5f);
    light.diffuse = random.color();
    light.specular = random.color();
    return light;
}

Material randomMaterial(Random& random) {
    Material m;
    m.ambient = random.color();
    m.diffuse = random.color();
    m.specular = random.color();
    m.emission = random.color(0.3f);
    m.shininess = random.uniform(1, 128);
    return m;
}

// A camera at the origin looking down -z, so world coordinates are eye coordinates
// and a tile's corners can be placed on exact pixel boundaries at any depth.
Scene tileScene(Random& random) {
    Scene scene;
    scene.width = scene.height = kSide;
    scene.shading = ShadingMode::flat;
    scene.camera.set({0, 0, 0}, {0, 0, -1}, {0, 1, 0});
    scene.camera.setShape(90, 1, 0.5f, 100);
    scene.globalAmbient = random.color(0.3f);
    int lightCount = 1 + int(random.uniform(0, 8)) % 8;
    for (int i = 0; i < lightCount; ++i) scene.lights.push_back(randomLight(random));
    scene.materials.clear();
    for (int ty = 0; ty < kTiles; ++ty)
        for (int tx = 0; tx < kTiles; ++tx) {
            // Window x in [x0, x0 + 16] maps to ndc x / 128 - 1, and at depth z (< 0) with a
            // 90 degree view the eye x is ndc * -z.
            float z = random.uniform(-8, -1.5f);
            auto corner = [&](int px, int py) {
                return glm::vec3((float(px) / (kSide / 2) - 1) * -z, (float(py) / (kSide / 2) - 1) * -z, z);
            };
            int x0 = tx * kTilePixels, y0 = ty * kTilePixels;
            Object tile;
            tile.mesh.positions = {corner(x0, y0), corner(x0 + kTilePixels, y0),
                                   corner(x0 + kTilePixels, y0 + kTilePixels), corner(x0, y0 + kTilePixels)};
            tile.mesh.normals.assign(4, random.unitVector());
            tile.mesh.colors.assign(4, glm::vec3(1));
            tile.mesh.faces = {{0, 1, 2, 3}};
            tile.material = int(scene.materials.size());
            scene.materials.push_back(randomMaterial(random));
            scene.objects.push_back(tile);
        }
    return scene;
}

TEST(GlrefOracle, FlatTilesMatchCoreShadingExactly) {
    Random random{std::mt19937(20261212)};
    int scenes = 500, compared = 0, differing = 0, maxDifference = 0, interior = 0;
    int directional = 0, positional = 0;  // lights, counted
    glref::OsmesaRenderer renderer;
    for (int s = 0; s < scenes; ++s) {
        Scene scene = tileScene(random);
        Image gl = renderer.render(scene);
        for (const Light& light : scene.lights) (light.position.w == 0 ? directional : positional)++;
        std::vector<Light> eyeLights;
        for (const Light& light : scene.lights) eyeLights.push_back(toEyeSpace(light, scene.camera.viewMatrix()));

        for (std::size_t k = 0; k < scene.objects.size(); ++k) {
            const Object& tile = scene.objects[k];
            // Core: the provoking (last) vertex of the quad, shaded the OpenGL way.
            Shading shading = shade(Convention::opengl, tile.mesh.positions[3], tile.mesh.normals[3],
                                    scene.materials[tile.material], eyeLights.data(), int(eyeLights.size()),
                                    scene.globalAmbient);
            // OpenGL: the tile's center pixel (window y up; Image rows top first).
            int cx = int(k % kTiles) * kTilePixels + kTilePixels / 2;
            int cy = int(k / kTiles) * kTilePixels + kTilePixels / 2;
            const std::uint8_t* pixel = gl.at(cx, kSide - 1 - cy);
            int difference = 0;
            for (int c = 0; c < 3; ++c) {
                difference = std::max(difference, std::abs(int(pixel[c]) - int(toByte(shading.color[c]))));
                interior += pixel[c] > 0 && pixel[c] < 255;  // a channel not clamped away
            }
            ++compared;
            differing += difference > 0;
            maxDifference = std::max(maxDifference, difference);
        }
    }
    std::printf("oracle: %d tiles in %d scenes under %d directional and %d positional lights: %d differ, "
                "max difference %d (0..255); %d of %d channels inside 1..254\n", compared, scenes, directional,
                positional, differing, maxDifference, interior, 3 * compared);
    EXPECT_EQ(maxDifference, 0);
    EXPECT_EQ(differing, 0);
    EXPECT_GT(interior, compared);  // most channels carry a real value, not a clamped 0 or 255
}

TEST(GlrefOracle, ImageTopRowIsTheTop) {
    // A red rectangle over the bottom half in window coordinates (y up): rows 0..7 of the
    // 16-row image, counted from the bottom, so the image's top 8 rows stay background.
    Scene scene;
    scene.width = 8;
    scene.height = 16;
    scene.background = glm::vec3(0);
    scene.screenPolygons.push_back({{{0, 0}, {8, 0}, {8, 8}, {0, 8}}, std::vector<glm::vec3>(4, {1, 0, 0})});
    Image image = glref::renderOsmesa(scene);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 8; ++x) EXPECT_EQ(image.at(x, y)[0], y < 8 ? 0 : 255) << x << "," << y;
}

TEST(GlrefOracle, NotesTriangleIsBlueOnWhite) {
    // Topic 6: the blue triangle under GL_LIGHT0, by hand. colorBlue reflects only blue, so
    // red = green = 0. Blue = 0.2 (global ambient) + 0.6 (amb0) + 0.5 (diff0) * lambert, and
    // lambert = 5 / |L - P| is smallest at the corner (-1, 0, 0): 5 / |(4, 6, 5)| = 0.570,
    // so blue >= 1.085 everywhere: every pixel of it is exactly (0, 0, 255), on white.
    Scene scene;
    scene.width = 64;
    scene.height = 48;
    Light light;
    light.position = {3, 6, 5, 1};
    light.ambient = {0.2f, 0.4f, 0.6f};
    light.diffuse = {0.8f, 0.9f, 0.5f};
    scene.lights = {light};
    scene.materials[0].ambient = scene.materials[0].diffuse = {0, 0, 1};
    Object triangle;
    triangle.mesh.positions = {{-1, 0, 0}, {0, -1, 0}, {1, 0, 0}};
    triangle.mesh.normals.assign(3, {0, 0, 1});
    triangle.mesh.faces = {{0, 1, 2}};
    scene.objects.push_back(triangle);
    scene.camera = defaultCamera(64.0f / 48);
    Image image = glref::renderOsmesa(scene);
    int blue = 0, white = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) {
            const std::uint8_t* p = image.at(x, y);
            blue += p[0] == 0 && p[1] == 0 && p[2] == 255;
            white += p[0] == 255 && p[1] == 255 && p[2] == 255;
        }
    EXPECT_GT(blue, 20);
    EXPECT_EQ(blue + white, 64 * 48);
}

}  // namespace
}  // namespace rs
