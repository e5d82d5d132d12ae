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

// opengl: an edge's bound on x at the current scan line, ceil(N / D) with
// N = quotient D + remainder (0 <= remainder < D); each line adds step, also kept as a
// quotient and a remainder, so the bound stays exact with no division per line.
// (No initializers: a RowBounds is set up by rowBounds, not zeroed first.)
struct BoundStepper {
    std::int64_t quotient, remainder, D, stepQuotient, stepRemainder;

    std::int64_t ceiling() const { return quotient + (remainder > 0); }  // ceil(N / D)
    void step() {  // one line on: N += step
        quotient += stepQuotient;
        remainder += stepRemainder;
        bool carry = remainder >= D;
        remainder -= carry ? D : 0;
        quotient += carry;
    }
};

// One edge, from corner i to corner i + 1 (counter-clockwise order), set up once per
// polygon so that each scan line costs a few additions (the notes' x += 1/slope, done
// exactly for opengl).
struct Edge {
    enum Kind { left, right, bottom, top, point } kind = point;  // point: zero length
    BoundStepper bound{0, 0, 1, 0, 0};  // opengl, a left or right edge: its bound on x (a bottom or top edge's is not stepped)
    std::int64_t dx = 0, Ya = 0;        // horizontal edges: their test dx (Yc - Ya) > 0
    // Both conventions: the edge's lower and upper ends, for f and the lerps.
    int lower = 0, upper = 0;           // indices into the polygon's corners
    double ylow = 0, yhigh = 0;
    double xa = 0, ya = 0, slope = 0;   // textbook: x = xa + (yc - ya) * slope (opengl: 0)
};

struct PolygonEdges {
    Convention ownership = Convention::opengl;
    std::vector<int> corner;              // counter-clockwise order -> index into corners
    std::vector<glm::dvec2> p;            // the corners in that order, in pixels
    std::vector<std::int64_t> X, Y;       // opengl: the same, snapped to 1/256 pixel
    std::vector<Edge> edges;              // edge i: corner i -> corner i + 1
    std::vector<int> lefts, rights, flats;  // which edges are left, right, bottom or top
    int ybott = 0;                        // first and last scan line, inside the image
    int ytop = -1;
    bool noArea = false;                  // fewer than 3 corners, a corner not finite, or zero area
    bool betweenRows = false;             // it has area, but its y-span holds no row's center y + 0.5
    int row = 0;                          // the scan line findSpan works out next
};

// One scan line's run of pixels, and the two edges that bound it.
struct SpanEnds {
    int xleft = 0;
    int xright = -1;     // xright < xleft: the line has no pixel
    int leftEdge = -1;   // edge i runs from corner i to corner i + 1 (counter-clockwise order)
    int rightEdge = -1;
};

// Orients the polygon and finds ybott and ytop, kept within rows rowMin..rowMax (the
// image, or one band of it). A polygon of zero area gets no rows.
void setUpEdges(const RasterPolygon& polygon, Convention ownership, int rowMin, int rowMax,
                PolygonEdges& edges);

// xleft and xright on scan line edges.row, clamped to 0..width - 1; then steps to the
// next line. Call it for ybott, ybott + 1, ..., ytop in turn.
SpanEnds findSpan(PolygonEdges& edges, int width);

// The fast path's walk down a polygon's edges (opengl), for a polygon whose values come
// from planes: only xleft and xright on each line, as findSpan finds them (the same
// bounds, the max and min over the same left and right edges, stepped the same way), but
// not which edges they are, which only a recording and the lerps read. A bottom or top
// edge, which findSpan tests on every line, becomes the first and last line it leaves.
// Held inline, for up to two left and two right edges (every triangle).
struct RowBounds {
    int lefts = 0, rights = 0;
    BoundStepper left[2], right[2];
    int firstRow = 0, lastRow = -1;  // within ybott..ytop
    // Which edges they are, and the y range of each (for the edges findSpan names; set
    // only where rowBounds is asked for them).
    int leftEdge[2], rightEdge[2];
    double leftLow[2], leftHigh[2], rightLow[2], rightHigh[2];
};
// False (nothing set up) unless opengl, with area, and at most two edges of each kind.
// withEdges: which edges they are as well (eachRowSpan's WithEdges reads them).
bool rowBounds(const PolygonEdges& edges, RowBounds& b, bool withEdges = false);

// row(ys, xleft, xright) for each line from ybott to ytop whose span has a pixel
// (clamped to 0..width - 1, as findSpan clamps), with L left and R right edges.
// WithEdges: row(ys, ends), with the edges findSpan names for the line as well (for the
// lerps along them: the first of each kind whose y range holds the line's center y + 0.5,
// failing that the one that bounds the pixels), as a recording's lines take them.
template <int L, int R, bool WithEdges = false, class Row>
[[gnu::always_inline]] inline void eachRowSpan(const PolygonEdges& edges, const RowBounds& b, int width, Row&& row) {
    BoundStepper l[L], r[R];
    for (int i = 0; i < L; ++i) l[i] = b.left[i];
    for (int i = 0; i < R; ++i) r[i] = b.right[i];
    for (int ys = edges.ybott; ys <= b.lastRow; ++ys) {
        std::int64_t lo = 0, hi = width - 1;
        [[maybe_unused]] const double yc = ys + 0.5;
        [[maybe_unused]] int left = -1, right = -1, leftSpanning = -1, rightSpanning = -1;
        if constexpr (WithEdges) left = b.leftEdge[0], right = b.rightEdge[0];
        for (int i = 0; i < L; ++i) {
            std::int64_t x = l[i].ceiling();
            if constexpr (WithEdges) {
                left = x > lo ? b.leftEdge[i] : left;
                leftSpanning =
                    leftSpanning < 0 && yc >= b.leftLow[i] && yc <= b.leftHigh[i] ? b.leftEdge[i] : leftSpanning;
            }
            lo = x > lo ? x : lo;
            l[i].step();
        }
        for (int i = 0; i < R; ++i) {
            std::int64_t x = r[i].ceiling() - 1;
            if constexpr (WithEdges) {
                right = x < hi ? b.rightEdge[i] : right;
                rightSpanning =
                    rightSpanning < 0 && yc >= b.rightLow[i] && yc <= b.rightHigh[i] ? b.rightEdge[i] : rightSpanning;
            }
            hi = x < hi ? x : hi;
            r[i].step();
        }
        if (lo <= hi && ys >= b.firstRow) {
            if constexpr (WithEdges)
                row(ys, SpanEnds{int(lo), int(hi), leftSpanning >= 0 ? leftSpanning : left,
                                 rightSpanning >= 0 ? rightSpanning : right});
            else
                row(ys, int(lo), int(hi));
        }
    }
}

// eachRowSpan for the polygon's count of left and right edges (rowBounds: at most two each).
template <bool WithEdges = false, class Row>
[[gnu::always_inline]] inline void eachRowSpanOf(const PolygonEdges& edges, const RowBounds& b, int width, Row&& row) {
    if (b.lefts == 1 && b.rights == 1) eachRowSpan<1, 1, WithEdges>(edges, b, width, row);
    else if (b.lefts == 1) eachRowSpan<1, 2, WithEdges>(edges, b, width, row);
    else if (b.rights == 1) eachRowSpan<2, 1, WithEdges>(edges, b, width, row);
    else eachRowSpan<2, 2, WithEdges>(edges, b, width, row);
}

// Where edge i crosses the line y = ys + 0.5: f from its lower end to its upper end
// (clamped to 0..1), and which corners those ends are (indices into the polygon).
struct EdgeCrossing {
    double f = 0;
    int lower = 0;
    int upper = 0;
};
// 1 / the edge's height (0 for a flat edge): found once a polygon by the loops that ask
// (the fast path's walks never do), so that a scan line's crossing waits on no division.
inline double inverseHeight(const Edge& e) { return e.yhigh > e.ylow ? 1.0 / (e.yhigh - e.ylow) : 0.0; }
inline EdgeCrossing crossEdge(const PolygonEdges& edges, int i, int ys, double invHeight) {
    const Edge& e = edges.edges[i];
    double f = (ys + 0.5 - e.ylow) * invHeight;
    return EdgeCrossing{f < 0 ? 0.0 : (f > 1 ? 1.0 : f), e.lower, e.upper};
}

}  // namespace rs
