// Lessons (lessons/*.json, core/lesson): every lesson loads, every step's place exists in
// its scene's recording, every question's answer is what the notes or an independent
// computation give; bad lesson files are one line naming the file and the field.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/lesson_json.h"
#include "core/io/load_error.h"
#include "core/pipeline/pipeline.h"
#include "core/scene/stage_size.h"
#include "core/measure/shadow_reference.h"
#include "core/texture/texture.h"

namespace rs {
namespace {

TEST(Lessons, AllElevenLoadInTheNotesOrderAndEveryStepIsAPlaceInItsScene) {
    std::vector<std::string> files = lessonFiles();
    const char* ids[] = {"shading-model", "tiler", "gouraud", "phong", "texture", "stepping", "projected-shadows",
                         "shadow-buffer", "camera", "shaded-objects", "rendering-textures"};
    ASSERT_EQ(files.size(), 11u);
    for (std::size_t i = 0; i < files.size(); ++i) {
        Lesson l = loadLesson(files[i]);
        EXPECT_EQ(l.id, ids[i]) << files[i];
        EXPECT_FALSE(l.title.empty());
        EXPECT_EQ(l.topic.rfind("Topic ", 0), 0u) << l.topic;
        ASSERT_FALSE(l.steps.empty());
        for (const LessonStep& step : l.steps) {
            Timeline t;
            record(stagedScene(stepScene(l, step)), t);
            std::int64_t at = resolveStep(t, step.at);
            EXPECT_GE(at, -1) << l.id << ": \"" << step.at << "\" is no place in its stage's recording";
            EXPECT_FALSE(step.text.empty());
        }
        for (const LessonQuestion& q : l.questions) EXPECT_TRUE(answer(l, q).found) << l.id << " " << q.id;
        EXPECT_EQ(findLesson(l.id), files[i]);
    }
}

const LessonQuestion& question(const Lesson& l, const std::string& id) {
    for (const LessonQuestion& q : l.questions)
        if (q.id == id) return q;
    throw std::out_of_range(id);
}

TEST(Lessons, TheTilersAnswersAreTheNotesQuadrilateralWorkedByHand) {
    Lesson l = loadLesson(findLesson("tiler"));
    // Corners y 6.25 .. 40.5: the first center at or above 6.25 is 6.5 (row 6), the last at
    // or below 40.5 is 40.5 (row 40, the notes' <= loops keep it).
    EXPECT_EQ(answer(l, question(l, "ybott")).values, std::vector<double>{6});
    EXPECT_EQ(answer(l, question(l, "ytop")).values, std::vector<double>{40});
    // Row 20's center y = 20.5: the left edge (12.5, 6.25)-(8.75, 30) at x = 12.5 - 0.6 * 3.75 =
    // 10.25, the right (52.75, 14.5)-(44.25, 40.5) at 52.75 - 8.5 * 6 / 26 = 50.79.
    // xleft = ceil(10.25 - 0.5) = 10, xright = floor(50.79 - 0.5) = 50.
    EXPECT_EQ(answer(l, question(l, "xleft-20")).values, std::vector<double>{10});
    EXPECT_EQ(answer(l, question(l, "xright-20")).values, std::vector<double>{50});
}

TEST(Lessons, GouraudsColorincAndPixelAreTheNotesNumbers) {
    Lesson l = loadLesson(findLesson("gouraud"));
    // docs: on scan line 20, f = 0.6 on the left edge, colorleft = (1, 0.6, 0); colorright at
    // f = 0.2308 on the right edge: (0, 0.769, 0.231); colorinc = (colorright - colorleft) / 40.
    const LessonQuestion& q = question(l, "colorinc-20");
    LessonAnswer a = answer(l, q);
    ASSERT_EQ(a.values.size(), 3u);
    EXPECT_NEAR(a.values[0], -1.0 / 40, 1e-4);
    EXPECT_NEAR(a.values[1], (0.7692 - 0.6) / 40, 1e-4);
    EXPECT_NEAR(a.values[2], 0.2308 / 40, 1e-4);
    EXPECT_TRUE(accepts(q, a, {-0.025, 0.0042, 0.0058}));    // the notes' rounded numbers
    EXPECT_FALSE(accepts(q, a, {-0.025, 0.0042, 0.0158}));   // one of them off
    EXPECT_FALSE(accepts(q, a, {-0.025, 0.0042}));           // too few
    // Pixel (30, 20): colorleft + 20 colorinc = (0.5, 0.6846, 0.1154) -> (128, 175, 29).
    EXPECT_EQ(answer(l, question(l, "pixel-30-20")).values, (std::vector<double>{128, 175, 29}));
}

TEST(Lessons, TheShadingModelsAndTexturesAnswersWorkedByHand) {
    Lesson model = loadLesson(findLesson("shading-model"));
    EXPECT_NEAR(answer(model, question(model, "lambert-45")).values[0], std::sqrt(0.5), 1e-6);  // cos 45
    // r = 2 (s.m) m - s = (-0.7071, 0.7071, 0); r.v = 0.7071; 0.7071^10 = 1/32.
    EXPECT_NEAR(answer(model, question(model, "phong-f10")).values[0], 1.0 / 32, 1e-6);
    Lesson texture = loadLesson(findLesson("texture"));
    // The notes: (int)(0.261 x 600) = 156, (int)(0.783 x 400) = 313.
    EXPECT_EQ(answer(texture, question(texture, "texel")).values, (std::vector<double>{156, 313}));
    // s = 1: (int)(1 x 600) = 600 is past the last column; repeat reads 600 mod 600 = 0, and
    // t = 0.5 reads row 200.
    EXPECT_EQ(answer(texture, question(texture, "texel-at-one")).values, (std::vector<double>{0, 200}));
}

// The camera lesson's axes, by hand: eye - look = (0, 3.3, 9), |.| = sqrt(10.89 + 81) =
// 9.5859; n = (0, 0.34426, 0.93888); u = up x n = (0.93888, 0, 0) normalized = (1, 0, 0);
// v = n x u = (0, 0.93888, -0.34426).
TEST(Lessons, TheCameraAxesAreSetsWorkedByHand) {
    Lesson l = loadLesson(findLesson("camera"));
    auto near = [](const std::vector<double>& a, glm::dvec3 b) {
        return a.size() == 3 && std::abs(a[0] - b.x) < 1e-4 && std::abs(a[1] - b.y) < 1e-4 && std::abs(a[2] - b.z) < 1e-4;
    };
    double len = std::sqrt(3.3 * 3.3 + 81.0);
    EXPECT_TRUE(near(answer(l, question(l, "n")).values, {0, 3.3 / len, 9 / len}));
    EXPECT_TRUE(near(answer(l, question(l, "u")).values, {1, 0, 0}));
    EXPECT_TRUE(near(answer(l, question(l, "v")).values, {0, 9 / len, -3.3 / len}));
    EXPECT_TRUE(accepts(question(l, "n"), answer(l, question(l, "n")), {0, 0.344, 0.939}));
}

// The projected-shadow lesson's top corner, by hand: S = (2, 4, 1), the plane y = 0.002 (the
// offset), V = (0.5, 1, -0.5): t = (0.002 - 4) / (1 - 4) = 1.332667, V' = S + (V - S) t =
// (2 - 1.5 t, 4 - 3 t, 1 - 1.5 t) = (0.001, 0.002, -0.999).
TEST(Lessons, TheProjectionOfTheBoxsTopCornerWorkedByHand) {
    Lesson l = loadLesson(findLesson("projected-shadows"));
    double t = 3.998 / 3;
    LessonAnswer at = answer(l, question(l, "t-top"));
    ASSERT_EQ(at.values.size(), 1u);
    EXPECT_NEAR(at.values[0], t, 1e-5);
    LessonAnswer vp = answer(l, question(l, "vprime-top"));
    ASSERT_EQ(vp.values.size(), 3u);
    EXPECT_NEAR(vp.values[0], 2 - 1.5 * t, 1e-5);
    EXPECT_NEAR(vp.values[1], 0.002, 1e-5);
    EXPECT_NEAR(vp.values[2], 1 - 1.5 * t, 1e-5);
    EXPECT_TRUE(accepts(question(l, "t-top"), at, {1.333}));
    EXPECT_FALSE(accepts(question(l, "t-top"), at, {1.0}));  // V itself: t = 1 only on the plane
}

// The new calculations, by hand. Stepping: a at w = 1, b at w = 3, half way across the
// screen: g = 0.5 x 1 / (0.5 x 3 + 0.5 x 1) = 0.25 (the near half of the screen covers a
// quarter of the face). Phong's term: s = (1, 2, 2)/3, m = (0, 1, 0): r = 2 (2/3) m - s =
// (-1/3, 2/3, -2/3), r.v = 2/3, (2/3)^5 = 32/243. The shadow buffer's element: x/w =
// -0.0416/7.2754 = -0.0057179, (x/w + 1)/2 x 128 = 63.63 -> 63; y/w = 0.103197 -> 70.60 -> 70;
// D = (4.4478/7.2754 + 1)/2 = 0.805668. Topic 6: s = (2, 6, 5)/sqrt(65), m = z: 5/8.0623.
// Topic 7: s = 2.67 on 64 columns is 170.88, mod 64 = 42.88 -> 42 (the fraction 0.67 x 64);
// t = 0.5 -> 32.
TEST(Lessons, TheNewCalculationsWorkedByHand) {
    Lesson stepping = loadLesson(findLesson("stepping"));
    EXPECT_NEAR(answer(stepping, question(stepping, "g-half")).values[0], 0.25, 1e-12);
    LessonQuestion g = question(stepping, "g-half");
    g.fraction = 0, g.wa = 1, g.wb = 3;
    EXPECT_NEAR(answer(stepping, g).values[0], 0, 1e-12);  // the ends are the ends
    g.fraction = 1;
    EXPECT_NEAR(answer(stepping, g).values[0], 1, 1e-12);
    g.fraction = 0.3, g.wb = 1;
    EXPECT_NEAR(answer(stepping, g).values[0], 0.3, 1e-12);  // no perspective: g = f
    Lesson phong = loadLesson(findLesson("phong"));
    EXPECT_NEAR(answer(phong, question(phong, "phong-term")).values[0], 32.0 / 243, 1e-6);
    Lesson buffer = loadLesson(findLesson("shadow-buffer"));
    LessonAnswer e = answer(buffer, question(buffer, "element"));
    ASSERT_EQ(e.values.size(), 3u);
    EXPECT_EQ(e.values[0], 63);
    EXPECT_EQ(e.values[1], 70);
    EXPECT_NEAR(e.values[2], (4.4478 / 7.2754 + 1) / 2, 1e-9);
    EXPECT_TRUE(accepts(question(buffer, "element"), e, {63, 70, 0.8057}));
    EXPECT_FALSE(accepts(question(buffer, "element"), e, {64, 71, 0.8057}));  // rounded, not floored
    Lesson objects = loadLesson(findLesson("shaded-objects"));
    EXPECT_NEAR(answer(objects, question(objects, "lambert-corner")).values[0], 5 / std::sqrt(65.0), 1e-6);
    Lesson cube = loadLesson(findLesson("rendering-textures"));
    EXPECT_EQ(answer(cube, question(cube, "repeat-texel")).values, (std::vector<double>{42, 32}));
}

// Every lesson asks at least one question worked by a calculation on its topic, not a
// look-up of the final image.
TEST(Lessons, EveryLessonAsksACalculation) {
    for (const std::string& file : lessonFiles()) {
        Lesson l = loadLesson(file);
        int calculations = 0;
        for (const LessonQuestion& q : l.questions) calculations += q.kind != "pixel" && q.kind != "shadowed";
        EXPECT_GE(calculations, 1) << l.id;
    }
}

// A step's focus: its own, else the panels it highlights, else the panels that draw its
// marks, then the lesson's panels.
TEST(Lessons, AStepsFocusComesFromItsFocusThenItsHighlights) {
    Lesson l;
    l.panels = {"values", "camera", "final"};
    LessonStep own, marks, panels, axes, drift, none;
    own.focus = {"light"}, own.highlight = {"final"};
    marks.highlight = {"xleft"};
    panels.highlight = {"opengl", "xleft"};
    axes.highlight = {"u"};
    drift.highlight = {"drift"};
    EXPECT_EQ(stepFocus(l, own), (std::vector<std::string>{"light", "final", "values", "camera"}));
    EXPECT_EQ(stepFocus(l, marks), (std::vector<std::string>{"stage", "values", "camera", "final"}));
    EXPECT_EQ(stepFocus(l, panels)[0], "opengl");
    EXPECT_EQ(stepFocus(l, panels)[1], "stage");
    EXPECT_EQ(stepFocus(l, axes)[0], "camera");
    EXPECT_EQ(stepFocus(Lesson{}, drift), (std::vector<std::string>{"camera"}));  // u, v, n's lengths: the camera's
    EXPECT_EQ(stepFocus(l, none), (std::vector<std::string>{"values", "camera", "final"}));
    EXPECT_EQ(stepFocus(Lesson{}, none), (std::vector<std::string>{"stage"}));
}

// A wrong answer's hint: the question's own, else its kind's formula.
TEST(Lessons, AWrongAnswerIsToldWhichFormulaToUse) {
    LessonQuestion q;
    q.kind = "colorinc";
    EXPECT_NE(questionHint(q).find("(colorright - colorleft) / (xright - xleft)"), std::string::npos);
    q.kind = "g";
    EXPECT_NE(questionHint(q).find("f wa / ((1 - f) wb + f wa)"), std::string::npos);
    q.hint = "read xl off the values panel";
    EXPECT_EQ(questionHint(q), "read xl off the values panel");
    for (const std::string& kind : questionKinds()) {
        LessonQuestion k;
        k.kind = kind;
        EXPECT_NE(questionHint(k), "read the step's formula off the values panel") << kind << " has no hint of its own";
    }
}

// A tiler question's answer (streamed, stopped at its record) is the record the stage view
// shows at that place: the same polygon and scan line in the app's whole recording.
TEST(Lessons, TilerAnswersAreTheStageRecordingsRecords) {
    int checked = 0;
    for (const std::string& file : lessonFiles()) {
        Lesson l = loadLesson(file);
        Timeline t;
        record(stagedScene(l.scene), t);
        for (const LessonQuestion& q : l.questions) {
            bool rows = q.kind == "ybott" || q.kind == "ytop";
            if (!rows && q.kind != "xleft" && q.kind != "xright" && q.kind != "colorinc") continue;
            LessonAnswer a = answer(l, q);
            ASSERT_TRUE(a.found) << l.id << " " << q.id;
            const PolygonRecord& p = t.polygons()[std::size_t(q.polygon)];
            std::vector<double> expected;
            if (rows) {
                expected = {double(q.kind == "ybott" ? p.ybott : p.ytop)};
            } else {
                std::int64_t step = resolveStep(t, "scanline " + std::to_string(q.polygon) + " " + std::to_string(q.ys));
                ASSERT_GE(step, 0) << l.id << " " << q.id;
                const ScanlineRecord& s = t.scanlines()[std::size_t(t.at(step).scanline)];
                if (q.kind == "colorinc") expected = {s.colorinc.r, s.colorinc.g, s.colorinc.b};
                else expected = {double(q.kind == "xleft" ? s.xleft : s.xright)};
            }
            EXPECT_EQ(a.values, expected) << l.id << " " << q.id;
            ++checked;
        }
    }
    EXPECT_GE(checked, 5);  // the tiler's four and Gouraud's colorinc
}

TEST(Lessons, TheShadowQuestionsAgreeWithRaysCastToTheLight) {
    Lesson l = loadLesson(findLesson("shadow-buffer"));
    std::vector<std::int8_t> truth = shadowReference(l.scene);
    for (const char* id : {"in-shadow", "lit"}) {
        const LessonQuestion& q = question(l, id);
        double expected = truth[std::size_t(q.y) * l.scene.width + q.x];
        EXPECT_EQ(answer(l, q).values, std::vector<double>{expected}) << id;
    }
    EXPECT_EQ(answer(l, question(l, "in-shadow")).values[0], 1);
    EXPECT_EQ(answer(l, question(l, "lit")).values[0], 0);
}

TEST(Lessons, PixelAnswersReadTheFinalImageInWindowCoordinates) {
    for (const std::string& file : lessonFiles()) {
        Lesson l = loadLesson(file);
        Image image = render(l.scene);
        for (const LessonQuestion& q : l.questions) {
            if (q.kind != "pixel") continue;
            const std::uint8_t* p = image.at(q.x, image.height - 1 - q.y);  // the PNG's row from the top
            EXPECT_EQ(answer(l, q).values, (std::vector<double>{double(p[0]), double(p[1]), double(p[2])})) << l.id << " " << q.id;
        }
    }
}

void expectRefused(const std::string& text, const std::string& says) {
    try {
        parseLesson(text, "bad.json");
        ADD_FAILURE() << "accepted: " << text;
    } catch (const LoadError& e) {
        std::string what = e.what();
        EXPECT_NE(what.find("bad.json"), std::string::npos) << what;
        EXPECT_NE(what.find(says), std::string::npos) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
}

TEST(Lessons, ABadLessonIsOneLineNamingTheFieldPath) {
    const std::string head = R"({"id": "x", "title": "t", "topic": "Topic 2", "scene": "tiler-quad.json", )";
    expectRefused(head + R"("steps": [{"at": "polygon", "text": "a"}]})", "steps[0].at");
    expectRefused(head + R"("steps": [{"at": "polygon 1", "text": "a", "colour": 1}]})", "colour");
    expectRefused(head + R"("steps": []})", "steps");
    expectRefused(head + R"("steps": [{"text": "a"}], "questions": [{"id": "q", "ask": "?", "kind": "colour"}]})",
                  "questions[0].kind");
    expectRefused(head + R"("steps": [{"text": "a"}], "questions": [{"id": "q", "ask": "?", "kind": "colorinc", "polygon": 0}]})",
                  "questions[0].ys");
    expectRefused(head + R"("steps": [{"text": "a"}], "questions": [{"id": "q", "ask": "?", "kind": "phong", "s": [1, 0, 0], "m": [0, 1, 0], "v": [0, 1, 0], "f": 500}]})",
                  "questions[0].f");
    expectRefused(head + R"("steps": [{"text": "a"}], "questions": [{"id": "q", "ask": "?", "kind": "t"}]})",
                  "questions[0].record");
    expectRefused(head + R"("steps": [{"text": "a"}], "questions": [{"id": "q", "ask": "?", "kind": "axis"}]})",
                  "questions[0].axis");
    expectRefused(head + R"("steps": [{"text": "a"}], "questions": [{"id": "q", "ask": "?", "kind": "axis", "axis": "w"}]})",
                  "questions[0].axis");
    expectRefused(head + R"("steps": [{"text": "a"}], "parameters": [{"field": "shininess", "min": 5, "max": 1}]})",
                  "parameters[0].max");
    expectRefused(head + R"("steps": [{"text": "a"}], "switches": [{"name": "break", "says": "?"}]})", "switches[0].name");
    expectRefused(head + R"("steps": [{"text": "a"}], "panels": ["stage", "chat"]})", "panels[1]");
    expectRefused(head + R"("steps": [{"text": "a", "highlight": ["xleft", "xlfet"]}]})", "steps[0].highlight[1]");
    expectRefused(R"({"id": "x", "title": "t", "topic": "T", "scene": 3, "steps": [{"text": "a"}]})", "scene");
    expectRefused(R"({"id": "x", "title": "t", "topic": "T", "scene": "nowhere.json", "steps": [{"text": "a"}]})",
                  "scene: no scene file \"nowhere.json\"");
    expectRefused(R"({"id": "x", "title": "t", "topic": "T", "scene": {"width": 0}, "steps": [{"text": "a"}]})", "width");
    expectRefused(R"({"id": "x", "title": )", "malformed JSON");
    // Found by fuzz_lesson: a scene name too long for the file system threw filesystem_error.
    expectRefused(R"({"id": "x", "title": "t", "topic": "T", "scene": ")" + std::string(5000, 'a') +
                      R"(.json", "steps": [{"text": "a"}]})",
                  "scene: no scene file");
    EXPECT_THROW(findLesson(std::string(5000, 'b') + ".json"), LoadError);
    EXPECT_THROW(findLesson("no-such-lesson"), LoadError);
}

// What the hostile-input attack found (issue 27), each refused in one line naming the field:
// a slider range past its field's own limits (dragging a resolution slider to 1e7 took
// 23 GB), a scene nested 70,000 deep (its dump() overflowed the stack), text too long for
// a panel to draw (ImGui's 16-bit indices), raw control characters.
TEST(Lessons, HostileLessonsAreRefusedBeforeTheyCostAnything) {
    const std::string head = R"({"id": "x", "title": "t", "topic": "Topic 2", "scene": "tiler-quad.json", )";
    expectRefused(head + R"("steps": [{"text": "a"}], "parameters": [{"field": "resolution", "min": 64, "max": 10000000}]})",
                  "parameters[0].max: must lie within resolution's own limits, 64 to 4096, got 10000000");
    expectRefused(head + R"("steps": [{"text": "a"}], "parameters": [{"field": "correctEvery", "min": 0, "max": 8}]})",
                  "parameters[0].min");
    expectRefused(head + R"("steps": [{"text": "a"}], "parameters": [{"field": "shininess", "min": 1, "max": 200.0001}]})",
                  "got 200.0001");
    std::string deep = std::string(70000, '[') + std::string(70000, ']');
    expectRefused(R"({"id": "x", "title": "t", "topic": "T", "scene": {"objects": )" + deep + R"(}, "steps": [{"text": "a"}]})",
                  "scene: nests more than 32 levels deep");
    expectRefused(head + R"("steps": [{"text": ")" + std::string(17000, 'a') + R"("}]})",
                  "steps[0].text: is 17000 characters long; at most 1200 here");
    expectRefused(R"({"id": "x", "title": ")" + std::string(20000, 't') + R"(", "topic": "T", "scene": "tiler-quad.json", "steps": [{"text": "a"}]})",
                  "title: is 20000 characters long");
    std::string many = "[";
    for (int i = 0; i < 10000; ++i) many += std::string(i ? ", " : "") + "\"xleft\"";
    expectRefused(head + R"("steps": [{"text": "a", "highlight": )" + many + "]}]}", "steps[0].highlight: has 10000 entries; at most 64");
    expectRefused(R"({"id": "x", "title": "t\u001b[31m", "topic": "T", "scene": "tiler-quad.json", "steps": [{"text": "a"}]})",
                  "title: holds a control character (code 27) at character 2");
}

// The notes' (int)(s * C) is undefined in C past int's range: s = 600,000 on 4,096 columns
// is 2.46e9. Core holds it at 2^30 (past the array either way), with no UB (UBSan checks).
TEST(Lessons, TheNotesIndexPastIntsRangeIsHeld) {
    EXPECT_EQ(notesTexel(600000.0f, 0.5f, 4096, 2), glm::ivec2(1 << 30, 1));
    EXPECT_EQ(notesTexel(-600000.0f, 0.5f, 4096, 2), glm::ivec2(-(1 << 30), 1));
    EXPECT_EQ(notesTexel(0.261f, 0.783f, 600, 400), glm::ivec2(156, 313));  // the notes' example, unchanged
    EXPECT_EQ(notesTexel(std::nanf(""), 1.0f, 600, 400), glm::ivec2(0, 400));
}

TEST(Lessons, BreakItSwitchesSetTheClassicBug) {
    Lesson l = loadLesson(findLesson("shadow-buffer"));
    Scene acne = broken(l.scene, "zero-bias");
    EXPECT_EQ(acne.shadows.bias, 0);
    EXPECT_EQ(acne.shadows.slopeBias, 0);
    Lesson phong = loadLesson(findLesson("phong"));
    EXPECT_FALSE(broken(phong.scene, "no-renormalize").renormalize);
    EXPECT_EQ(broken(phong.scene, "textbook-fill").convention, Convention::textbook);
    EXPECT_EQ(broken(phong.scene, "affine").stepping, TextureStepping::affine);
    EXPECT_FALSE(broken(phong.scene, "no-reorthonormalize").camera.keepOrthonormal);
    // Parameters stay in their range.
    Scene s = phong.scene;
    setParameter(s, LessonParameter{"shininess", 1, 128}, 500);
    EXPECT_EQ(parameterValue(s, "shininess"), 128);
}

}  // namespace
}  // namespace rs
