// Speed against accuracy (core/measure): the exact references worked by hand, the error
// and the Pareto front on hand-made numbers, and the orderings the notes predict, measured.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/files.h"
#include "core/io/scene_json.h"
#include "core/measure/chart.h"
#include "core/measure/exact.h"
#include "core/measure/measure.h"
#include "core/measure/needs.h"
#include "core/pipeline/pipeline.h"
#include "core/scene/mesh.h"
#include "core/measure/stepping_error.h"

namespace rs {
namespace {

// A unit sphere at the origin seen from (0, 0, 5) with a 30-degree view, 101 x 101 (so
// pixel 50's center is the image's), lit from (0, 0, 10).
Scene headOnSphere(Convention convention) {
    Scene s = litSphere(16, ShadingMode::phong, convention, 101, 101);
    s.camera.setShape(30, 1, 0.5f, 50);
    s.lights[0].position = glm::vec4(0, 0, 10, 1);
    s.lights[0].ambient = glm::vec3(0.1f), s.lights[0].diffuse = glm::vec3(0.9f), s.lights[0].specular = glm::vec3(1);
    Material& m = s.materials[1];
    m.ambient = glm::vec3(0.3f), m.diffuse = glm::vec3(0.5f), m.specular = glm::vec3(0.2f), m.shininess = 10;
    return s;
}

TEST(Exact, TheSpheresNearestPointIsShadedAsWorkedByHand) {
    // At the center the ray meets (0, 0, 1): m = s = v = (0, 0, 1), so lambert = 1 and
    // phong = 1 (r and h both (0, 0, 1)).
    // opengl: 0.2 * 0.3 (global) + 0.1 * 0.3 + 0.9 * 0.5 + 1 * 0.2 = 0.74 -> 189.
    // textbook (no global ambient): 0.03 + 0.45 + 0.2 = 0.68 -> 173.
    Reference gl = exactSphere(headOnSphere(Convention::opengl));
    Reference book = exactSphere(headOnSphere(Convention::textbook));
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(gl.image.at(50, 50)[k], 189);
        EXPECT_EQ(book.image.at(50, 50)[k], 173);
    }
    EXPECT_EQ(gl.covered[50 * 101 + 50], 1);
    EXPECT_EQ(gl.covered[0], 0);
    EXPECT_EQ(gl.image.at(0, 0)[2], toByte(0.15f));  // the background
}

TEST(Exact, TheSpheresOutlineIsTheTrueCirclesArea) {
    // The silhouette cone from the eye has half-angle asin(1/5); on the image it is a circle
    // of radius tan(asin 0.2) / tan(15 deg) * 50.5 = 0.204124 / 0.267949 * 50.5 = 38.47 px.
    Reference r = exactSphere(headOnSphere(Convention::opengl));
    double radius = std::tan(std::asin(0.2)) / std::tan(glm::radians(15.0)) * 50.5;
    double area = 3.14159265358979 * radius * radius;  // 4649.6
    long covered = 0;
    for (std::uint8_t c : r.covered) covered += c;
    EXPECT_NEAR(double(covered), area, 0.01 * area);
    // A coarse mesh of it is smaller: its faces are chords, inside the sphere.
    Scene coarse = headOnSphere(Convention::opengl);
    coarse.objects[0].mesh = makeSphere(6);
    Image image = render(coarse);
    long uncovered = 0;  // inside the true outline, background in the mesh's picture
    for (int row = 0; row < 101; ++row)
        for (int x = 0; x < 101; ++x)
            uncovered += r.covered[std::size_t(100 - row) * 101 + x] && image.at(x, row)[2] == toByte(0.15f) &&
                         image.at(x, row)[0] == toByte(0.1f);
    EXPECT_GT(uncovered, 0.05 * area);
}

TEST(Exact, ImageErrorWorkedByHand) {
    // Two pixels, both covered: channel differences (3, 0, 0) and (0, 0, 4):
    // RMSE = sqrt((9 + 16) / 6) = 2.0412, max 4, both pixels off by more than 2.
    Reference ref{Image(2, 1), {1, 1}};
    ref.image.at(0, 0)[0] = ref.image.at(0, 0)[1] = ref.image.at(0, 0)[2] = 10;
    Image image(2, 1);
    image.at(0, 0)[0] = 13, image.at(0, 0)[1] = 10, image.at(0, 0)[2] = 10;
    image.at(1, 0)[2] = 4;
    ImageError e = imageError(image, ref, glm::vec3(0));
    EXPECT_NEAR(e.rmse, std::sqrt(25.0 / 6.0), 1e-12);
    EXPECT_EQ(e.max, 4);
    EXPECT_EQ(e.pixels, 2);
    EXPECT_EQ(e.differing, 2);
    // Uncovered and drawn as background: not counted.
    ref.covered[1] = 0;
    image.at(1, 0)[2] = 0;
    e = imageError(image, ref, glm::vec3(0));
    EXPECT_EQ(e.pixels, 1);
    EXPECT_NEAR(e.rmse, std::sqrt(9.0 / 3.0), 1e-12);
}

TEST(Exact, TheTexturedFacesReferenceIsWhatTheExactStepperReads) {
    // Head-on, every method reads the exact (s, t), so the picture is the reference's but
    // for centers within rounding of a texel's edge; tilted 60 degrees, affine stepping is
    // far off and hyperbolic stays on it.
    for (double tilt : {0.0, 60.0}) {
        Scene hyper = tiltedFace(tilt, 128, 64, TextureStepping::hyperbolic);
        Scene affine = tiltedFace(tilt, 128, 64, TextureStepping::affine);
        Reference ref = exactTexturedFace(hyper, 1, TextureFilter::nearest);
        ImageError h = imageError(render(hyper), ref, hyper.background, false);
        ImageError a = imageError(render(affine), ref, affine.background, false);
        EXPECT_GT(h.pixels, 1000);
        EXPECT_LT(h.differing, h.pixels / 500 + 2) << tilt;
        if (tilt == 0) EXPECT_LT(a.differing, a.pixels / 500 + 2);
        else EXPECT_GT(a.rmse, 20 * (h.rmse + 0.1));
    }
}

MeasurePoint point(const char* method, const char* group, double ms, double rmse) {
    MeasurePoint p;
    p.family = "shading", p.method = method, p.group = group, p.ms = ms, p.rmse = rmse;
    return p;
}

TEST(Measure, TheParetoFrontWorkedByHand) {
    std::vector<MeasurePoint> p{point("a", "g", 1, 10), point("b", "g", 2, 5), point("c", "g", 3, 6),
                                point("d", "g", 0.5, 20), point("e", "g", 2, 5.5), point("f", "h", 3, 6)};
    markPareto(p);
    EXPECT_TRUE(p[0].pareto);   // the fastest below 20
    EXPECT_TRUE(p[1].pareto);   // the most accurate
    EXPECT_FALSE(p[2].pareto);  // b is faster and more accurate
    EXPECT_TRUE(p[3].pareto);   // the fastest
    EXPECT_FALSE(p[4].pareto);  // as fast as b, less accurate
    EXPECT_TRUE(p[5].pareto);   // alone in its group: c does not count against it
    std::vector<Cheapest> c = cheapestWithin(p, 6);
    ASSERT_FALSE(c.empty());
    EXPECT_EQ(c[0].group, "g");
    EXPECT_EQ(c[0].method, "");
    ASSERT_NE(c[0].point, nullptr);
    EXPECT_EQ(c[0].point->method, "b");  // 2 ms, within 6 (e, as fast and also within, comes after it)
    for (const Cheapest& k : c)
        if (k.method == "a" || k.method == "d") {
            EXPECT_EQ(k.point, nullptr);  // 10 and 20: over the budget
        }
}

TEST(Measure, LogAxesEndOnWholeDecades) {
    std::vector<MeasurePoint> p{point("a", "g", 0.3, 0), point("b", "g", 42, 7)};
    std::vector<ChartPanel> panels = chartPanels(p);
    ASSERT_EQ(panels.size(), 1u);
    EXPECT_DOUBLE_EQ(panels[0].time.lo, 0.1);
    EXPECT_DOUBLE_EQ(panels[0].time.hi, 100);
    EXPECT_EQ(panels[0].time.ticks.size(), 4u);
    EXPECT_NEAR(panels[0].time.at(1), 1.0 / 3.0, 1e-12);
    EXPECT_TRUE(panels[0].zeroOnFloor);        // an error of 0 sits on the floor,
    EXPECT_DOUBLE_EQ(panels[0].error.lo, 0.1);  // a decade below 7's (1 .. 10)
    EXPECT_EQ(panels[0].error.at(0), 0);
}

// The orderings the notes predict, measured (one timed render a point: only errors are asserted).
TEST(Measure, TheOrderingsTheNotesPredictHold) {
    MeasureOptions o;
    o.quick = true;
    o.repeats = 1;
    o.shadowScene = loadScene(std::string(RASTERSTEP_SOURCE_DIR) + "/assets/scenes/shadow-box.json");
    std::vector<MeasurePoint> points = measure(o);
    auto at = [&](const std::string& family, const std::string& method, const std::string& setting) -> const MeasurePoint& {
        for (const MeasurePoint& p : points)
            if (p.family == family && p.method == method && p.setting == setting) return p;
        ADD_FAILURE() << "no point " << family << " / " << method << " / " << setting;
        static MeasurePoint none;
        return none;
    };
    for (const MeasurePoint& p : points) {
        EXPECT_TRUE(std::isfinite(p.ms) && p.ms > 0) << p.method << " " << p.setting;
        EXPECT_TRUE(std::isfinite(p.rmse) && std::isfinite(p.max)) << p.method << " " << p.setting;
    }
    for (const char* n : {"8 segments", "32 segments", "128 segments"}) {
        EXPECT_LT(at("shading", "phong", n).rmse, at("shading", "gouraud", n).rmse) << n;
        EXPECT_LT(at("shading", "gouraud", n).rmse, at("shading", "flat", n).rmse) << n;
        EXPECT_LT(at("shading", "phong", n).rmse, at("shading", "phong, not renormalized", n).rmse) << n;
        EXPECT_LE(at("shading", "phong", n).failureCount, at("shading", "gouraud", n).failureCount) << n;
    }
    EXPECT_GT(at("shading", "gouraud", "8 segments").rmse, at("shading", "gouraud", "32 segments").rmse);
    EXPECT_GT(at("shading", "gouraud", "32 segments").rmse, at("shading", "gouraud", "128 segments").rmse);
    EXPECT_LT(at("stepping", "hyperbolic", "60 deg").rmse, 1);
    EXPECT_GT(at("stepping", "affine", "60 deg").rmse, 20);
    EXPECT_LT(at("stepping", "affine, exact every 8", "60 deg").rmse, at("stepping", "affine, exact every 32", "60 deg").rmse);
    EXPECT_LT(at("stepping", "affine", "0 deg").rmse, 1);
    EXPECT_LT(at("filtering", "bilinear", "magnified").rmse, at("filtering", "nearest", "magnified").rmse / 5);
    EXPECT_LT(at("filtering", "nearest, mipmap level", "minified").rmse, at("filtering", "nearest", "minified").rmse / 5);
    EXPECT_GT(at("filtering", "bilinear", "minified").rmse, at("filtering", "nearest", "minified").rmse / 2);  // no fix
    EXPECT_GT(at("shadows", "buffer, no bias", "256").rmse, 10 * at("shadows", "buffer, bias 0.0005 + slope 2", "256").rmse);
    EXPECT_LT(at("shadows", "buffer, bias 0.0005 + slope 2", "1024").rmse, at("shadows", "buffer, bias 0.0005 + slope 2", "64").rmse);
    EXPECT_LT(at("shadows", "projected", "on the plane").rmse, 0.05);
    for (const std::string& f : measureFamilies())
        EXPECT_TRUE(std::any_of(points.begin(), points.end(), [&](const MeasurePoint& p) { return p.family == f && p.pareto; })) << f;
    MeasureOptions unknown;
    unknown.families = {"colour"};
    EXPECT_THROW(measure(unknown), std::invalid_argument);
}

TEST(Needs, AMeshOfFacesUnderAPixelIsNotedAndOneThatShowsIsNot) {
    // 256 segments: 32,768 faces on a sphere about 45 pixels across (160 x 120): most under
    // a pixel. 16 segments at 640 x 480: 128 faces, each hundreds of pixels.
    std::vector<ModellingNote> fine = modellingNotes(litSphere(256, ShadingMode::gouraud, Convention::opengl, 160, 120));
    ASSERT_EQ(fine.size(), 1u);
    EXPECT_EQ(fine[0].object, 0);
    EXPECT_NE(fine[0].text.find("cover under a pixel"), std::string::npos) << fine[0].text;
    EXPECT_TRUE(modellingNotes(litSphere(16, ShadingMode::gouraud, Convention::opengl, 640, 480)).empty());
    // Seen from behind (the eye inside it) nothing is on screen to note.
    Scene inside = litSphere(256, ShadingMode::gouraud, Convention::opengl, 160, 120);
    inside.camera.set({0, 0, 0.5f}, {0, 0, 0}, {0, 1, 0});
    for (const ModellingNote& n : modellingNotes(inside)) EXPECT_EQ(n.text.find("texture"), std::string::npos);
}

TEST(Needs, ATextureFarLargerThanItsFaceIsNotedWithWhatWouldDo) {
    // The 2 x 2 face at distance 3 under a 60-degree view spans 2 / (2 * 3 tan 30) = 0.577 of
    // the 64 x 64 image each way: 36.95^2 = 1365 pixels. 1024 x 1024 texels is 768 times
    // that; halving both sides until within 4 times the pixels (5460): 64 x 64 (4096).
    std::vector<ModellingNote> big = modellingNotes(tiltedFace(0, 64, 1024, TextureStepping::hyperbolic));
    ASSERT_EQ(big.size(), 1u);
    EXPECT_NE(big[0].text.find("1024 x 1024 texels for about 1365 pixels"), std::string::npos) << big[0].text;
    EXPECT_NE(big[0].text.find("64 x 64 would do"), std::string::npos) << big[0].text;
    EXPECT_TRUE(modellingNotes(tiltedFace(0, 512, 256, TextureStepping::hyperbolic)).empty());
}

}  // namespace
}  // namespace rs

namespace rs {
namespace {

// The committed chart read back (the browser's page shows it before measuring): every row
// of docs/speed-accuracy.csv is a point of the full plan, with its group and scene again.
TEST(MeasuredPoints, TheCommittedTableIsThePlansPointsWithTheirGroupsAndScenes) {
    MeasureOptions options;
    options.shadowScene = loadScene(std::string(RASTERSTEP_SOURCE_DIR) + "/assets/scenes/shadow-box.json");
    std::vector<MeasurePoint> points =
        measuredPoints(readTextFile(std::string(RASTERSTEP_SOURCE_DIR) + "/docs/speed-accuracy.csv", "chart"), options);
    ASSERT_EQ(points.size(), 104u);  // the table's 105 lines, less the header
    // Its first row, by hand: shading, flat, 4 segments, 640x480, 0.215371 ms, RMSE 59.3619.
    EXPECT_EQ(points[0].family, "shading");
    EXPECT_EQ(points[0].method, "flat");
    EXPECT_EQ(points[0].group, "opengl");
    EXPECT_DOUBLE_EQ(points[0].ms, 0.215371);
    EXPECT_DOUBLE_EQ(points[0].rmse, 59.3619);
    EXPECT_TRUE(points[0].pareto);
    EXPECT_EQ(points[0].scene.width, 640);
    ASSERT_EQ(points[0].scene.objects.size(), 1u);
    EXPECT_EQ(points[0].scene.objects[0].mesh.faces.size(), 4u * 2u);  // 4 around, 2 rings
    for (const MeasurePoint& p : points) EXPECT_FALSE(p.scene.objects.empty() && p.scene.screenPolygons.empty()) << p.method;
    // Written and read again, a point keeps its numbers.
    std::vector<MeasurePoint> again = measuredPoints(measureCsv(points), options);
    ASSERT_EQ(again.size(), points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        EXPECT_EQ(again[i].setting, points[i].setting);
        EXPECT_EQ(again[i].group, points[i].group);
        EXPECT_NEAR(again[i].rmse, points[i].rmse, 1e-6 * (1 + points[i].rmse));
    }
}

TEST(MeasuredPoints, ABadRowIsRefusedWithItsLine) {
    MeasureOptions options;
    const std::string header = "family,method,setting,image,ms,rmse,max,unit,failure,failure_count,pareto\n";
    auto refused = [&](const std::string& row) {
        try {
            measuredPoints(header + row + "\n", options);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_EQ(refused("shading,\"flat\",\"4 segments\",640x480,nan,1,2,\"0..255\",\"\",0,1").rfind("line 2: ms:", 0), 0u);
    EXPECT_EQ(refused("shading,\"flat\",\"5 segments\",640x480,1,1,2,\"0..255\",\"\",0,1").rfind("line 2: no point", 0), 0u);
    EXPECT_EQ(refused("shading,\"flat\",\"4 segments\",640x480,1").rfind("line 2: expected 11 fields", 0), 0u);
    EXPECT_EQ(refused("shading,\"flat,\"4 segments\",640x480,1,1,2,\"0..255\",\"\",0,1").rfind("line 2: ", 0), 0u);
}

}  // namespace
}  // namespace rs

namespace rs {
namespace {

// measure --shadow-scene on a scene that cannot show shadows: refused with why, not a chart
// of zero errors. The shipped shadow box can.
TEST(Measure, AShadowSceneWithNothingToShadowIsRefused) {
    Scene box = loadScene(std::string(RASTERSTEP_SOURCE_DIR) + "/assets/scenes/shadow-box.json");
    EXPECT_EQ(shadowSceneProblem(box), "");
    Scene noReceiver = box;
    noReceiver.shadows.receiver = -1;
    EXPECT_NE(shadowSceneProblem(noReceiver).find("no object receives shadows"), std::string::npos);
    Scene directional = box;
    directional.lights[std::size_t(box.shadows.light)].position.w = 0;
    EXPECT_NE(shadowSceneProblem(directional).find("directional"), std::string::npos);
    Scene noCaster = box;
    for (Object& o : noCaster.objects) o.castsShadow = false;
    EXPECT_EQ(shadowSceneProblem(noCaster), "no object casts a shadow");
    Scene unlit = box;
    unlit.lights.clear();
    EXPECT_NE(shadowSceneProblem(unlit).find("no light"), std::string::npos);
    MeasureOptions options;
    options.families = {"shadows"};
    options.shadowScene = noReceiver;
    EXPECT_THROW(measure(options), std::invalid_argument);
}

// A scene with no shadows never builds the light's camera: a vertex far up (where that
// camera's up would be parallel to its view) does not stop it rendering.
TEST(Measure, ASceneWithoutShadowsBuildsNoLightCamera) {
    Scene s;
    s.width = 16, s.height = 12;
    Light light;
    light.position = glm::vec4(0, 5, 0, 1);
    s.lights.push_back(light);
    Object o;
    o.mesh.positions = {{-1, 0, 0}, {1, 0, 0}, {0, 1e30f, 0}};
    o.mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    o.mesh.colors = {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}};
    o.mesh.faces = {{0, 1, 2}};
    s.objects.push_back(o);
    EXPECT_NO_THROW(render(s));
}

}  // namespace
}  // namespace rs
