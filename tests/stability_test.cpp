// Where methods fail: degenerate and extreme polygons, geometry behind the eye or across
// the near plane. Nothing crashes, nothing is written outside the image (the sanitizer
// build checks every access), and no NaN reaches a pixel or a record.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/pipeline/explain.h"
#include "core/pipeline/pipeline.h"
#include "core/scene/mesh.h"

namespace rs {
namespace {

Scene screenScene(Convention convention) {
    Scene scene;
    scene.width = 32;
    scene.height = 24;
    scene.background = glm::vec3(0);
    scene.convention = convention;
    return scene;
}

void addTriangle(Scene& scene, glm::vec2 a, glm::vec2 b, glm::vec2 c) {
    scene.screenPolygons.push_back({{a, b, c}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}});
}

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Every record finite, every pixel inside the image.
void expectSaneTimeline(const Scene& scene, const Timeline& t) {
    for (const PixelRecord& p : t.pixels()) {
        ASSERT_GE(p.x, 0);
        ASSERT_LT(p.x, scene.width);
        ASSERT_GE(p.y, 0);
        ASSERT_LT(p.y, scene.height);
    }
    for (const ScanlineRecord& s : t.scanlines()) {
        ASSERT_TRUE(finite(s.colorleft) && finite(s.colorright) && finite(s.colorinc));
        ASSERT_TRUE(finite(s.mleft) && finite(s.mright));
        ASSERT_TRUE(std::isfinite(s.xl) && std::isfinite(s.xr));
    }
}

std::size_t writes(const Timeline& t) {
    std::size_t n = 0;
    for (const PixelRecord& p : t.pixels()) n += (p.flags & kPixelWritten) != 0;
    return n;
}

class BothConventions : public ::testing::TestWithParam<Convention> {};

TEST_P(BothConventions, DegeneratePolygonsFillNothing) {
    Scene scene = screenScene(GetParam());
    addTriangle(scene, {2, 2}, {10, 10}, {20, 20});       // collinear
    addTriangle(scene, {5.5f, 5.5f}, {5.5f, 5.5f}, {5.5f, 5.5f});  // a point
    addTriangle(scene, {3, 3}, {3, 3}, {12, 7});            // repeated vertex: a segment
    scene.screenPolygons.push_back({{{1, 1}, {9, 1}}, {{1, 1, 1}, {1, 1, 1}}});  // two corners
    Timeline t = record(scene);
    expectSaneTimeline(scene, t);
    EXPECT_EQ(writes(t), 0u);
}

TEST_P(BothConventions, HorizontalEdgesAndOnePixelSpans) {
    Scene scene = screenScene(GetParam());
    addTriangle(scene, {4, 4}, {12, 4}, {8, 12});       // horizontal bottom edge
    addTriangle(scene, {14, 20}, {22, 12}, {30, 20});   // horizontal top edge
    addTriangle(scene, {20.2f, 1}, {20.8f, 1}, {20.5f, 9});  // a sliver, spans of one pixel
    Timeline t = record(scene);
    expectSaneTimeline(scene, t);
    bool onePixelSpan = false;
    for (const ScanlineRecord& s : t.scanlines()) onePixelSpan = onePixelSpan || s.xleft == s.xright;
    EXPECT_TRUE(onePixelSpan);
    EXPECT_GT(writes(t), 40u);
}

TEST_P(BothConventions, HugeAndOffscreenCoordinates) {
    Scene scene = screenScene(GetParam());
    addTriangle(scene, {-1e6f, -1e6f}, {1e6f, -1e6f}, {0, 1e6f});  // covers the whole image
    addTriangle(scene, {100, 100}, {140, 100}, {120, 130});        // wholly off screen
    addTriangle(scene, {-50, 5}, {-10, 5}, {-30, 20});             // off the left side
    Timeline t = record(scene);
    expectSaneTimeline(scene, t);
    EXPECT_EQ(writes(t), std::size_t(scene.width * scene.height));  // only the first one draws
    EXPECT_EQ(render(scene).rgb, t.frameAt(t.stepCount() - 1).color.rgb);
}

TEST_P(BothConventions, NaNAndInfiniteCoordinatesDrawNothing) {
    // The loader refuses them (JSON has neither); a scene built in code must not crash.
    Scene scene = screenScene(GetParam());
    float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    addTriangle(scene, {nan, 2}, {10, 10}, {3, 20});
    addTriangle(scene, {inf, 2}, {10, 10}, {3, 20});
    addTriangle(scene, {-inf, -inf}, {inf, -inf}, {0, inf});
    Timeline t = record(scene);
    expectSaneTimeline(scene, t);
    EXPECT_EQ(writes(t), 0u);
}

INSTANTIATE_TEST_SUITE_P(Conventions, BothConventions, ::testing::Values(Convention::opengl, Convention::textbook));

// A 3D scene: the camera at the origin looking down -z, one triangle placed by the test.
Scene eyeScene(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    Scene scene;
    scene.width = 32;
    scene.height = 24;
    scene.background = glm::vec3(0);
    scene.camera.set({0, 0, 0}, {0, 0, -1}, {0, 1, 0});
    scene.camera.setShape(60, 32.0f / 24.0f, 0.5f, 50);
    Object o;
    o.mesh.positions = {a, b, c};
    o.mesh.colors = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    o.mesh.faces = {{0, 1, 2}};
    scene.objects.push_back(o);
    return scene;
}

TEST(Clipping, BehindTheEyeDrawsNothing) {
    Scene scene = eyeScene({-1, -1, 2}, {1, -1, 2}, {0, 1, 2});  // z > 0: behind the camera
    Timeline t = record(scene);
    expectSaneTimeline(scene, t);
    EXPECT_EQ(writes(t), 0u);
    EXPECT_TRUE(t.polygons().empty()) << "clipped away before the tiler";
}

TEST(Clipping, CrossingTheNearPlaneIsCutNotFolded) {
    // One corner behind the eye (w < 0), two in front: dividing by w unclipped would fold
    // the triangle through infinity. Cut at the near plane, it covers the lower middle.
    Scene scene = eyeScene({-1, -1, -3}, {1, -1, -3}, {0, -1, 3});
    Timeline t = record(scene);
    expectSaneTimeline(scene, t);
    ASSERT_EQ(t.polygons().size(), 1u);
    EXPECT_TRUE(t.polygons()[0].clipped);
    EXPECT_EQ(t.polygons()[0].cornerCount, 4) << "a triangle cut by one plane is a quadrilateral";
    for (int i = 0; i < 4; ++i) EXPECT_GE(t.polygons()[0].corners[i].depth, 0.0f);
    EXPECT_GT(writes(t), 20u);
    // Every pixel it wrote is below the horizon (the triangle lies in the plane y = -1).
    for (const PixelRecord& p : t.pixels()) EXPECT_LT(p.y, scene.height / 2);
}

TEST(Clipping, GeometryBeyondTheFarPlaneIsCut) {
    Scene scene = eyeScene({-1, -1, -60}, {1, -1, -60}, {0, 1, -60});
    EXPECT_EQ(writes(record(scene)), 0u);
}

TEST(Phong, ZeroNormalsGiveNoNaN) {
    // Every corner's normal is zero: the lerped m is zero, and renormalizing it divides by
    // its length 0. The side data keeps m and P as the fragment step had them, and core
    // shades them again exactly as the tiler did, so a NaN anywhere would show here (a
    // NaN color would otherwise become byte 0 quietly).
    Scene scene = eyeScene({-1, -1, -3}, {1, -1, -3}, {0, 1, -3});
    scene.shading = ShadingMode::phong;
    scene.objects[0].mesh.normals = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    scene.lights.push_back(Light{});
    Timeline t = record(scene);
    expectSaneTimeline(scene, t);
    EXPECT_GT(writes(t), 0u);
    for (std::size_t i = 0; i < t.pixels().size(); ++i) {
        const PixelSide* side = t.side(std::int64_t(i));
        ASSERT_NE(side, nullptr) << "lit Phong keeps m and P per pixel";
        ASSERT_TRUE(finite(side->m) && finite(side->P)) << "pixel record " << i;
        ASSERT_TRUE(finite(pixelShading(scene, t.polygons()[0], *side).color)) << "pixel record " << i;
    }
}

TEST(Bytes, EveryFloatBecomesADefinedByte) {
    // toByte clamps first, so NaN, infinities and huge values never reach an undefined
    // float-to-int conversion: NaN and anything below 0 give 0, anything above 1 gives 255.
    EXPECT_EQ(toByte(std::numeric_limits<float>::quiet_NaN()), 0);
    EXPECT_EQ(toByte(-std::numeric_limits<float>::infinity()), 0);
    EXPECT_EQ(toByte(std::numeric_limits<float>::infinity()), 255);
    EXPECT_EQ(toByte(3e38f), 255);
    EXPECT_EQ(toByte(-3e38f), 0);
    EXPECT_EQ(toByte(0.5f), 128);  // 127.5 + 0.5 = 128, truncated
    EXPECT_EQ(toByte(1.0f / 255.0f * 2.49f), 2);
}

}  // namespace
}  // namespace rs
