// Topic 4's shadow buffer: loading worked by hand (every element starts at 1.0 and keeps
// the smallest pseudodepth), the test at one pixel, and the method measured against rays
// cast towards the light: acne with no bias, peter-panning with too much, jagged edges at a
// low resolution, and under 0.5% of visible pixels wrong at 2048 with the default bias.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "core/io/scene_json.h"
#include "core/pipeline/pipeline.h"
#include "core/raster/depth_plane.h"
#include "core/raster/span_kernel.h"
#include "core/shadow/shadow_buffer.h"
#include "core/pipeline/shadow_cache.h"
#include "core/measure/shadow_reference.h"
#include "core/trace/span_values.h"
#include "core/trace/timeline.h"

namespace rs {
namespace {

const std::string kScenes = std::string(RASTERSTEP_SOURCE_DIR) + "/assets/scenes/";

// Planes facing a light straight above at (0, 4, 0); the light camera looks down at them
// (viewAngle 60, near 1, far 10), so the middle element sees the planes' middles.
Scene planesUnderALight(std::vector<float> heights) {
    Scene s;
    s.width = 64;
    s.height = 48;
    Light l;
    l.position = glm::vec4(0, 4, 0, 1);
    s.lights.push_back(l);
    for (float h : heights) {
        Object plane;
        plane.mesh = makePlane(1);
        plane.transform = glm::scale(glm::translate(glm::mat4(1), glm::vec3(0, h, 0)), glm::vec3(h > 0 ? 0.5f : 3, 1, h > 0 ? 0.5f : 3));
        s.objects.push_back(plane);
    }
    s.shadows.method = ShadowMethod::buffer;
    s.shadows.resolution = 64;
    s.shadows.nearDist = 1;
    s.shadows.farDist = 10;
    s.shadows.viewAngle = 60;
    s.shadows.slopeBias = 0;
    return s;
}

// The pseudodepth of a point at distance z in front of a camera with near n and far f, as
// the window keeps it: (1 + (f + n)/(f - n) - 2 f n / ((f - n) z)) / 2.
double pseudodepth(double z, double n, double f) { return (1 + (f + n) / (f - n) - 2 * f * n / ((f - n) * z)) / 2; }

// The light pass's depth plane, worked by hand: corners (0.5, 0.5) at depth 0.25, (4.5, 0.5)
// at 0.75 and (0.5, 4.5) at 0.25 rise by 0.5 / 4 = 0.125 a pixel in x and not at all in y,
// so at pixel (0, 0), whose center is the first corner, the depth is 0.25. Listed
// clockwise the triangle starts from its second corner and gives the same plane. The
// offset is the slope bias times the larger slope, 0.125; the depth at pixel 3 of row 2 is
// 0.25 + 3 x 0.125 = 0.625, pushed back by 2 x 0.125 to 0.875, and 0.875 (2^24 - 1)
// = 14680063.125 rounds to 14680063. Past the far plane the depth clamps to 2^24 - 1.
TEST(ShadowBuffer, TheLightPassDepthPlaneWorkedByHand) {
    RasterPolygon t;
    auto corner = [](float x, float y, float z) { RasterVertex v; v.screen = {x, y}; v.depth = z; return v; };
    t.corners = {corner(0.5f, 0.5f, 0.25f), corner(4.5f, 0.5f, 0.75f), corner(0.5f, 4.5f, 0.25f)};
    RasterPolygon clockwise = t;
    std::swap(clockwise.corners[1], clockwise.corners[2]);
    for (const RasterPolygon* p : {&t, &clockwise}) {
        DepthPlane plane = depthPlane(*p, 2.0f);
        ASSERT_TRUE(plane.valid);
        EXPECT_EQ(plane.dzdx, 0.125f);
        EXPECT_EQ(plane.dzdy, 0.0f);
        EXPECT_EQ(plane.z0, 0.25f);
        EXPECT_EQ(plane.offset, 0.25f);
        SpanInput in;
        in.plane = true;
        in.z0 = plane.z0, in.dzdx = plane.dzdx, in.dzdy = plane.dzdy, in.offset = plane.offset;
        in.x0 = 1, in.y = 2;
        EXPECT_EQ(planeDepth(in, 2), 0.875f);
        EXPECT_EQ(depthAt(in, 2), 14680063);
        EXPECT_EQ(depthAt(in, 20), 16777215);  // 0.25 + 21 x 0.125 + 0.25: past 1, clamped
    }
    // A triangle with its corners in a line has no plane (the tiler keeps its own).
    RasterPolygon flat = t;
    flat.corners[2] = corner(8.5f, 0.5f, 0.5f);
    EXPECT_FALSE(depthPlane(flat, 2.0f).valid);
}

TEST(ShadowBuffer, LoadingKeepsTheSmallestPseudodepthWorkedByHand) {
    // n = 1, f = 10: the floor at distance 4 has 11/18 + ... = (1 + 11/9 - 20/36) / 2 = 0.8333.
    EXPECT_NEAR(pseudodepth(4, 1, 10), 0.83333333, 1e-7);
    Scene floorOnly = planesUnderALight({0});
    std::vector<Framebuffer> targets = clearedTargets(floorOnly);
    ASSERT_EQ(targets.size(), 2u);
    for (std::uint32_t d : targets[1].depth) ASSERT_EQ(d, kDepthFar) << "every element starts at 1.0";
    Timeline t = record(floorOnly);
    std::int64_t last = t.stepCount() - 1;
    Framebuffer loaded = t.frameAt(last, 1);
    EXPECT_NEAR(loaded.depthAt(32, 32) / double(kDepthFar), pseudodepth(4, 1, 10), 2e-6);
    // A small square at height 1 (distance 3) above the floor: the middle keeps the nearer.
    Scene two = planesUnderALight({0, 1});
    Framebuffer both = record(two).frameAt(record(two).stepCount() - 1, 1);
    EXPECT_NEAR(both.depthAt(32, 32) / double(kDepthFar), pseudodepth(3, 1, 10), 2e-6);
    EXPECT_NEAR(both.depthAt(2, 2) / double(kDepthFar), loaded.depthAt(2, 2) / double(kDepthFar), 1e-9)
        << "outside the square, the floor";
    // Each loading step records the element's old and new d[i][j].
    int loads = 0;
    for (std::int64_t step = 0; step < t.stepCount(); ++step) {
        StepInfo info = t.at(step);
        if (info.kind != StepKind::pixel || t.stages()[std::size_t(info.stage)].target != 1) continue;
        const PixelRecord& px = t.pixels()[std::size_t(info.pixel)];
        EXPECT_EQ(px.oldDepth(), kDepthFar);
        EXPECT_LT(px.depth(), kDepthFar);
        ++loads;
    }
    EXPECT_EQ(loads, 64 * 64) << "the floor fills the light's whole view";
}

// The test at one pixel: P under the square is in shadow (d = its pseudodepth 3 < D at 4),
// P beside it is not; the recorded flag and the lookup from the scan line's record agree.
TEST(ShadowBuffer, ThePixelTestFindsTheSquaresShadow) {
    Scene s = planesUnderALight({0, 1});
    s.camera.set({0, 6, 0.01f}, {0, 0, 0}, {0, 0, -1});
    s.camera.setShape(60, 64.0f / 48, 1, 20);
    Timeline t = record(s);
    Framebuffer buffer = t.frameAt(t.stepCount() - 1, 1);
    int shadowed = 0, lit = 0, checked = 0;
    for (std::int64_t step = 0; step < t.stepCount(); ++step) {
        StepInfo info = t.at(step);
        if (info.kind != StepKind::pixel || t.stages()[std::size_t(info.stage)].target != 0) continue;
        const PolygonRecord& p = t.polygons()[std::size_t(info.polygon)];
        if (p.object != 0) continue;  // the floor
        const PixelRecord& px = t.pixels()[std::size_t(info.pixel)];
        const ScanlineRecord& line = t.scanlines()[std::size_t(info.scanline)];
        ShadowLookup look = lookUpShadow(spanValuesAt(line, px.x).vec4(line.layout, Slot::lightClip), buffer, s.shadows.bias);
        EXPECT_EQ(look.shadowed, (px.flags & kPixelShadowed) != 0);
        EXPECT_TRUE(p.shadowTested);
        if (look.inside) {
            EXPECT_NEAR(look.D, pseudodepth(4, 1, 10), 0.01) << "the floor, about 4 below the light";
        }
        shadowed += look.shadowed;
        lit += !look.shadowed;
        ++checked;
    }
    EXPECT_GT(checked, 500);
    EXPECT_GT(shadowed, 20);
    EXPECT_GT(lit, 20);
}

// Against rays cast towards the light, on the example scene at 160 x 120.
ShadowErrors errorsOf(Scene s) {
    resize(s, 160, 120);
    return compareShadows(shadowVerdicts(s), shadowReference(s));
}

TEST(ShadowBuffer, AgainstTheRayCastReference) {
    Scene s = loadScene(kScenes + "shadow-buffer.json");
    ShadowErrors good = errorsOf(s);
    std::printf("2048, bias %.4f, slope %.1f: %lld of %lld visible pixels wrong (%lld acne, %lld missed)\n",
                double(s.shadows.bias), double(s.shadows.slopeBias), (long long)(good.acne + good.missed),
                (long long)good.visible, (long long)good.acne, (long long)good.missed);
    EXPECT_GT(good.visible, 5000);
    EXPECT_LT(good.wrongShare(), 0.005);
    // Acne: no bias at all, and faces shadow themselves.
    Scene noBias = s;
    noBias.shadows.bias = 0;
    noBias.shadows.slopeBias = 0;
    ShadowErrors acne = errorsOf(noBias);
    EXPECT_GT(acne.acne, 10 * (good.acne + 5)) << "acne with no bias";
    // Peter-panning: a bias so large the shadow comes loose from its caster.
    Scene panning = s;
    panning.shadows.bias = 0.15f;
    ShadowErrors loose = errorsOf(panning);
    EXPECT_GT(loose.missed, 5 * (good.missed + 5)) << "too much bias: shadows missed";
    std::printf("no bias: %lld acne; bias 0.15: %lld missed\n", (long long)acne.acne, (long long)loose.missed);
    // Jagged edges: a 64 x 64 buffer misses and invents far more at the shadows' edges.
    Scene coarse = s;
    coarse.shadows.resolution = 64;
    ShadowErrors jagged = errorsOf(coarse);
    EXPECT_GT(jagged.acne + jagged.missed, 3 * (good.acne + good.missed + 5)) << "jagged at 64 x 64";
    std::printf("64 x 64: %lld wrong\n", (long long)(jagged.acne + jagged.missed));
}

// A small near distance spends the pseudodepth's precision close to the light: at the
// scene's distances (about 4 to 8 from it) D changes little per unit, so the same
// constant bias stands for a far longer distance and shadows come loose (and the 24-bit
// steps grow). Near 0.01 against the scene's 2, same far, same bias.
TEST(ShadowBuffer, ASmallNearDistanceLosesPrecision) {
    Scene s = loadScene(kScenes + "shadow-buffer.json");
    ShadowErrors good = errorsOf(s);
    Scene nearby = s;
    nearby.shadows.nearDist = 0.01f;
    ShadowErrors poor = errorsOf(nearby);
    std::printf("near 2: %lld wrong; near 0.01: %lld wrong (%lld missed)\n", (long long)(good.acne + good.missed),
                (long long)(poor.acne + poor.missed), (long long)poor.missed);
    EXPECT_GT(poor.acne + poor.missed, 5 * (good.acne + good.missed + 5));
}

// The fast path and the recorder give the same image with a shadow buffer, in each shading.
TEST(ShadowBuffer, TheFastPathAndTheRecorderAgree) {
    Scene s = loadScene(kScenes + "shadow-buffer.json");
    resize(s, 160, 120);
    s.shadows.resolution = 256;
    for (ShadingMode shading : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong}) {
        s.shading = shading;
        Timeline t = record(s);
        EXPECT_EQ(t.frameAt(t.stepCount() - 1).color.rgb, render(s, 1).rgb) << int(shading);
        EXPECT_EQ(render(s, 1).rgb, render(s, 3).rgb) << int(shading);
    }
}

// The notes: loaded once while only the eye moves, loaded again when an object or the light
// moves. Each cached image is the uncached one, bit for bit.
TEST(ShadowBuffer, LoadedOnceWhileOnlyTheEyeMoves) {
    Scene s = loadScene(kScenes + "shadow-buffer.json");
    resize(s, 160, 120);
    s.shadows.resolution = 256;
    ShadowCache cache;
    EXPECT_EQ(render(s, cache).rgb, render(s).rgb);
    EXPECT_EQ(cache.loads(), 1);
    for (int i = 0; i < 3; ++i) {  // the eye moves (and the image size changes): no loading
        s.camera.slide(0.3f, 0.1f, 0.2f);
        if (i == 2) resize(s, 200, 150);
        EXPECT_EQ(render(s, cache).rgb, render(s).rgb);
    }
    EXPECT_EQ(cache.loads(), 1) << "only the eye moved";
    s.objects[1].transform = glm::translate(s.objects[1].transform, glm::vec3(0.2f, 0, 0));  // the box moves
    EXPECT_EQ(render(s, cache).rgb, render(s).rgb);
    EXPECT_EQ(cache.loads(), 2) << "an object moved";
    s.lights[0].position.x += 0.5f;  // the light moves
    EXPECT_EQ(render(s, cache).rgb, render(s).rgb);
    EXPECT_EQ(cache.loads(), 3) << "the light moved";
    s.yAngle = 10;  // the whole scene turns (the notes' spin): the objects move relative to the light
    render(s, cache);
    EXPECT_EQ(cache.loads(), 4) << "the scene turned";
}

}  // namespace
}  // namespace rs
