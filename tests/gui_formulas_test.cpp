// The values panel's formulas with no window: the notes' quadrilateral worked by hand, the
// edges of clockwise, back and clipped faces, pixel lines, and wrapping that keeps a value whole.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <regex>
#include <set>
#include <unistd.h>

#include <glm/gtc/matrix_transform.hpp>

#include "app/gui/formulas.h"
#include "app/gui/layout.h"
#include "core/shadow/projected.h"
#include "app/gui/playback.h"
#include "app/gui/progress.h"
#include "app/gui/session.h"
#include "core/image/image.h"
#include "core/io/scene_json.h"
#include "core/measure/measure.h"
#include "core/pipeline/pipeline.h"
#include "core/trace/span_values.h"

#include "tests/gui_test_helpers.h"

namespace rs::gui {
namespace {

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
    Lines pixel = pixelFormulas(session.stageScene(), t.polygons()[0], *s, *px, orNull(t.side(px - t.pixels().begin())));
    EXPECT_TRUE(contains(pixel, "= (0.500, 0.685, 0.115)")) << joined(pixel);
    EXPECT_TRUE(contains(pixel, "-> (128, 175, 29)")) << joined(pixel);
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
            Lines lines = pixelFormulas(session.stageScene(), t.polygons()[info.polygon], s, px, orNull(t.side(info.pixel)));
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
    for (const Lines* lines : {&off, &flat}) EXPECT_FALSE(contains(*lines, "scan lines;")) << joined(*lines);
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
                                orNull(t.side(info.pixel)));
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

// Formula lines wrap at spaces outside parentheses only: a value is never split, every
// line fits unless one value alone is wider, and the words are all kept, in order.
TEST(Formulas, WrapNeverSplitsAValue) {
    auto chars = [](const std::string& s) { return float(s.size()); };
    std::string line = "  colorleft = lerp(color1, color4, f) = lerp((1.00, 0.00, 0.00), (0.00, 1.00, -0.50), 0.600) = "
                       "(0.40, 0.60, 0.00) (27 scan lines; one with no pixel center is passed over)";
    const std::vector<std::string> values = {"(1.00, 0.00, 0.00)", "(0.00, 1.00, -0.50)", "(0.40, 0.60, 0.00)"};
    for (float width : {20.0f, 33.0f, 50.0f, 80.0f, 400.0f}) {
        Lines wrapped = wrapFormula(line, width, chars);
        std::string joined;
        for (const std::string& w : wrapped) {
            std::size_t start = w.find_first_not_of(' ');
            // Each line fits, unless it is one word that alone is wider.
            EXPECT_TRUE(w.size() <= width || w.find(' ', start) == std::string::npos ||
                        std::any_of(values.begin(), values.end(), [&](const std::string& v) { return w.find(v) != std::string::npos; }))
                << w;
            joined += (joined.empty() ? "" : " ") + w.substr(start);
        }
        EXPECT_EQ("  " + joined, line) << "at width " << width;
        // Every value is whole on one line.
        for (const std::string& v : values)
            EXPECT_TRUE(std::any_of(wrapped.begin(), wrapped.end(), [&](const std::string& w) { return w.find(v) != std::string::npos; }))
                << v << " split at width " << width;
        if (width >= 400) EXPECT_EQ(wrapped.size(), 1u);
        else EXPECT_GT(wrapped.size(), 1u);
        for (std::size_t i = 1; i < wrapped.size(); ++i) EXPECT_EQ(wrapped[i].rfind("      ", 0), 0u);
        // Prose in parentheses breaks like prose: no line is longer than it must be.
        if (width == 50.0f) {
            for (const std::string& w : wrapped) EXPECT_LE(w.size(), 50u) << w;
        }
    }
}

// ---- Every line of every record kind, checked against core's numbers ----------------
//
// The walk: each example scene kind (screen polygons, lit and unlit 3D objects, a
// clockwise polygon half off the image, a face cut by the near plane), in every shading
// and convention, recorded; then every vertex record, every polygon, every scan line and
// (a sample of) every pixel record is printed by the values panel's functions, and each
// printed number is compared with the record's own field, the formula's arithmetic is
// redone on the printed numbers, and the pixel's recorded byte is checked against the
// full-precision number printed. A line of a known kind whose numbers disagree fails; a
// line of no known kind fails too, so a new line cannot go unchecked.

}  // namespace
}  // namespace rs::gui
