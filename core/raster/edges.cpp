// core/raster/edges.cpp: ybott, ytop, xleft and xright, exactly (opengl) or as the notes' loops.
#include "core/raster/edges.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rs {

namespace {

constexpr std::int64_t kSub = 256;       // subpixel steps per pixel (llvmpipe's 8 bits)
constexpr std::int64_t kHalf = kSub / 2;  // a pixel center, in subpixel steps

// Integer division rounding towards -infinity and +infinity.
std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
    std::int64_t q = a / b;
    return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}
std::int64_t ceilDiv(std::int64_t a, std::int64_t b) { return -floorDiv(-a, b); }

// x in pixels to the nearest 1/256 pixel, halves away from zero (std::llround, inline).
// |x| stays within the guard band, far inside the int64 range.
inline std::int64_t snap(double x) {
    double s = x * kSub;
    return std::int64_t(s >= 0 ? s + 0.5 : s - 0.5);
}

// The corner after corner i of n, going round (i + 1 mod n, with no division).
inline std::size_t nextCorner(std::size_t i, std::size_t n) { return i + 1 == n ? 0 : i + 1; }

// Twice the signed area: > 0 counter-clockwise (y up).
double twiceArea(const std::vector<glm::dvec2>& p) {
    double a = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const glm::dvec2& q = p[i];
        const glm::dvec2& r = p[nextCorner(i, p.size())];
        a += q.x * r.y - r.x * q.y;
    }
    return a;
}

std::int64_t twiceAreaSnapped(const std::vector<std::int64_t>& X, const std::vector<std::int64_t>& Y) {
    std::int64_t a = 0;
    for (std::size_t i = 0; i < X.size(); ++i) {
        std::size_t j = nextCorner(i, X.size());
        a += X[i] * Y[j] - X[j] * Y[i];
    }
    return a;
}

// opengl: the integer edge test E(x, y) = dx (Yc - Ya) - dy (Xc - Xa) > 0 inside, or = 0
// on a left or bottom edge, solved for x on the first scan line:
//   left edge (dy < 0):  x >= ceil((|dy| (Xa - 1/2) - dx (Yc - Ya)) / (256 |dy|))
//   right edge (dy > 0): x <  (dx (Yc - Ya) + dy (Xa - 1/2)) / (256 dy)
// Each next line adds 256 to Yc, so the numerator N changes by a constant: kept as
// quotient and remainder, the bound is exact with no division per line.
void setUpSnappedEdge(Edge& e, std::int64_t Xa, std::int64_t Ya, std::int64_t Xb, std::int64_t Yb, int ybott) {
    std::int64_t dx = Xb - Xa, dy = Yb - Ya;
    std::int64_t Yc = ybott * kSub + kHalf;
    e.dx = dx;
    e.Ya = Ya;
    if (dy == 0) {
        e.kind = dx > 0 ? Edge::bottom : dx < 0 ? Edge::top : Edge::point;
        e.bound = BoundStepper{0, 0, 1, 0, 0};  // (not stepped)
        return;
    }
    e.kind = dy < 0 ? Edge::left : Edge::right;
    std::int64_t N, step;
    BoundStepper& b = e.bound;
    if (dy < 0) {
        N = -dy * (Xa - kHalf) - dx * (Yc - Ya);
        step = -dx * kSub;
        b.D = -dy * kSub;
    } else {
        N = dx * (Yc - Ya) + dy * (Xa - kHalf);
        step = dx * kSub;
        b.D = dy * kSub;
    }
    b.quotient = floorDiv(N, b.D);
    b.remainder = N - b.quotient * b.D;
    b.stepQuotient = floorDiv(step, b.D);
    b.stepRemainder = step - b.stepQuotient * b.D;
}

// The notes' geometry of edge i: its lower and upper ends, for f and the lerps.
void setUpEdgeEnds(Edge& e, const PolygonEdges& edges, int i) {
    std::size_t n = edges.p.size();
    int a = i, b = int(nextCorner(std::size_t(i), n));
    glm::dvec2 pa = edges.p[a], pb = edges.p[b];
    e.xa = pa.x;
    e.ya = pa.y;
    e.slope = edges.ownership == Convention::textbook && pb.y != pa.y ? (pb.x - pa.x) / (pb.y - pa.y) : 0.0;
    if (pa.y > pb.y) std::swap(a, b);
    e.lower = edges.corner[a];
    e.upper = edges.corner[b];
    e.ylow = std::min(pa.y, pb.y);
    e.yhigh = std::max(pa.y, pb.y);
}

// opengl: the span from the edges' exact bounds, then one line on. (Written without
// branches that depend on the data: a row of a small triangle costs a few dozen
// instructions.)
SpanEnds openglSpan(PolygonEdges& pe, int width) {
    std::int64_t lo = 0, hi = width - 1;
    std::int64_t Yc = pe.row * kSub + kHalf;
    double yc = pe.row + 0.5;
    ++pe.row;
    // The edges whose y range holds the line are the ones to lerp along (spanningEdge);
    // failing that, the ones that bound the pixels.
    int left = pe.lefts.empty() ? -1 : pe.lefts[0], right = pe.rights.empty() ? -1 : pe.rights[0];
    int leftSpanning = -1, rightSpanning = -1;
    for (int i : pe.lefts) {
        Edge& e = pe.edges[i];
        std::int64_t x = e.bound.ceiling();
        left = x > lo ? i : left;
        lo = x > lo ? x : lo;
        leftSpanning = leftSpanning < 0 && yc >= e.ylow && yc <= e.yhigh ? i : leftSpanning;
        e.bound.step();
    }
    for (int i : pe.rights) {
        Edge& e = pe.edges[i];
        std::int64_t x = e.bound.ceiling() - 1;
        right = x < hi ? i : right;
        hi = x < hi ? x : hi;
        rightSpanning = rightSpanning < 0 && yc >= e.ylow && yc <= e.yhigh ? i : rightSpanning;
        e.bound.step();
    }
    bool empty = left < 0 || right < 0;
    for (int i : pe.flats) {
        const Edge& e = pe.edges[i];
        empty = empty || (e.kind == Edge::bottom ? Yc < e.Ya : Yc >= e.Ya);  // on a bottom edge: in
    }
    if (empty) return SpanEnds{};
    return SpanEnds{int(lo), int(hi), leftSpanning >= 0 ? leftSpanning : left,
                    rightSpanning >= 0 ? rightSpanning : right};
}

// textbook: the crossings of the left and right edges with y = ys + 0.5, then every
// pixel center between them, both ends included.
SpanEnds textbookSpan(PolygonEdges& pe, int width) {
    SpanEnds span;
    double yc = pe.row + 0.5;
    ++pe.row;
    double xl = -std::numeric_limits<double>::infinity(), xr = -xl;
    for (std::size_t i = 0; i < pe.edges.size(); ++i) {
        const Edge& e = pe.edges[i];
        if (e.kind == Edge::point) continue;
        if (e.kind == Edge::bottom || e.kind == Edge::top) {
            if ((e.kind == Edge::bottom && yc < e.ya) || (e.kind == Edge::top && yc > e.ya)) return SpanEnds{};
            continue;
        }
        double x = e.xa + (yc - e.ya) * e.slope;
        if (e.kind == Edge::left && (x > xl || span.leftEdge < 0)) { xl = std::max(xl, x); span.leftEdge = int(i); }
        if (e.kind == Edge::right && (x < xr || span.rightEdge < 0)) { xr = std::min(xr, x); span.rightEdge = int(i); }
    }
    if (span.leftEdge < 0 || span.rightEdge < 0) return SpanEnds{};
    double xleft = std::max(0.0, std::ceil(xl - 0.5));
    double xright = std::min(double(width - 1), std::floor(xr - 0.5));
    if (!(xleft <= xright)) return SpanEnds{};
    span.xleft = int(xleft);
    span.xright = int(xright);
    return span;
}

// The left (or right) edge whose own y range holds the line ys + 0.5: the edge the
// notes lerp along. (The edge that bounds the pixels may be another edge's extension
// when both give the same pixel, and lerping along that would extrapolate.)
int spanningEdge(const PolygonEdges& pe, int ys, Edge::Kind kind, int fallback) {
    double yc = ys + 0.5;
    for (std::size_t i = 0; i < pe.edges.size(); ++i) {
        const Edge& e = pe.edges[i];
        if (e.kind == kind && yc >= e.ylow && yc <= e.yhigh) return int(i);
    }
    return fallback;
}

}  // namespace

void setUpEdges(const RasterPolygon& polygon, Convention ownership, int rowMin, int rowMax,
                PolygonEdges& edges) {
    // The corners, counter-clockwise (reversed if the polygon was given clockwise).
    std::size_t n = polygon.corners.size();
    edges.ownership = ownership;
    edges.corner.resize(n);
    edges.p.resize(n);
    edges.lefts.clear();
    edges.rights.clear();
    edges.flats.clear();
    for (std::size_t i = 0; i < n; ++i) edges.p[i] = glm::dvec2(polygon.corners[i].screen);
    for (std::size_t i = 0; i < n; ++i) edges.corner[i] = int(i);
    edges.ybott = edges.row = 0;
    edges.ytop = -1;
    edges.noArea = true;  // until the area says otherwise
    edges.betweenRows = false;
    if (n < 3) return;
    // A corner at NaN or infinity (only a scene built in code can have one) fills nothing.
    for (const glm::dvec2& q : edges.p)
        if (!std::isfinite(q.x) || !std::isfinite(q.y)) return;

    bool opengl = ownership == Convention::opengl;
    double area = opengl ? 0.0 : twiceArea(edges.p);  // (opengl: the snapped corners' area, below)
    if (opengl) {
        // Snap to the 1/256 grid; the snapped polygon's area decides (zero: nothing drawn).
        edges.X.resize(n);
        edges.Y.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            edges.X[i] = snap(edges.p[i].x);
            edges.Y[i] = snap(edges.p[i].y);
        }
        area = double(twiceAreaSnapped(edges.X, edges.Y));
    }
    if (!(area != 0) || !std::isfinite(area)) return;
    edges.noArea = false;
    if (area < 0) {
        std::reverse(edges.corner.begin(), edges.corner.end());
        std::reverse(edges.p.begin(), edges.p.end());
        std::reverse(edges.X.begin(), edges.X.end());
        std::reverse(edges.Y.begin(), edges.Y.end());
    }

    // ybott and ytop: the first and last rows whose center y + 0.5 can be inside.
    if (opengl) {
        auto [ymin, ymax] = std::minmax_element(edges.Y.begin(), edges.Y.end());
        edges.betweenRows = ceilDiv(*ymin - kHalf, kSub) > floorDiv(*ymax - kHalf, kSub);
        edges.ybott = int(std::max<std::int64_t>(rowMin, ceilDiv(*ymin - kHalf, kSub)));
        edges.ytop = int(std::min<std::int64_t>(rowMax, floorDiv(*ymax - kHalf, kSub)));
    } else {
        auto [ymin, ymax] = std::minmax_element(edges.p.begin(), edges.p.end(),
                                                [](auto a, auto b) { return a.y < b.y; });
        edges.betweenRows = std::ceil(ymin->y - 0.5) > std::floor(ymax->y - 0.5);
        edges.ybott = int(std::max(double(rowMin), std::ceil(ymin->y - 0.5)));
        edges.ytop = int(std::min(double(rowMax), std::floor(ymax->y - 0.5)));
    }
    edges.row = edges.ybott;

    // Each edge, ready for the scan lines.
    edges.edges.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        // (Every field is set below, each convention's own: the edge is not zeroed first.)
        Edge& e = edges.edges[i];
        std::size_t j = nextCorner(i, n);
        setUpEdgeEnds(e, edges, int(i));
        if (opengl) {
            setUpSnappedEdge(e, edges.X[i], edges.Y[i], edges.X[j], edges.Y[j], edges.ybott);
        } else {
            double dy = edges.p[j].y - edges.p[i].y, dx = edges.p[j].x - edges.p[i].x;
            e.dx = e.Ya = 0;  // (opengl's only)
            e.bound = BoundStepper{0, 0, 1, 0, 0};
            e.kind = dy < 0 ? Edge::left : dy > 0 ? Edge::right : dx > 0 ? Edge::bottom : dx < 0 ? Edge::top : Edge::point;
        }
        if (e.kind == Edge::left) edges.lefts.push_back(int(i));
        if (e.kind == Edge::right) edges.rights.push_back(int(i));
        if (e.kind == Edge::bottom || e.kind == Edge::top) edges.flats.push_back(int(i));
    }
}

bool rowBounds(const PolygonEdges& edges, RowBounds& b, bool withEdges) {
    if (edges.ownership != Convention::opengl || edges.noArea || edges.lefts.empty() || edges.rights.empty() ||
        edges.lefts.size() > 2 || edges.rights.size() > 2)
        return false;
    b.lefts = int(edges.lefts.size());
    b.rights = int(edges.rights.size());
    for (int i = 0; i < b.lefts; ++i) b.left[i] = edges.edges[std::size_t(edges.lefts[std::size_t(i)])].bound;
    for (int i = 0; i < b.rights; ++i) b.right[i] = edges.edges[std::size_t(edges.rights[std::size_t(i)])].bound;
    if (withEdges) {
        for (int i = 0; i < b.lefts; ++i) {
            const int k = edges.lefts[std::size_t(i)];
            const Edge& e = edges.edges[std::size_t(k)];
            b.leftEdge[i] = k, b.leftLow[i] = e.ylow, b.leftHigh[i] = e.yhigh;
        }
        for (int i = 0; i < b.rights; ++i) {
            const int k = edges.rights[std::size_t(i)];
            const Edge& e = edges.edges[std::size_t(k)];
            b.rightEdge[i] = k, b.rightLow[i] = e.ylow, b.rightHigh[i] = e.yhigh;
        }
    }
    // findSpan leaves a line with Yc < Ya of a bottom edge, or Yc >= Ya of a top edge
    // (Yc = 256 ys + 128): the lines before ceil((Ya - 128) / 256), and from it on.
    std::int64_t first = edges.ybott, last = edges.ytop;
    for (int i : edges.flats) {
        const Edge& e = edges.edges[std::size_t(i)];
        std::int64_t from = ceilDiv(e.Ya - kHalf, kSub);
        if (e.kind == Edge::bottom) first = std::max(first, from);
        else last = std::min(last, from - 1);
    }
    b.firstRow = int(std::max<std::int64_t>(first, edges.ybott));
    b.lastRow = int(std::min<std::int64_t>(last, edges.ytop));
    return true;
}

SpanEnds findSpan(PolygonEdges& edges, int width) {
    if (edges.ownership == Convention::opengl) return openglSpan(edges, width);
    int ys = edges.row;
    SpanEnds span = textbookSpan(edges, width);
    if (span.xleft > span.xright) return span;
    span.leftEdge = spanningEdge(edges, ys, Edge::left, span.leftEdge);
    span.rightEdge = spanningEdge(edges, ys, Edge::right, span.rightEdge);
    return span;
}

}  // namespace rs
