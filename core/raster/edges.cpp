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

// ceil(a / b) for b > 0, as fast as a double division, still exact: the double quotient
// (|a| < 2^52), truncated, is at most one or two away, and integer tests correct it.
std::int64_t ceilDivPositive(std::int64_t a, std::int64_t b) {
    constexpr std::int64_t kExact = std::int64_t(1) << 52;
    if (a >= kExact || a <= -kExact) return ceilDiv(a, b);  // huge polygons: the slow exact way
    std::int64_t q = std::int64_t(double(a) / double(b));  // truncated: ceil, or one below
    while (q * b < a) ++q;
    while ((q - 1) * b >= a) --q;
    return q;
}

// Twice the signed area: > 0 counter-clockwise (y up).
template <class P>
double twiceArea(const std::vector<P>& p) {
    double a = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const P& q = p[i];
        const P& r = p[(i + 1) % p.size()];
        a += double(q.x) * double(r.y) - double(r.x) * double(q.y);
    }
    return a;
}

std::int64_t twiceAreaSnapped(const std::vector<std::int64_t>& X, const std::vector<std::int64_t>& Y) {
    std::int64_t a = 0;
    for (std::size_t i = 0; i < X.size(); ++i) {
        std::size_t j = (i + 1) % X.size();
        a += X[i] * Y[j] - X[j] * Y[i];
    }
    return a;
}

// opengl: the span from the integer edge tests E(x, y) > 0, or E = 0 on a left or bottom edge.
SpanEnds openglSpan(const PolygonEdges& e, int ys, int width) {
    SpanEnds span;
    std::int64_t lo = 0, hi = width - 1;
    std::int64_t Yc = ys * kSub + kHalf;
    std::size_t n = e.X.size();
    for (std::size_t i = 0; i < n; ++i) {
        std::size_t j = (i + 1) % n;
        std::int64_t dx = e.X[j] - e.X[i], dy = e.Y[j] - e.Y[i];
        std::int64_t along = dx * (Yc - e.Y[i]);  // the part of E that does not depend on x
        if (dy == 0) {
            // A bottom edge (dx > 0) keeps the line on it; a top edge (dx < 0) does not.
            if (dx != 0 && !(along > 0 || (along == 0 && dx > 0))) return SpanEnds{};
        } else if (dy < 0) {
            // Left edge: x >= ceil((|dy| (Xa - 1/2) - dx (Yc - Ya)) / (256 |dy|)).
            std::int64_t x = ceilDivPositive(-dy * (e.X[i] - kHalf) - along, -dy * kSub);
            if (x > lo || span.leftEdge < 0) span.leftEdge = int(i);
            lo = std::max(lo, x);
        } else {
            // Right edge: 256 dy x < dx (Yc - Ya) + dy (Xa - 1/2), strictly.
            std::int64_t x = ceilDivPositive(along + dy * (e.X[i] - kHalf), dy * kSub) - 1;
            if (x < hi || span.rightEdge < 0) span.rightEdge = int(i);
            hi = std::min(hi, x);
        }
    }
    span.xleft = int(lo);
    span.xright = int(hi);
    return span;
}

// textbook: the crossings of the left and right edges with y = ys + 0.5, then every
// pixel center between them, both ends included.
SpanEnds textbookSpan(const PolygonEdges& e, int ys, int width) {
    SpanEnds span;
    double yc = ys + 0.5;
    double xl = -std::numeric_limits<double>::infinity(), xr = -xl;
    std::size_t n = e.p.size();
    for (std::size_t i = 0; i < n; ++i) {
        glm::dvec2 a = e.p[i], b = e.p[(i + 1) % n];
        double dx = b.x - a.x, dy = b.y - a.y;
        if (dy == 0) {
            if ((dx > 0 && yc < a.y) || (dx < 0 && yc > a.y)) return SpanEnds{};
            continue;
        }
        double x = a.x + (yc - a.y) * dx / dy;
        if (dy < 0 && (x > xl || span.leftEdge < 0)) { xl = std::max(xl, x); span.leftEdge = int(i); }
        if (dy > 0 && (x < xr || span.rightEdge < 0)) { xr = std::min(xr, x); span.rightEdge = int(i); }
    }
    if (span.leftEdge < 0 || span.rightEdge < 0) return SpanEnds{};
    double xleft = std::max(0.0, std::ceil(xl - 0.5));
    double xright = std::min(double(width - 1), std::floor(xr - 0.5));
    if (!(xleft <= xright)) return SpanEnds{};
    span.xleft = int(xleft);
    span.xright = int(xright);
    return span;
}

}  // namespace

void setUpEdges(const RasterPolygon& polygon, Convention ownership, int width, int height,
                PolygonEdges& edges) {
    // The corners, counter-clockwise (reversed if the polygon was given clockwise).
    std::size_t n = polygon.corners.size();
    edges.ownership = ownership;
    edges.corner.resize(n);
    edges.p.resize(n);
    for (std::size_t i = 0; i < n; ++i) edges.p[i] = glm::dvec2(polygon.corners[i].screen);
    for (std::size_t i = 0; i < n; ++i) edges.corner[i] = int(i);
    edges.ybott = 0;
    edges.ytop = -1;
    if (n < 3) return;

    double area = twiceArea(edges.p);
    if (ownership == Convention::opengl) {
        // Snap to the 1/256 grid; the snapped polygon's area decides (zero: nothing drawn).
        edges.X.resize(n);
        edges.Y.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            edges.X[i] = std::llround(edges.p[i].x * kSub);
            edges.Y[i] = std::llround(edges.p[i].y * kSub);
        }
        std::int64_t snapped = twiceAreaSnapped(edges.X, edges.Y);
        if (snapped == 0) return;
        area = double(snapped);
    }
    if (!(area != 0) || !std::isfinite(area)) return;
    if (area < 0) {
        std::reverse(edges.corner.begin(), edges.corner.end());
        std::reverse(edges.p.begin(), edges.p.end());
        std::reverse(edges.X.begin(), edges.X.end());
        std::reverse(edges.Y.begin(), edges.Y.end());
    }

    // ybott and ytop: the first and last rows whose center y + 0.5 can be inside.
    if (ownership == Convention::opengl) {
        auto [ymin, ymax] = std::minmax_element(edges.Y.begin(), edges.Y.end());
        edges.ybott = int(std::max<std::int64_t>(0, ceilDiv(*ymin - kHalf, kSub)));
        edges.ytop = int(std::min<std::int64_t>(height - 1, floorDiv(*ymax - kHalf, kSub)));
    } else {
        auto [ymin, ymax] = std::minmax_element(edges.p.begin(), edges.p.end(),
                                                [](auto a, auto b) { return a.y < b.y; });
        edges.ybott = int(std::max(0.0, std::ceil(ymin->y - 0.5)));
        edges.ytop = int(std::min(double(height - 1), std::floor(ymax->y - 0.5)));
    }
    (void)width;
}

// The left (or right) edge whose own y range holds the line ys + 0.5: the edge the
// notes lerp along. (The edge that bounds the pixels may be another edge's extension
// when both give the same pixel, and lerping along that would extrapolate.)
int spanningEdge(const PolygonEdges& e, int ys, bool left, int fallback) {
    double yc = ys + 0.5;
    std::size_t n = e.p.size();
    for (std::size_t i = 0; i < n; ++i) {
        glm::dvec2 a = e.p[i], b = e.p[(i + 1) % n];
        bool down = b.y < a.y, up = b.y > a.y;
        if ((left ? down : up) && yc >= std::min(a.y, b.y) && yc <= std::max(a.y, b.y)) return int(i);
    }
    return fallback;
}

SpanEnds findSpan(const PolygonEdges& edges, int ys, int width) {
    SpanEnds span = edges.ownership == Convention::opengl ? openglSpan(edges, ys, width)
                                                          : textbookSpan(edges, ys, width);
    if (span.xleft > span.xright) return span;
    span.leftEdge = spanningEdge(edges, ys, true, span.leftEdge);
    span.rightEdge = spanningEdge(edges, ys, false, span.rightEdge);
    return span;
}

EdgeCrossing crossEdge(const PolygonEdges& edges, int i, int ys) {
    std::size_t n = edges.p.size();
    int a = i, b = int((i + 1) % n);
    if (edges.p[a].y > edges.p[b].y) std::swap(a, b);
    EdgeCrossing c;
    c.lower = edges.corner[a];
    c.upper = edges.corner[b];
    double height = edges.p[b].y - edges.p[a].y;
    c.f = height > 0 ? std::clamp((ys + 0.5 - edges.p[a].y) / height, 0.0, 1.0) : 0.0;
    return c;
}

}  // namespace rs
