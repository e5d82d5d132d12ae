// core/camera/camera.h: the camera the lecture notes build in a program (Topic 5, 4.5).
//
// The camera keeps an eye point and three unit axes u, v, n: n points back from the
// scene towards the eye, u to the camera's right, v up. set() builds them as the notes'
// camera1::set does, slide() moves the eye along them, and roll/pitch/yaw rotate two of
// them about the third, exactly as the notes' code does. The view matrix V is the notes'
// setModelViewMatrix() m[16]; the projection is setShape()'s gluPerspective.
//
// Differences from the notes: set() refuses an up vector parallel to eye - look, or
// eye == look, instead of silently making a NaN axis; and, by default, each rotation is
// followed by a re-orthonormalization, so that a million rotations in float keep u, v, n
// orthonormal (keepOrthonormal = false shows the drift the notes' code has).
#pragma once

#include <array>
#include <glm/glm.hpp>

namespace rs {

class Camera {
public:
    // Re-orthonormalize u, v, n after every roll, pitch and yaw (Gram-Schmidt from n).
    bool keepOrthonormal = true;

    // Like gluLookAt: n = eye - look, u = up x n, v = n x u, all normalized.
    // Throws std::invalid_argument when eye == look or up is parallel to eye - look.
    void set(glm::vec3 eye, glm::vec3 look, glm::vec3 up);

    // Move the eye delU along u, delV along v and delN along n (no rotation).
    void slide(float delU, float delV, float delN);

    void roll(float angle);   // rotate u and v about n, in degrees
    void pitch(float angle);  // rotate v and n about u, in degrees
    void yaw(float angle);    // rotate n and u about v, in degrees

    // The view volume, as gluPerspective: vertical angle in degrees, width/height,
    // and the distances to the near and far planes. Throws std::invalid_argument
    // unless 0 < viewAngle < 180, aspect > 0 and 0 < nearDist < farDist.
    void setShape(float viewAngle, float aspect, float nearDist, float farDist);

    // The notes' setModelViewMatrix() m[16], column-major, ready for glLoadMatrixf.
    std::array<float, 16> modelViewArray() const;
    glm::mat4 viewMatrix() const;        // the same matrix V as a glm::mat4
    glm::mat4 projectionMatrix() const;  // gluPerspective(viewAngle, aspect, near, far)

    glm::vec3 eye() const { return eye_; }
    glm::vec3 u() const { return u_; }
    glm::vec3 v() const { return v_; }
    glm::vec3 n() const { return n_; }
    float viewAngle() const { return viewAngle_; }
    float aspect() const { return aspect_; }
    float nearDist() const { return nearDist_; }
    float farDist() const { return farDist_; }

    // How far u, v, n are from orthonormal (the drift the notes' code has after many turns
    // in float): each axis's length and each pair's dot product, and the worst of
    // | |a| - 1 | and |a . b|.
    struct Drift {
        glm::vec3 lengths{1};  // |u|, |v|, |n|
        glm::vec3 dots{0};     // u.v, v.n, n.u
        float worst = 0;
    };
    Drift drift() const;

private:
    void rotate(glm::vec3& a, glm::vec3& b, float angle);
    void afterRotation();

    glm::vec3 eye_{0, 0, 0};  // the eye, in world coordinates
    glm::vec3 u_{1, 0, 0};    // to the camera's right
    glm::vec3 v_{0, 1, 0};    // camera's up
    glm::vec3 n_{0, 0, 1};    // from the look point back towards the eye
    float viewAngle_ = 30.0f;  // degrees between the top and bottom walls
    float aspect_ = 64.0f / 48.0f;
    float nearDist_ = 0.5f;
    float farDist_ = 50.0f;
};

}  // namespace rs
