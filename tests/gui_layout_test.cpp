// Playback and the layout with no window: the rate, the end, stepping by scan line and
// polygon; panels tiling the window at lecture sizes, a lesson's step in front, splitters.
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

TEST(Playback, AdvancesAtItsRateAndCarriesFractions) {
    Session session;
    ASSERT_TRUE(session.open(scenePath("tiler-quad.json")));
    Playback p;
    EXPECT_FALSE(p.playing) << "a lesson opens paused";
    p.playing = true;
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
    p.playing = true;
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
// A lesson's step decides the layout: its first panel in front in the main area (the
// first tab of the group on the left), the lesson alone in a band on the right at least
// 34 characters wide, every panel in exactly one group; the second panel under the band's
// text when its contents leave eight lines (1920 x 1080 at font 2, 400 px of lesson), else
// a tab of the focus's group (1280 x 800 at font 2, 560 px of lesson).
TEST(Layout, ALessonsStepPutsItsPanelInFrontAndTheLessonInABand) {
    LessonFocus focus{{Panel::stage, Panel::values}, 0, 400, 4.0f / 3};
    for (glm::vec2 size : {glm::vec2(1280, 800), glm::vec2(1920, 1080)}) {
        Layout l = layoutFor(size, 26, {}, focus);
        EXPECT_EQ(l.mode, LayoutMode::lesson);
        const Group* main = l.find(Panel::stage);
        ASSERT_NE(main, nullptr);
        EXPECT_EQ(main->panels.front(), Panel::stage);  // the first tab: in front
        EXPECT_EQ(main->rect.position.x, 0);
        const Group* band = l.find(Panel::lesson);
        ASSERT_NE(band, nullptr);
        EXPECT_EQ(band->panels, std::vector<Panel>{Panel::lesson});
        EXPECT_GE(band->rect.size.x, kBandChars * charWidth(26) - 0.5f);
        EXPECT_NEAR(band->rect.position.x + band->rect.size.x, size.x, 0.5f);
        for (int p = 0; p < kPanelCount; ++p) {
            int holders = 0;
            for (const Group& g : l.groups) holders += int(std::count(g.panels.begin(), g.panels.end(), Panel(p)));
            EXPECT_EQ(holders, 1) << panelTitle(Panel(p));
        }
    }
    Layout large = layoutFor({1920, 1080}, 26, {}, focus);
    const Group* wide = large.find(Panel::values);
    ASSERT_NE(wide, nullptr);
    EXPECT_EQ(wide->panels, std::vector<Panel>{Panel::values});  // its own group, in the band
    EXPECT_GT(wide->rect.position.x, 1000);
    focus.bandContent = 560;
    Layout narrow = layoutFor({1280, 800}, 26, {}, focus);
    EXPECT_EQ(narrow.find(Panel::values), narrow.find(Panel::stage));  // a tab beside the stage
    // "all panels" gives the usual columns back; presenting, the focus and the caption only.
    LayoutState free;
    free.freeLayout = true;
    EXPECT_EQ(layoutFor({1280, 800}, 26, free, focus).mode, LayoutMode::narrow);
    LayoutState presenting;
    presenting.presentation = true;
    Layout p = layoutFor({1280, 800}, 26, presenting, focus);
    EXPECT_EQ(p.mode, LayoutMode::lessonPresentation);
    EXPECT_EQ(p.groups.size(), 2u);
    ASSERT_NE(p.find(Panel::stage), nullptr);
    EXPECT_EQ(p.find(Panel::values), nullptr);
}

// Presenting a step whose highlights name its second panel too ("OpenGL agrees"): the two
// side by side over the window's width, each half of it, the caption under both, where the
// focus's 4:3 picture keeps a quarter of the window in its half, under its title, tabs and
// three lines of controls (1920 x 1080 at font 20, a caption of two lines); at 1280 x 800
// and font 26 with five lines of caption it would not (624 px wide, 380 high: 0.19 of the
// window), so the focus is presented alone. A focus of words (the inspector) takes its pair
// at any size.
TEST(Layout, PresentingAPairPutsTheSecondPanelBesideTheFocus) {
    LayoutState presenting;
    presenting.presentation = true;
    LessonFocus focus{{Panel::final, Panel::opengl}, 60, 0, 4.0f / 3};
    focus.presentPair = true;
    Layout large = layoutFor({1920, 1080}, 20, presenting, focus);
    EXPECT_EQ(large.mode, LayoutMode::lessonPresentation);
    ASSERT_EQ(large.groups.size(), 3u);
    const Group *a = large.find(Panel::final), *b = large.find(Panel::opengl), *caption = large.find(Panel::lesson);
    ASSERT_TRUE(a && b && caption);
    EXPECT_NE(a, b);
    EXPECT_EQ(a->rect.position.x, 0);
    EXPECT_NEAR(b->rect.position.x, 960, 0.5f);
    EXPECT_NEAR(a->rect.size.x, 960, 0.5f);
    EXPECT_EQ(a->rect.position.y, b->rect.position.y);
    EXPECT_NEAR(caption->rect.position.y, a->rect.position.y + a->rect.size.y, 0.5f);
    EXPECT_NEAR(caption->rect.size.x, 1920, 0.5f);
    expectTiles(large, {1920, 1080});

    focus.captionHeight = 150;
    Layout small = layoutFor({1280, 800}, 26, presenting, focus);
    EXPECT_EQ(small.groups.size(), 2u);
    EXPECT_EQ(small.find(Panel::opengl), nullptr);
    ASSERT_NE(small.find(Panel::final), nullptr);
    EXPECT_GT(small.find(Panel::final)->rect.size.x, 640);  // (more than half: alone, with the caption beside it)

    LessonFocus words{{Panel::inspector, Panel::final}, 60, 0, 2};
    words.presentPair = true;
    Layout text = layoutFor({1280, 800}, 26, presenting, words);
    EXPECT_EQ(text.groups.size(), 3u);
    ASSERT_NE(text.find(Panel::final), nullptr);
    EXPECT_NEAR(text.find(Panel::final)->rect.position.x, 640, 0.5f);

    focus.presentPair = false;  // the step does not name the second: the focus alone
    EXPECT_EQ(layoutFor({1920, 1080}, 20, presenting, focus).find(Panel::opengl), nullptr);
}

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

}  // namespace
}  // namespace rs::gui
