// core/raster/tiler.h: Topic 2's tiler, the double loop that paints a face.
//
//   for (int y = ybott; y <= ytop; y++)            // for each scan line
//       find xleft and xright
//       find colorleft and colorright (or mleft and mright)
//       colorinc = (colorright - colorleft) / (xright - xleft)
//       for (int x = xleft, c = colorleft; x <= xright; x++, c += colorinc)
//           put c into the pixel at (x, y)
//
// Flat shading finds c once, before the loops; Gouraud shading lerps colors along the
// edges and across the span; Phong shading lerps normals the same way and shades each
// pixel. Which pixels a line covers is edges.h's business; the depth test is GL_LESS.
//
// Where the conventions differ (CONVENTIONS.md):
//   textbook: c starts at colorleft in pixel xleft and steps by colorinc per pixel.
//   opengl: values are taken at pixel centers, x + 0.5, perspective-correct unless the
//   scene asks for screen-linear. OpenGL fills triangles, whose values are linear in
//   screen space, so colorleft, colorright and colorinc come from planes set up once per
//   triangle (the same numbers as the lerps along the edges, which a recording shows).
//
// fillPolygon is a template over the Sink (trace/sink.h): with a NullSink the record
// building below compiles away and this is the fast path; with a Recorder the same loop
// fills a Timeline.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/raster/edges.h"
#include "core/raster/framebuffer.h"
#include "core/raster/span_kernel.h"
#include "core/raster/varying.h"
#include "core/shading/shading.h"
#include "core/trace/sink.h"

namespace rs {

// Space the tiler reuses from polygon to polygon.
struct TilerScratch {
    PolygonEdges edges;
    std::vector<Varying> values;  // each corner's values, ready to lerp
};

namespace tiler {

// Where one edge crosses the scan line, and the values there.
struct EdgePoint {
    double x = 0;       // the crossing, in pixels
    EdgeCrossing crossing;
    Varying value;      // lerp(lower end, upper end, f)
};

inline EdgePoint edgePoint(const RasterPolygon& polygon, const TilerScratch& scratch, int edge, int ys,
                           bool normals) {
    EdgePoint e;
    e.crossing = crossEdge(scratch.edges, edge, ys);
    double xlower = polygon.corners[e.crossing.lower].screen.x;
    double xupper = polygon.corners[e.crossing.upper].screen.x;
    e.x = xlower + (xupper - xlower) * e.crossing.f;
    e.value = lerp(scratch.values[e.crossing.lower], scratch.values[e.crossing.upper], e.crossing.f, normals);
    return e;
}

// A value in -1..1 as an 8-bit integer (x 127, rounded to nearest).
inline std::int8_t toUnit8(float v) {
    v = std::clamp(v, -1.0f, 1.0f) * 127.0f;
    return std::int8_t(v >= 0 ? v + 0.5f : v - 0.5f);
}

// Phong shading's pixel: the lerped normal m (renormalized, or not) and the lerped eye
// position P, shaded there. shown is what the pixel record keeps: m (or, unlit, the color).
inline glm::vec3 phongPixel(const RasterPolygon& polygon, const TilerSettings& s, const Varying& v,
                            glm::vec3& shown, glm::vec3& eye) {
    double w = 1.0 / v.q;
    if (!s.lit) return shown = glm::vec3(v.color * w);  // nothing to shade: lerp the colors
    glm::vec3 m = glm::vec3(v.normal * w);
    if (s.renormalize) {
        float length = glm::length(m);
        if (length > 0) m /= length;
    }
    shown = m;
    eye = glm::vec3(v.eye * w);
    const Material& material = (*s.materials)[polygon.material];
    return shade(s.lighting, eye, m, material, s.lights, s.lightCount, s.globalAmbient, s.renormalize).color;
}

// v moved k steps along the span: v + k * inc.
inline Varying advanced(const Varying& v, const Varying& inc, double k) {
    Varying r;
    r.z = v.z + k * inc.z;
    r.q = v.q + k * inc.q;
    r.color = v.color + k * inc.color;
    r.normal = v.normal + k * inc.normal;
    r.eye = v.eye + k * inc.eye;
    return r;
}

// The chunk's start and steps, for span_kernel.h.
inline ChunkInput chunkInput(const Varying& v, const Varying& inc, double depthSteps, double depthInc) {
    return ChunkInput{depthSteps, depthInc, v.q, inc.q, v.color.r, inc.color.r,
                      v.color.g, inc.color.g, v.color.b, inc.color.b};
}

// Phong shading's depth test, one pixel at a time (each pixel is shaded anyway).
inline void testDepthOne(double steps, std::uint32_t* stored, ChunkValues& chunk, int k) {
    std::uint32_t d = std::uint32_t(std::clamp(steps, 0.0, double(kDepthFar)));
    chunk.depth[k] = std::int32_t(d);
    chunk.oldDepth[k] = stored ? std::int32_t(*stored) : 0;
    chunk.passed[k] = !stored || d < *stored;
    if (stored && chunk.passed[k]) *stored = d;
}

// What the recorder keeps of a pixel: before and after, the depth test, the value.
template <class Sink>
[[gnu::always_inline]] inline void recordPixel(Sink& sink, int x, int ys, std::array<std::uint8_t, 3> before,
                                               const std::uint8_t* rgb, const ChunkValues& chunk, int k,
                                               bool depthTest, const PixelDetail& detail) {
    PixelRecord& record = sink.pixelSlot();  // written in place: no copy of the record
    bool passed = chunk.passed[k];
    record.x = std::int16_t(x);
    record.y = std::int16_t(ys);
    record.oldColor = before;
    record.newColor = passed ? std::array<std::uint8_t, 3>{rgb[0], rgb[1], rgb[2]} : before;
    record.flags = std::uint8_t((passed ? kPixelWritten : 0) | (passed && depthTest ? kDepthWritten : 0));
    record.value = {toUnit8(detail.value.x), toUnit8(detail.value.y), toUnit8(detail.value.z)};
    record.setDepth(std::uint32_t(chunk.depth[k]));
    record.setOldDepth(std::uint32_t(depthTest ? chunk.oldDepth[k] : 0));
    sink.pixel(record, detail);
}

// The inner loop: x from xleft to xright, c += colorinc, the depth test, the write.
template <class Sink, ShadingMode mode>
void fillSpan(const RasterPolygon& polygon, const TilerSettings& s, int ys, const SpanEnds& span,
              Varying v, const Varying& inc, double g, double dg, Framebuffer& fb, Sink& sink) {
    std::uint8_t* pixel = fb.pixel(span.xleft, ys);
    std::uint32_t* stored = s.depthTest ? &fb.depthAt(span.xleft, ys) : nullptr;
    double depthSteps = v.z * kDepthFar + 0.5, depthInc = inc.z * kDepthFar;
    ChunkValues chunk;
    std::uint8_t flat[3] = {0, 0, 0};
    if constexpr (mode == ShadingMode::flat)
        flat[0] = toByte(polygon.flatColor.r), flat[1] = toByte(polygon.flatColor.g), flat[2] = toByte(polygon.flatColor.b);
    for (int x0 = span.xleft; x0 <= span.xright; x0 += kChunk) {
        // The chunk's depths, depth tests and (Gouraud) colors, all at once.
        int n = std::min(kChunk, span.xright - x0 + 1);
        ChunkInput in = chunkInput(v, inc, depthSteps, depthInc);
        if constexpr (mode == ShadingMode::gouraud) gouraudChunk(in, n, stored, chunk, Sink::records);
        else if constexpr (mode == ShadingMode::flat) depthChunk(in, n, stored, chunk, Sink::records);
        // Then each pixel in turn: its color, the write, the record.
        for (int k = 0; k < n; ++k, pixel += 3) {
            glm::vec3 shown{0}, eye{0}, c{0};
            std::uint8_t rgb[3] = {flat[0], flat[1], flat[2]};
            if constexpr (mode == ShadingMode::gouraud) {
                rgb[0] = std::uint8_t(chunk.r[k]);
                rgb[1] = std::uint8_t(chunk.g[k]);
                rgb[2] = std::uint8_t(chunk.b[k]);
                if constexpr (Sink::records) c = shown = glm::vec3(chunk.fr[k], chunk.fg[k], chunk.fb[k]);
            } else if constexpr (mode == ShadingMode::phong) {
                testDepthOne(depthSteps + k * depthInc, stored ? stored + k : nullptr, chunk, k);
                if (chunk.passed[k] || Sink::records)
                    c = phongPixel(polygon, s, advanced(v, inc, double(k)), shown, eye);
                rgb[0] = toByte(c.r);
                rgb[1] = toByte(c.g);
                rgb[2] = toByte(c.b);
            } else if constexpr (Sink::records) {
                c = shown = polygon.flatColor;
            }
            std::array<std::uint8_t, 3> before = {pixel[0], pixel[1], pixel[2]};
            if (chunk.passed[k]) {
                pixel[0] = rgb[0];
                pixel[1] = rgb[1];
                pixel[2] = rgb[2];
            }
            if constexpr (Sink::records)
                recordPixel(sink, x0 + k, ys, before, rgb, chunk, k, stored != nullptr,
                            PixelDetail{g + k * dg, shown, c, eye, (depthSteps + k * depthInc - 0.5) / kDepthFar});
        }
        // On to the next chunk: c += n * colorinc (and the rest).
        v = advanced(v, inc, double(n));
        depthSteps += n * depthInc;
        g += n * dg;
        if (stored) stored += n;
    }
}

template <class Sink>
void recordScanline(int ys, const SpanEnds& span, const EdgePoint& left, const EdgePoint& right, Sink& sink) {
    ScanlineRecord r;
    r.ys = ys;
    r.xleft = span.xleft;
    r.xright = span.xright;
    r.xl = float(left.x);
    r.xr = float(right.x);
    r.leftEdge = span.leftEdge;
    r.rightEdge = span.rightEdge;
    r.fleft = float(left.crossing.f);
    r.fright = float(right.crossing.f);
    r.colorleft = glm::vec3(left.value.color / left.value.q);
    r.colorright = glm::vec3(right.value.color / right.value.q);
    if (span.xright > span.xleft)
        r.colorinc = (r.colorright - r.colorleft) / float(span.xright - span.xleft);
    r.mleft = glm::vec3(left.value.normal / left.value.q);
    r.mright = glm::vec3(right.value.normal / right.value.q);
    sink.scanline(r);
}

PolygonRecord polygonRecord(const RasterPolygon& polygon, const PolygonEdges& edges);

// The planes through the polygon's widest triangle of corners (0, i, i + 1): a clipped
// triangle can have corners nearly in line, and those would make the planes ill-conditioned.
inline VaryingPlanes facePlanes(const TilerScratch& scratch, bool normals) {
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
                         scratch.values[c], normals);
}

}  // namespace tiler

// Fill one convex polygon into fb: its scan lines from ybott to ytop, or only those
// within rows rowMin..rowMax (the fast path fills the image a band at a time).
template <class Sink>
void fillPolygon(const RasterPolygon& polygon, const TilerSettings& s, Framebuffer& fb,
                 TilerScratch& scratch, Sink& sink, int rowMin = 0, int rowMax = 1 << 30) {
    using namespace tiler;
    // ybott and ytop (none for a polygon of zero area or wholly off the image).
    PolygonEdges& edges = scratch.edges;
    setUpEdges(polygon, s.ownership, std::max(rowMin, 0), std::min(rowMax, fb.height() - 1), edges);
    scratch.values.clear();
    for (const RasterVertex& corner : polygon.corners) scratch.values.push_back(varyingAt(corner, s.perspective));
    if constexpr (Sink::records) sink.polygon(polygonRecord(polygon, edges));
    bool textbook = s.ownership == Convention::textbook;
    bool normals = s.shading == ShadingMode::phong || Sink::records;  // carry m and P too

    // opengl: the face is a triangle (or a triangle cut by the near or far plane), so its
    // values are planes (varying.h), set up once; textbook lerps along the edges per line.
    VaryingPlanes planes;
    if (!textbook && polygon.corners.size() >= 3) planes = facePlanes(scratch, normals);

    for (int ys = edges.ybott; ys <= edges.ytop; ++ys) {
        // Find xleft and xright, and the values where the edges cross the line.
        SpanEnds span = findSpan(edges, fb.width());
        if (span.xleft > span.xright) continue;
        // The lerps along the edges: what a recording shows, and the values themselves
        // in the textbook convention (or for a polygon whose planes are degenerate).
        Varying start, inc;
        double g = 0, dg = 0;
        if (!planes.valid || Sink::records) {
            EdgePoint left = edgePoint(polygon, scratch, span.leftEdge, ys, normals);
            EdgePoint right = edgePoint(polygon, scratch, span.rightEdge, ys, normals);
            if constexpr (Sink::records) recordScanline(ys, span, left, right, sink);
            // Where c starts and how it steps: textbook, colorleft at xleft and colorinc
            // per pixel; opengl, the values at the center of xleft and the change per pixel.
            if (textbook) {
                dg = span.xright > span.xleft ? 1.0 / (span.xright - span.xleft) : 0.0;
            } else {
                double width = right.x - left.x;
                dg = width > 1e-12 ? 1.0 / width : 0.0;
                g = (span.xleft + 0.5 - left.x) * dg;
            }
            if (!planes.valid) {
                start = lerp(left.value, right.value, g, normals);
                inc = increment(left.value, right.value, dg, normals);
            }
        }
        if (planes.valid) {
            // opengl: the values at the center of xleft, and colorinc, from the planes.
            start = planeAt(planes, span.xleft + 0.5, ys + 0.5, normals);
            inc = planes.ddx;
        }
        switch (s.shading) {
            case ShadingMode::flat: fillSpan<Sink, ShadingMode::flat>(polygon, s, ys, span, start, inc, g, dg, fb, sink); break;
            case ShadingMode::gouraud: fillSpan<Sink, ShadingMode::gouraud>(polygon, s, ys, span, start, inc, g, dg, fb, sink); break;
            case ShadingMode::phong: fillSpan<Sink, ShadingMode::phong>(polygon, s, ys, span, start, inc, g, dg, fb, sink); break;
        }
    }
}

}  // namespace rs
