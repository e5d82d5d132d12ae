// core/raster/edges.h: which pixels of a scan line a convex polygon covers (Topic 2's
// "find xleft and xright").
//
// The polygon's edges are kept counter-clockwise, so its inside is to the left of each
// edge. An edge going down is a left edge (it bounds xleft), an edge going up a right
// edge (it bounds xright), a horizontal edge a bottom or top edge.
//
// opengl: the corners are snapped to 1/256 pixel, as llvmpipe does, and a pixel is in
// when its center (x + 0.5, y + 0.5) is inside; a center exactly on a left or bottom
// edge is in, on a right or top edge out, so a shared edge is filled exactly once. The
// arithmetic is exact (64-bit integers).
// textbook: the notes' loops, for (y = ybott; y <= ytop; y++) and for (x = xleft;
// x <= xright; x++), with every pixel whose center lies in the closed polygon: a center
// on a shared edge is filled by both polygons (a double fill).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "core/raster/raster_polygon.h"

namespace rs {

struct PolygonEdges {
    Convention ownership = Convention::opengl;
    std::vector<int> corner;              // counter-clockwise order -> index into corners
    std::vector<glm::dvec2> p;            // the corners in that order, in pixels
    std::vector<std::int64_t> X, Y;       // opengl: the same, snapped to 1/256 pixel
    int ybott = 0;                        // first and last scan line, inside the image
    int ytop = -1;
};

// One scan line's run of pixels, and the two edges that bound it.
struct SpanEnds {
    int xleft = 0;
    int xright = -1;     // xright < xleft: the line has no pixel
    int leftEdge = -1;   // edge i runs from corner i to corner i + 1 (counter-clockwise order)
    int rightEdge = -1;
};

// Orients the polygon and finds ybott and ytop. A polygon of zero area gets no rows.
void setUpEdges(const RasterPolygon& polygon, Convention ownership, int width, int height,
                PolygonEdges& edges);

// xleft and xright on scan line ys, clamped to 0..width - 1.
SpanEnds findSpan(const PolygonEdges& edges, int ys, int width);

// Where edge i crosses the line y = ys + 0.5: f from its lower end to its upper end
// (clamped to 0..1), and which corners those ends are (indices into the polygon).
struct EdgeCrossing {
    double f = 0;
    int lower = 0;
    int upper = 0;
};
EdgeCrossing crossEdge(const PolygonEdges& edges, int i, int ys);

}  // namespace rs
