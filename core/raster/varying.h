// core/raster/varying.h: the values the tiler carries along edges and across spans.
//
// For perspective-correct interpolation (OpenGL), a value a is carried as a/w together
// with 1/w (q), both linear in screen space, and a = (a/w) / (1/w) at each pixel. For
// screen-linear interpolation (the notes' lerp), q is 1 at every corner. Depth z is
// always screen-linear, as OpenGL's window z is. Values are in double and taken as
// start + k * inc, so a long span's c += colorinc does not drift.
#pragma once

#include <glm/glm.hpp>

#include "core/raster/raster_polygon.h"

namespace rs {

struct Varying {
    double z = 0;            // window depth (not divided by w)
    double q = 1;            // 1/w, or 1 for screen-linear interpolation
    glm::dvec3 color{0};     // color * q
    glm::dvec3 normal{0};    // eye-space normal * q
    glm::dvec3 eye{0};       // eye-space position * q
};

// A corner's values, ready to lerp.
inline Varying varyingAt(const RasterVertex& v, bool perspective) {
    Varying a;
    a.z = v.depth;
    a.q = perspective ? double(v.invW) : 1.0;
    a.color = glm::dvec3(v.color) * a.q;
    a.normal = glm::dvec3(v.normal) * a.q;
    a.eye = glm::dvec3(v.eye) * a.q;
    return a;
}

// lerp(a, b, f) = a + (b - a) f, for every value at once (the normal and the eye
// position only when Phong shading needs them).
inline Varying lerp(const Varying& a, const Varying& b, double f, bool normals) {
    Varying r;
    r.z = a.z + (b.z - a.z) * f;
    r.q = a.q + (b.q - a.q) * f;
    r.color = a.color + (b.color - a.color) * f;
    if (normals) {
        r.normal = a.normal + (b.normal - a.normal) * f;
        r.eye = a.eye + (b.eye - a.eye) * f;
    }
    return r;
}

// (b - a) * perStep: the increment that takes a to b in 1 / perStep steps.
inline Varying increment(const Varying& a, const Varying& b, double perStep, bool normals) {
    Varying d;
    d.z = (b.z - a.z) * perStep;
    d.q = (b.q - a.q) * perStep;
    d.color = (b.color - a.color) * perStep;
    if (normals) {
        d.normal = (b.normal - a.normal) * perStep;
        d.eye = (b.eye - a.eye) * perStep;
    }
    return d;
}

}  // namespace rs
