// core/trace/span_values.h: a recorded pixel's values at full precision, from its scan line.
//
// A pixel record keeps its value as three 8-bit numbers (20 bytes a pixel). The scan-line
// record keeps how the span steps, exactly as the tiler took it (q0, qinc, cq0, cqinc),
// so any pixel's interpolated color follows from it with the tiler's own arithmetic
// (span_kernel.h): the same number the fragment step got, to the last bit. The values
// panel and `explain` print it; a test holds it equal to what the tiler computed.
#pragma once

#include <glm/glm.hpp>

#include "core/raster/span_kernel.h"
#include "core/math/values.h"
#include "core/record/records.h"

namespace rs {

// The scan line's step as the per-pixel arithmetic takes it.
inline SpanInput spanInput(const ScanlineRecord& s) {
    SpanInput in;
    in.q = s.q0;
    in.qInc = s.qinc;
    for (int i = 0; i < 3; ++i) in.c[i] = s.cq0[i], in.cInc[i] = s.cqinc[i];
    return in;
}

// The interpolated color at pixel x of scan line s (Gouraud; Phong with no lights):
// c = (c/w at x) / (1/w at x), or with screen-linear values c = colorleft + (x - xleft) colorinc.
inline glm::vec3 spanColorAt(const ScanlineRecord& s, int x) {
    SpanInput in = spanInput(s);
    int k = x - s.xleft;
    float w = wAt(in, k);
    return {colorAt(in, 0, k, w), colorAt(in, 1, k, w), colorAt(in, 2, k, w)};
}

// The value a pixel was given, as the stage view draws it and `trace` prints it: lit
// Phong, the normal m it was shaded with (the side data); flat, the polygon's one color;
// otherwise the interpolated color.
inline glm::vec3 pixelValue(bool flat, const PolygonRecord& p, const ScanlineRecord& s, const PixelRecord& px,
                            const FragmentRecord* side) {
    if (side && p.lit) return side->m;
    if (flat) return p.flatColor;
    return spanColorAt(s, px.x);
}

// Every slot's value at pixel x of scan line s, as the tiler divides it: (a/w at x) /
// (1/w at x), the numbers the fragment step got (for (s, t), stepped hyperbolic: see
// spanTexcoordAt). The specular part, P's light clip coordinates, the ambient-only
// color, the normal and P are its slots: spanValuesAt(s, x).vec3(s.layout, Slot::specular).
inline Values spanValuesAt(const ScanlineRecord& s, int x) {
    Values v;
    valuesAt(s.start, s.inc, x - s.xleft, s.layout, v);
    return v;
}

// 1/w at pixel x of scan line s, as the tiler steps it: q0 + (x - xleft) qinc (1 when
// screen-linear).
inline float spanInverseWAt(const ScanlineRecord& s, int x) { return inverseWAt(spanInput(s), x - s.xleft); }

// The fraction across the span at pixel x: textbook (x - xleft) / (xright - xleft),
// opengl (x + 0.5 - xl) / (xr - xl).
inline float spanFractionAt(const ScanlineRecord& s, int x) { return s.g0 + float(x - s.xleft) * s.ginc; }

// Textured: the exact (hyperbolic) (s, t) at pixel k = x - xleft of scan line s, as the
// tiler divides it: (s/w, t/w at k) / (1/w at k).
inline glm::dvec2 spanExactTexcoordAt(const ScanlineRecord& s, int k) {
    return spanValuesAt(s, s.xleft + k).vec2(s.layout, Slot::texcoord);
}

// Textured: (s, t) at pixel x, stepped as the polygon's record says (affine, hyperbolic
// or corrected): the number the fragment step read the texture at, to the last bit.
inline glm::vec2 spanTexcoordAt(const PolygonRecord& p, const ScanlineRecord& s, int x) {
    auto exact = [&](int j) { return spanExactTexcoordAt(s, j); };
    return glm::vec2(steppedTexcoord(p.stepping, p.correctEvery, x - s.xleft, s.xright - s.xleft + 1, exact));
}

}  // namespace rs
