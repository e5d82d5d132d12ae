// The oracle for the pipeline: core's tiler in the opengl convention against real OpenGL
// (glref under OSMesa, Mesa's llvmpipe).
//   Coverage: 2,000 random screen triangles, flat colors: not one pixel may differ.
//   Lit scenes: every example scene, flat and Gouraud: at least 99.9% of pixels
//   identical, no channel off by more than 1 inside a face; larger differences only on
//   edge pixels (whose coverage turns on float rounding), counted and printed.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "core/image/compare.h"
#include "core/io/scene_json.h"
#include "core/pipeline/pipeline.h"
#include "tests/oracle.h"
#include "core/scene/mesh.h"

namespace rs {
namespace {

// A point on the 1/256-pixel grid inside [lo, hi); every fourth one on a pixel center or
// corner, so that centers fall exactly on edges and the tie rule decides.
glm::vec2 gridPoint(std::mt19937& random, glm::vec2 lo, glm::vec2 hi) {
    auto pick = [&](float a, float b) {
        int steps = int((b - a) * 256);
        float v = a + float(std::uniform_int_distribution<int>(0, steps)(random)) / 256.0f;
        if (std::uniform_int_distribution<int>(0, 3)(random) == 0) v = std::floor(v) + (random() % 2 ? 0.5f : 0.0f);
        return v;
    };
    return {pick(lo.x, hi.x), pick(lo.y, hi.y)};
}

// 1,000 triangles, each in its own 32 x 32 cell of a 1280 x 800 image; in every third
// cell a second triangle shares an edge with the first (different color).
Scene coverageScene(unsigned seed) {
    std::mt19937 random(seed);
    Scene scene;
    scene.width = 1280;
    scene.height = 800;
    scene.background = glm::vec3(0);
    scene.shading = ShadingMode::flat;
    int cell = 32, n = 0;
    for (int cy = 0; cy < scene.height / cell; ++cy) {
        for (int cx = 0; cx < scene.width / cell; ++cx, ++n) {
            glm::vec2 lo(cx * cell + 1, cy * cell + 1), hi(cx * cell + cell - 1, cy * cell + cell - 1);
            glm::vec2 a = gridPoint(random, lo, hi), b = gridPoint(random, lo, hi), c = gridPoint(random, lo, hi);
            auto color = [&](int k) { return glm::vec3((k * 37 % 255 + 1) / 256.0f, (k * 91 % 255 + 1) / 256.0f, 1); };
            scene.screenPolygons.push_back({{a, b, c}, std::vector<glm::vec3>(3, color(n))});
            if (n % 3 == 0) {
                glm::vec2 d = gridPoint(random, lo, hi);
                scene.screenPolygons.push_back({{a, c, d}, std::vector<glm::vec3>(3, color(n + 5000))});
            }
        }
    }
    return scene;
}

TEST(PipelineOracle, CoverageOfRandomTrianglesIsExact) {
    std::size_t triangles = 0, covered = 0;
    for (unsigned seed : {1u, 2u}) {
        Scene scene = coverageScene(seed);
        Image core = render(scene), opengl = gl().render(scene);
        Comparison c = compare(core, opengl);
        for (std::size_t i = 0; i < core.rgb.size(); i += 3) covered += core.rgb[i + 2] != 0;
        triangles += 1000;
        EXPECT_EQ(c.differing, 0u) << "seed " << seed << ": max difference " << c.max;
    }
    std::printf("coverage: %zu cells (each 1 triangle, every third cell 2 sharing an edge), "
                "%zu pixels covered, 0 allowed to differ\n", triangles, covered);
    EXPECT_GT(covered, 100000u);
}

// Which face won each pixel (object * 2^20 + face; -1 the background), from the timeline.
std::vector<int> faceMap(const Scene& scene) {
    Timeline t = record(scene);
    std::vector<int> map(std::size_t(scene.width) * scene.height, -1);
    for (std::int64_t step = 0; step < t.stepCount(); ++step) {
        StepInfo info = t.at(step);
        if (info.kind != StepKind::pixel) continue;
        const PixelRecord& p = t.pixels()[info.pixel];
        if (!(p.flags & kPixelWritten)) continue;
        const PolygonRecord& polygon = t.polygons()[info.polygon];
        map[std::size_t(scene.height - 1 - p.y) * scene.width + p.x] = polygon.object * (1 << 20) + polygon.face;
    }
    return map;
}

struct Agreement {
    std::size_t pixels = 0, identical = 0, interiorDiffering = 0, edgeDiffering = 0;
    int interiorMax = 0, edgeMax = 0;
};

Agreement agreement(const Scene& scene) {
    Image core = render(scene), opengl = gl().render(scene);
    std::vector<int> faces = faceMap(scene);
    Agreement a;
    for (int y = 0; y < scene.height; ++y) {
        for (int x = 0; x < scene.width; ++x) {
            int d = 0;
            for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(core.at(x, y)[k] - opengl.at(x, y)[k]));
            ++a.pixels;
            if (d == 0) { ++a.identical; continue; }
            // An edge pixel: a different face (or the background) wins a neighbor.
            bool edge = false;
            int self = faces[std::size_t(y) * scene.width + x];
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= scene.width || ny >= scene.height) continue;
                    edge = edge || faces[std::size_t(ny) * scene.width + nx] != self;
                }
            if (edge) { ++a.edgeDiffering; a.edgeMax = std::max(a.edgeMax, d); }
            else { ++a.interiorDiffering; a.interiorMax = std::max(a.interiorMax, d); }
        }
    }
    return a;
}

class LitScene : public ::testing::TestWithParam<std::tuple<const char*, ShadingMode>> {};

TEST_P(LitScene, MatchesOpenGL) {
    auto [name, shading] = GetParam();
    Scene scene = loadScene(kScenes + name + ".json");
    scene.shading = shading;
    Agreement a = agreement(scene);
    double identical = 100.0 * double(a.identical) / double(a.pixels);
    std::printf("%s, %s: %zu of %zu pixels identical (%.4f%%); inside faces %zu differ (max %d); "
                "on edges %zu differ (max %d)\n", name, shading == ShadingMode::flat ? "flat" : "gouraud",
                a.identical, a.pixels, identical, a.interiorDiffering, a.interiorMax, a.edgeDiffering, a.edgeMax);
    EXPECT_GE(identical, 99.9);
    EXPECT_LE(a.interiorMax, 1);
}

INSTANTIATE_TEST_SUITE_P(Examples, LitScene,
                         ::testing::Combine(::testing::Values("topic6-triangle", "tiler-quad", "shared-edge", "lit-sphere",
                                                              "cube-directional", "teapot"),
                                            ::testing::Values(ShadingMode::flat, ShadingMode::gouraud)));

// The camera inside a box of floor and walls, so that faces cross the near plane and
// reach far past the image's sides.
TEST(PipelineOracle, ClippedAtTheNearPlaneMatchesOpenGL) {
    Scene scene;
    scene.width = 320;
    scene.height = 240;
    scene.camera.set({0.3f, 0.2f, 0.5f}, {0, -0.2f, -1}, {0, 1, 0});
    scene.camera.setShape(70, 320.0f / 240.0f, 0.3f, 20);
    Light light;
    light.position = {1, 2, 1, 1};
    scene.lights.push_back(light);
    Object floor;
    floor.mesh = makePlane(6);
    floor.transform = glm::scale(glm::translate(glm::mat4(1), glm::vec3(0, -1, 0)), glm::vec3(4, 1, 4));
    scene.objects.push_back(floor);
    Object cube;
    cube.mesh = makeCube();
    cube.transform = glm::translate(glm::mat4(1), glm::vec3(0.2f, -0.3f, 0.2f));  // the eye is inside it
    scene.objects.push_back(cube);
    // The scene does what it is for: faces cut by the near plane, and a full image.
    Timeline t = record(scene);
    int clipped = 0;
    for (const PolygonRecord& p : t.polygons()) clipped += p.clipped;
    EXPECT_GT(clipped, 4);
    std::printf("near plane: %d of %zu polygons clipped\n", clipped, t.polygons().size());
    for (ShadingMode shading : {ShadingMode::flat, ShadingMode::gouraud}) {
        scene.shading = shading;
        Agreement a = agreement(scene);
        double identical = 100.0 * double(a.identical) / double(a.pixels);
        std::printf("near plane, %s: %.4f%% identical; inside %zu differ (max %d), edges %zu (max %d)\n",
                    shading == ShadingMode::flat ? "flat" : "gouraud", identical, a.interiorDiffering,
                    a.interiorMax, a.edgeDiffering, a.edgeMax);
        EXPECT_GE(identical, 99.9);
        EXPECT_LE(a.interiorMax, 1);
    }
}

}  // namespace
}  // namespace rs
