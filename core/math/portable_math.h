// core/math/portable_math.h: sine and cosine that give the same float on every platform.
//
// A scene's numbers must be the same wherever core runs: the browser's page (wasm, with
// emscripten's libc) names the desktop's OpenGL pictures by the scene's fingerprint
// (core/scene/fingerprint.h), and its stage view is meant to be the desktop's picture.
// glibc's sinf and cosf and emscripten's differ in the last bit for some angles (the lit
// sphere's mesh came out different); both libraries' double sin and cos are within an ulp
// of the true value, so rounded to float they agree but for about one angle in 2^29.
// Everything else a scene is made of (+ - * /, sqrt) is IEEE arithmetic, exact alike.
#pragma once

#include <cmath>

#include <glm/glm.hpp>

namespace rs {

inline float portableSin(float x) { return float(std::sin(double(x))); }
inline float portableCos(float x) { return float(std::cos(double(x))); }
inline float portableTan(float x) { return float(std::tan(double(x))); }

// glm::rotate(m, angle, axis), with the sine and cosine above: the same matrix, by the
// same (Rodrigues) formula, in the same order of operations.
inline glm::mat4 portableRotate(const glm::mat4& m, float angle, glm::vec3 axis) {
    float c = portableCos(angle), s = portableSin(angle);
    glm::vec3 a = glm::normalize(axis);
    glm::vec3 t = (1.0f - c) * a;
    glm::mat4 r(1.0f);
    r[0][0] = c + t[0] * a[0];
    r[0][1] = t[0] * a[1] + s * a[2];
    r[0][2] = t[0] * a[2] - s * a[1];
    r[1][0] = t[1] * a[0] - s * a[2];
    r[1][1] = c + t[1] * a[1];
    r[1][2] = t[1] * a[2] + s * a[0];
    r[2][0] = t[2] * a[0] + s * a[1];
    r[2][1] = t[2] * a[1] - s * a[0];
    r[2][2] = c + t[2] * a[2];
    glm::mat4 out;
    out[0] = m[0] * r[0][0] + m[1] * r[0][1] + m[2] * r[0][2];
    out[1] = m[0] * r[1][0] + m[1] * r[1][1] + m[2] * r[1][2];
    out[2] = m[0] * r[2][0] + m[1] * r[2][1] + m[2] * r[2][2];
    out[3] = m[3];
    return out;
}

}  // namespace rs
