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
//   opengl: values are taken at pixel centers, x + 0.5, between the edge crossings xl
//   and xr, perspective-correct unless the scene asks for screen-linear.
//
// fillPolygon is a template over the Sink (trace/sink.h): with a NullSink the record
// building below compiles away and this is the fast path; with a Recorder the same loop
// fills a Timeline.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/raster/edges.h"
#include "core/raster/framebuffer.h"
#include "core/raster/varying.h"
#include "core/shading/shading.h"
#include "core/trace/sink.h"

namespace rs {

namespace tiler {

// Where one edge crosses the scan line, and the values there.
struct EdgePoint {
    double x = 0;       // the crossing, in pixels
    EdgeCrossing crossing;
    Varying value;      // lerp(lower end, upper end, f)
};

inline EdgePoint edgePoint(const RasterPolygon& polygon, const PolygonEdges& edges, int edge,
                           int ys, bool perspective) {
    EdgePoint e;
    e.crossing = crossEdge(edges, edge, ys);
    const RasterVertex& lower = polygon.corners[e.crossing.lower];
    const RasterVertex& upper = polygon.corners[e.crossing.upper];
    e.x = lower.screen.x + (double(upper.screen.x) - lower.screen.x) * e.crossing.f;
    e.value = lerp(varyingAt(lower, perspective), varyingAt(upper, perspective), e.crossing.f);
    return e;
}

inline std::int16_t toUnit16(float v) {
    return std::int16_t(std::lround(std::clamp(v, -1.0f, 1.0f) * 32767.0f));
}

// The color of the pixel from the carried values: the heart of each shading mode.
inline glm::vec3 shadePixel(const RasterPolygon& polygon, const TilerSettings& s,
                            const Varying& v, glm::vec3& shown, glm::vec3& eye) {
    if (s.shading == ShadingMode::flat) return shown = polygon.flatColor;
    double w = 1.0 / v.q;
    if (s.shading == ShadingMode::gouraud || !s.lit) return shown = glm::vec3(v.color * w);
    // Phong shading: the lerped normal, renormalized (or not), shaded here.
    glm::vec3 m = glm::vec3(v.normal * w);
    if (s.renormalize) {
        float length = glm::length(m);
        if (length > 0) m /= length;
    }
    shown = m;
    eye = glm::vec3(v.eye * w);
    const Material& material = (*s.materials)[polygon.material];
    return shade(s.lighting, eye, m, material, s.lights, s.lightCount, s.globalAmbient,
                 s.renormalize).color;
}

// The inner loop: x from xleft to xright, c += colorinc.
template <class Sink>
void fillSpan(const RasterPolygon& polygon, const TilerSettings& s, int ys, const SpanEnds& span,
              Varying v, const Varying& inc, double g, double dg, Framebuffer& fb, Sink& sink) {
    for (int x = span.xleft; x <= span.xright; ++x, v += inc, g += dg) {
        // The depth test (GL_LESS), then the color.
        std::uint32_t depth = toDepth24(v.z);
        std::uint32_t& stored = fb.depthAt(x, ys);
        std::uint32_t oldDepth = stored;
        bool passed = !s.depthTest || depth < stored;
        std::uint8_t* pixel = fb.pixel(x, ys);
        PixelRecord record;
        if constexpr (Sink::records)
            record.oldColor = {pixel[0], pixel[1], pixel[2]};
        glm::vec3 shown{0}, eye{0}, c{0};
        if (passed || Sink::records) c = shadePixel(polygon, s, v, shown, eye);
        if (passed) {
            pixel[0] = toByte(c.r);
            pixel[1] = toByte(c.g);
            pixel[2] = toByte(c.b);
            if (s.depthTest) stored = depth;
        }
        if constexpr (Sink::records) {
            record.x = std::int16_t(x);
            record.y = std::int16_t(ys);
            record.newColor = {pixel[0], pixel[1], pixel[2]};
            record.flags = std::uint8_t((passed ? kPixelWritten : 0) |
                                        (passed && s.depthTest ? kDepthWritten : 0));
            record.value = {toUnit16(shown.x), toUnit16(shown.y), toUnit16(shown.z)};
            record.depth = depth;
            record.oldDepth = oldDepth;
            sink.pixel(record, PixelDetail{g, shown, c, eye, v.z});
        }
    }
}

template <class Sink>
void recordScanline(const TilerSettings& s, int ys, const SpanEnds& span, const EdgePoint& left,
                    const EdgePoint& right, Sink& sink) {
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
    (void)s;
    sink.scanline(r);
}

PolygonRecord polygonRecord(const RasterPolygon& polygon, const PolygonEdges& edges);

}  // namespace tiler

// Fill one convex polygon into fb. edges is scratch space, reused between polygons.
template <class Sink>
void fillPolygon(const RasterPolygon& polygon, const TilerSettings& s, Framebuffer& fb,
                 PolygonEdges& edges, Sink& sink) {
    using namespace tiler;
    // ybott and ytop (none for a polygon of zero area or wholly off the image).
    setUpEdges(polygon, s.ownership, fb.width(), fb.height(), edges);
    if constexpr (Sink::records) sink.polygon(polygonRecord(polygon, edges));
    bool textbook = s.ownership == Convention::textbook;

    for (int ys = edges.ybott; ys <= edges.ytop; ++ys) {
        // Find xleft and xright, and the values where the edges cross the line.
        SpanEnds span = findSpan(edges, ys, fb.width());
        if (span.xleft > span.xright) continue;
        EdgePoint left = edgePoint(polygon, edges, span.leftEdge, ys, s.perspective);
        EdgePoint right = edgePoint(polygon, edges, span.rightEdge, ys, s.perspective);
        if constexpr (Sink::records) recordScanline(s, ys, span, left, right, sink);

        // Where c starts and how it steps: textbook, colorleft at xleft and colorinc per
        // pixel; opengl, the values at the center of xleft and the change per pixel.
        double g, dg;
        if (textbook) {
            g = 0;
            dg = span.xright > span.xleft ? 1.0 / (span.xright - span.xleft) : 0.0;
        } else {
            double width = right.x - left.x;
            dg = width > 1e-12 ? 1.0 / width : 0.0;
            g = (span.xleft + 0.5 - left.x) * dg;
        }
        Varying start = lerp(left.value, right.value, g);
        Varying inc = increment(left.value, right.value, dg);
        fillSpan(polygon, s, ys, span, start, inc, g, dg, fb, sink);
    }
}

}  // namespace rs
