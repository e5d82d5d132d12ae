// core/raster/scan_line.h: one scan line of the tiler (tiler.h), from its span (xleft and
// xright: edges.h) to where its values start and how they step: where the line crosses the
// left and right edges (xl, xr, f) and the values there (the lerps along the edges,
// colorleft and colorright), then the span's start and step (colorinc; on a triangle's
// planes in the opengl convention). And the line's record, as a recording keeps it
// (record/records.h): its head and its value set packed to the layout's numbers, written
// by one function for each count of numbers so that every loop over them unrolls.
#pragma once

#include <cstddef>
#include <vector>

#include "core/math/values.h"
#include "core/raster/depth_plane.h"
#include "core/raster/edges.h"
#include "core/raster/span.h"
#include "core/record/records.h"

namespace rs {

// Space the tiler reuses from polygon to polygon.
struct TilerScratch {
    PolygonEdges edges;
    std::vector<Values> values;  // each corner's values, ready to lerp (times q)
    std::vector<double> invHeights;  // each edge's inverseHeight, where the lerps along the edges run
};

namespace tiler {

// Where one edge crosses the scan line, and the values there.
struct EdgePoint {
    double x = 0;  // the crossing, in pixels
    EdgeCrossing crossing;
    Values value{Values::Unset{}};  // lerp(lower end, upper end, f)
    double w = 1;  // 1 / value.q: what divides the values there (divided(), values.h)
};

// (Into e: its value set is written in place, the layout's numbers only (count of them:
// values.h, Fixed); scratch.invHeights holds each edge's inverseHeight.)
template <class Count>
[[gnu::always_inline]] inline void edgePoint(const RasterPolygon& polygon, const TilerScratch& scratch, int edge, int ys,
                                             Count count, EdgePoint& e) {
    e.crossing = crossEdge(scratch.edges, edge, ys, scratch.invHeights[std::size_t(edge)]);
    double xlower = polygon.corners[e.crossing.lower].screen.x;
    double xupper = polygon.corners[e.crossing.upper].screen.x;
    e.x = xlower + (xupper - xlower) * e.crossing.f;
    lerpNumbers(scratch.values[e.crossing.lower], scratch.values[e.crossing.upper], e.crossing.f, count, e.value);
    e.w = 1.0 / e.value.q;
}

// What a scan line's set-up reads that is the same on every line of the polygon.
struct LineSetUp {
    const RasterPolygon& polygon;
    const TilerScratch& scratch;
    const ValuePlanes& planes;  // opengl, a triangle: its values' planes (else not valid)
    const ValueLayout& layout;
    bool textbook = false;
};

// A scan line's crossings, the lerps there, and where its span starts and how it steps
// (span.g, dg, start, inc and the kernel), for a line whose span (span.ends) is found.
// Where c starts and how it steps: textbook, colorleft at xleft and colorinc per pixel;
// opengl, the values at the center of xleft and the change per pixel.
template <class Count>
[[gnu::always_inline]] inline void lineAlongEdges(const LineSetUp& l, int ys, Count count, Span& span, EdgePoint& left,
                                                  EdgePoint& right) {
    edgePoint(l.polygon, l.scratch, span.ends.leftEdge, ys, count, left);
    edgePoint(l.polygon, l.scratch, span.ends.rightEdge, ys, count, right);
    if (l.textbook) {
        span.dg = span.ends.xright > span.ends.xleft ? 1.0 / (span.ends.xright - span.ends.xleft) : 0.0;
    } else {
        double width = right.x - left.x;
        span.dg = width > 1e-12 ? 1.0 / width : 0.0;
        span.g = (span.ends.xleft + 0.5 - left.x) * span.dg;
    }
    if (!l.planes.valid) {
        lerpNumbers(left.value, right.value, span.g, count, span.start);
        incrementNumbers(left.value, right.value, span.dg, count, span.inc);
    } else {
        planeAtNumbers(l.planes, span.ends.xleft + 0.5, ys + 0.5, count, span.start);
    }
    kernelInput(span.start, span.inc, l.layout, span.kernel);
}

// A recording's scan line, as a timeline keeps it (its head and its value set packed:
// record/records.h): lineAlongEdges, the depth from the plane where there is one, then the
// record written into its places. One for each count of numbers (the layout's), so that
// every loop over them unrolls: chosen once a polygon (scan_line.cpp).
using PackedLine = void (*)(const LineSetUp& l, int ys, const DepthPlane& zPlane, Span& span, EdgePoint& left,
                            EdgePoint& right, ScanlineHead& head, std::byte* numbers);
PackedLine packedLineFor(const ValueLayout& layout);

// A scan line's record, for the sinks that take it whole (the Recorder keeps it packed:
// packedLineFor): where it crosses the edges, the lerps there and how its span steps.
// (Written in place: the sink's slot for it, r.)
void scanlineRecord(int ys, const Span& span, const EdgePoint& left, const EdgePoint& right, const ValueLayout& layout,
                    ScanlineRecord& r);

// A sink that keeps scan line records packed (record/sink.h: the Recorder).
template <class Sink>
concept SinkPacksScanlines = Sink::packsScanlines;

}  // namespace tiler
}  // namespace rs
