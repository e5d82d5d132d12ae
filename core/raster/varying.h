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

// a s + b t, for every value.
inline Varying weighted(const Varying& a, double s, const Varying& b, double t, bool normals) {
    Varying r;
    r.z = a.z * s + b.z * t;
    r.q = a.q * s + b.q * t;
    r.color = a.color * s + b.color * t;
    if (normals) {
        r.normal = a.normal * s + b.normal * t;
        r.eye = a.eye * s + b.eye * t;
    }
    return r;
}

// A polygon's values as planes in screen space: value(x, y) = at + ddx (x - x0) + ddy (y - y0).
// A triangle's values are linear in window x and y (c/w and 1/w for perspective, z as it
// is), so in the opengl convention colorinc is the same on every scan line: ddx.
struct VaryingPlanes {
    bool valid = false;   // false for corners on one line
    double x0 = 0, y0 = 0;
    Varying at, ddx, ddy;
};

// The planes through three corners: positions pa, pb, pc, values a, b, c.
inline VaryingPlanes planesThrough(glm::dvec2 pa, glm::dvec2 pb, glm::dvec2 pc, const Varying& a,
                                   const Varying& b, const Varying& c, bool normals) {
    VaryingPlanes p;
    glm::dvec2 e1 = pb - pa, e2 = pc - pa;
    double det = e1.x * e2.y - e2.x * e1.y;
    if (!(det != 0)) return p;
    // d1 = ddx e1.x + ddy e1.y and d2 = ddx e2.x + ddy e2.y, solved by Cramer's rule.
    Varying d1 = weighted(b, 1, a, -1, normals), d2 = weighted(c, 1, a, -1, normals);
    p.valid = true;
    p.x0 = pa.x;
    p.y0 = pa.y;
    p.at = a;
    p.ddx = weighted(d1, e2.y / det, d2, -e1.y / det, normals);
    p.ddy = weighted(d2, e1.x / det, d1, -e2.x / det, normals);
    return p;
}

// The values at (x, y).
inline Varying planeAt(const VaryingPlanes& p, double x, double y, bool normals) {
    double dx = x - p.x0, dy = y - p.y0;
    Varying r;
    r.z = p.at.z + p.ddx.z * dx + p.ddy.z * dy;
    r.q = p.at.q + p.ddx.q * dx + p.ddy.q * dy;
    r.color = p.at.color + p.ddx.color * dx + p.ddy.color * dy;
    if (normals) {
        r.normal = p.at.normal + p.ddx.normal * dx + p.ddy.normal * dy;
        r.eye = p.at.eye + p.ddx.eye * dx + p.ddy.eye * dy;
    }
    return r;
}

}  // namespace rs
