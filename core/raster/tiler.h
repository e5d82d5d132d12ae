// core/raster/tiler.h: Topic 2's tiler, the double loop that paints a face.
//
//   for (int y = ybott; y <= ytop; y++)            // for each scan line
//       find xleft and xright
//       find colorleft and colorright (or mleft and mright)
//       colorinc = (colorright - colorleft) / (xright - xleft)
//       for (int x = xleft, c = colorleft; x <= xright; x++, c += colorinc)
//           put c into the pixel at (x, y)
//
// Which pixels a line covers is edges.h's business; what is carried along the edges and
// across the span is values.h's (one value set); each pixel's color is fragment.h's.
//
// Where the conventions differ (CONVENTIONS.md):
//   textbook: c starts at colorleft in pixel xleft and steps by colorinc per pixel.
//   opengl: values are taken at pixel centers, x + 0.5, perspective-correct unless the
//   scene asks for screen-linear. OpenGL fills triangles, whose values are linear in
//   screen space, so colorleft, colorright and colorinc come from planes set up once per
//   triangle (the same numbers as the lerps along the edges, which a recording shows).
//
// fillPolygon is a template over the Sink (record/sink.h). With a sink that records (the
// Recorder, explain's PixelProbe) each span runs the notes' inner loop as written,
// fillSpanStepped, one pixel at a time, reporting each. With the NullSink (the fast path)
// it runs fillSpanFast, the same arithmetic a chunk of up to 64 pixels at a time
// (span_kernel.h), which gives the same image, bit for bit.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/raster/depth_plane.h"
#include "core/raster/edges.h"
#include "core/raster/fragment.h"
#include "core/image/framebuffer.h"
#include "core/raster/span_kernel.h"
#include "core/math/values.h"
#include "core/shadow/shadow_buffer.h"
#include "core/record/sink.h"

namespace rs {

// Space the tiler reuses from polygon to polygon.
struct TilerScratch {
    PolygonEdges edges;
    std::vector<Values> values;  // each corner's values, ready to lerp (times q)
};

namespace tiler {

// Where one edge crosses the scan line, and the values there.
struct EdgePoint {
    double x = 0;  // the crossing, in pixels
    EdgeCrossing crossing;
    Values value;  // lerp(lower end, upper end, f)
};

inline EdgePoint edgePoint(const RasterPolygon& polygon, const TilerScratch& scratch, int edge, int ys,
                           const ValueLayout& layout) {
    EdgePoint e;
    e.crossing = crossEdge(scratch.edges, edge, ys);
    double xlower = polygon.corners[e.crossing.lower].screen.x;
    double xupper = polygon.corners[e.crossing.upper].screen.x;
    e.x = xlower + (xupper - xlower) * e.crossing.f;
    e.value = lerp(scratch.values[e.crossing.lower], scratch.values[e.crossing.upper], e.crossing.f, layout);
    return e;
}

// One scan line's run of pixels and the values along it.
struct Span {
    SpanEnds ends;          // xleft, xright and the two edges
    Values start, inc;      // at pixel xleft (its center, opengl) and the change per pixel, times q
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
inline SpanInput kernelInput(const Values& start, const Values& inc, const ValueLayout& layout) {
    SpanInput in;
    in.depth = start.z * kDepthFar + 0.5;
    in.depthInc = inc.z * kDepthFar;
    in.q = float(start.q);
    in.qInc = float(inc.q);
    glm::dvec3 c = start.vec3(layout, Slot::color), dc = inc.vec3(layout, Slot::color);
    for (int i = 0; i < 3; ++i) in.c[i] = float(c[i]), in.cInc[i] = float(dc[i]);
    return in;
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

// Pixel k's values for the fragment step (k = x - xleft): every slot the pass carries,
// start + k inc divided by q (valuesAt, math/values.h), with (s, t) stepped as the
// settings say where that is not the exact division (affine, corrected: texture/stepping.h),
// and the color as the span kernel finds it in float. A decal face's color is its
// texture's, so withColor false leaves the kernel's color out.
inline void fragmentInAt(const Span& span, const TilerSettings& s, int k, FragmentIn& in, bool withColor = true) {
    const ValueLayout& layout = s.layout;
    in.layout = &layout;
    // (A color alone is the kernel's, below; divided again only where a record keeps it.)
    if (layout.count > (layout.has(Slot::color) ? 3 : 0) || s.fragmentParts)
        valuesAt(span.start, span.inc, k, layout, in.values);
    if (layout.has(Slot::texcoord) && s.stepping != TextureStepping::hyperbolic)
        in.values.set2(layout, Slot::texcoord, span.st.at(k));
    if (withColor && layout.has(Slot::color)) {
        float w = wAt(span.kernel, k);
        in.color = {colorAt(span.kernel, 0, k, w), colorAt(span.kernel, 1, k, w), colorAt(span.kernel, 2, k, w)};
    }
}

// fragment()'s color at pixel k of a modulated Gouraud face (FastPlan::modulated), with
// only the numbers it reads: (s, t) and the specular part, divided by q as valuesAt
// divides them (or (s, t) stepped as the settings say), and the kernel's color.
inline glm::vec3 modulatedColor(const Span& span, const TilerSettings& s, const RasterPolygon& polygon,
                                const Texture& t, int k) {
    const ValueLayout& layout = s.layout;
    double dk = double(k), w = 1.0 / (span.start.q + dk * span.inc.q);
    auto divided = [&](Slot slot, int i) {
        int o = layout.offset[int(slot)] + i;
        return float((span.start.a[std::size_t(o)] + dk * span.inc.a[std::size_t(o)]) * w);
    };
    glm::vec2 st = s.stepping == TextureStepping::hyperbolic ? glm::vec2(divided(Slot::texcoord, 0), divided(Slot::texcoord, 1))
                                                             : texcoordAt(span, k);
    float kw = wAt(span.kernel, k);
    glm::vec3 color(colorAt(span.kernel, 0, k, kw), colorAt(span.kernel, 1, k, kw), colorAt(span.kernel, 2, k, kw));
    glm::vec3 c = texelColor(t, nearestTexel(t, st, polygon.texture.wrap)) * color;
    if (!polygon.splitSpecular) return c;
    glm::vec3 specular(0);
    if (layout.has(Slot::specular))
        specular = glm::vec3(divided(Slot::specular, 0), divided(Slot::specular, 1), divided(Slot::specular, 2));
    return glm::min(c + specular, glm::vec3(1));
}

// What the fragment step knew at a pixel, as its record keeps it (record/records.h),
// packed straight into `to` (fragmentBytes(s.fragmentParts, s.recordLayout) bytes, the
// stage's); sameLayout: the settings' slots are the stage's (s.layout == s.recordLayout).
void packFragmentRecord(const TilerSettings& s, bool sameLayout, const FragmentIn& in, const FragmentOut& out,
                        std::byte* to);

// The notes' inner loop, one pixel at a time, each reported to the sink:
//   for (x = xleft; x <= xright; x++) { find c; put c into the pixel at (x, ys) }
template <class Sink>
void fillSpanStepped(const RasterPolygon& polygon, const TilerSettings& s, int ys, const Span& span,
                     Framebuffer& fb, Sink& sink) {
    // The scan line's pixels and depths, from pixel xleft on.
    std::uint8_t* row = s.writeColor ? fb.pixel(span.ends.xleft, ys) : nullptr;
    std::uint32_t* depths = s.depthTest ? &fb.depthAt(span.ends.xleft, ys) : nullptr;
    const bool showNormal = s.shading == ShadingMode::phong && s.lit;
    const bool withColor = !decalTexture(s, polygon);
    const bool sameLayout = s.layout == s.recordLayout;
    FragmentIn in;
    for (int x = span.ends.xleft; x <= span.ends.xright; ++x) {
        // c = colorleft + (x - xleft) * colorinc (and so for every value), then the fragment step.
        int k = x - span.ends.xleft;
        fragmentInAt(span, s, k, in, withColor);
        FragmentOut out = s.writeColor ? fragment(s, polygon, in) : FragmentOut{};
        // The depth test (GL_LESS; screen polygons have none), then c into the pixel at
        // (x, ys) and its depth into the depth buffer.
        std::uint32_t depth = std::uint32_t(depthAt(span.kernel, k)), stored = depths ? depths[k] : 0;
        bool written = depthPasses(s, depth, stored);
        std::uint8_t* pixel = row ? row + 3 * k : nullptr;
        std::array<std::uint8_t, 3> before{}, after{};
        if (pixel) before = after = {pixel[0], pixel[1], pixel[2]};
        if (written && pixel) {
            after = {toByte(out.color.r), toByte(out.color.g), toByte(out.color.b)};
            std::copy_n(after.data(), 3, pixel);
        }
        if (written && depths) depths[k] = depth;
        // The record: written in place in the sink's slot (no copy of the record).
        PixelRecord& r = sink.pixelSlot();
        r.x = std::int16_t(x);
        r.y = std::int16_t(ys);
        r.oldColor = before;
        r.newColor = after;
        r.flags = std::uint8_t((written ? kPixelWritten : 0) | (written && depths ? kDepthWritten : 0) |
                               (out.shadow.shadowed ? kPixelShadowed : 0));
        r.setDepth(depth);
        r.setOldDepth(stored);
        PixelDetail detail;
        if constexpr (Sink::wantsDetail)
            detail = PixelDetail{span.g + k * span.dg, showNormal ? out.m : out.color, out.color, in.vec3(Slot::eye),
                                 depthValueAt(span.kernel, k)};
        if (s.fragmentParts) packFragmentRecord(s, sameLayout, in, out, sink.sideSlot());
        sink.pixel(r, detail);
    }
}

// How the fast path fills a polygon's spans, decided once for the polygon: where the
// fragment step's answer is not known beforehand, each pixel goes through it (general);
// else the specialisations: a depth-only target, the depth test alone; flat, its one
// color; Gouraud (and Phong with no lights), the kernel's color; a decal face with
// nearest filtering (and no specular kept apart), its texel; a Gouraud face modulated by
// its texture, read nearest, the kernel's color times the texel (plus the specular part,
// kept apart), as fragment() finds it for such a face.
struct FastPlan {
    enum Kind { depthOnly, texel, kernel, oneColor, modulated, general } kind = general;
    std::uint8_t flat[3] = {0, 0, 0};  // flat: the color's bytes
    const Texture* decal = nullptr;    // decal, modulated: the texture
};

// A Gouraud face modulated by a texture read nearest, with no shadow test: its texture.
inline const Texture* modulatedTexture(const TilerSettings& s, const RasterPolygon& polygon) {
    const TextureUse& use = polygon.texture;
    if (s.shading != ShadingMode::gouraud || s.shadowBuffer || !s.layout.has(Slot::texcoord)) return nullptr;
    if (use.texture < 0 || !s.textures || use.texture >= int(s.textures->size())) return nullptr;
    if (use.mode != TextureMode::modulate || !(use.filter == TextureFilter::nearest || use.wrap == TextureWrap::notes))
        return nullptr;
    const Texture& t = (*s.textures)[std::size_t(use.texture)];
    return t.columns > 0 && t.rows > 0 ? &t : nullptr;
}

inline FastPlan fastPlan(const RasterPolygon& polygon, const TilerSettings& s) {
    FastPlan plan;
    plan.decal = decalTexture(s, polygon);
    const bool general = polygon.texture.texture >= 0 || polygon.splitSpecular || s.shadowBuffer ||
                         (s.shading == ShadingMode::phong && s.lit);
    const Texture* modulated = modulatedTexture(s, polygon);
    if (!s.writeColor) plan.kind = FastPlan::depthOnly;
    else if (plan.decal) plan.kind = FastPlan::texel;
    else if (modulated) plan.kind = FastPlan::modulated, plan.decal = modulated;
    else if (s.shading == ShadingMode::gouraud && !general) plan.kind = FastPlan::kernel;
    else if (s.shading == ShadingMode::flat && !general) plan.kind = FastPlan::oneColor;
    for (int i = 0; i < 3; ++i) plan.flat[i] = toByte(polygon.flatColor[i]);
    return plan;
}

// The same loop on the fast path: the depths, depth tests and (Gouraud) colors of up to
// kChunk pixels at once, then each pixel's write in order (a loop per kind of plan).
inline void fillSpanFast(const RasterPolygon& polygon, const TilerSettings& s, const FastPlan& plan, int ys,
                         const Span& span, Framebuffer& fb) {
    const int xleft = span.ends.xleft, count = span.ends.xright - xleft + 1;
    std::uint8_t* pixel = s.writeColor ? fb.pixel(xleft, ys) : nullptr;
    std::uint32_t* stored = s.depthTest ? &fb.depthAt(xleft, ys) : nullptr;
    const Texture* decal = plan.decal;
    const std::uint8_t* flat = plan.flat;
    // A short span (a sliver's, a small triangle's): its few pixels one at a time, with the
    // chunk kernels' arithmetic (span_kernel.h) but not their set-up.
    constexpr int kShortSpan = 8;
    if (count <= kShortSpan &&
        (plan.kind == FastPlan::depthOnly || plan.kind == FastPlan::kernel || plan.kind == FastPlan::oneColor)) {
        const SpanInput& in = span.kernel;
        for (int k = 0; k < count; ++k) {
            std::int32_t d = depthAt(in, k);
            if (stored) {
                if (!(d < std::int32_t(stored[k]))) continue;  // GL_LESS
                stored[k] = std::uint32_t(d);
            }
            if (!pixel) continue;
            std::uint8_t* p = pixel + 3 * k;
            if (plan.kind == FastPlan::kernel) {
                float w = wAt(in, k);
                for (int c = 0; c < 3; ++c) p[c] = std::uint8_t(byteValue(colorAt(in, c, k, w)));
            } else {
                p[0] = flat[0], p[1] = flat[1], p[2] = flat[2];
            }
        }
        return;
    }
    ChunkValues chunk;
    FragmentIn in;
    for (int k0 = 0; k0 < count; k0 += kChunk) {
        int n = std::min(kChunk, count - k0);
        std::uint32_t* storedHere = stored ? stored + k0 : nullptr;
        std::uint8_t* p = pixel ? pixel + 3 * k0 : nullptr;
        if (plan.kind == FastPlan::depthOnly) {  // a depth-only target: the depth test is all
            depthChunk(span.kernel, k0, n, storedHere, chunk);
        } else if (plan.kind == FastPlan::texel) {  // decal, nearest: the texel is the color; nothing else to find
            depthChunk(span.kernel, k0, n, storedHere, chunk);
            for (int k = 0; k < n; ++k, p += 3) {
                if (!chunk.passed[k]) continue;
                glm::u8vec3 c = texelBytes(*decal, nearestTexel(*decal, texcoordAt(span, k0 + k), polygon.texture.wrap));
                p[0] = c.r, p[1] = c.g, p[2] = c.b;
            }
        } else if (plan.kind == FastPlan::kernel) {
            gouraudChunk(span.kernel, k0, n, storedHere, chunk);
            for (int k = 0; k < n; ++k, p += 3)
                if (chunk.passed[k])
                    p[0] = std::uint8_t(chunk.r[k]), p[1] = std::uint8_t(chunk.g[k]), p[2] = std::uint8_t(chunk.b[k]);
        } else if (plan.kind == FastPlan::modulated) {  // c = texel times the kernel's color (+ specular)
            depthChunk(span.kernel, k0, n, storedHere, chunk);
            for (int k = 0; k < n; ++k, p += 3) {
                if (!chunk.passed[k]) continue;
                glm::vec3 c = modulatedColor(span, s, polygon, *decal, k0 + k);
                p[0] = toByte(c.r), p[1] = toByte(c.g), p[2] = toByte(c.b);
            }
        } else if (plan.kind == FastPlan::oneColor) {
            depthChunk(span.kernel, k0, n, storedHere, chunk);
            for (int k = 0; k < n; ++k, p += 3)
                if (chunk.passed[k]) p[0] = flat[0], p[1] = flat[1], p[2] = flat[2];
        } else {
            // Lit Phong, textured, the specular kept apart or shadow-tested: the depth test
            // for the chunk, then each passing pixel's values and the fragment step.
            depthChunk(span.kernel, k0, n, storedHere, chunk);
            for (int k = 0; k < n; ++k, p += 3) {
                if (!chunk.passed[k]) continue;
                fragmentInAt(span, s, k0 + k, in);
                glm::vec3 c = fragment(s, polygon, in).color;
                p[0] = toByte(c.r), p[1] = toByte(c.g), p[2] = toByte(c.b);
            }
        }
    }
}

// A scan line's record: where it crosses the edges, the lerps there and how its span steps.
ScanlineRecord scanlineRecord(int ys, const Span& span, const EdgePoint& left, const EdgePoint& right,
                              const ValueLayout& layout);

PolygonRecord polygonRecord(const RasterPolygon& polygon, const PolygonEdges& edges, const TilerSettings& s);


// The planes through the polygon's widest triangle of corners (0, i, i + 1): a clipped
// triangle can have corners nearly in line, and those would make the planes ill-conditioned.
inline ValuePlanes facePlanes(const TilerScratch& scratch, const ValueLayout& layout) {
    const PolygonEdges& e = scratch.edges;
    std::size_t best = 1;
    double widest = -1;
    for (std::size_t i = 1; i + 1 < e.p.size(); ++i) {
        glm::dvec2 e1 = e.p[i] - e.p[0], e2 = e.p[i + 1] - e.p[0];
        double area = std::abs(e1.x * e2.y - e2.x * e1.y);
        if (area > widest) { widest = area; best = i; }
    }
    int a = e.corner[0], b = e.corner[best], c = e.corner[best + 1];
    return planesThrough(e.p[0], e.p[best], e.p[best + 1], scratch.values[a], scratch.values[b],
                         scratch.values[c], layout);
}

}  // namespace tiler

// Fill one convex polygon into fb: its scan lines from ybott to ytop, or only those
// within rows rowMin..rowMax (the fast path fills the image a band at a time).
template <class Sink>
void fillPolygon(const RasterPolygon& polygon, const TilerSettings& s, Framebuffer& fb,
                 TilerScratch& scratch, Sink& sink, int rowMin = 0, int rowMax = 1 << 30) {
    using namespace tiler;
    const ValueLayout& layout = s.layout;
    // ybott and ytop (none for a polygon of zero area or wholly off the image).
    PolygonEdges& edges = scratch.edges;
    setUpEdges(polygon, s.ownership, std::max(rowMin, 0), std::min(rowMax, fb.height() - 1), edges);
    scratch.values.clear();
    for (const RasterVertex& corner : polygon.corners) {
        Values v = premultiplied(corner.values, s.perspective ? double(corner.invW) : 1.0, layout);
        v.z = corner.depth;
        scratch.values.push_back(v);
    }
    bool textbook = s.ownership == Convention::textbook;
    // The shadow buffer's light pass: a triangle's depth as llvmpipe finds it, pushed back
    // per pixel (depth_plane.h). Otherwise (a triangle cut by clipping, the notes' polygons)
    // glPolygonOffset(factor, 0) pushes every corner back by factor times the face's largest
    // depth slope, m = max(|dz/dx|, |dz/dy|), from its planes.
    DepthPlane zPlane;
    if (s.openglDepth && !textbook) zPlane = depthPlane(polygon, float(s.depthSlopeOffset));
    if (!zPlane.valid && s.depthSlopeOffset != 0 && polygon.corners.size() >= 3) {
        ValuePlanes z = facePlanes(scratch, layout);
        double m = z.valid ? std::max(std::abs(z.ddx.z), std::abs(z.ddy.z)) : 0.0;
        for (Values& v : scratch.values) v.z = std::min(1.0, v.z + s.depthSlopeOffset * m);
    }
    if constexpr (Sink::records) sink.polygon(polygonRecord(polygon, edges, s));

    // opengl: the face is a triangle (or a triangle cut by the near or far plane), so its
    // values are planes (values.h), set up once; textbook lerps along the edges per line.
    ValuePlanes planes;
    if (!textbook && polygon.corners.size() >= 3) planes = facePlanes(scratch, layout);

    Span span;  // (one for all the lines: set afresh on each)
    if (planes.valid) span.inc = planes.ddx;  // colorinc, the same on every line
    FastPlan plan;
    if constexpr (!Sink::records) plan = fastPlan(polygon, s);
    for (int ys = edges.ybott; ys <= edges.ytop; ++ys) {
        // Find xleft and xright, and the values where the edges cross the line.
        span.ends = findSpan(edges, fb.width());
        span.g = span.dg = 0;
        if (span.ends.xleft > span.ends.xright) continue;
        // The lerps along the edges: what a recording shows, and the values themselves
        // in the textbook convention (or for a polygon whose planes are degenerate).
        if (!planes.valid || Sink::records) {
            EdgePoint left = edgePoint(polygon, scratch, span.ends.leftEdge, ys, layout);
            EdgePoint right = edgePoint(polygon, scratch, span.ends.rightEdge, ys, layout);
            // Where c starts and how it steps: textbook, colorleft at xleft and colorinc
            // per pixel; opengl, the values at the center of xleft and the change per pixel.
            if (textbook) {
                span.dg = span.ends.xright > span.ends.xleft ? 1.0 / (span.ends.xright - span.ends.xleft) : 0.0;
            } else {
                double width = right.x - left.x;
                span.dg = width > 1e-12 ? 1.0 / width : 0.0;
                span.g = (span.ends.xleft + 0.5 - left.x) * span.dg;
            }
            if (!planes.valid) {
                span.start = lerp(left.value, right.value, span.g, layout);
                span.inc = increment(left.value, right.value, span.dg, layout);
            } else {
                planeAt(planes, span.ends.xleft + 0.5, ys + 0.5, layout, span.start);
            }
            span.kernel = kernelInput(span.start, span.inc, layout);
            if (zPlane.valid) usePlaneDepth(span, zPlane, ys);
            if constexpr (Sink::records) sink.scanline(scanlineRecord(ys, span, left, right, layout));
        } else {
            // opengl: the values at the center of xleft, and colorinc, from the planes.
            planeAt(planes, span.ends.xleft + 0.5, ys + 0.5, layout, span.start);
            span.kernel = kernelInput(span.start, span.inc, layout);
            if (zPlane.valid) usePlaneDepth(span, zPlane, ys);
        }
        if (layout.has(Slot::texcoord)) setUpTexcoords(span, s);
        if constexpr (Sink::records) fillSpanStepped(polygon, s, ys, span, fb, sink);
        else fillSpanFast(polygon, s, plan, ys, span, fb);
    }
}

}  // namespace rs
