// core/raster/span.h: one scan line's span, from xleft to xright: where its values start,
// how they step per pixel (the notes' colorleft and colorinc, for every value the pass
// carries), and any pixel k's values from them, as the fragment step takes them
// (k = x - xleft). The tiler (tiler.h) sets a span up on each scan line; both of its
// loops, the notes' (tiler.h) and the fast path's (span_fast.h), read pixels from it.
#pragma once

#include <glm/glm.hpp>

#include "core/image/framebuffer.h"
#include "core/math/values.h"
#include "core/raster/depth_plane.h"
#include "core/raster/edges.h"
#include "core/raster/fragment.h"
#include "core/raster/span_kernel.h"
#include "core/texture/stepping.h"

namespace rs::tiler {

// One scan line's run of pixels and the values along it.
struct Span {
    SpanEnds ends;          // xleft, xright and the two edges
    // At pixel xleft (its center, opengl) and the change per pixel, times q (the layout's
    // numbers set on each line, or each polygon; not zeroed first).
    Values start{Values::Unset{}}, inc{Values::Unset{}};
    SpanInput kernel;       // the same as the per-pixel arithmetic takes it (span_kernel.h)
    double g = 0, dg = 0;   // the fraction across the span at xleft, and per pixel
    mutable TexcoordStepper st;  // textured, stepped affine or corrected: how (s, t) steps (k rising)
};

// The span's texture-coordinate stepper: (s/w, t/w, 1/w) at xleft and per pixel.
inline void setUpTexcoords(Span& span, const TilerSettings& s) {
    const ValueLayout& layout = s.layout;
    span.st = TexcoordStepper{};
    span.st.stq0 = glm::dvec3(span.start.vec2(layout, Slot::texcoord), span.start.q);
    span.st.stqinc = glm::dvec3(span.inc.vec2(layout, Slot::texcoord), span.inc.q);
    span.st.n = span.ends.xright - span.ends.xleft + 1;
    span.st.stepping = s.stepping;
    span.st.every = s.correctEvery;
}

// The span's start and step as span_kernel.h takes them: depth in 24-bit steps, and the
// Gouraud color and 1/w in float.
// The kernel's steps per pixel, from colorinc (on a triangle's planes colorinc is the
// same on every line, so the fast path sets these once a polygon).
inline void kernelSteps(const Values& inc, const ValueLayout& layout, SpanInput& in) {
    in.depthInc = inc.z * kDepthFar;
    in.qInc = float(inc.q);
    int o = layout.offset[int(Slot::color)];
    for (int i = 0; i < 3; ++i) in.cInc[i] = o >= 0 ? float(inc.a[std::size_t(o + i)]) : 0.0f;
}
// (Written in place, field by field: a SpanInput made in a local and copied whole is read
// back in wider pieces than it was written, which waits for the stores.)
inline void kernelInput(const Values& start, const Values& inc, const ValueLayout& layout, SpanInput& in) {
    in.depth = start.z * kDepthFar + 0.5;
    in.plane = false;
    in.q = float(start.q);
    glm::dvec3 c = start.vec3(layout, Slot::color);
    for (int i = 0; i < 3; ++i) in.c[i] = float(c[i]);
    kernelSteps(inc, layout, in);
}
inline SpanInput kernelInput(const Values& start, const Values& inc, const ValueLayout& layout) {
    SpanInput in;
    kernelInput(start, inc, layout, in);
    return in;
}

// The kernel's start at (x, y), straight from a triangle's planes: the numbers planeAt
// finds there (the same expressions), converted as kernelInput converts them. For the
// fast path's fills that read nothing but the kernel (depth only, one color, Gouraud),
// which so need no span.start: written as scalars in place, so the kernel's loads of
// them are not held up behind stores of another width.
inline void kernelStartAt(const ValuePlanes& p, double x, double y, const ValueLayout& layout, SpanInput& in) {
    double dx = x - p.x0, dy = y - p.y0;
    in.depth = planeValue(p.at.z, p.ddx.z, p.ddy.z, dx, dy) * kDepthFar + 0.5;
    in.q = float(planeValue(p.at.q, p.ddx.q, p.ddy.q, dx, dy));
    int o = layout.offset[int(Slot::color)];
    for (int i = 0; i < 3; ++i) {
        std::size_t j = std::size_t(o + i);
        in.c[i] = o >= 0 ? float(planeValue(p.at.a[j], p.ddx.a[j], p.ddy.a[j], dx, dy)) : 0.0f;
    }
}

// The span's depth from a triangle's float plane (the light pass), at row ys from xleft.
inline void usePlaneDepth(Span& span, const DepthPlane& plane, int ys) {
    SpanInput& in = span.kernel;
    in.plane = true;
    in.z0 = plane.z0, in.dzdx = plane.dzdx, in.dzdy = plane.dzdy, in.offset = plane.offset;
    in.x0 = float(span.ends.xleft);
    in.y = float(ys);
}

// Pixel k's depth in window units before it is rounded to 24 bits (what a record shows).
inline double depthValueAt(const SpanInput& in, int k) {
    return in.plane ? double(planeDepth(in, k)) : (in.depth + k * in.depthInc - 0.5) / kDepthFar;
}

// The texture coordinates at pixel k, stepped as the settings say (texture/stepping.h).
inline glm::vec2 texcoordAt(const Span& span, int k) { return glm::vec2(span.st.at(k)); }

// Which of a pixel's values the fragment step (and its record) needs, the same all along
// a span: every slot divided by q (a color alone is the kernel's, divided again only where
// a record keeps it), (s, t) stepped as the settings say, the kernel's color (not on a
// decal face, whose color is its texture's).
struct PixelNeeds {
    bool values = false, steppedTexcoords = false, color = false;
};
inline PixelNeeds pixelNeeds(const TilerSettings& s, bool withColor) {
    const ValueLayout& layout = s.layout;
    return {layout.count > (layout.has(Slot::color) ? 3 : 0) || s.fragmentParts,
            layout.has(Slot::texcoord) && s.stepping != TextureStepping::hyperbolic,
            withColor && layout.has(Slot::color)};
}

// Pixel k's values for the fragment step (k = x - xleft): every slot the pass carries,
// start + k inc divided by q (valuesAt, math/values.h), with (s, t) stepped as the
// settings say where that is not the exact division (affine, corrected: texture/stepping.h),
// and the color as the span kernel finds it in float. (in.layout is the settings'.)
// (The values and the color apart: the notes' loop finds the values a few pixels ahead.)
inline void valuesInAt(const Span& span, const TilerSettings& s, int k, FragmentIn& in, PixelNeeds needs) {
    const ValueLayout& layout = s.layout;
    if (needs.values) valuesAt(span.start, span.inc, k, layout, in.values);
    if (needs.steppedTexcoords) in.values.set2(layout, Slot::texcoord, span.st.at(k));
}
inline void colorInAt(const Span& span, int k, FragmentIn& in, PixelNeeds needs) {
    if (needs.color) {
        float w = wAt(span.kernel, k);
        in.color = {colorAt(span.kernel, 0, k, w), colorAt(span.kernel, 1, k, w), colorAt(span.kernel, 2, k, w)};
    }
}
inline void fragmentInAt(const Span& span, const TilerSettings& s, int k, FragmentIn& in, bool withColor = true) {
    const PixelNeeds needs = pixelNeeds(s, withColor);
    in.layout = &s.layout;
    valuesInAt(span, s, k, in, needs);
    colorInAt(span, k, in, needs);
}

}  // namespace rs::tiler
