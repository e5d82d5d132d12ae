// The app's model with no window: the session (open, edit, step), playback, the layout,
// and the values panel's formulas, against answers worked out by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "app/gui/formulas.h"
#include "app/gui/layout.h"
#include "app/gui/playback.h"
#include "app/gui/session.h"
#include "core/pipeline/pipeline.h"
#include "core/trace/span_values.h"

namespace rs::gui {
namespace {

std::string scenePath(const std::string& name) {
    return std::string(RASTERSTEP_SOURCE_DIR) + "/assets/scenes/" + name;
}

bool contains(const Lines& lines, const std::string& text) {
    return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(text) != std::string::npos; });
}

std::string joined(const Lines& lines) {
    std::string all;
    for (const std::string& l : lines) all += l + "\n";
    return all;
}

TEST(StageSize, FitsTheTeachingResolutionKeepingTheShape) {
    EXPECT_EQ(fitStageSize({320, 240}), glm::ivec2(160, 120));
    EXPECT_EQ(fitStageSize({400, 300}), glm::ivec2(160, 120));
    EXPECT_EQ(fitStageSize({64, 48}), glm::ivec2(64, 48));     // small scenes keep their own size
    EXPECT_EQ(fitStageSize({640, 240}), glm::ivec2(160, 60));  // wide: the width decides
    EXPECT_EQ(fitStageSize({1000, 1}), glm::ivec2(160, 1));    // never below one pixel
}

// The notes' quadrilateral (tiler_test.cpp works the numbers out): on scan line 20 the left
// edge runs from corner 1 (12.5, 6.25) to corner 4 (8.75, 30), f = 14.25 / 23.75 = 0.6,
// xl = 12.5 - 3.75 * 0.6 = 10.25, colorleft = lerp(red, yellow, 0.6) = (1, 0.6, 0);
// xleft = 10, xright = 50, colorinc = ((0, 10/13, 3/13) - (1, 0.6, 0)) / 40.
TEST(Formulas, ShowTheNotesQuadrilateralOnScanLine20) {
    Session session;
    ASSERT_TRUE(session.open(scenePath("tiler-quad.json")));
    session.scene().convention = Convention::textbook;
    session.changed();
    session.update();
    const Timeline& t = session.timeline();
    auto s = std::find_if(t.scanlines().begin(), t.scanlines().end(), [](const ScanlineRecord& r) { return r.ys == 20; });
    ASSERT_NE(s, t.scanlines().end());
    Lines lines = scanlineFormulas(session.stageScene(), t.polygons()[0], *s);
    EXPECT_TRUE(contains(lines, "left edge: corner 1 -> corner 4")) << joined(lines);
    EXPECT_TRUE(contains(lines, "(ys + 0.5 - y1) / (y4 - y1) = (20.50 - 6.25) / (30.00 - 6.25) = 0.600")) << joined(lines);
    EXPECT_TRUE(contains(lines, "xl = lerp(x1, x4, f) = lerp(12.50, 8.75, 0.600) = 10.25")) << joined(lines);
    EXPECT_TRUE(contains(lines, "colorleft = lerp(color1, color4, f) = lerp((1.00, 0.00, 0.00), (1.00, 1.00, 0.00), 0.600) = (1.00, 0.60, 0.00)"))
        << joined(lines);
    EXPECT_TRUE(contains(lines, "xleft = ceil(xl - 0.5) = 10, xright = floor(xr - 0.5) = 50")) << joined(lines);
    EXPECT_TRUE(contains(lines, "colorinc = (colorright - colorleft) / (xright - xleft) = (-1.00, 0.17, 0.23) / 40 = (-0.0250, 0.0042, 0.0058)"))
        << joined(lines);

    // Pixel (30, 20): c = colorleft + 20 * colorinc = (0.5, 0.6 + 20 * 0.0042308, 20 * 0.0057692).
    auto px = std::find_if(t.pixels().begin(), t.pixels().end(),
                           [](const PixelRecord& p) { return p.x == 30 && p.y == 20; });
    ASSERT_NE(px, t.pixels().end());
    Lines pixel = pixelFormulas(session.stageScene(), t.polygons()[0], *s, *px, t.side(px - t.pixels().begin()));
    EXPECT_TRUE(contains(pixel, "= (0.500, 0.685, 0.115)")) << joined(pixel);
    EXPECT_TRUE(contains(pixel, "-> (128, 175, 29)")) << joined(pixel);
}

// Every scan line's printed edge lines must agree with themselves and with the record:
// f from the printed y's of the two corners named, x from their printed x's and f, the
// line's center within the edge's y range, and x equal to the recorded crossing. A formula
// naming the wrong corners (as clockwise polygons once got) fails all of these.
void expectEdgeFormulasAgree(const Scene& scene, const Timeline& t, int& linesChecked) {
    for (std::int64_t step = 0; step < t.stepCount(); ++step) {
        StepInfo info = t.at(step);
        if (info.kind != StepKind::scanline) continue;
        const PolygonRecord& p = t.polygons()[info.polygon];
        const ScanlineRecord& s = t.scanlines()[info.scanline];
        if (s.xright < s.xleft) continue;
        Lines lines = scanlineFormulas(scene, p, s);
        for (const char* side : {"left", "right"}) {
            int a, b, a2, b2, a3;
            float yc, ylo, yhi, ylo2, f, xlo, xhi, f2, x;
            std::string fPattern = std::string("  f") + side + " = (ys + 0.5 - y%d) / (y%d - y%d) = (%f - %f) / (%f - %f) = %f";
            std::string xPattern = std::string("  x") + side[0] + " = lerp(x%d, x%d, f) = lerp(%f, %f, %f) = %f";
            bool fFound = false, xFound = false;
            for (const std::string& line : lines) {
                fFound = fFound || std::sscanf(line.c_str(), fPattern.c_str(), &a, &b, &a2, &yc, &ylo, &yhi, &ylo2, &f) == 8;
                xFound = xFound || std::sscanf(line.c_str(), xPattern.c_str(), &a3, &b2, &xlo, &xhi, &f2, &x) == 6;
            }
            ASSERT_TRUE(fFound && xFound) << side << "\n" << joined(lines);
            std::string where = std::string(side) + " edge at ys = " + std::to_string(s.ys) + "\n" + joined(lines);
            EXPECT_EQ(a, a2) << where;
            EXPECT_EQ(a, a3) << where;
            EXPECT_EQ(b, b2) << where;
            EXPECT_NEAR(yc, s.ys + 0.5f, 1e-4) << where;
            EXPECT_LE(ylo, yc + 0.01f) << "the edge's lower end is below the line's center: " << where;
            EXPECT_GE(yhi, yc - 0.01f) << "its upper end above: " << where;
            if (yhi - ylo > 1) {
                EXPECT_NEAR((yc - ylo) / (yhi - ylo), f, 0.002) << where;
            }
            EXPECT_NEAR(xlo + (xhi - xlo) * f2, x, 0.02) << where;
            EXPECT_NEAR(x, side[0] == 'l' ? s.xl : s.xr, 0.006) << where;
            ++linesChecked;
        }
    }
}

Scene recordedIn(Scene scene, Convention convention) {
    scene.convention = convention;
    return scene;
}

TEST(Formulas, EdgesOfClockwisePolygonsBackFacesAndClippedFacesNameTheirOwnCorners) {
    // The notes' quadrilateral given clockwise (the tiler reverses it).
    Scene clockwise;
    clockwise.width = 64;
    clockwise.height = 48;
    clockwise.screenPolygons.push_back({{{8.75f, 30}, {44.25f, 40.5f}, {52.75f, 14.5f}, {12.5f, 6.25f}},
                                        {{1, 1, 0}, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}}});
    // A 3D triangle seen from behind (clockwise on the screen), and one cut by the near plane.
    auto eyeScene = [](std::vector<glm::vec3> corners) {
        Scene scene;
        scene.width = 48;
        scene.height = 36;
        scene.camera.set({0, 0, 0}, {0, 0, -1}, {0, 1, 0});
        scene.camera.setShape(60, 48.0f / 36.0f, 0.5f, 50);
        Object o;
        o.mesh.positions = corners;
        o.mesh.colors = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        o.mesh.faces = {{0, 1, 2}};
        scene.objects.push_back(o);
        return scene;
    };
    Scene backFace = eyeScene({{-1, -1, -3}, {0, 1, -3}, {1, -1, -3}});
    Scene clipped = eyeScene({{-1, -1, -3}, {1, -1, -3}, {0, -1, 3}});
    for (Convention c : {Convention::textbook, Convention::opengl}) {
        for (const Scene& given : {clockwise, backFace, clipped}) {
            Scene scene = recordedIn(given, c);
            Timeline t = record(scene);
            int checked = 0;
            expectEdgeFormulasAgree(scene, t, checked);
            EXPECT_GT(checked, 10);
        }
        EXPECT_TRUE(record(recordedIn(clipped, c)).polygons()[0].clipped);
    }
}

// The pixel lines' numbers are core's: the printed c is the tiler's own color, the one
// its byte was rounded from.
TEST(Formulas, PixelLinesCarryTheTilersNumbers) {
    for (Convention c : {Convention::textbook, Convention::opengl}) {
        Session session;
        ASSERT_TRUE(session.open(scenePath("lit-sphere.json")));
        session.scene().convention = c;
        session.scene().shading = ShadingMode::gouraud;
        session.changed();
        session.update();
        const Timeline& t = session.timeline();
        int checked = 0;
        for (std::int64_t step = 0; step < t.stepCount(); step += 7) {
            StepInfo info = t.at(step);
            if (info.kind != StepKind::pixel) continue;
            const PixelRecord& px = t.pixels()[info.pixel];
            if (!(px.flags & kPixelWritten)) continue;
            const ScanlineRecord& s = t.scanlines()[info.scanline];
            Lines lines = pixelFormulas(session.stageScene(), t.polygons()[info.polygon], s, px, t.side(info.pixel));
            float r, g, b;
            bool found = false;
            for (const std::string& line : lines) {
                std::size_t at = line.find("= (");
                while (!found && at != std::string::npos) {
                    found = std::sscanf(line.c_str() + at, "= (%f, %f, %f)", &r, &g, &b) == 3 &&
                            line.find("perspective-correct") != std::string::npos;
                    at = line.find("= (", at + 1);
                }
                if (c == Convention::textbook && line.rfind("  = (", 0) == 0) found = std::sscanf(line.c_str(), "  = (%f, %f, %f)", &r, &g, &b) == 3;
            }
            ASSERT_TRUE(found) << joined(lines);
            // c * 255 lies within half a step of its byte; printed to 3 decimals, within 0.13 more.
            EXPECT_NEAR(r * 255, px.newColor[0], 0.63) << joined(lines);
            EXPECT_NEAR(g * 255, px.newColor[1], 0.63) << joined(lines);
            EXPECT_NEAR(b * 255, px.newColor[2], 0.63) << joined(lines);
            ++checked;
        }
        EXPECT_GT(checked, 100);
    }
}

// A polygon with no row on the image, and one with no area: the formulas say which, and
// never count a negative number of scan lines.
TEST(Formulas, APolygonOffTheImageOrWithNoAreaSaysSo) {
    Scene scene;
    scene.width = 64;
    scene.height = 48;
    scene.screenPolygons.push_back({{{10, 100}, {40, 100}, {20, 140}}, {glm::vec3(1), glm::vec3(1), glm::vec3(1)}});
    scene.screenPolygons.push_back({{{10, 10}, {20, 20}, {30, 30}}, {glm::vec3(1), glm::vec3(1), glm::vec3(1)}});
    Timeline t = record(scene);
    ASSERT_EQ(t.polygons().size(), 2u);
    Lines off = polygonFormulas(scene, t.polygons()[0]);
    EXPECT_TRUE(contains(off, "every row of the polygon is below the image or above it")) << joined(off);
    Lines flat = polygonFormulas(scene, t.polygons()[1]);
    EXPECT_TRUE(contains(flat, "the polygon has no area")) << joined(flat);
    for (const Lines* lines : {&off, &flat}) EXPECT_FALSE(contains(*lines, "scan lines)")) << joined(*lines);
}

// Phong shading with no lights lerps the colors, and the pixel's lines say why (they
// once labelled the lerped color as the normal m).
TEST(Formulas, PhongWithNoLightsSaysItLerpsColors) {
    Session session;
    ASSERT_TRUE(session.open(scenePath("tiler-quad.json")));
    session.scene().shading = ShadingMode::phong;
    session.changed();
    session.update();
    const Timeline& t = session.timeline();
    std::int64_t step = t.next(t.next(0, StepKind::scanline), StepKind::pixel);
    StepInfo info = t.at(step);
    ASSERT_EQ(info.kind, StepKind::pixel);
    const PixelRecord& px = t.pixels()[info.pixel];
    Lines lines = pixelFormulas(session.stageScene(), t.polygons()[info.polygon], t.scanlines()[info.scanline], px,
                                t.side(info.pixel));
    EXPECT_TRUE(contains(lines, "no lights: nothing to shade at this pixel")) << joined(lines);
    EXPECT_FALSE(contains(lines, "m = lerp")) << joined(lines);
    EXPECT_TRUE(contains(lines, "c = " + format(spanColorAt(t.scanlines()[info.scanline], px.x), 3))) << joined(lines);
}

// The notes' Topic 6 triangle: I = Ia rho_a + Id rho_d lambert + Isp rho_s phong^f per
// light, summed; the clamped line must be the vertex's recorded color.
TEST(Formulas, VertexShadingEndsInTheRecordedColor) {
    Session session;
    ASSERT_TRUE(session.open(scenePath("topic6-triangle.json")));
    const Timeline& t = session.timeline();
    ASSERT_FALSE(t.vertices().empty());
    for (const VertexRecord& v : t.vertices()) {
        Lines lines = vertexFormulas(session.stageScene(), v);
        EXPECT_TRUE(contains(lines, "clamped to [0, 1]: " + format(v.color, 3))) << joined(lines);
        EXPECT_TRUE(contains(lines, "lambert = max(0, s.m)")) << joined(lines);
    }
}

TEST(Session, ABadSceneKeepsTheOneThatWasOpen) {
    Session session;
    ASSERT_TRUE(session.open(scenePath("tiler-quad.json")));
    session.moveTo(300);
    std::int64_t steps = session.timeline().stepCount();
    std::string bad = (std::filesystem::temp_directory_path() / "rasterstep-bad-scene.json").string();
    std::ofstream(bad) << R"({ "width": 64, "height": 48, "shadng": "flat" })";
    EXPECT_FALSE(session.open(bad));
    EXPECT_NE(session.error().find(bad), std::string::npos) << session.error();
    EXPECT_NE(session.error().find("shadng"), std::string::npos) << session.error();
    EXPECT_EQ(session.error().find('\n'), std::string::npos) << "one line: " << session.error();
    EXPECT_EQ(session.path(), scenePath("tiler-quad.json"));
    EXPECT_EQ(session.timeline().stepCount(), steps);
    EXPECT_EQ(session.step(), 300);
    EXPECT_FALSE(session.open("/no/such/scene.json"));
    EXPECT_NE(session.error().find("/no/such/scene.json"), std::string::npos) << session.error();
    std::remove(bad.c_str());
}

TEST(Session, AMissingMeshIsAnErrorToo) {
    Session session;
    ASSERT_TRUE(session.open(scenePath("shared-edge.json")));
    std::string bad = (std::filesystem::temp_directory_path() / "rasterstep-missing-mesh.json").string();
    std::ofstream(bad) << R"({ "objects": [ { "shape": "obj", "file": "no-such-mesh.obj" } ] })";
    EXPECT_FALSE(session.open(bad));
    EXPECT_NE(session.error().find("no-such-mesh.obj"), std::string::npos) << session.error();
    EXPECT_EQ(session.path(), scenePath("shared-edge.json"));
    std::remove(bad.c_str());
}

TEST(Session, AnEditKeepsTheStepWhereItStillExists) {
    Session session;
    ASSERT_TRUE(session.open(scenePath("lit-sphere.json")));
    session.moveTo(2000);
    session.scene().shading = ShadingMode::flat;  // the same polygons and pixels, other colors
    session.changed();
    EXPECT_TRUE(session.update());
    EXPECT_EQ(session.step(), 2000);
    EXPECT_EQ(session.stageFrame().color.rgb, session.timeline().frameAt(2000).color.rgb);
    // A smaller stage has fewer steps: the step becomes the last one.
    std::int64_t before = session.lastStep();
    session.moveTo(before);
    session.stageSizeWanted = glm::ivec2(32, 24);
    session.changed();
    session.update();
    EXPECT_LT(session.lastStep(), before);
    EXPECT_EQ(session.step(), session.lastStep());
    EXPECT_FALSE(session.update());  // nothing changed since
}

// Stepping back and forth by moveFrame's undo and redo gives the frame a direct rebuild gives.
TEST(Session, SteppingAnywhereShowsTheTimelinesFrame) {
    Session session;
    ASSERT_TRUE(session.open(scenePath("teapot.json")));
    std::mt19937 random(7);
    std::uniform_int_distribution<std::int64_t> anywhere(-1, session.lastStep());
    for (int i = 0; i < 40; ++i) {
        std::int64_t to = i % 2 ? anywhere(random) : session.step() + std::int64_t(random() % 200) - 100;
        session.moveTo(to);
        ASSERT_EQ(session.stageFrame().color.rgb, session.timeline().frameAt(session.step()).color.rgb)
            << "after moving to " << session.step();
    }
    // The end of the recording is the fast path's image of the stage scene.
    session.moveTo(session.lastStep());
    EXPECT_EQ(session.stageFrame().color.rgb, render(session.stageScene()).rgb);
}

TEST(Session, PickExplainsAFinalImagePixel) {
    Session session;
    ASSERT_TRUE(session.open(scenePath("tiler-quad.json")));
    session.pick(30, 47 - 20);  // window row 20, counted from the top
    ASSERT_TRUE(session.picked());
    const Explanation& e = *session.picked();
    ASSERT_GE(e.winner, 0);
    Lines lines = explanationFormulas(session.finalScene(), e);
    EXPECT_TRUE(contains(lines, "window (30, 20)")) << joined(lines);
    EXPECT_TRUE(contains(lines, "scan line ys = 20")) << joined(lines);
    session.pick(64, 0);  // off the image: ignored
    EXPECT_EQ(session.picked()->x, 30);
}

TEST(Playback, AdvancesAtItsRateAndCarriesFractions) {
    Session session;
    ASSERT_TRUE(session.open(scenePath("tiler-quad.json")));
    Playback p;
    p.stepsPerSecond = 240;
    p.advance(session, 0.5);  // 120 steps from -1
    EXPECT_EQ(session.step(), 119);
    p.stepsPerSecond = 0.5;
    p.advance(session, 1.0);  // half a step: nothing yet
    EXPECT_EQ(session.step(), 119);
    p.advance(session, 1.0);  // the other half
    EXPECT_EQ(session.step(), 120);
    p.playing = false;
    p.advance(session, 10.0);
    EXPECT_EQ(session.step(), 120);
}

TEST(Playback, StopsAtTheEndUnlessLooping) {
    Session session;
    ASSERT_TRUE(session.open(scenePath("tiler-quad.json")));
    Playback p;
    p.stepsPerSecond = 1e5;
    p.advance(session, 1.0);
    EXPECT_EQ(session.step(), session.lastStep());
    p.advance(session, 0.01);
    EXPECT_FALSE(p.playing);
    p.playing = p.loop = true;
    p.advance(session, 0.0);  // wraps to the cleared frame
    EXPECT_EQ(session.step(), -1);
}

TEST(Playback, StepsByScanLineAndPolygon) {
    Session session;
    ASSERT_TRUE(session.open(scenePath("shared-edge.json")));
    const Timeline& t = session.timeline();
    stepBy(session, StepKind::polygon, +1);
    EXPECT_EQ(t.at(session.step()).kind, StepKind::polygon);
    int polygon = t.at(session.step()).polygon;
    stepBy(session, StepKind::scanline, +1);
    StepInfo line = t.at(session.step());
    EXPECT_EQ(line.kind, StepKind::scanline);
    EXPECT_EQ(line.polygon, polygon);
    stepBy(session, StepKind::pixel, +1);
    EXPECT_EQ(t.at(session.step()).kind, StepKind::pixel);
    stepBy(session, StepKind::scanline, -1);  // back to the scan line's own step
    EXPECT_EQ(session.step(), line.step);
    stepBy(session, StepKind::polygon, +1);
    EXPECT_EQ(t.at(session.step()).polygon, polygon + 1);
}

// The groups tile the window: inside it, not overlapping, covering it; every panel is in
// exactly one group (none in presentation mode but the stage and the values).
void expectTiles(const Layout& l, glm::vec2 size) {
    float area = 0;
    for (const Group& a : l.groups) {
        EXPECT_GE(a.rect.position.x, 0);
        EXPECT_GE(a.rect.position.y, 0);
        EXPECT_LE(a.rect.position.x + a.rect.size.x, size.x + 0.01f);
        EXPECT_LE(a.rect.position.y + a.rect.size.y, size.y + 0.01f);
        EXPECT_GT(a.rect.size.x * a.rect.size.y, 0) << a.id;
        area += a.rect.size.x * a.rect.size.y;
        for (const Group& b : l.groups) {
            if (&a == &b) continue;
            glm::vec2 lo = glm::max(a.rect.position, b.rect.position);
            glm::vec2 hi = glm::min(a.rect.position + a.rect.size, b.rect.position + b.rect.size);
            EXPECT_TRUE(hi.x - lo.x <= 0.01f || hi.y - lo.y <= 0.01f) << a.id << " overlaps " << b.id;
        }
    }
    EXPECT_NEAR(area, size.x * size.y, size.x * size.y * 1e-4f);
}

TEST(Layout, FollowsTheFontAndTilesTheWindowAtLectureSizes) {
    struct Case { glm::vec2 size; float font; LayoutMode mode; };
    // ImGui's default font is 13 px: font scale 1, 1.5 and 2 are 13, 19.5 and 26 px.
    for (Case c : {Case{{1280, 800}, 13, LayoutMode::wide}, Case{{1920, 1080}, 19.5f, LayoutMode::wide},
                   Case{{1280, 800}, 26, LayoutMode::narrow}, Case{{1280, 800}, 19.5f, LayoutMode::narrow},
                   Case{{640, 400}, 13, LayoutMode::narrow}}) {
        Layout l = layoutFor(c.size, c.font);
        EXPECT_EQ(l.mode, c.mode) << c.size.x << " at font " << c.font;
        expectTiles(l, c.size);
        for (int p = 0; p < kPanelCount; ++p) {
            int holders = 0;
            for (const Group& g : l.groups) holders += int(std::count(g.panels.begin(), g.panels.end(), Panel(p)));
            EXPECT_EQ(holders, 1) << panelTitle(Panel(p));
        }
        // In three columns, each is at least as wide as its lines need at this font.
        if (l.mode == LayoutMode::wide) {
            EXPECT_GE(l.find(Panel::scene)->rect.size.x, kLeftColumnChars * charWidth(c.font) - 0.01f);
            EXPECT_GE(l.find(Panel::values)->rect.size.x, kLessonColumnChars * charWidth(c.font) - 0.01f);
            EXPECT_GE(l.find(Panel::camera)->rect.size.x, kRightColumnChars * charWidth(c.font) - 0.01f);
        }
    }
    LayoutState presenting;
    presenting.presentation = true;
    Layout p = layoutFor({1280, 800}, 26, presenting);
    EXPECT_EQ(p.mode, LayoutMode::presentation);
    expectTiles(p, {1280, 800});
    ASSERT_EQ(p.groups.size(), 2u);
    EXPECT_TRUE(p.find(Panel::stage) && p.find(Panel::values));
    EXPECT_FALSE(p.find(Panel::timeline));
    for (glm::vec2 size : {glm::vec2(0, 0), glm::vec2(-5, 3), glm::vec2(1, 0)})
        for (const Group& g : layoutFor(size, 13).groups) {
            EXPECT_GE(g.rect.size.x, 0);
            EXPECT_GE(g.rect.size.y, 0);
        }
}

// A collapsed group keeps its title bar and its neighbour takes the room; a splitter
// dragged moves the boundary by as many pixels, and never past the minimum.
TEST(Layout, CollapsedGroupsGiveTheirRoomAndSplittersMoveBoundaries) {
    glm::vec2 size(1280, 800);
    LayoutState state;
    Layout before = layoutFor(size, 13, state);
    float stageHeight = before.find(Panel::stage)->rect.size.y;
    state.collapsed[before.find(Panel::values)->id] = true;
    Layout after = layoutFor(size, 13, state);
    EXPECT_TRUE(after.find(Panel::values)->collapsed);
    EXPECT_NEAR(after.find(Panel::values)->rect.size.y, 13 + 8, 0.01f);
    EXPECT_NEAR(after.find(Panel::stage)->rect.size.y, 800 - 21, 0.01f);
    EXPECT_GT(after.find(Panel::stage)->rect.size.y, stageHeight);
    expectTiles(after, size);

    state = {};
    const Splitter* between = nullptr;  // the bar under the stage view
    for (const Splitter& s : before.splitters)
        if (s.shares == "wide.middle") between = &s;
    ASSERT_TRUE(between);
    dragSplitter(state, before, *between, 40, 52);
    Layout dragged = layoutFor(size, 13, state);
    EXPECT_NEAR(dragged.find(Panel::stage)->rect.size.y, stageHeight + 40, 0.05f);
    expectTiles(dragged, size);
    dragSplitter(state, dragged, *between, 5000, 52);
    Layout far = layoutFor(size, 13, state);
    EXPECT_NEAR(far.find(Panel::values)->rect.size.y, 52, 0.05f);
    const Splitter* column = nullptr;
    for (const Splitter& s : before.splitters)
        if (s.shares == "wide.columns" && s.index == 0) column = &s;
    ASSERT_TRUE(column);
    float left = before.find(Panel::scene)->rect.size.x;
    dragSplitter(state, far, *column, -30, 52);
    EXPECT_NEAR(layoutFor(size, 13, state).find(Panel::scene)->rect.size.x, left - 30, 0.05f);
}

// Formula lines wrap at spaces outside parentheses only: a value is never split, every
// line fits unless one value alone is wider, and the words are all kept, in order.
TEST(Formulas, WrapNeverSplitsAValue) {
    auto chars = [](const std::string& s) { return float(s.size()); };
    std::string line = "  colorleft = lerp(color1, color4, f) = lerp((1.00, 0.00, 0.00), (0.00, 1.00, 0.00), 0.600) = (0.40, 0.60, 0.00)";
    for (float width : {20.0f, 33.0f, 50.0f, 80.0f, 200.0f}) {
        Lines wrapped = wrapFormula(line, width, chars);
        std::string joined;
        for (const std::string& w : wrapped) {
            int depth = 0;
            for (char c : w) depth += c == '(' ? 1 : c == ')' ? -1 : 0;
            EXPECT_EQ(depth, 0) << "a value split at width " << width << ": " << w;
            std::size_t start = w.find_first_not_of(' ');
            bool oneValue = w.find(' ', start) == std::string::npos;
            EXPECT_TRUE(w.size() <= width || oneValue) << w;
            joined += (joined.empty() ? "" : " ") + w.substr(start);
        }
        EXPECT_EQ("  " + joined, line) << "at width " << width;
        if (width >= 200) EXPECT_EQ(wrapped.size(), 1u);
        else EXPECT_GT(wrapped.size(), 1u);
        for (std::size_t i = 1; i < wrapped.size(); ++i) EXPECT_EQ(wrapped[i].rfind("      ", 0), 0u);
    }
}

}  // namespace
}  // namespace rs::gui
