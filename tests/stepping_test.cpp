// Texture-coordinate stepping (Topic 3): affine against hyperbolic, worked by hand on a
// face tilted 60 degrees; the recorded spans give back the (s, t) the tiler read; and the
// cases where the methods fail: grazing angles, an edge-on face, the near plane, huge
// coordinates, a 1 x 1 and a 4096 x 4096 texture.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "core/pipeline/pipeline.h"
#include "core/texture/procedural.h"
#include "core/measure/stepping_error.h"
#include "core/trace/span_values.h"

namespace rs {
namespace {

// A texture whose texel (c, r) is colored (c, r, 7), so a pixel says which texel it shows.
Texture numbered(int columns, int rows) {
    Texture t;
    t.name = "numbered";
    t.columns = columns;
    t.rows = rows;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < columns; ++c) t.texels.push_back(glm::u8vec3(c % 256, r % 256, 7));
    return t;
}

// One textured quad, decal, nearest, seen from the origin looking down -z.
Scene quadScene(std::vector<glm::vec3> corners, std::vector<glm::vec2> st, Texture texture, TextureStepping stepping) {
    Scene s;
    s.width = 160;
    s.height = 120;
    s.background = glm::vec3(0);
    s.camera.set({0, 0, 0}, {0, 0, -1}, {0, 1, 0});
    s.camera.setShape(60, 160.0f / 120.0f, 0.5f, 50);
    s.textures.push_back(std::move(texture));
    Object o;
    o.mesh.positions = std::move(corners);
    o.mesh.texcoords = std::move(st);
    o.mesh.colors.assign(o.mesh.positions.size(), glm::vec3(1));
    o.mesh.faces = {{0, 1, 2, 3}};
    o.texture.texture = 0;
    o.texture.mode = TextureMode::decal;
    s.objects.push_back(o);
    s.stepping = stepping;
    s.steppingGiven = true;
    return s;
}

const std::vector<glm::vec2> kUnit = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};

// The face tilted 60 degrees about the vertical: its left edge at depth 2, its right at
// depth 4 (tan 60 = 2 / 1.1547), s = 0 on the left and 1 on the right.
Scene tilted(TextureStepping stepping) {
    float h = 0.57735f;  // half of 2 / tan(60)
    return quadScene({{-h, -1, -2}, {h, -1, -4}, {h, 1, -4}, {-h, 1, -2}}, kUnit, numbered(256, 256), stepping);
}

// Head-on, 1/w is the same at both ends of every span, so affine and hyperbolic agree.
TEST(Stepping, HeadOnAffineAndHyperbolicAgreeExactly) {
    std::vector<glm::vec3> square = {{-1, -1, -3}, {1, -1, -3}, {1, 1, -3}, {-1, 1, -3}};
    Scene a = quadScene(square, kUnit, numbered(256, 256), TextureStepping::affine);
    Scene h = quadScene(square, kUnit, numbered(256, 256), TextureStepping::hyperbolic);
    Scene c = quadScene(square, kUnit, numbered(256, 256), TextureStepping::corrected);
    EXPECT_EQ(render(a).rgb, render(h).rgb);
    EXPECT_EQ(render(c).rgb, render(h).rgb);
}

// Tilted 60 degrees: at screen fraction f across a span, hyperbolic s is
// g = f qR / ((1 - f) qL + f qR) with qL = 1/2 and qR = 1/4, so at f = 1/2, s = 1/3, where
// affine says 1/2. In the textbook convention the span's values run from the left edge's
// crossing (k = 0) to the right edge's (the last pixel), so f = k / (n - 1) across the
// face exactly; at the pixel nearest f = 1/2 hyperbolic s is the formula's g, and affine
// exceeds it by the worked amount.
TEST(Stepping, TiltedSixtyDegreesHyperbolicFollowsTheFormula) {
    Scene h = tilted(TextureStepping::hyperbolic);
    h.convention = Convention::textbook;
    Timeline t = record(h);
    std::optional<ScanlineRecord> line;
    for (const ScanlineRecord& s : t.scanlines())
        if (s.ys == 60) line = s;
    ASSERT_TRUE(line.has_value());
    const PolygonRecord& p = t.polygons()[0];
    ASSERT_TRUE(p.textured);
    int middle = line->xleft;  // the pixel whose center is nearest f = 1/2
    for (int x = line->xleft; x <= line->xright; ++x)
        if (std::abs(spanFractionAt(*line, x) - 0.5f) < std::abs(spanFractionAt(*line, middle) - 0.5f)) middle = x;
    double f = spanFractionAt(*line, middle);
    double g = f * 0.25 / ((1 - f) * 0.5 + f * 0.25);
    EXPECT_NEAR(faceFraction(0.5, 0.5, 0.25), 1.0 / 3.0, 1e-12);
    EXPECT_NEAR(spanTexcoordAt(p, *line, middle).x, g, 1e-4);
    EXPECT_NEAR(g, 1.0 / 3.0, 0.01);
    // Affine: a straight line from the first pixel's exact s to the last's.
    PolygonRecord affine = p;
    affine.stepping = TextureStepping::affine;
    double s0 = spanExactTexcoordAt(*line, 0).x, s1 = spanExactTexcoordAt(*line, line->xright - line->xleft).x;
    double k = middle - line->xleft, n = line->xright - line->xleft;
    EXPECT_NEAR(spanTexcoordAt(affine, *line, middle).x, s0 + (s1 - s0) * k / n, 1e-6);
    EXPECT_NEAR(spanTexcoordAt(affine, *line, middle).x - spanTexcoordAt(p, *line, middle).x, 0.5 - 1.0 / 3.0, 0.02);
    // Every pixel of the span follows the formula.
    for (int x = line->xleft; x <= line->xright; ++x) {
        double fx = spanFractionAt(*line, x);
        ASSERT_NEAR(spanTexcoordAt(p, *line, x).x, faceFraction(fx, 0.5, 0.25), 1e-4) << "x = " << x;
    }
    // The two images differ.
    Scene a = tilted(TextureStepping::affine);
    a.convention = Convention::textbook;
    EXPECT_NE(render(a).rgb, render(h).rgb);
}

// The records give back what the tiler read: at every recorded pixel, the texel that
// spanTexcoordAt's (s, t) names is the color the pixel took, for each stepping.
TEST(Stepping, RecordedSpansGiveTheTexelEachPixelShows) {
    for (TextureStepping m : {TextureStepping::affine, TextureStepping::hyperbolic, TextureStepping::corrected}) {
        Scene s = tilted(m);
        s.correctEvery = 8;
        Timeline t = record(s);
        int checked = 0;
        for (std::int64_t step = 0; step < t.stepCount(); ++step) {
            StepInfo info = t.at(step);
            if (info.kind != StepKind::pixel) continue;
            const PixelRecord& px = t.pixels()[info.pixel];
            glm::vec2 st = spanTexcoordAt(t.polygons()[info.polygon], t.scanlines()[info.scanline], px.x);
            glm::ivec2 texel = nearestTexel(s.textures[0], st, TextureWrap::repeat);
            ASSERT_EQ(px.newColor[0], texel.x % 256) << "pixel " << px.x << ", " << px.y;
            ASSERT_EQ(px.newColor[1], texel.y % 256);
            ++checked;
        }
        EXPECT_GT(checked, 2000);
    }
}

// Corrected every 8: exact at pixels 0, 8, 16, ... and at the last; in between, nearer
// the exact value than affine is (on the tilted face).
TEST(Stepping, CorrectedIsExactEveryNthPixel) {
    Scene s = tilted(TextureStepping::corrected);
    s.correctEvery = 8;
    Timeline t = record(s);
    PolygonRecord p = t.polygons()[0], hyper = p, affine = p;
    hyper.stepping = TextureStepping::hyperbolic;
    affine.stepping = TextureStepping::affine;
    double worstCorrected = 0, worstAffine = 0;
    for (const ScanlineRecord& line : t.scanlines())
        for (int x = line.xleft; x <= line.xright; ++x) {
            double exact = spanTexcoordAt(hyper, line, x).x;
            double c = spanTexcoordAt(p, line, x).x;
            if ((x - line.xleft) % 8 == 0 || x == line.xright) {
                ASSERT_EQ(c, exact);
            }
            worstCorrected = std::max(worstCorrected, std::abs(c - exact));
            worstAffine = std::max(worstAffine, std::abs(spanTexcoordAt(affine, line, x).x - exact));
        }
    EXPECT_GT(worstAffine, 0.1);
    EXPECT_LT(worstCorrected, worstAffine / 10);
}

// Where methods fail: nothing crashes, nothing is NaN, and every (s, t) read lies within
// the face's own range (a convex mix of its corners'), however the face is turned.
TEST(Stepping, GrazingEdgeOnNearPlaneAndHugeCoordinatesStayInRange) {
    struct Case {
        const char* name;
        std::vector<glm::vec3> corners;
        std::vector<glm::vec2> st;
        Texture texture;
    };
    auto floorAt = [](double degrees) {  // a floor seen at (90 - degrees) above its plane
        double a = glm::radians(degrees);
        float dz = float(20 * std::sin(a)), dy = float(20 * std::cos(a));
        return std::vector<glm::vec3>{{-4, -1, -1}, {4, -1, -1}, {4, -1 + dy * 0.01f, -1 - dz}, {-4, -1 + dy * 0.01f, -1 - dz}};
    };
    std::vector<Case> cases = {
        {"grazing 89.9", floorAt(89.9), kUnit, numbered(64, 64)},
        {"grazing 85", floorAt(85), {{0, 0}, {8, 0}, {8, 40}, {0, 40}}, numbered(64, 64)},
        {"edge-on", {{-1, -1, -2}, {1, -1, -2}, {1, -1, -2}, {-1, -1, -2}}, kUnit, numbered(8, 8)},
        {"through the near plane", {{-1, -1, 1}, {1, -1, 1}, {1, 1, -5}, {-1, 1, -5}}, kUnit, numbered(64, 64)},
        {"coordinates 1e6", {{-1, -1, -3}, {1, -1, -3}, {1, 1, -3}, {-1, 1, -3}},
         {{-1e6f, -1e6f}, {1e6f, -1e6f}, {1e6f, 1e6f}, {-1e6f, 1e6f}}, numbered(64, 64)},
        {"1 x 1 texture", {{-1, -1, -3}, {1, -1, -3}, {1, 1, -6}, {-1, 1, -6}}, kUnit, numbered(1, 1)},
        {"4096 x 4096 texture", {{-1, -1, -3}, {1, -1, -3}, {1, 1, -6}, {-1, 1, -6}}, kUnit, numbered(4096, 4096)},
    };
    for (const Case& c : cases)
        for (TextureStepping m : {TextureStepping::affine, TextureStepping::hyperbolic, TextureStepping::corrected})
            for (Convention convention : {Convention::opengl, Convention::textbook}) {
                Scene s = quadScene(c.corners, c.st, c.texture, m);
                s.convention = convention;
                glm::vec2 lo(1e30f), hi(-1e30f);
                for (glm::vec2 st : c.st) lo = glm::min(lo, st), hi = glm::max(hi, st);
                Timeline t = record(s);
                EXPECT_EQ(t.frameAt(t.stepCount() - 1).color.rgb, render(s).rgb) << c.name;
                for (std::int64_t step = 0; step < t.stepCount(); ++step) {
                    StepInfo info = t.at(step);
                    if (info.kind != StepKind::pixel) continue;
                    const PixelRecord& px = t.pixels()[info.pixel];
                    glm::vec2 st = spanTexcoordAt(t.polygons()[info.polygon], t.scanlines()[info.scanline], px.x);
                    ASSERT_TRUE(std::isfinite(st.x) && std::isfinite(st.y)) << c.name;
                    glm::vec2 slack = (hi - lo) * 1e-3f + 1e-3f;
                    ASSERT_TRUE(glm::all(glm::greaterThanEqual(st, lo - slack)) && glm::all(glm::lessThanEqual(st, hi + slack)))
                        << c.name << ": (" << st.x << ", " << st.y << ") outside the face's range";
                }
            }
}

// The error measure: head-on every method is within rounding of the truth (a nearest
// texel read is at most half a texel's diagonal off, and the recorded (s, t) is far
// closer); tilted, hyperbolic stays within rounding while affine grows with the angle and
// corrected every 8 lies between.
TEST(Stepping, ErrorAgainstRayPlaneIntersectionsGrowsOnlyForAffine) {
    SteppingError flat = steppingError(tiltedFace(0, 128, 256, TextureStepping::hyperbolic));
    EXPECT_GT(flat.pixels, 3000);
    EXPECT_LT(flat.max, 0.01);
    EXPECT_LT(steppingError(tiltedFace(0, 128, 256, TextureStepping::affine)).max, 0.01);
    SteppingError h = steppingError(tiltedFace(60, 128, 256, TextureStepping::hyperbolic));
    SteppingError a = steppingError(tiltedFace(60, 128, 256, TextureStepping::affine));
    SteppingError c = steppingError(tiltedFace(60, 128, 256, TextureStepping::corrected, 8));
    EXPECT_LT(h.max, 0.01);
    EXPECT_GT(a.max, 5.0) << "affine at 60 degrees is off by texels";
    EXPECT_LT(c.max, a.max / 4);
    EXPECT_GT(c.max, h.max);
    EXPECT_GT(steppingError(tiltedFace(80, 128, 256, TextureStepping::affine)).rmse, a.rmse);
}

}  // namespace
}  // namespace rs
