// core/camera/camera.cpp: the notes' camera1, member by member (Topic 5).
#include "core/camera/camera.h"
#include "core/math/portable_math.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rs {

namespace {
constexpr float kPi = 3.14159265f;  // the notes' own constant

// The notes' Vector3::normalize, but a zero vector is the caller's error to catch.
glm::vec3 normalized(glm::vec3 a) { return a / std::sqrt(glm::dot(a, a)); }
}  // namespace

void Camera::set(glm::vec3 eye, glm::vec3 look, glm::vec3 up) {
    // Make n = eye - look and u = up x n, then check neither collapsed.
    glm::vec3 n = eye - look;
    glm::vec3 u = glm::cross(up, n);
    if (!(glm::dot(n, n) > 0.0f))
        throw std::invalid_argument("camera: eye and look are the same point, so there is no view direction n");
    if (!(glm::length(u) > 1e-6f * glm::length(up) * glm::length(n)))
        throw std::invalid_argument("camera: up is parallel to eye - look (or zero), so u = up x n is zero");

    // Make them unit length; v = n x u is then unit length too (up to rounding).
    eye_ = eye;
    n_ = normalized(n);
    u_ = normalized(u);
    v_ = normalized(glm::cross(n_, u_));
}

void Camera::slide(float delU, float delV, float delN) {
    eye_ += delU * u_ + delV * v_ + delN * n_;
}

// The notes' three rotations share one pattern: turn axis a towards axis b through the
// angle, and b along with it (the third axis is the one rotated about).
//     a' = cos * a - sin * b,    b' = sin * a + cos * b
void Camera::rotate(glm::vec3& a, glm::vec3& b, float angle) {
    float cs = portableCos(kPi / 180 * angle);  // (the same float on every platform)
    float sn = portableSin(kPi / 180 * angle);
    glm::vec3 t = a;  // remember old a
    a = cs * t - sn * b;
    b = sn * t + cs * b;
    afterRotation();
}

void Camera::roll(float angle) { rotate(u_, v_, angle); }   // about n
void Camera::pitch(float angle) { rotate(v_, n_, angle); }  // about u
void Camera::yaw(float angle) { rotate(n_, u_, angle); }    // about v

void Camera::afterRotation() {
    if (!keepOrthonormal) return;
    // Gram-Schmidt: keep n's direction, make u perpendicular to it, v completes the frame.
    n_ = normalized(n_);
    u_ = normalized(u_ - glm::dot(u_, n_) * n_);
    v_ = glm::cross(n_, u_);
}

void Camera::setShape(float viewAngle, float aspect, float nearDist, float farDist) {
    if (!(viewAngle > 0 && viewAngle < 180))
        throw std::invalid_argument("camera: viewAngle must be between 0 and 180 degrees");
    if (!(aspect > 0 && std::isfinite(aspect)))
        throw std::invalid_argument("camera: aspect must be a positive number");
    if (!(nearDist > 0 && nearDist < farDist && std::isfinite(farDist)))
        throw std::invalid_argument("camera: need 0 < nearDist < farDist");
    viewAngle_ = viewAngle;
    aspect_ = aspect;
    nearDist_ = nearDist;
    farDist_ = farDist;
}

std::array<float, 16> Camera::modelViewArray() const {
    std::array<float, 16> m{};
    glm::vec3 eVec = eye_;  // a vector version of eye
    m[0] = u_.x; m[4] = u_.y; m[8] = u_.z;  m[12] = -glm::dot(eVec, u_);
    m[1] = v_.x; m[5] = v_.y; m[9] = v_.z;  m[13] = -glm::dot(eVec, v_);
    // The notes print m[10] = y.z, a typo: the third row is n, so m[10] = n.z.
    m[2] = n_.x; m[6] = n_.y; m[10] = n_.z; m[14] = -glm::dot(eVec, n_);
    m[3] = 0;    m[7] = 0;    m[11] = 0;    m[15] = 1.0f;
    return m;
}

glm::mat4 Camera::viewMatrix() const {
    std::array<float, 16> m = modelViewArray();
    glm::mat4 V;
    for (int column = 0; column < 4; ++column)
        for (int row = 0; row < 4; ++row) V[column][row] = m[column * 4 + row];
    return V;
}

glm::mat4 Camera::projectionMatrix() const {
    // gluPerspective: f = cot(viewAngle / 2); depth maps near -> -1, far -> +1.
    float f = 1.0f / portableTan(kPi / 180 * viewAngle_ / 2);
    glm::mat4 P(0.0f);
    P[0][0] = f / aspect_;
    P[1][1] = f;
    P[2][2] = (farDist_ + nearDist_) / (nearDist_ - farDist_);
    P[2][3] = -1.0f;
    P[3][2] = 2 * farDist_ * nearDist_ / (nearDist_ - farDist_);
    return P;
}

Camera::Drift Camera::drift() const {
    Drift d;
    d.lengths = glm::vec3(glm::length(u_), glm::length(v_), glm::length(n_));
    d.dots = glm::vec3(glm::dot(u_, v_), glm::dot(v_, n_), glm::dot(n_, u_));
    for (int i = 0; i < 3; ++i) d.worst = std::max({d.worst, std::abs(d.lengths[i] - 1), std::abs(d.dots[i])});
    return d;
}

}  // namespace rs
