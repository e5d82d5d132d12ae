// Camera (Topic 5): the notes' own example worked out by hand, OpenGL's matrices, and
// the edges where the method fails (a parallel up vector, long runs of rotations).
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <random>

#include "core/camera/camera.h"

namespace rs {
namespace {

void expectNear(glm::vec3 actual, glm::vec3 expected, float tolerance = 1e-5f) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], tolerance) << "component " << i;
}

// The notes: cam.set(Point3(4, 4, 4), Point3(0, 0, 0), Vector3(0, 1, 0)).
Camera notesCamera() {
    Camera cam;
    cam.set({4, 4, 4}, {0, 0, 0}, {0, 1, 0});
    return cam;
}

TEST(Camera, SetFromNotesGivesHandWorkedAxes) {
    Camera cam = notesCamera();
    // n = eye - look = (4,4,4) -> (1,1,1)/sqrt 3; u = up x n = (4, 0, -4) -> (1,0,-1)/sqrt 2;
    // v = n x u = (-1, 2, -1)/sqrt 6.
    float r2 = std::sqrt(2.0f), r3 = std::sqrt(3.0f), r6 = std::sqrt(6.0f);
    expectNear(cam.n(), {1 / r3, 1 / r3, 1 / r3});
    expectNear(cam.u(), {1 / r2, 0, -1 / r2});
    expectNear(cam.v(), {-1 / r6, 2 / r6, -1 / r6});
}

TEST(Camera, ModelViewArrayIsTheNotesMatrix) {
    std::array<float, 16> m = notesCamera().modelViewArray();
    float r2 = std::sqrt(2.0f), r3 = std::sqrt(3.0f), r6 = std::sqrt(6.0f);
    // Column-major: rows are u, v, n; the last column is (-eye.u, -eye.v, -eye.n) =
    // (0, 0, -12/sqrt 3 = -4 sqrt 3) by hand.
    float expected[16] = {1 / r2, -1 / r6, 1 / r3, 0,  0, 2 / r6, 1 / r3, 0,
                          -1 / r2, -1 / r6, 1 / r3, 0, 0, 0, -4 * r3, 1};
    for (int i = 0; i < 16; ++i) EXPECT_NEAR(m[i], expected[i], 1e-5f) << "m[" << i << "]";
    EXPECT_NEAR(m[10], 1 / r3, 1e-6f);  // the notes' typo says y.z; it is n.z
}

TEST(Camera, ViewMatrixEqualsGlmLookAt) {
    Camera cam = notesCamera();
    glm::mat4 expected = glm::lookAt(glm::vec3(4, 4, 4), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(cam.viewMatrix()[c][r], expected[c][r], 1e-5f);
}

TEST(Camera, SetShapeEqualsGlmPerspective) {
    Camera cam = notesCamera();
    cam.setShape(30.0f, 64.0f / 48.0f, 0.5f, 50.0f);  // the notes' setShape
    glm::mat4 expected = glm::perspective(glm::radians(30.0f), 64.0f / 48.0f, 0.5f, 50.0f);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(cam.projectionMatrix()[c][r], expected[c][r], 1e-5f);
    // By hand: f = cot 15 deg = 3.7320508; P[0][0] = f / aspect = 2.7990381.
    EXPECT_NEAR(cam.projectionMatrix()[1][1], 3.7320508f, 1e-5f);
    EXPECT_NEAR(cam.projectionMatrix()[0][0], 2.7990381f, 1e-5f);
}

TEST(Camera, SlideForwardAndLeftFromNotes) {
    Camera cam = notesCamera();
    cam.slide(-1, 0, -2);  // eye - u - 2n
    // (4,4,4) - (0.70711, 0, -0.70711) - 2 (0.57735, 0.57735, 0.57735)
    expectNear(cam.eye(), {2.13818f, 2.84530f, 3.55240f}, 1e-4f);
    expectNear(cam.n(), notesCamera().n());  // sliding does not turn the camera
}

TEST(Camera, RollThirtyThenYawTwentyFromNotes) {
    Camera cam = notesCamera();
    cam.roll(30);
    // u' = cos30 u - sin30 v, v' = sin30 u + cos30 v, with u = (.70711, 0, -.70711),
    // v = (-.40825, .81650, -.40825).
    expectNear(cam.u(), {0.81650f, -0.40825f, -0.40825f}, 1e-4f);
    expectNear(cam.v(), {0.0f, 0.70711f, -0.70711f}, 1e-4f);
    expectNear(cam.n(), notesCamera().n());
    cam.yaw(20);
    // n' = cos20 n - sin20 u', u'' = sin20 n + cos20 u'; v' unchanged.
    expectNear(cam.n(), {0.26327f, 0.68216f, 0.68216f}, 1e-4f);
    expectNear(cam.u(), {0.96473f, -0.18616f, -0.18616f}, 1e-4f);
    expectNear(cam.v(), {0.0f, 0.70711f, -0.70711f}, 1e-4f);
}

TEST(Camera, NotesSequenceGivesHandWorkedViewMatrix) {
    // The notes' example in order: set, slide(-1, 0, -2), roll(30), yaw(20).
    Camera cam = notesCamera();
    cam.slide(-1, 0, -2);
    cam.roll(30);
    cam.yaw(20);
    std::array<float, 16> m = cam.modelViewArray();
    // Rows u'', v', n' from the two tests above; the translation column by hand with
    // eye = (2.13818, 2.84530, 3.55240):
    //   -eye.u'' = -(2.06273 - 0.52968 - 0.66132) = -0.87175
    //   -eye.v'  = -(0.70711 * (2.84530 - 3.55240)) = +0.50000
    //   -eye.n'  = -(0.56292 + 0.68216 * 6.39770)   = -4.92719
    EXPECT_NEAR(m[0], 0.96473f, 1e-4f);
    EXPECT_NEAR(m[5], 0.70711f, 1e-4f);
    EXPECT_NEAR(m[10], 0.68216f, 1e-4f);
    EXPECT_NEAR(m[12], -0.87175f, 1e-4f);
    EXPECT_NEAR(m[13], 0.50000f, 1e-4f);
    EXPECT_NEAR(m[14], -4.92719f, 1e-4f);
    // And it is still what glm::lookAt makes of the same eye and axes.
    glm::mat4 expected = glm::lookAt(cam.eye(), cam.eye() - cam.n(), cam.v());
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(cam.viewMatrix()[c][r], expected[c][r], 1e-5f);
}

TEST(Camera, PitchTurnsVTowardsMinusN) {
    Camera cam;
    cam.set({0, 0, 5}, {0, 0, 0}, {0, 1, 0});  // u = x, v = y, n = z
    cam.pitch(90);  // v' = cos90 v - sin90 n = -z, n' = sin90 v + cos90 n = +y
    expectNear(cam.v(), {0, 0, -1});
    expectNear(cam.n(), {0, 1, 0});
    expectNear(cam.u(), {1, 0, 0});
}

TEST(Camera, RefusesUpParallelToViewDirection) {
    Camera cam = notesCamera();
    EXPECT_THROW(cam.set({0, 5, 0}, {0, 0, 0}, {0, 1, 0}), std::invalid_argument);
    EXPECT_THROW(cam.set({0, 5, 0}, {0, 0, 0}, {0, -3, 0}), std::invalid_argument);
    EXPECT_THROW(cam.set({1, 1, 1}, {0, 0, 0}, {0, 0, 0}), std::invalid_argument);
    // The camera it had is untouched, with no NaN in it.
    expectNear(cam.n(), notesCamera().n());
}

TEST(Camera, RefusesEyeEqualToLook) {
    Camera cam;
    EXPECT_THROW(cam.set({2, 2, 2}, {2, 2, 2}, {0, 1, 0}), std::invalid_argument);
}

TEST(Camera, RefusesBadShape) {
    Camera cam;
    EXPECT_THROW(cam.setShape(0, 1, 0.5f, 50), std::invalid_argument);
    EXPECT_THROW(cam.setShape(180, 1, 0.5f, 50), std::invalid_argument);
    EXPECT_THROW(cam.setShape(30, 0, 0.5f, 50), std::invalid_argument);
    EXPECT_THROW(cam.setShape(30, 1, 0, 50), std::invalid_argument);
    EXPECT_THROW(cam.setShape(30, 1, 5, 5), std::invalid_argument);
    EXPECT_THROW(cam.setShape(30, 1, NAN, 5), std::invalid_argument);
}

// How far u, v, n are from an orthonormal frame: the worst of | |a| - 1 | and |a . b|.
float frameError(const Camera& cam) {
    glm::vec3 a[3] = {cam.u(), cam.v(), cam.n()};
    float worst = 0;
    for (int i = 0; i < 3; ++i) {
        worst = std::max(worst, std::abs(glm::length(a[i]) - 1));
        worst = std::max(worst, std::abs(glm::dot(a[i], a[(i + 1) % 3])));
    }
    return worst;
}

// A million random roll, pitch, yaw and slide calls, as a student holding the keys.
float errorAfterMillionMoves(bool keepOrthonormal) {
    Camera cam = notesCamera();
    cam.keepOrthonormal = keepOrthonormal;
    std::mt19937 engine(5);
    std::uniform_real_distribution<float> angle(-5, 5);
    for (int i = 0; i < 1000000; ++i) {
        switch (i % 4) {
            case 0: cam.roll(angle(engine)); break;
            case 1: cam.pitch(angle(engine)); break;
            case 2: cam.yaw(angle(engine)); break;
            default: cam.slide(angle(engine) / 50, 0, angle(engine) / 50); break;
        }
    }
    return frameError(cam);
}

// The camera view's drift readout is core's: |u|, |v|, |n| and the dot products, the
// worst of them as frameError finds it; after 100,000 of the notes' rolls by 1 degree with
// nothing after them, |u| is off by over 1e-4, and re-orthonormalized by under 1e-5.
TEST(Camera, DriftIsTheFramesLengthsAndDots) {
    for (bool keep : {true, false}) {
        Camera cam = notesCamera();
        cam.keepOrthonormal = keep;
        for (int k = 0; k < 100000; ++k) cam.roll(1.0f);
        Camera::Drift d = cam.drift();
        EXPECT_FLOAT_EQ(d.worst, frameError(cam));
        EXPECT_FLOAT_EQ(d.lengths[0], glm::length(cam.u()));
        EXPECT_FLOAT_EQ(d.dots[0], glm::dot(cam.u(), cam.v()));
        if (keep) EXPECT_LT(d.worst, 1e-5f);
        else EXPECT_GT(std::abs(d.lengths[0] - 1), 1e-4f);
    }
}

TEST(Camera, StaysOrthonormalAfterMillionMoves) {
    float error = errorAfterMillionMoves(true);
    std::printf("frame error after 1e6 moves, re-orthonormalized: %g\n", error);
    EXPECT_LT(error, 1e-5f);
}

TEST(Camera, NotesCodeDriftsWithoutReorthonormalizing) {
    // Lesson material: the notes' rotations alone let rounding pile up in float.
    float error = errorAfterMillionMoves(false);
    std::printf("frame error after 1e6 moves, the notes' code as written: %g\n", error);
    EXPECT_GT(error, 1e-5f);  // past the tolerance the re-orthonormalized camera keeps
}

}  // namespace
}  // namespace rs
