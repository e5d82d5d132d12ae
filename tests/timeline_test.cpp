// The steppable state: the last step of a recording is the fast path's image, bit for bit;
// stepping back undoes exactly; steps by scan line, polygon and stage land on those records.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <random>
#include <stdexcept>
#include <thread>

#include "core/io/scene_json.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/workers.h"
#include "core/trace/stream.h"
#include "tests/same_bits.h"

namespace rs {
namespace {

const std::string kScenes = std::string(RASTERSTEP_SOURCE_DIR) + "/assets/scenes/";
const char* kExampleScenes[] = {"topic6-triangle", "tiler-quad", "shared-edge", "lit-sphere", "cube-directional", "teapot",
                                "textured-cube", "topic3-textures", "textured-cube-modulate"};

bool sameFrame(const Framebuffer& a, const Framebuffer& b) {
    return a.color.rgb == b.color.rgb && a.depth == b.depth;
}

class EveryExample : public ::testing::TestWithParam<std::tuple<const char*, ShadingMode, Convention>> {};

TEST_P(EveryExample, LastStepIsTheFastPathImage) {
    auto [name, shading, convention] = GetParam();
    Scene scene = loadScene(kScenes + name + ".json");
    scene.shading = shading;
    scene.convention = convention;
    Timeline t = record(scene);
    Image last = t.frameAt(t.stepCount() - 1).color;
    Image fast1 = render(scene, 1), fast2 = render(scene, 2), fast3 = render(scene, 3);
    EXPECT_EQ(last.rgb, fast1.rgb);
    EXPECT_EQ(fast1.rgb, fast2.rgb) << "two threads give the same image";
    EXPECT_EQ(fast1.rgb, fast3.rgb) << "three threads give the same image";
    EXPECT_EQ(fast1.rgb, render(scene, 12).rgb) << "more threads than the helpers run at once: the same image";
    // And something was drawn: the image is not just the background.
    Framebuffer cleared(scene.width, scene.height, scene.background);
    EXPECT_NE(last.rgb, cleared.color.rgb);
    // Into targets kept from frame to frame: after a frame of another shading (the same
    // depths, other colors: a target not cleared would keep them, every pixel failing
    // GL_LESS), the same image, on one thread and on two.
    Scene other = scene;
    other.shading = shading == ShadingMode::flat ? ShadingMode::gouraud : ShadingMode::flat;
    std::vector<Framebuffer> kept;
    for (int threads : {1, 2, 1}) {
        render(other, kept, threads);
        EXPECT_EQ(render(scene, kept, threads).rgb, fast1.rgb) << threads << " thread(s), kept targets";
    }
}

// A kept shadow buffer is cleared and loaded again each frame: after a frame with the
// light elsewhere, the image with the light back is the one a fresh run gives, on one
// thread and two; and kept targets of another size are made anew.
TEST(Render, KeptTargetsAreClearedEveryFrame) {
    Scene scene = loadScene(kScenes + "shadow-buffer.json");
    ASSERT_FALSE(scene.lights.empty());
    Scene moved = scene;
    moved.lights[0].position += glm::vec4(3, 0, -2, 0);
    Image fresh = render(scene, 1);
    ASSERT_NE(render(moved, 1).rgb, fresh.rgb) << "the moved light changes the shadows";
    std::vector<Framebuffer> kept;
    for (int threads : {1, 2}) {
        render(moved, kept, threads);
        EXPECT_EQ(render(scene, kept, threads).rgb, fresh.rgb) << threads << " thread(s)";
    }
    Scene smaller = scene;
    smaller.width /= 2;
    EXPECT_EQ(render(smaller, kept, 2).rgb, render(smaller, 1).rgb);
    EXPECT_EQ(kept[0].width(), smaller.width);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, EveryExample,
    ::testing::Combine(::testing::ValuesIn(kExampleScenes),
                       ::testing::Values(ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong),
                       ::testing::Values(Convention::opengl, Convention::textbook)));

TEST(Timeline, SteppingBackIsAnExactUndo) {
    Scene scene = loadScene(kScenes + "teapot.json");
    Timeline t = record(scene);
    std::mt19937 random(7);
    std::uniform_int_distribution<std::int64_t> anyStep(-1, t.stepCount() - 1);
    std::int64_t at = t.stepCount() - 1;
    Framebuffer fb = t.frameAt(at);
    for (int i = 0; i < 40; ++i) {
        std::int64_t to = i % 2 ? anyStep(random) : std::max<std::int64_t>(-1, at - 1 - i * 37);
        t.moveFrame(fb, at, to);
        at = to;
        ASSERT_TRUE(sameFrame(fb, t.frameAt(to))) << "after moving to step " << to;
    }
    // Before the first step: the cleared image.
    Framebuffer cleared(scene.width, scene.height, scene.background);
    EXPECT_TRUE(sameFrame(t.frameAt(-1), cleared));
}

TEST(Timeline, StepsByKindLandOnThoseRecords) {
    Scene scene = loadScene(kScenes + "tiler-quad.json");
    Timeline t = record(scene);
    // Steps: stage vertex, stage raster, then per triangle a polygon, its scan lines and pixels.
    EXPECT_EQ(t.at(0).kind, StepKind::stage);
    std::int64_t raster = t.next(0, StepKind::stage);
    EXPECT_EQ(t.stages()[t.at(raster).stage].kind, StageKind::raster);
    std::int64_t polygon = t.next(raster, StepKind::polygon);
    EXPECT_EQ(t.at(polygon).kind, StepKind::polygon);
    std::int64_t line = t.next(polygon, StepKind::scanline);
    EXPECT_EQ(t.at(line).kind, StepKind::scanline);
    EXPECT_EQ(t.at(line + 1).kind, StepKind::pixel);
    EXPECT_EQ(t.previous(line + 1, StepKind::scanline), line);
    // The first scan line filled is the polygon's ybott.
    EXPECT_EQ(t.scanlines()[t.at(line).scanline].ys, t.polygons()[t.at(polygon).polygon].ybott);
    // The quad is split into two triangles (opengl): two polygon records.
    EXPECT_EQ(t.polygons().size(), 2u);
    // Every step is counted once: events plus pixels.
    std::int64_t events = 2 + std::int64_t(t.polygons().size() + t.scanlines().size() + t.vertices().size());
    EXPECT_EQ(t.stepCount(), events + std::int64_t(t.pixels().size()));
}

// "Go to the step that wrote it": every pixel record's step is a pixel step showing that
// very record, and the steps rise with the records.
TEST(Timeline, EveryPixelRecordKnowsItsStep) {
    Scene scene = loadScene(kScenes + "shared-edge.json");
    Timeline t = record(scene);
    std::int64_t last = -1;
    for (std::int64_t i = 0; i < std::int64_t(t.pixels().size()); ++i) {
        std::int64_t step = t.stepOfPixel(i);
        ASSERT_GT(step, last);
        StepInfo info = t.at(step);
        ASSERT_EQ(info.kind, StepKind::pixel);
        ASSERT_EQ(info.pixel, i);
        last = step;
    }
    EXPECT_EQ(t.stepOfPixel(-1), -1);
    EXPECT_EQ(t.stepOfPixel(std::int64_t(t.pixels().size())), -1);
}


// A pixel record keeps y in 13 bits beside its flags (records.h): the tallest target a
// scene can ask for, 8192 rows, is recorded to its top row, and a taller one is refused
// before anything is recorded (or lost). A red rectangle over the top two rows of a 13 x 8192
// image (no depth test; the textbook convention fills it as one polygon, not two
// triangles), by hand: rows 8190 and 8191, x 0..12 in order (a run of eight and one of
// five), each written red over black, and nothing else.
TEST(Timeline, RecordsTheTopRowOfTheTallestTarget) {
    Scene scene;
    scene.convention = Convention::textbook;
    scene.width = 13;
    scene.height = kMaxImageSide;
    scene.background = glm::vec3(0);
    scene.screenPolygons.push_back({{{0, 8190}, {13, 8190}, {13, 8192}, {0, 8192}}, std::vector<glm::vec3>(4, {1, 0, 0})});
    Timeline t = record(scene);
    ASSERT_EQ(t.pixels().size(), 26u);
    for (std::size_t i = 0; i < 26; ++i) {
        const PixelRecord& p = t.pixels()[i];
        EXPECT_EQ(p.y, 8190 + int(i / 13)) << i;
        EXPECT_EQ(p.x, int(i % 13)) << i;
        EXPECT_EQ(p.flags, kPixelWritten) << i;
        EXPECT_EQ(p.oldColor, (std::array<std::uint8_t, 3>{0, 0, 0})) << i;
        EXPECT_EQ(p.newColor, (std::array<std::uint8_t, 3>{255, 0, 0})) << i;
    }
    Framebuffer last = t.frameAt(t.stepCount() - 1);
    EXPECT_EQ(last.pixel(12, 8191)[0], 255);
    EXPECT_EQ(last.pixel(12, 8189)[0], 0);

    // Recorded again into the same timeline, 8193 rows high: refused, and the timeline
    // still holds the recording it had.
    const std::int64_t steps = t.stepCount();
    scene.height = kMaxImageSide + 1;
    try {
        record(scene, t);
        ADD_FAILURE() << "a target of 8193 rows was recorded";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("8193 rows"), std::string::npos) << e.what();
    }
    EXPECT_EQ(t.stepCount(), steps);
    ASSERT_EQ(t.pixels().size(), 26u);
    EXPECT_EQ(t.pixels()[25].y, 8191);
    EXPECT_EQ(t.frameAt(t.stepCount() - 1).pixel(12, 8191)[0], 255);
}

// The helper threads the fast path keeps: every part runs once, a part's exception comes
// back to the caller (and the helpers go on working), parts out of range are refused, and
// two callers at once each get all their parts run (one of them on its own thread).
// A timeline keeps a scan line as its head and its value set packed to the layout's
// numbers (records.h); read back, each is the whole record the tiler builds for a sink that
// takes records whole (stream()), bit for bit: every field of the head, and every number of
// start, inc, left and right (those the layout does not carry are 0 in both). Scenes of
// every kind of value set: a Gouraud color, Phong's m, P and s, a texture's (s, t) with
// the specular part kept apart, and the shadow buffer's light clip coordinates and
// ambient color; both conventions (the textbook one lerps along the edges, the opengl one
// takes the start from the planes).
bool sameScanline(const ScanlineRecord& a, const ScanlineRecord& b) {
    return a.ys == b.ys && a.xleft == b.xleft && a.xright == b.xright && sameBits(a.xl, b.xl) && sameBits(a.xr, b.xr) &&
           a.leftEdge == b.leftEdge && a.rightEdge == b.rightEdge && a.leftLower == b.leftLower &&
           a.leftUpper == b.leftUpper && a.rightLower == b.rightLower && a.rightUpper == b.rightUpper &&
           sameBits(a.fleft, b.fleft) && sameBits(a.fright, b.fright) && sameBits(a.colorleft, b.colorleft) &&
           sameBits(a.colorright, b.colorright) && sameBits(a.colorinc, b.colorinc) && sameBits(a.q0, b.q0) &&
           sameBits(a.qinc, b.qinc) && sameBits(a.qleft, b.qleft) && sameBits(a.qright, b.qright) &&
           sameBits(a.cq0, b.cq0) && sameBits(a.cqinc, b.cqinc) && sameBits(a.g0, b.g0) && sameBits(a.ginc, b.ginc) &&
           a.layout == b.layout && sameBits(a.start.z, b.start.z) && sameBits(a.start.q, b.start.q) &&
           sameBits(a.inc.z, b.inc.z) && sameBits(a.inc.q, b.inc.q) && sameBits(a.start.a, b.start.a) &&
           sameBits(a.inc.a, b.inc.a) && sameBits(a.left.a, b.left.a) && sameBits(a.right.a, b.right.a);
}

TEST(Timeline, KeepsScanLinesPackedAsTheWholeRecords) {
    struct Case { const char* name; ShadingMode shading; };
    const Case cases[] = {{"teapot", ShadingMode::gouraud},
                          {"lit-sphere", ShadingMode::phong},
                          {"textured-cube-modulate", ShadingMode::gouraud},
                          {"shadow-buffer", ShadingMode::gouraud}};
    for (const Case& c : cases)
        for (Convention convention : {Convention::opengl, Convention::textbook}) {
            Scene scene = loadScene(kScenes + c.name + ".json");
            scene.shading = c.shading;
            scene.convention = convention;
            scene.shadows.resolution = std::min(scene.shadows.resolution, 256);
            const std::string what = std::string(c.name) + (convention == Convention::opengl ? ", opengl" : ", textbook");
            Timeline t = record(scene);
            const ScanlineRecords kept = t.scanlines();
            std::size_t i = 0, differing = 0;
            int mostNumbers = 0;
            stream(scene, [&](const StreamStep& s) {
                if (s.kind != StepKind::scanline) return true;
                if (i < kept.size() && !sameScanline(kept[i], *s.scanlineRecord) && differing++ == 0)
                    ADD_FAILURE() << what << ": scan line record " << i << " (ys " << s.scanlineRecord->ys
                                  << ") differs from the whole record";
                mostNumbers = std::max(mostNumbers, int(s.scanlineRecord->layout.count));
                ++i;
                return true;
            });
            EXPECT_EQ(i, kept.size()) << what << ": as many scan line records";
            EXPECT_GT(i, 0u) << what;
            EXPECT_EQ(differing, 0u) << what;
            EXPECT_GE(mostNumbers, 3) << what << ": a value set to pack";
        }
}

TEST(Workers, EveryPartRunsOnceAndErrorsComeBack) {
    for (int parts = 1; parts <= kMaxParts; ++parts) {
        std::array<std::atomic<int>, kMaxParts> ran{};
        runParts(parts, [&](int i) { ++ran[std::size_t(i)]; });
        for (int i = 0; i < kMaxParts; ++i) EXPECT_EQ(ran[std::size_t(i)].load(), i < parts ? 1 : 0) << parts << " parts";
    }
    EXPECT_THROW(runParts(2, [](int i) { if (i == 1) throw std::runtime_error("part 1"); }), std::runtime_error);
    EXPECT_THROW(runParts(3, [](int i) { if (i == 0) throw std::runtime_error("part 0"); }), std::runtime_error);
    std::atomic<int> after{0};
    runParts(2, [&](int) { ++after; });
    EXPECT_EQ(after.load(), 2);
    EXPECT_THROW(runParts(0, [](int) {}), std::invalid_argument);
    EXPECT_THROW(runParts(kMaxParts + 1, [](int) {}), std::invalid_argument);

    std::array<std::atomic<int>, 2> sums{};
    auto caller = [&](int who) {
        for (int round = 0; round < 200; ++round) runParts(2, [&](int i) { sums[std::size_t(who)] += i + 1; });
    };
    std::thread other(caller, 1);
    caller(0);
    other.join();
    EXPECT_EQ(sums[0].load(), 200 * 3);
    EXPECT_EQ(sums[1].load(), 200 * 3);
}

}  // namespace
}  // namespace rs
