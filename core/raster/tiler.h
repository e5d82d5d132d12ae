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
// fillSpanStepped, one pixel at a time, reporting each; a sink that takes runs of pixels
// (the Recorder) gets a span's records a run at a time where span_recorded.h knows the
// face, the same records, eight pixels found at once. With the NullSink (the fast path)
// it runs fillSpanFast (span_fast.h), the same arithmetic a chunk of up to 64 pixels at a
// time (span_kernel.h), which gives the same image, bit for bit. A scan line's span and
// its values at each pixel are span.h's; where it crosses the edges, its set-up and its
// record, scan_line.h's.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/raster/depth_plane.h"
#include "core/raster/edges.h"
#include "core/raster/fragment.h"
#include "core/raster/scan_line.h"
#include "core/image/framebuffer.h"
#include "core/raster/span.h"
#include "core/raster/span_fast.h"
#include "core/raster/span_kernel.h"
#include "core/raster/span_recorded.h"
#include "core/math/values.h"
#include "core/shadow/shadow_buffer.h"
#include "core/record/sink.h"

namespace rs {

namespace tiler {

template <class T>
[[gnu::always_inline]] inline std::byte* put(std::byte* to, const T& v) {
    std::memcpy(to, &v, sizeof v);
    return to + sizeof v;
}

// The parts of the packing that are not in the loop: the values of a polygon whose slots
// are not its stage's (a screen polygon carries fewer than the objects of its stage: the
// others read as zero), and the shadow part (tiler.cpp). Each returns the next byte.
std::byte* packValuesOfOtherLayout(const TilerSettings& s, const FragmentIn& in, std::byte* to);
std::byte* putShadow(const TilerSettings& s, const FragmentIn& in, const FragmentShadow& look, std::byte* to);

// What the fragment step knew at a pixel, as its record keeps it (record/records.h),
// packed straight into `to` (fragmentBytes(s.fragmentParts, s.recordLayout) bytes, the
// stage's); sameLayout: the settings' slots are the stage's (s.layout == s.recordLayout).
// (Inlined into the notes' loop, so the fragment step's results go from registers to the
// record, not through a FragmentOut in memory.)
[[gnu::always_inline]] inline void packFragmentRecord(const TilerSettings& s, bool sameLayout, const FragmentIn& in,
                                                      const FragmentOut& out, std::byte* to) {
    // The pixel's values, in the stage's slots.
    if (sameLayout) {
        // (four at a time, as two conversions of two doubles each, then the rest)
        const double* a = in.values.a.data();
        int i = 0;
        for (; i + 4 <= s.layout.count; i += 4)
            to = put(to, std::array<float, 4>{float(a[i]), float(a[i + 1]), float(a[i + 2]), float(a[i + 3])});
        for (; i < s.layout.count; ++i) to = put(to, float(a[i]));
    } else {
        to = packValuesOfOtherLayout(s, in, to);
    }
    // The parts, in kFragmentParts' order.
    if (s.fragmentParts & kFragmentShading) to = put(to, out.m);
    if (s.fragmentParts & kFragmentColor) {
        to = put(to, out.shaded);
        to = put(to, out.specular);
        to = put(to, out.texture);
        to = put(to, out.texel);
    }
    if (s.fragmentParts & kFragmentShadow) putShadow(s, in, out.shadow, to);
}

// A sink that takes a run of pixels' records at once (record/sink.h: the Recorder).
template <class Sink>
concept SinkTakesRuns = Sink::runs;

// The span's records a run at a time, eight pixels at once (span_recorded.h), where that
// applies (else false, nothing done): runs that end where the sink takes a checkpoint.
// (r: what recordedFace found for the polygon; the span's part is set here.)
template <class Sink>
bool recordRuns(const TilerSettings& s, RecordedSpan& r, int ys, const Span& span, Framebuffer& fb, Sink& sink) {
    if (!recordedSpan(s, ys, span, r)) return false;
    std::uint8_t* row = s.writeColor ? fb.pixel(span.ends.xleft, ys) : nullptr;
    std::uint32_t* depths = s.depthTest ? &fb.depthAt(span.ends.xleft, ys) : nullptr;
    const std::size_t sideBytes = r.sideBytes;
    const int roomAfter = fb.width() - 1 - span.ends.xright;
    for (int k = 0; k < r.count;) {
        const int m = int(std::min<std::int64_t>(r.count - k, sink.pixelsBeforeCheckpoint()));
        PixelRecord* records = sink.pixelSlots(m);
        std::byte* sides = sideBytes ? sink.sideSlots(m) : nullptr;
        recordEightAtATime(r, k, k + m, depths, row, roomAfter, records, sides, sideBytes);
        sink.pixels(m);
        k += m;
    }
    return true;
}

// The notes' inner loop, one pixel at a time, each reported to the sink:
//   for (x = xleft; x <= xright; x++) { find c; put c into the pixel at (x, ys) }
// (What does not change along the span is decided before the loop: which values the
// fragment step needs, whether the pixel has a color or a depth to write.)
// (runs: where the sink takes runs and the polygon's spans can be recorded a run at a
// time, what recordedFace found for it; else null.)
template <class Sink>
void fillSpanStepped(const RasterPolygon& polygon, const TilerSettings& s, RecordedSpan* runs, int ys,
                     const Span& span, Framebuffer& fb, Sink& sink) {
    if constexpr (SinkTakesRuns<Sink>)
        if (runs && recordRuns(s, *runs, ys, span, fb, sink)) return;
    // The scan line's pixels and depths, from pixel xleft on.
    std::uint8_t* row = s.writeColor ? fb.pixel(span.ends.xleft, ys) : nullptr;
    std::uint32_t* depths = s.depthTest ? &fb.depthAt(span.ends.xleft, ys) : nullptr;
    const bool showNormal = s.shading == ShadingMode::phong && s.lit;
    const PixelNeeds needs = pixelNeeds(s, !decalTexture(s, polygon));
    const bool sameLayout = s.layout == s.recordLayout;
    const std::uint8_t depthWritten = depths ? kDepthWritten : 0;
    // The next few pixels' values and fragment steps are found before their writes: each
    // pixel's are its own (c = colorleft + k colorinc, then fragment()), but found 16 at a
    // time the divisions by q and the texel reads overlap, instead of each waiting for the
    // pixel before it. Then each pixel in order: the depth test, the write, the record.
    constexpr int kAhead = 16;
    std::array<FragmentIn, kAhead> ahead;
    for (FragmentIn& in : ahead) in.layout = &s.layout;
    std::array<FragmentOut, kAhead> outs;
    const int n = span.ends.xright - span.ends.xleft + 1;
    for (int k = 0; k < n; ++k) {
        // c = colorleft + k * colorinc (and so for every value), then the fragment step.
        const int j = k % kAhead;
        if (j == 0) {
            const int m = std::min(kAhead, n - k);
            if (needs.values || needs.steppedTexcoords)
                for (int i = 0; i < m; ++i) valuesInAt(span, s, k + i, ahead[std::size_t(i)], needs);
            for (int i = 0; i < m; ++i) colorInAt(span, k + i, ahead[std::size_t(i)], needs);
            if (s.writeColor)
                for (int i = 0; i < m; ++i) fragment(s, polygon, ahead[std::size_t(i)], outs[std::size_t(i)]);
        }
        const FragmentIn& in = ahead[std::size_t(j)];
        const FragmentOut& out = outs[std::size_t(j)];
        // The depth test (GL_LESS; screen polygons have none), then c into the pixel at
        // (x, ys) and its depth into the depth buffer.
        std::uint32_t depth = std::uint32_t(depthAt(span.kernel, k)), stored = depths ? depths[k] : 0;
        bool written = depthPasses(s, depth, stored);
        // The record: written in place in the sink's slot (no copy of the record).
        PixelRecord& r = sink.pixelSlot();
        r.x = std::int16_t(span.ends.xleft + k);
        r.y = std::uint16_t(ys);
        if (row) {
            std::uint8_t* pixel = row + 3 * k;
            r.oldColor = {pixel[0], pixel[1], pixel[2]};
            if (written) {
                std::uint8_t red = toByte(out.color.r), green = toByte(out.color.g), blue = toByte(out.color.b);
                r.newColor = {red, green, blue};
                pixel[0] = red, pixel[1] = green, pixel[2] = blue;
            } else {
                r.newColor = r.oldColor;
            }
        } else {
            r.oldColor = r.newColor = {};
        }
        if (written && depths) depths[k] = depth;
        r.flags = std::uint8_t((written ? kPixelWritten | depthWritten : 0) | (out.shadow.shadowed ? kPixelShadowed : 0));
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

PolygonRecord polygonRecord(const RasterPolygon& polygon, const PolygonEdges& edges, const TilerSettings& s);


// The planes through the polygon's widest triangle of corners (0, i, i + 1): a clipped
// triangle can have corners nearly in line, and those would make the planes ill-conditioned.
inline void facePlanes(const TilerScratch& scratch, const ValueLayout& layout, ValuePlanes& planes) {
    const PolygonEdges& e = scratch.edges;
    std::size_t best = 1;
    double widest = -1;
    for (std::size_t i = 1; i + 1 < e.p.size(); ++i) {
        glm::dvec2 e1 = e.p[i] - e.p[0], e2 = e.p[i + 1] - e.p[0];
        double area = std::abs(e1.x * e2.y - e2.x * e1.y);
        if (area > widest) { widest = area; best = i; }
    }
    int a = e.corner[0], b = e.corner[best], c = e.corner[best + 1];
    planesThrough(e.p[0], e.p[best], e.p[best + 1], scratch.values[a], scratch.values[b], scratch.values[c], layout,
                  planes);
}

// The fast path's fill of a polygon whose spans read only the kernel (depth only, one
// color, Gouraud) from its planes, with at most two left and two right edges: xleft and
// xright alone on each line, from edges held inline (edges.h, eachRowSpan), the kernel's
// start straight from the planes, and a span of one pixel written straight in. False
// (nothing filled) for a polygon of more edges: the notes' loop then fills it.
inline bool fillWalkingEdges(const RasterPolygon& polygon, const TilerSettings& s, const FastPlan& plan,
                             const ValuePlanes& planes, const DepthPlane& zPlane, const PolygonEdges& edges, Span& span,
                             Framebuffer& fb) {
    RowBounds bounds;
    if (!rowBounds(edges, bounds)) return false;
    auto row = [&](int ys, int xleft, int xright) {
        span.ends.xleft = xleft, span.ends.xright = xright;
        kernelStartAt(planes, xleft + 0.5, ys + 0.5, s.layout, span.kernel);
        if (zPlane.valid) usePlaneDepth(span, zPlane, ys);
        if (xleft == xright)
            shortSpanFast(plan, span.kernel, 1, s.writeColor ? fb.pixel(xleft, ys) : nullptr,
                          s.depthTest ? &fb.depthAt(xleft, ys) : nullptr);
        else
            fillSpanFast(polygon, s, plan, ys, span, fb);
    };
    eachRowSpanOf(edges, bounds, fb.width(), row);
    return true;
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
    // (Each written in place: z, q and the layout's numbers.)
    if (scratch.values.size() < polygon.corners.size()) scratch.values.resize(polygon.corners.size());
    for (std::size_t i = 0; i < polygon.corners.size(); ++i) {
        const RasterVertex& corner = polygon.corners[i];
        Values& v = scratch.values[i];
        premultiplied(corner.values, s.perspective ? double(corner.invW) : 1.0, layout, v);
        v.z = corner.depth;
    }
    bool textbook = s.ownership == Convention::textbook;
    // The shadow buffer's light pass: a triangle's depth as llvmpipe finds it, pushed back
    // per pixel (depth_plane.h). Otherwise (a triangle cut by clipping, the notes' polygons)
    // glPolygonOffset(factor, 0) pushes every corner back by factor times the face's largest
    // depth slope, m = max(|dz/dx|, |dz/dy|), from its planes.
    DepthPlane zPlane;
    if (s.openglDepth && !textbook) zPlane = depthPlane(polygon, float(s.depthSlopeOffset));
    if (!zPlane.valid && s.depthSlopeOffset != 0 && polygon.corners.size() >= 3) {
        ValuePlanes z;
        facePlanes(scratch, layout, z);
        double m = z.valid ? std::max(std::abs(z.ddx.z), std::abs(z.ddy.z)) : 0.0;
        for (std::size_t i = 0; i < polygon.corners.size(); ++i)
            scratch.values[i].z = std::min(1.0, scratch.values[i].z + s.depthSlopeOffset * m);
    }
    if constexpr (Sink::records) sink.polygon(polygonRecord(polygon, edges, s));

    // opengl: the face is a triangle (or a triangle cut by the near or far plane), so its
    // values are planes (values.h), set up once; textbook lerps along the edges per line.
    ValuePlanes planes;
    if (!textbook && polygon.corners.size() >= 3) facePlanes(scratch, layout, planes);

    Span span;  // (one for all the lines: set afresh on each)
    EdgePoint left, right;  // (the same)
    if (planes.valid) span.inc = planes.ddx;  // colorinc, the same on every line
    FastPlan plan;
    if constexpr (!Sink::records || SinkTakesRuns<Sink>) plan = fastPlan(polygon, s);
    // A recording's runs (span_recorded.h): what is the same for every span of the face.
    RecordedSpan runs;
    bool takesRuns = false;
    if constexpr (SinkTakesRuns<Sink>) takesRuns = recordedFace(polygon, s, plan, runs);
    // The fast path's fills that read only the kernel (depth only, one color, Gouraud)
    // need no span.start: the kernel's start comes straight from the planes, its steps once.
    const bool kernelOnly = !Sink::records && planes.valid &&
                            (plan.kind == FastPlan::depthOnly || plan.kind == FastPlan::oneColor ||
                             plan.kind == FastPlan::kernel);
    if (kernelOnly) {
        kernelSteps(span.inc, layout, span.kernel);
        span.kernel.plane = false;
    }
    if constexpr (!Sink::records)
        if (kernelOnly && fillWalkingEdges(polygon, s, plan, planes, zPlane, edges, span, fb)) return;
    // The lerps along the edges (edgePoint): the values themselves in the textbook
    // convention (or where the planes are degenerate), and what a recording shows.
    const bool alongEdges = !planes.valid || Sink::records;
    const LineSetUp line{polygon, scratch, planes, layout, textbook};
    [[maybe_unused]] PackedLine packedLine = nullptr;
    [[maybe_unused]] std::size_t lineBytes = 0;
    if constexpr (SinkPacksScanlines<Sink>) packedLine = packedLineFor(layout), lineBytes = scanlineNumberBytes(layout);
    if (alongEdges) {
        scratch.invHeights.resize(edges.edges.size());
        for (std::size_t i = 0; i < edges.edges.size(); ++i) scratch.invHeights[i] = inverseHeight(edges.edges[i]);
    }
    // One scan line whose span (span.ends) has a pixel: the values where the edges cross
    // it, then its span's pixels.
    auto fillLine = [&](int ys) __attribute__((always_inline)) {
        span.g = span.dg = 0;
        if (alongEdges) {
            if constexpr (SinkPacksScanlines<Sink>) {
                const PackedScanline slot = sink.scanlineSlot(lineBytes);
                packedLine(line, ys, zPlane, span, left, right, *slot.head, slot.numbers);
                sink.scanline();
            } else {
                lineAlongEdges(line, ys, layout.count, span, left, right);
                if (zPlane.valid) usePlaneDepth(span, zPlane, ys);
                if constexpr (Sink::records) {
                    ScanlineRecord& r = sink.scanlineSlot();
                    scanlineRecord(ys, span, left, right, layout, r);
                    sink.scanline(r);
                }
            }
        } else if (kernelOnly) {
            kernelStartAt(planes, span.ends.xleft + 0.5, ys + 0.5, layout, span.kernel);
            if (zPlane.valid) usePlaneDepth(span, zPlane, ys);
            fillSpanFast(polygon, s, plan, ys, span, fb);
            return;
        } else {
            // opengl: the values at the center of xleft, and colorinc, from the planes.
            planeAt(planes, span.ends.xleft + 0.5, ys + 0.5, layout, span.start);
            kernelInput(span.start, span.inc, layout, span.kernel);
            if (zPlane.valid) usePlaneDepth(span, zPlane, ys);
        }
        if (layout.has(Slot::texcoord)) setUpTexcoords(span, s);
        if constexpr (Sink::records) fillSpanStepped(polygon, s, takesRuns ? &runs : nullptr, ys, span, fb, sink);
        else fillSpanFast(polygon, s, plan, ys, span, fb);
    };
    // A recording's polygon of at most two left and two right edges (opengl): xleft, xright
    // and the edges findSpan would name, from edges held inline (edges.h, eachRowSpan).
    if constexpr (SinkPacksScanlines<Sink>) {
        RowBounds bounds;
        if (rowBounds(edges, bounds, true)) {
            eachRowSpanOf<true>(edges, bounds, fb.width(), [&](int ys, const SpanEnds& ends) {
                span.ends = ends;
                fillLine(ys);
            });
            return;
        }
    }
    for (int ys = edges.ybott; ys <= edges.ytop; ++ys) {
        // Find xleft and xright, then the rest of the line.
        span.ends = findSpan(edges, fb.width());
        if (span.ends.xleft <= span.ends.xright) fillLine(ys);
    }
}

}  // namespace rs
