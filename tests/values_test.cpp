// The one value set (values.h), the pass list (pass.h), timelines of several targets with
// side data, and the fragment step, against answers worked out by hand.
#include <gtest/gtest.h>

#include "core/io/scene_json.h"
#include "core/pipeline/pass.h"
#include "core/pipeline/pipeline.h"
#include "core/raster/fragment.h"
#include "core/math/values.h"
#include "core/trace/fill_counts.h"
#include "core/trace/span_values.h"
#include "core/trace/timeline.h"

namespace rs {
namespace {

TEST(Values, ALayoutPacksOnlyTheSlotsItCarries) {
    ValueLayout gouraud{Slot::color};
    EXPECT_EQ(gouraud.count, 3);
    EXPECT_EQ(gouraud.offset[int(Slot::color)], 0);
    EXPECT_FALSE(gouraud.has(Slot::normal));
    ValueLayout phong{Slot::normal, Slot::eye};
    EXPECT_EQ(phong.count, 6);
    EXPECT_EQ(phong.offset[int(Slot::normal)], 0);
    EXPECT_EQ(phong.offset[int(Slot::eye)], 3);
    EXPECT_FALSE(phong.has(Slot::color));
    // A slot the layout does not carry reads as zero and ignores writes.
    Values v;
    v.set(gouraud, Slot::normal, {1, 2, 3});
    EXPECT_EQ(v.vec3(gouraud, Slot::normal), glm::dvec3(0));
}

TEST(Values, PerspectiveDivideByHand) {
    // Corner a: value 0 at w = 1; corner b: value 1 at w = 3. Half way across the screen:
    // 1/w = (1 + 1/3) / 2 = 2/3 and value/w = (0 + 1/3) / 2 = 1/6, so value = (1/6) / (2/3)
    // = 1/4 (not the screen-linear 1/2: the far corner's value counts for less).
    ValueLayout layout{Slot::color};
    Values a, b;
    a.set(layout, Slot::color, {0, 0, 0});
    b.set(layout, Slot::color, {1, 1, 1});
    Values mid = divided(lerp(premultiplied(a, 1.0, layout), premultiplied(b, 1.0 / 3.0, layout), 0.5, layout), layout);
    EXPECT_NEAR(mid.q, 2.0 / 3.0, 1e-15);
    EXPECT_NEAR(mid.vec3(layout, Slot::color).x, 0.25, 1e-15);
    // increment and valuesAt: 4 steps of (b - a) / 4 from a reach b.
    Values inc = increment(a, b, 0.25, layout), at4;
    valuesAt(a, inc, 4, layout, at4);
    EXPECT_NEAR(at4.vec3(layout, Slot::color).y, 1.0, 1e-15);
}

TEST(Values, PlanesThroughThreeCornersGiveTheirValuesBack) {
    // value = 2x + 3y + 1 sampled at three corners; the plane gives ddx = 2, ddy = 3.
    ValueLayout layout{Slot::color};
    auto at = [&](double x, double y) {
        Values v;
        v.set(layout, Slot::color, glm::dvec3(2 * x + 3 * y + 1));
        return v;
    };
    ValuePlanes p = planesThrough({0, 0}, {4, 0}, {0, 2}, at(0, 0), at(4, 0), at(0, 2), layout);
    ASSERT_TRUE(p.valid);
    EXPECT_NEAR(p.ddx.vec3(layout, Slot::color).x, 2.0, 1e-12);
    EXPECT_NEAR(p.ddy.vec3(layout, Slot::color).x, 3.0, 1e-12);
    EXPECT_NEAR(planeAt(p, 1.5, 0.5, layout).vec3(layout, Slot::color).x, 2 * 1.5 + 3 * 0.5 + 1, 1e-12);
    // Corners on one line: no plane.
    EXPECT_FALSE(planesThrough({0, 0}, {1, 1}, {2, 2}, at(0, 0), at(1, 1), at(2, 2), layout).valid);
}

TEST(FragmentStep, EachModeAndTheDepthTest) {
    TilerSettings s;
    RasterPolygon polygon;
    polygon.flatColor = {0.25f, 0.5f, 0.75f};
    FragmentIn in;
    in.layout = &s.layout;
    in.color = {1, 0, 0};
    s.shading = ShadingMode::flat;
    EXPECT_EQ(fragment(s, polygon, in).color, polygon.flatColor);
    s.shading = ShadingMode::gouraud;
    EXPECT_EQ(fragment(s, polygon, in).color, in.color);
    // The depth test is a raster rule, the tiler's: GL_LESS, or none for screen polygons.
    EXPECT_TRUE(depthPasses(s, 100, 200)) << "100 < 200: GL_LESS passes";
    EXPECT_FALSE(depthPasses(s, 100, 100)) << "100 < 100 fails: the nearer fragment stays";
    s.depthTest = false;
    EXPECT_TRUE(depthPasses(s, 100, 100)) << "screen polygons have no depth test";
}

TEST(Passes, OneEyePassIntoTheImage) {
    Scene scene;
    scene.width = 64;
    scene.height = 48;
    std::vector<Pass> list = passes(scene);
    ASSERT_EQ(list.size(), 1u);
    EXPECT_EQ(list[0].target, 0);
    EXPECT_EQ(list[0].view.width, 64);
    EXPECT_EQ(list[0].view.V, scene.camera.viewMatrix());
    EXPECT_EQ(list[0].objectSettings.layout.count, 3) << "Gouraud carries a color and nothing more";
    scene.shading = ShadingMode::phong;
    scene.lights.push_back(Light{});
    list = passes(scene);
    EXPECT_EQ(list[0].objectSettings.layout.count, 9) << "lit Phong carries m, P and the light vector s, not the color";
    EXPECT_TRUE(list[0].pixelSides);
    EXPECT_EQ(list[0].screenSettings.layout.count, 3) << "screen polygons are never lit";
}

// Projected shadows: the projection is a pass of its own, first, and the passes after it
// draw the faces F' it makes (drawnScene: the objects the records name). A scene that
// already holds its F' is not projected again.
TEST(Passes, ProjectionIsThePassBeforeTheEyePass) {
    Scene scene = loadScene(std::string(RASTERSTEP_SOURCE_DIR) + "/assets/scenes/shadow-box.json");
    std::vector<Pass> list = passes(scene);
    ASSERT_EQ(list.size(), 2u);
    EXPECT_EQ(list[0].kind, PassKind::project);
    EXPECT_EQ(list[1].kind, PassKind::draw);
    EXPECT_EQ(list[1].role, Role::image);
    Scene drawn = drawnScene(scene);
    EXPECT_GT(drawn.objects.size(), scene.objects.size()) << "the faces F' are objects of the drawn scene";
    EXPECT_EQ(passes(drawn).size(), 1u) << "a scene holding its F' is drawn, not projected again";
    Timeline t = record(scene);
    ASSERT_GE(t.stages().size(), 3u);
    EXPECT_EQ(t.stages()[0].kind, StageKind::projection);
    EXPECT_EQ(t.stages()[0].pass, 0);
    EXPECT_EQ(t.stages()[1].pass, 1);
    EXPECT_GT(t.projections().size(), 0u);
    int shadowPolygons = 0;
    for (const PolygonRecord& p : t.polygons()) shadowPolygons += p.shadowOf >= 0;
    EXPECT_GT(shadowPolygons, 0) << "the eye pass draws F'";
    for (const PolygonRecord& p : t.polygons()) ASSERT_LT(p.object, int(drawn.objects.size()));
}

// A timeline through two targets: a depth-only buffer (as a shadow buffer loads) and the
// image, each rebuilt at any step from its own checkpoints, untouched by the other's pixels.
TEST(Timeline, StepsThroughASecondTargetAndBack) {
    const int W = 80, H = 60;  // 4,800 pixels: checkpoints every 4,800 records of a target
    std::vector<Framebuffer> live = {Framebuffer(W, H, glm::vec3(1)), Framebuffer::depthOnly(W, H)};
    Timeline t;
    t.reset(live);
    auto put = [&](int target, int x, int y, std::uint32_t depth, std::array<std::uint8_t, 3> c) {
        PixelRecord& r = t.nextPixel();
        r.x = std::int16_t(x);
        r.y = std::int16_t(y);
        Framebuffer& fb = live[target];
        r.oldColor = fb.hasColor() ? std::array<std::uint8_t, 3>{fb.pixel(x, y)[0], fb.pixel(x, y)[1], fb.pixel(x, y)[2]}
                                   : std::array<std::uint8_t, 3>{};
        r.newColor = c;
        r.flags = kPixelWritten | kDepthWritten;
        r.setDepth(depth);
        r.setOldDepth(fb.depthAt(x, y));
        if (fb.hasColor()) std::copy_n(c.data(), 3, fb.pixel(x, y));
        fb.depthAt(x, y) = depth;
        t.commitPixel(live);
    };
    // Stage 0 loads the depth-only target twice over (9,600 records: two checkpoints),
    // every element ending at depth 7; stage 1 paints the image's bottom row.
    t.beginStage(StageRecord{StageKind::raster, 1, 1, 0, Role::shadowBuffer, ValueLayout{}});
    for (int pass = 0; pass < 2; ++pass)
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) put(1, x, y, pass == 0 ? 9u : 7u, {0, 0, 0});
    std::int64_t loaded = t.stepCount() - 1;
    t.beginStage(StageRecord{StageKind::raster, 0, 0, 0, Role::image, ValueLayout{}});
    for (int x = 0; x < W; ++x) put(0, x, 0, 5, {255, 0, 0});
    EXPECT_GE(t.checkpointCount(), 4u) << "two targets' cleared frames and the depth buffer's checkpoints";

    // The depth buffer half way through its loading, and after it.
    Framebuffer half = t.frameAt(1 + W * H + 10, 1);  // the stage step, a full pass, 11 more
    EXPECT_FALSE(half.hasColor());
    EXPECT_EQ(half.depthAt(10, 0), 7u);
    EXPECT_EQ(half.depthAt(11, 0), 9u);
    EXPECT_EQ(t.frameAt(loaded, 1).depthAt(W - 1, H - 1), 7u);
    // The image is untouched while the other target loads, then takes its row.
    EXPECT_EQ(t.frameAt(loaded, 0).pixel(3, 0)[1], 255);
    Framebuffer end = t.frameAt(t.stepCount() - 1, 0);
    EXPECT_EQ(end.pixel(3, 0)[1], 0);
    EXPECT_EQ(end.depthAt(3, 0), 5u);
    // Moving back and forth by undo and redo gives the same frames as rebuilding them.
    Framebuffer moving = t.frameAt(t.stepCount() - 1, 1);
    t.moveFrame(moving, t.stepCount() - 1, 1 + W * H + 10, 1);
    EXPECT_EQ(moving.depth, half.depth);
    EXPECT_EQ(t.stageOfPixel(0), 0);
    EXPECT_EQ(t.stageOfPixel(2 * W * H), 1);
}

// The scan-line record keeps how the span steps, so spanColorAt gives each pixel's color
// exactly as the tiler found it: its bytes are the pixel's, for every written pixel.
TEST(Records, ASpanGivesBackEachPixelsColor) {
    for (Convention convention : {Convention::textbook, Convention::opengl}) {
        Scene scene;
        scene.width = 40;
        scene.height = 30;
        scene.convention = convention;
        scene.screenPolygons.push_back({{{3, 2}, {37, 5}, {30, 27}, {6, 22}}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}}});
        Timeline t = record(scene);
        ASSERT_GT(t.pixels().size(), 500u);
        // Walk the steps: each pixel with the scan line current at its step.
        for (std::int64_t step = 0; step < t.stepCount(); ++step) {
            StepInfo info = t.at(step);
            if (info.kind != StepKind::pixel) continue;
            const PixelRecord& px = t.pixels()[info.pixel];
            glm::vec3 c = spanColorAt(t.scanlines()[info.scanline], px.x);
            std::array<std::uint8_t, 3> bytes = {toByte(c.r), toByte(c.g), toByte(c.b)};
            ASSERT_EQ(bytes, px.newColor) << "pixel (" << px.x << ", " << px.y << ")";
        }
    }
}

Scene overlappingQuads(int count, int size) {
    Scene scene;
    scene.width = scene.height = size;
    float s = float(size);
    for (int i = 0; i < count; ++i)
        scene.screenPolygons.push_back({{{-1, -1}, {s + 1, -1}, {s + 1, s + 1}, {-1, s + 1}},
                                        {glm::vec3(i / float(count)), glm::vec3(0), glm::vec3(1), glm::vec3(0.5f)}});
    return scene;
}

// stream() numbers its steps as a Timeline does, with the same polygon and scan line,
// and stops when asked; countRun() counts what record() keeps.
TEST(Stream, StepsAreTheTimelinesAndTheRunStopsWhenAsked) {
    for (const char* name : {"tiler-quad", "lit-sphere"}) {
        Scene scene = loadScene(std::string(RASTERSTEP_SOURCE_DIR) + "/assets/scenes/" + name + ".json");
        Timeline t = record(scene);
        std::int64_t seen = 0;
        stream(scene, [&](const StreamStep& s) {
            StepInfo info = t.at(s.step);
            EXPECT_EQ(s.step, seen++);
            EXPECT_EQ(s.kind, info.kind);
            EXPECT_EQ(s.polygon, info.polygon) << "step " << s.step;
            if (s.kind == StepKind::pixel) {
                EXPECT_EQ(s.scanline, info.scanline) << "step " << s.step;
                EXPECT_EQ(s.pixel->x, t.pixels()[info.pixel].x);
                EXPECT_EQ(s.pixel->newColor, t.pixels()[info.pixel].newColor);
            }
            return true;
        });
        EXPECT_EQ(seen, t.stepCount());
        RunCounts c = countRun(scene);
        EXPECT_EQ(c.steps, t.stepCount());
        EXPECT_EQ(c.fills.pixelRecords, std::int64_t(t.pixels().size()));
        EXPECT_EQ(c.scanlines, std::int64_t(t.scanlines().size()));
        FillCounts f = fillCounts(t, scene.width, scene.height);
        EXPECT_EQ(c.fills.pixelsWritten, f.pixelsWritten);
        EXPECT_EQ(c.fills.pixelsWrittenTwiceOrMore, f.pixelsWrittenTwiceOrMore);
    }
    // Asked for five steps, the run ends at the fifth.
    std::int64_t calls = 0;
    stream(overlappingQuads(1000, 256), [&](const StreamStep&) { return ++calls < 5; });
    EXPECT_EQ(calls, 5);
}

// A recording that would pass its budget stops at it and keeps the steps before; the
// frame at its last step is what those steps drew.
TEST(Timeline, ARecordingStopsAtItsBudget) {
    Scene scene = overlappingQuads(40, 128);  // 40 * 16,384 pixel records, about 12 MB
    RunCounts whole = countRun(scene);
    Timeline t;
    t.budget = 4 << 20;
    record(scene, t);
    EXPECT_TRUE(t.truncated());
    EXPECT_LE(t.bytes(), t.budget);
    EXPECT_GT(t.stepCount(), 1000);
    EXPECT_LT(t.stepCount(), whole.steps);
    EXPECT_GT(whole.bytes, t.budget);
    Framebuffer last = t.frameAt(t.stepCount() - 1);
    EXPECT_EQ(last.width(), 128);
    std::string note = budgetMessage(scene, t);
    EXPECT_NE(note.find("of " + std::to_string(whole.steps) + " steps"), std::string::npos) << note;
    EXPECT_NE(note.find("budget of 4 MB"), std::string::npos) << note;
    // With room enough, the same timeline records it all.
    t.budget = kDefaultRecordingBudget;
    record(scene, t);
    EXPECT_FALSE(t.truncated());
    EXPECT_EQ(t.stepCount(), whole.steps);
}

}  // namespace
}  // namespace rs

namespace rs {
namespace {

std::array<std::uint8_t, 3> bytesOf(glm::vec3 c) { return {toByte(c.r), toByte(c.g), toByte(c.b)}; }

// Each written pixel's fragment record keeps what the fragment step knew, and it is enough
// to make the pixel again: a decal pixel's bytes are its texel's, read at the texel the
// record names; a modulated one is texture(s, t) times c (the shaded color the record
// keeps); a shadow-tested one holds the element [i][j] whose d[i][j] the loaded buffer has
// there, the verdict the pixel's flag says, and its color is the ambient-only shaded c.
TEST(FragmentRecords, KeepWhatTheFragmentStepKnew) {
    const std::string dir = std::string(RASTERSTEP_SOURCE_DIR) + "/assets/scenes/";
    for (const char* name : {"textured-cube", "textured-cube-modulate"}) {
        Scene scene = loadScene(dir + name + ".json");
        Timeline t = record(scene);
        std::int64_t checked = 0;
        for (std::int64_t i = 0; i < std::int64_t(t.pixels().size()); ++i) {
            const PixelRecord& px = t.pixels()[std::size_t(i)];
            const std::optional<FragmentRecord> fKept = t.side(i);
            const FragmentRecord* f = orNull(fKept);
            ASSERT_NE(f, nullptr) << name << ": a textured scene keeps fragment records";
            if (!(px.flags & kPixelWritten) || f->texel.x < 0) continue;
            const PolygonRecord& p = t.polygons()[std::size_t(t.at(t.stepOfPixel(i)).polygon)];
            const TextureUse& use = scene.objects[std::size_t(p.object)].texture;
            ASSERT_EQ(f->texture, texelColor(scene.textures[std::size_t(use.texture)], glm::ivec2(f->texel)))
                << name << " pixel " << i;
            glm::vec3 c = use.mode == TextureMode::decal ? f->texture : f->texture * f->shaded;
            if (p.splitSpecular) c = glm::min(c + f->specular, glm::vec3(1));
            ASSERT_EQ(px.newColor, bytesOf(c)) << name << " pixel " << i;
            ++checked;
        }
        EXPECT_GT(checked, 10000) << name;
    }
    Scene scene = loadScene(dir + "shadow-buffer.json");
    Timeline t = record(scene);
    Framebuffer buffer = t.frameAt(t.stepCount() - 1, t.target(Role::shadowBuffer));
    std::int64_t shadowed = 0, lit = 0;
    for (std::int64_t i = 0; i < std::int64_t(t.pixels().size()); ++i) {
        if (t.stages()[std::size_t(t.stageOfPixel(i))].role != Role::image) continue;
        const PixelRecord& px = t.pixels()[std::size_t(i)];
        const std::optional<FragmentRecord> fKept = t.side(i);
        const FragmentRecord* f = orNull(fKept);
        ASSERT_NE(f, nullptr);
        if (!(f->shadow & kShadowTested) || !(f->shadow & kShadowInside)) continue;
        ASSERT_EQ(f->d, buffer.depthAt(f->i, f->j) / double(kDepthFar)) << "pixel " << i;
        bool inShadow = f->shadow & kShadowed;
        ASSERT_EQ(inShadow, f->d < f->D - scene.shadows.bias) << "pixel " << i;
        ASSERT_EQ(inShadow, (px.flags & kPixelShadowed) != 0) << "pixel " << i;
        if (px.flags & kPixelWritten) {
            ASSERT_EQ(px.newColor, bytesOf(f->shaded)) << "pixel " << i;
        }
        (inShadow ? shadowed : lit) += 1;
    }
    EXPECT_GT(shadowed, 1000);
    EXPECT_GT(lit, 10000);
}

}  // namespace
// The light vector s, carried as a slot (math/values.h, "toLight"): each corner's unit s
// towards light 0, lerped like every other value. A remote light has one direction, so
// every pixel's s is exactly it; a local light's corners point different ways, and the lerp
// of unit vectors is shorter than 1 and lies between them, close to the s at P itself.
TEST(Slots, TheLightVectorIsTheCornersUnitSLerped) {
    for (float w : {0.0f, 1.0f}) {
        Scene scene = loadScene(std::string(RASTERSTEP_SOURCE_DIR) + "/assets/scenes/lit-sphere.json");
        scene.shading = ShadingMode::phong;
        scene.lights[0].position = w == 0 ? glm::vec4(0, 0, 1, 0) : glm::vec4(3, 4, 5, 1);
        Timeline t = record(scene);
        // The light in eye space: the camera at (0, 0, 5) looking down -z, so V is a move by -5 in z.
        glm::vec3 L = w == 0 ? glm::vec3(0, 0, 1) : glm::vec3(3, 4, 0);
        std::int64_t checked = 0;
        for (std::int64_t i = 0; i < std::int64_t(t.pixels().size()); ++i) {
            const std::optional<FragmentRecord> f = t.side(i);
            ASSERT_TRUE(f.has_value()) << "lit Phong keeps fragment records";
            ASSERT_TRUE(f->layout.has(Slot::toLight));
            glm::vec3 s = f->vec3(Slot::toLight);
            if (w == 0) {
                ASSERT_NEAR(s.x, 0, 1e-6);
                ASSERT_NEAR(s.y, 0, 1e-6);
                ASSERT_NEAR(s.z, 1, 1e-6) << "a remote light: every corner's s is (0, 0, 1), and so is every lerp";
            } else {
                glm::vec3 exact = glm::normalize(L - f->vec3(Slot::eye));
                ASSERT_LE(glm::length(s), 1.0f + 1e-6f) << "a lerp of unit vectors is no longer than 1";
                ASSERT_GT(glm::length(s), 0.99f) << "the sphere's 32 segments keep a face's corners close";
                ASSERT_GT(glm::dot(glm::normalize(s), exact), std::cos(glm::radians(2.0f)))
                    << "within 2 degrees of the s at P";
            }
            ++checked;
        }
        EXPECT_GT(checked, 5000);
    }
}

}  // namespace rs
