// The app's session with no window: the stage size, opening and editing scenes, stepping,
// picking a pixel, the chart's points, and the lesson progress file.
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

TEST(StageSize, FitsTheTeachingResolutionKeepingTheShape) {
    EXPECT_EQ(fitStageSize({320, 240}), glm::ivec2(160, 120));
    EXPECT_EQ(fitStageSize({400, 300}), glm::ivec2(160, 120));
    EXPECT_EQ(fitStageSize({64, 48}), glm::ivec2(64, 48));     // small scenes keep their own size
    EXPECT_EQ(fitStageSize({640, 240}), glm::ivec2(160, 60));  // wide: the width decides
    EXPECT_EQ(fitStageSize({1000, 1}), glm::ivec2(160, 1));    // never below one pixel
}

// A point picked on the chart opens its scene, and the session keeps its error against the
// exact reference: a coarse flat sphere is far off on many more pixels than a fine Phong one,
// and the map follows an edit (switching the same mesh to Phong shading shrinks it).
TEST(Session, APointFromTheChartOpensWithItsErrorAgainstTheExactReference) {
    auto wrong = [](const Image& map) {  // heat map pixels off by 32 or more (yellow)
        long n = 0;
        for (int y = 0; y < map.height; ++y)
            for (int x = 0; x < map.width; ++x) n += map.at(x, y)[0] == 255 && map.at(x, y)[1] == 255 && map.at(x, y)[2] == 0;
        return n;
    };
    Session s;
    s.openMeasured(litSphere(8, ShadingMode::flat, Convention::opengl, 160, 120), "measured: flat, 8 segments", "shading");
    ASSERT_EQ(s.errorMap().width, 160);
    EXPECT_EQ(s.measuredFamily(), "shading");
    long coarse = wrong(s.errorMap());
    s.scene().shading = ShadingMode::phong;
    s.changed();
    s.update();
    long phong = wrong(s.errorMap());
    s.openMeasured(litSphere(128, ShadingMode::phong, Convention::opengl, 160, 120), "measured: phong, 128 segments", "shading");
    long fine = wrong(s.errorMap());
    EXPECT_GT(coarse, 300);
    EXPECT_LT(phong, coarse);
    EXPECT_LT(fine * 4, coarse);
    ASSERT_TRUE(s.open(scenePath("tiler-quad.json")));
    EXPECT_TRUE(s.errorMap().rgb.empty());  // a scene file has no reference
    EXPECT_EQ(s.measuredFamily(), "");
}

// A student's progress survives a restart; a broken, missing or unwritable file never
// stops the app (it starts afresh and says why once).
TEST(Progress, RoundTripsAndABrokenFileStartsAfresh) {
    std::string dir = std::filesystem::temp_directory_path() / ("rs-progress-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::string path = dir + "/rasterstep/progress.json";
    Progress p = loadProgress(path);  // missing: empty, no complaint
    EXPECT_TRUE(p.lessons.empty());
    EXPECT_TRUE(p.note.empty());
    p.lessons["tiler"].step = 3;
    p.lessons["tiler"].done = true;
    p.lessons["tiler"].answered = {"ybott", "ytop"};
    ASSERT_TRUE(saveProgress(path, p));  // its folder made
    Progress back = loadProgress(path);
    ASSERT_EQ(back.lessons.count("tiler"), 1u);
    EXPECT_EQ(back.lessons["tiler"].step, 3);
    EXPECT_TRUE(back.lessons["tiler"].done);
    EXPECT_EQ(back.lessons["tiler"].answered, (std::set<std::string>{"ybott", "ytop"}));
    for (const char* broken : {"{ \"lessons\": ", "[1, 2]", "{\"lessons\": {\"tiler\": {\"step\": \"three\"}}}"}) {
        std::ofstream(path) << broken;
        Progress afresh = loadProgress(path);
        EXPECT_TRUE(afresh.lessons.empty()) << broken;
        EXPECT_NE(afresh.note.find("starting with no progress"), std::string::npos) << broken;
    }
    EXPECT_FALSE(saveProgress("/proc/no-such-folder/progress.json", p));
    // A step far past int (1e300) is held to the last step kept, not cast past int's range.
    std::ofstream(path) << "{\"lessons\": {\"tiler\": {\"step\": 1e300}, \"gouraud\": {\"step\": -5}}}";
    Progress far = loadProgress(path);
    EXPECT_EQ(far.lessons["tiler"].step, 10000);
    EXPECT_EQ(far.lessons["gouraud"].step, 0);
    std::filesystem::remove_all(dir);
}

// Finishing "texture" does not finish "rendering-textures", and no id is a prefix of all.
TEST(Progress, LessonsAreMatchedByTheirIdExactly) {
    Progress p;
    p.lessons["texture"].done = true;
    p.lessons["e"].done = true;
    p.lessons[""].done = true;
    EXPECT_TRUE(lessonDone(p, "texture"));
    EXPECT_FALSE(lessonDone(p, "rendering-textures"));
    EXPECT_FALSE(lessonDone(p, "shading-model"));
    EXPECT_FALSE(lessonDone(p, ""));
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
    EXPECT_TRUE(contains(lines, "pixel (x, ys) = (30, 20) in window coordinates (y up)")) << joined(lines);
    EXPECT_TRUE(contains(lines, "(row 27 from the top in the PNG file)")) << joined(lines);
    // The stage runs at the final size here, so the stage pixel is the same one, and the
    // steps that wrote it are pixel steps at (30, 20).
    EXPECT_EQ(session.pickedStagePixel(), glm::ivec2(30, 20));
    ASSERT_FALSE(session.pickedSteps().empty());
    for (std::int64_t step : session.pickedSteps()) {
        const PixelRecord& px = session.timeline().pixels()[session.timeline().at(step).pixel];
        EXPECT_EQ(px.x, 30);
        EXPECT_EQ(px.y, 20);
    }
    EXPECT_TRUE(contains(lines, "scan line ys = 20")) << joined(lines);
    session.pick(64, 0);  // off the image: ignored
    EXPECT_EQ(session.picked()->x, 30);
}

// The polygon editor: a corner dragged moves the scene's corner (in scene pixels, held
// inside the image) and the tiler re-records, keeping the step; a corner added half way
// along an edge takes the lerped color; a triangle keeps its three corners; the edited
// scene saved and opened again is the edited one.
TEST(Session, EditedPolygonsReRecordAndSave) {
    Session session;
    session.stageSizeWanted = glm::ivec2(32, 24);  // the stage at half the scene's size
    ASSERT_TRUE(session.open(scenePath("tiler-quad.json")));
    ASSERT_TRUE(session.editable());
    EXPECT_EQ(session.sceneToStage(), glm::vec2(0.5f));
    session.moveTo(150);
    ASSERT_EQ(session.step(), 150);
    std::int64_t before = session.timeline().stepCount();
    session.moveCorner(0, 2, {30, 23});  // stage (30, 23) is scene (60, 46)
    EXPECT_EQ(session.scene().screenPolygons[0].vertices[2], glm::vec2(60, 46));
    ASSERT_TRUE(session.update());
    EXPECT_NE(session.timeline().stepCount(), before) << "a bigger quad has more pixels to fill";
    EXPECT_EQ(session.step(), 150);
    session.moveCorner(0, 0, {-5, 99});  // off the stage: held at its edge
    EXPECT_EQ(session.scene().screenPolygons[0].vertices[0], glm::vec2(0, 48));
    session.insertCorner(0, 1);  // between corner 2 (green) and corner 3
    const ScreenPolygon& p = session.scene().screenPolygons[0];
    ASSERT_EQ(p.vertices.size(), 5u);
    EXPECT_EQ(p.vertices[2], (p.vertices[1] + p.vertices[3]) * 0.5f);
    EXPECT_EQ(p.colors[2], (p.colors[1] + p.colors[3]) * 0.5f);
    EXPECT_TRUE(session.removeCorner(0, 2));
    EXPECT_TRUE(session.removeCorner(0, 0));
    EXPECT_FALSE(session.removeCorner(0, 0)) << "a triangle keeps its corners";
    session.update();
    std::string saved = (std::filesystem::temp_directory_path() / "rasterstep-edited.json").string();
    ASSERT_TRUE(session.save(saved)) << session.error();
    Session again;
    again.stageSizeWanted = session.stageSizeWanted;
    ASSERT_TRUE(again.open(saved));
    EXPECT_EQ(again.scene().screenPolygons[0].vertices, session.scene().screenPolygons[0].vertices);
    EXPECT_EQ(again.timeline().stepCount(), session.timeline().stepCount());
    std::filesystem::remove(saved);
    // A save that cannot be written says so and leaves nothing behind.
    EXPECT_FALSE(session.save("/nonexistent-folder/x.json"));
    EXPECT_NE(session.error().find("/nonexistent-folder/x.json"), std::string::npos) << session.error();
    EXPECT_FALSE(std::filesystem::exists("/nonexistent-folder/x.json"));
    // A 3D scene has no polygon editor.
    Session sphere;
    ASSERT_TRUE(sphere.open(scenePath("lit-sphere.json")));
    EXPECT_FALSE(sphere.editable());
}

}  // namespace
}  // namespace rs::gui
