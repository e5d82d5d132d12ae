// Topic 4's shadows as texture: V' = S + (V - S) n.(A - S) / n.(V - S) worked by hand for a
// unit box on the floor, and where the formula fails: a vertex level with the light or
// above it, the light under the plane, a face edge-on to the light, and the shadow fighting
// the floor in the depth buffer when it is not lifted off it.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "core/pipeline/pipeline.h"
#include "core/shadow/projected.h"
#include "core/trace/timeline.h"

namespace rs {
namespace {

// The floor y = 0 (the receiver), and a box [-0.5, 0.5] x [0, 1] x [-0.5, 0.5] on it.
Scene boxOnFloor(glm::vec3 light, float offset = 0) {
    Scene s;
    s.width = 160;
    s.height = 120;
    s.camera.set({4, 5, 7}, {0, 0.3f, 0}, {0, 1, 0});
    s.camera.setShape(40, 160.0f / 120.0f, 1, 40);
    Light l;
    l.position = glm::vec4(light, 1);
    l.ambient = glm::vec3(0.3f);
    s.lights.push_back(l);
    Object floor;
    floor.mesh = makePlane(1);
    floor.transform = glm::scale(glm::mat4(1), glm::vec3(4, 1, 4));
    s.objects.push_back(floor);
    Object box;
    box.mesh = makeCube();
    box.transform = glm::scale(glm::translate(glm::mat4(1), glm::vec3(0, 0.5f, 0)), glm::vec3(0.5f));
    s.objects.push_back(box);
    s.shadows.method = ShadowMethod::projected;
    s.shadows.receiver = 0;
    s.shadows.offset = offset;
    return s;
}

// The record of the box's vertex at world position V (any face's).
const ProjectionRecord* vertexAt(const std::vector<ProjectionRecord>& steps, glm::vec3 V) {
    for (const ProjectionRecord& r : steps)
        if (!r.face && glm::length(r.V - V) < 1e-5f) return &r;
    return nullptr;
}

void expectNear(glm::vec3 a, glm::vec3 b, const char* what) {
    EXPECT_NEAR(a.x, b.x, 1e-5) << what;
    EXPECT_NEAR(a.y, b.y, 1e-5) << what;
    EXPECT_NEAR(a.z, b.z, 1e-5) << what;
}

// Light straight above at (0, 4, 0): the top face's corners at height 1 go out by
// t = n.(A - S) / n.(V - S) = (0 - 4) / (1 - 4) = 4/3, to (+-2/3, 0, +-2/3); the bottom
// corners, on the floor, stay where they are (t = 1).
TEST(ProjectedShadow, LightAboveTheBoxWorkedByHand) {
    Projection p = projectShadows(boxOnFloor({0, 4, 0}));
    const ProjectionRecord* top = vertexAt(p.steps, {0.5f, 1, 0.5f});
    ASSERT_TRUE(top);
    EXPECT_EQ(top->outcome, ProjectionOutcome::hit);
    EXPECT_NEAR(top->numerator, -4, 1e-6);
    EXPECT_NEAR(top->denominator, -3, 1e-6);
    EXPECT_NEAR(top->t, 4.0 / 3.0, 1e-6);
    expectNear(top->Vp, {2.0f / 3, 0, 2.0f / 3}, "top corner");
    expectNear(vertexAt(p.steps, {-0.5f, 1, 0.5f})->Vp, {-2.0f / 3, 0, 2.0f / 3}, "another top corner");
    const ProjectionRecord* bottom = vertexAt(p.steps, {-0.5f, 0, -0.5f});
    ASSERT_TRUE(bottom);
    EXPECT_NEAR(bottom->t, 1, 1e-6);
    expectNear(bottom->Vp, {-0.5f, 0, -0.5f}, "bottom corner");
    ASSERT_EQ(p.shadows.size(), 1u);
    EXPECT_EQ(p.shadows[0].shadowOf, 1);
    // The bottom face lies on the floor and the top face's F' is the 4/3 square.
    int faces = 0;
    for (const ProjectionRecord& r : p.steps) faces += r.face;
    EXPECT_EQ(faces, 6);
}

// Light at (2, 4, 1): (0.5, 1, 0.5) - S = (-1.5, -3, -0.5), t = 4/3, so V' = (2 - 2, 0,
// 1 - 2/3) = (0, 0, 1/3); (-0.5, 1, -0.5) - S = (-2.5, -3, -1.5), V' = (2 - 10/3, 0, 1 - 2)
// = (-4/3, 0, -1).
TEST(ProjectedShadow, LightToOneSideWorkedByHand) {
    Projection p = projectShadows(boxOnFloor({2, 4, 1}));
    expectNear(vertexAt(p.steps, {0.5f, 1, 0.5f})->Vp, {0, 0, 1.0f / 3}, "(0.5, 1, 0.5)");
    expectNear(vertexAt(p.steps, {-0.5f, 1, -0.5f})->Vp, {-4.0f / 3, 0, -1}, "(-0.5, 1, -0.5)");
    // With the offset F' lies on the floor lifted by it: V' moves along its ray to y = offset.
    Projection lifted = projectShadows(boxOnFloor({2, 4, 1}, 0.01f));
    const ProjectionRecord* r = vertexAt(lifted.steps, {-0.5f, 1, -0.5f});
    EXPECT_NEAR(r->Vp.y, 0.01f, 1e-6);
    EXPECT_NEAR(r->t, (0.01 - 4) / -3.0, 1e-6);
}

// A pole from the floor to height 6 under a light at height 4: its top is above the
// light, where the ray from S meets the plane behind S (t < 0); the face is cut just below
// the light's height, so every V' lies beyond the pole from the light (none mirrored back
// past the light), and the corners the cut made are recorded as made.
TEST(ProjectedShadow, VerticesAboveOrLevelWithTheLightAreCutNotMirrored) {
    Scene s = boxOnFloor({2, 4, 0});
    s.objects[1].transform = glm::scale(glm::translate(glm::mat4(1), glm::vec3(0, 3, 0)), glm::vec3(0.1f, 3, 0.1f));
    Projection p = projectShadows(s);
    int beyond = 0, made = 0;
    for (const ProjectionRecord& r : p.steps) {
        if (r.face) continue;
        beyond += r.outcome == ProjectionOutcome::beyond;
        made += r.outcome == ProjectionOutcome::made;
        if (r.outcome == ProjectionOutcome::beyond) {
            EXPECT_LT(r.numerator / r.denominator, 0) << "the hit is behind S";
        }
    }
    EXPECT_EQ(beyond, 4 * 3);  // the 4 top corners, each in the 3 faces that meet there
    EXPECT_GT(made, 0);
    ASSERT_EQ(p.shadows.size(), 1u);
    for (glm::vec3 v : p.shadows[0].mesh.positions) EXPECT_LE(v.x, 0.1f + 1e-5f) << "a V' on the light's side: mirrored";
    // Level with the light: n.(V - S) = 0, no hit.
    ProjectionRecord level = projectVertex({0, 4, 0}, {2, 4, 0}, receiverPlane(s), 0);
    EXPECT_EQ(level.outcome, ProjectionOutcome::level);
    EXPECT_EQ(level.t, 0);
}

// The light under the floor: no shadow falls on its front; a face edge-on to the light
// (the light in its plane) projects to a line and is not drawn.
TEST(ProjectedShadow, LightUnderThePlaneAndEdgeOnFacesDrawNothing) {
    Projection under = projectShadows(boxOnFloor({1, -2, 0}));
    EXPECT_TRUE(under.shadows.empty());
    for (const ProjectionRecord& r : under.steps) {
        if (r.face) {
            EXPECT_TRUE(r.lightBelow);
        }
    }
    // The light at (0, 4, 0.5) lies in the plane z = 0.5 of the box's front face.
    Projection edgeOn = projectShadows(boxOnFloor({0, 4, 0.5f}));
    int degenerate = 0;
    for (const ProjectionRecord& r : edgeOn.steps) degenerate += r.face && r.degenerate;
    EXPECT_GE(degenerate, 1);
}

// Drawn on the floor itself (offset 0), F' fights the floor in the depth buffer: at a share
// of the pixels F' covers, no F' passes GL_LESS against the floor's own depth, and the floor
// shows through the shadow. Lifted by the scene's offset, F' wins at every pixel it covers.
// (F's overlap one another at equal depths, so a pixel may fail against an earlier F':
// what counts is whether some F' took the pixel.)
TEST(ProjectedShadow, TheOffsetEndsTheFightWithTheFloor) {
    auto lost = [](float offset) {
        Scene s = boxOnFloor({2, 4, 1}, offset);
        Timeline t = record(s);
        std::vector<std::uint8_t> covered(std::size_t(s.width * s.height), 0), taken(covered.size(), 0);
        for (std::int64_t step = 0; step < t.stepCount(); ++step) {
            StepInfo info = t.at(step);
            if (info.kind != StepKind::pixel || t.polygons()[info.polygon].shadowOf < 0) continue;
            const PixelRecord& px = t.pixels()[info.pixel];
            std::size_t i = std::size_t(px.y) * std::size_t(s.width) + std::size_t(px.x);
            covered[i] = 1;
            taken[i] |= (px.flags & kPixelWritten) != 0;
        }
        double all = 0, lostPixels = 0;
        for (std::size_t i = 0; i < covered.size(); ++i) all += covered[i], lostPixels += covered[i] && !taken[i];
        EXPECT_GT(all, 200);
        return lostPixels / all;
    };
    EXPECT_GT(lost(0), 0.05) << "on the floor itself, the floor shows through much of the shadow";
    EXPECT_EQ(lost(0.002f), 0.0) << "lifted, the shadow takes every pixel it covers";
}

// The shadow's color is the floor's under ambient light only: in the OpenGL convention
// emission + 0.2 rho_a + Ia rho_a = (0.2 + 0.3) * 0.2 = 0.1 with the default material.
TEST(ProjectedShadow, FPrimeIsLitByAmbientLightOnly) {
    Scene s = boxOnFloor({2, 4, 1}, 0.002f);
    Timeline t = record(s);
    int checked = 0;
    for (const VertexRecord& v : t.vertices()) {
        if (v.object < 2) continue;  // the shadow object follows the scene's two
        EXPECT_NEAR(v.color.r, (0.2f + 0.3f) * 0.2f, 1e-6);
        ++checked;
    }
    EXPECT_GT(checked, 0);
    int projectionSteps = 0;
    for (std::int64_t step = 0; step < t.stepCount(); ++step) projectionSteps += t.at(step).kind == StepKind::projection;
    EXPECT_EQ(projectionSteps, int(t.projections().size()));
    EXPECT_EQ(t.stages().front().kind, StageKind::projection);
}

}  // namespace
}  // namespace rs

namespace rs {
namespace {

// The notes draw the shadow on the face that receives it. With the light level with the
// box's top (y = 1) F' runs far off the 8 x 8 floor; cut to it, every corner of F' is on
// the floor square (|x|, |z| <= 4, as the eye sees it on F's lifted plane), and the cut
// is recorded. With the light high above,
// F' lies inside and nothing is cut (its corners are the projections themselves).
TEST(ProjectedShadow, FPrimeIsCutToTheReceivingFace) {
    for (glm::vec3 light : {glm::vec3(0.3f, 1.0f, 0.2f), glm::vec3(0.8f, 1.0001f, 0.5f), glm::vec3(2.5f, 1.2f, 0)}) {
        Projection p = projectShadows(boxOnFloor(light, 0.002f));
        int cut = 0;
        for (const ProjectionRecord& r : p.steps)
            if (r.face && r.clippedToReceiver) {
                ++cut;
                EXPECT_NE(r.beforeClip, 0);
            }
        EXPECT_GT(cut, 0) << "light at " << light.x << ", " << light.y << ", " << light.z;
        ASSERT_FALSE(p.shadows.empty());
        for (const Object& o : p.shadows)
            for (glm::vec3 v : o.mesh.positions) {
                // (On the floor's outline moved up 0.002 to F's plane along the eye's rays: out by
                // at most 0.002 times the eye's slope there, well under 0.01.)
                EXPECT_LE(std::abs(v.x), 4.01f);
                EXPECT_LE(std::abs(v.z), 4.01f);
                EXPECT_NEAR(v.y, 0.002f, 1e-5f);
            }
    }
    Projection high = projectShadows(boxOnFloor({2, 4, 1}, 0.002f));
    for (const ProjectionRecord& r : high.steps) EXPECT_FALSE(r.face && r.clippedToReceiver);
}

// In the picture: no pixel off the floor is darkened by a shadow. The floor is drawn
// without shadows and with; pixels the floor does not cover (the white background) must
// be the same in both, while the shadow does darken the floor.
TEST(ProjectedShadow, NoShadowPixelFallsOffTheReceivingFace) {
    Scene s = boxOnFloor({0.3f, 1.0f, 0.2f}, 0.002f);
    s.background = glm::vec3(1);
    Scene without = s;
    without.shadows.method = ShadowMethod::none;
    Scene floorOnly = without;
    floorOnly.objects.resize(1);
    for (Object& o : floorOnly.objects) o.mesh.colors.assign(o.mesh.positions.size(), glm::vec3(0));
    floorOnly.lights.clear();  // the floor in black on white: where it covers the image
    Image shadowed = render(s), plain = render(without), coverage = render(floorOnly);
    long long off = 0, darkened = 0;
    for (int y = 0; y < s.height; ++y)
        for (int x = 0; x < s.width; ++x) {
            bool onFloor = coverage.at(x, y)[0] == 0;
            bool differs = !std::equal(shadowed.at(x, y), shadowed.at(x, y) + 3, plain.at(x, y));
            if (differs && !onFloor) {
                // (The box itself may differ nowhere: only F' was added.)
                ++off;
            }
            if (differs && onFloor) ++darkened;
        }
    EXPECT_EQ(off, 0);
    EXPECT_GT(darkened, 100);
}

}  // namespace
}  // namespace rs
