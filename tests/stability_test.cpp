// Where methods fail: degenerate and extreme polygons, geometry behind the eye or across
// the near plane. Nothing crashes, nothing is written outside the image (the sanitizer
// build checks every access), and no NaN reaches a pixel or a record.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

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
        ASSERT_TRUE(finite(s.left.vec3(s.layout, Slot::normal)) && finite(s.right.vec3(s.layout, Slot::normal)));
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
        const std::optional<FragmentRecord> sideKept = t.side(std::int64_t(i));
        const FragmentRecord* side = orNull(sideKept);
        ASSERT_NE(side, nullptr) << "lit Phong keeps m and P per pixel";
        ASSERT_TRUE(finite(side->m) && finite(side->vec3(Slot::eye))) << "pixel record " << i;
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

namespace rs {
namespace {

// The battery: 10,000 degenerate and extreme polygons, the cases where the tiler's
// methods fail, through render, record, stream, countRun and explain. Nothing crashes
// or writes outside a buffer (the sanitizer build checks every access and every float
// conversion), no record holds a NaN, and the recording stays within its memory.
struct Battery {
    Scene screen;  // 2D: collinear, zero area, coincident corners, slivers, bow-ties, +-1e7
    Scene solid;   // 3D: through the eye, across the near plane, behind it, edge-on
};

Battery degenerateBattery(int count) {
    Battery b;
    b.screen.width = b.solid.width = 64;
    b.screen.height = b.solid.height = 48;
    b.solid.camera.set({0, 0, 0}, {0, 0, -1}, {0, 1, 0});
    b.solid.camera.setShape(60, 64.0f / 48.0f, 0.5f, 50);
    std::mt19937 random(2026);
    std::uniform_real_distribution<float> u(-8, 72), tiny(-1e-4f, 1e-4f), depth(-10, 10);
    Object triangles;
    auto color = [&] { return glm::vec3(u(random) / 80, 0.5f, 1); };
    for (int i = 0; i < count; ++i) {
        glm::vec2 a(u(random), u(random)), b2(u(random), u(random));
        std::vector<glm::vec2> v;
        switch (i % 8) {
            case 0: v = {a, b2, a + 0.5f * (b2 - a)}; break;                           // collinear
            case 1: v = {a, a, a}; break;                                              // a point
            case 2: v = {a, a, b2, b2}; break;                                         // coincident corners
            case 3: v = {a, a + glm::vec2(tiny(random), 0), a + glm::vec2(0, 40)}; break;  // a sliver
            case 4: v = {a, b2, glm::vec2(a.x, b2.y), glm::vec2(b2.x, a.y)}; break;    // a bow-tie
            case 5:
                if (i % 400 == 5) v = {{-1e7f, -1e7f}, {1e7f, -1e7f}, {0, 1e7f}};       // +-1e7: the whole image
                else v = {a, a + glm::vec2(1e-3f, 0), a + glm::vec2(0, 1e-3f)};         // smaller than a pixel
                break;
            default: {
                // 3D: a triangle through the eye, across the near plane, behind it, or edge-on.
                glm::vec3 p(depth(random), depth(random), depth(random));
                int base = int(triangles.mesh.positions.size());
                triangles.mesh.positions.push_back(p);
                triangles.mesh.positions.push_back(i % 8 == 6 ? glm::vec3(0) : -p);  // through the eye / mirrored
                triangles.mesh.positions.push_back(glm::vec3(p.x, p.y, 0.5f));       // at the near plane's depth
                triangles.mesh.faces.push_back({base, base + 1, base + 2});
                continue;
            }
        }
        std::vector<glm::vec3> colors(v.size());
        for (glm::vec3& c : colors) c = color();
        b.screen.screenPolygons.push_back({v, colors});
    }
    triangles.mesh.colors.assign(triangles.mesh.positions.size(), glm::vec3(0.2f, 0.8f, 0.4f));
    b.solid.objects.push_back(triangles);
    return b;
}

bool finiteRecord(const ScanlineRecord& s) {
    return finite(s.colorleft) && finite(s.colorright) && finite(s.colorinc) && finite(s.left.vec3(s.layout, Slot::normal)) && finite(s.right.vec3(s.layout, Slot::normal)) &&
           std::isfinite(s.xl) && std::isfinite(s.xr) && std::isfinite(s.fleft) && std::isfinite(s.fright) &&
           std::isfinite(s.q0) && std::isfinite(s.qinc) && finite(s.cq0) && finite(s.cqinc) && std::isfinite(s.g0) &&
           std::isfinite(s.ginc);
}

TEST(Battery, TenThousandDegeneratePolygonsCrashNothingAndLeaveNoNaN) {
    Battery battery = degenerateBattery(10000);
    int polygons = 0;
    for (Scene* scene : {&battery.screen, &battery.solid}) {
        for (Convention convention : {Convention::opengl, Convention::textbook}) {
            for (ShadingMode shading : {ShadingMode::gouraud, ShadingMode::phong}) {
                scene->convention = convention;
                scene->shading = shading;
                if (scene == &battery.solid) scene->lights = shading == ShadingMode::phong ? std::vector<Light>{Light{}}
                                                                                            : std::vector<Light>{};
                Image image = render(*scene);
                Timeline t;
                t.budget = 256 << 20;
                record(*scene, t);
                ASSERT_FALSE(t.truncated()) << "within 256 MB";
                // The memory is what the records need: the counted estimate, give or take growth.
                RunCounts counts = countRun(*scene);
                EXPECT_EQ(counts.steps, t.stepCount());
                EXPECT_LE(t.bytes(), 3 * counts.bytes + (8 << 20));
                EXPECT_EQ(image.rgb, t.frameAt(t.stepCount() - 1).color.rgb) << "recording = fast path";
                expectSaneTimeline(*scene, t);
                for (const ScanlineRecord& s : t.scanlines()) ASSERT_TRUE(finiteRecord(s));
                for (const PolygonRecord& p : t.polygons())
                    for (int i = 0; i < std::min(p.cornerCount, kMaxRecordedCorners); ++i)
                        ASSERT_TRUE(std::isfinite(p.corners[i].screen.x) && std::isfinite(p.corners[i].screen.y) &&
                                    std::isfinite(p.corners[i].depth) && finite(p.corners[i].color));
                for (std::size_t i = 0; i < t.pixels().size(); ++i) {
                    const std::optional<FragmentRecord> sideKept = t.side(std::int64_t(i));
                    const FragmentRecord* side = orNull(sideKept);
                    ASSERT_TRUE(!side || (finite(side->m) && finite(side->vec3(Slot::eye))));
                }
                polygons += int(t.polygons().size());
                // A stream of a window and the explanation of a few pixels.
                std::int64_t seen = 0;
                stream(*scene, [&](const StreamStep&) { return ++seen < 1000; });
                EXPECT_EQ(seen, std::min<std::int64_t>(1000, t.stepCount()));
                for (glm::ivec2 p : {glm::ivec2(0, 0), glm::ivec2(31, 23), glm::ivec2(63, 47)}) {
                    Explanation e = explain(*scene, p.x, p.y);
                    for (const Fragment& f : e.fragments) ASSERT_TRUE(finite(f.detail.color) && std::isfinite(f.detail.g));
                }
            }
        }
    }
    EXPECT_GT(polygons, 1000) << "the battery reached the tiler";
}

}  // namespace
}  // namespace rs
