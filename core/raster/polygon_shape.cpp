// core/raster/polygon_shape.cpp: the turns of a polygon's corners, and its area.
#include "core/raster/polygon_shape.h"

#include <cmath>

namespace rs {

PolygonShape shapeOf(std::span<const glm::vec2> corners) {
    std::size_t n = corners.size();
    if (n < 3) return PolygonShape::degenerate;
    double area = 0;
    for (std::size_t i = 0; i < n; ++i) {
        glm::dvec2 a(corners[i]), b(corners[(i + 1) % n]);
        if (!std::isfinite(a.x) || !std::isfinite(a.y)) return PolygonShape::degenerate;
        area += a.x * b.y - b.x * a.y;
    }
    if (std::abs(area) < 1e-9) return PolygonShape::degenerate;
    // Convex: every turn (cross product of two edges in turn) has the area's sign, and
    // the edge directions go around once (a star turns the same way but twice).
    double turned = 0;
    for (std::size_t i = 0; i < n; ++i) {
        glm::dvec2 a(corners[i]), b(corners[(i + 1) % n]), c(corners[(i + 2) % n]);
        glm::dvec2 e1 = b - a, e2 = c - b;
        if (glm::length(e1) == 0 || glm::length(e2) == 0) continue;  // a repeated corner turns nothing
        double cross = e1.x * e2.y - e1.y * e2.x;
        if (cross * area < -1e-12 * glm::length(e1) * glm::length(e2)) return PolygonShape::notConvex;
        turned += std::atan2(cross, e1.x * e2.x + e1.y * e2.y);
    }
    return std::abs(std::abs(turned) - 2 * M_PI) < 1e-3 ? PolygonShape::convex : PolygonShape::notConvex;
}

int crossings(std::span<const glm::vec2> corners, int ys) {
    double y = ys + 0.5;
    int count = 0;
    for (std::size_t i = 0; i < corners.size(); ++i) {
        double a = corners[i].y, b = corners[(i + 1) % corners.size()].y;
        if ((a <= y) != (b <= y)) ++count;  // half-open: a corner on the line counts once
    }
    return count;
}

}  // namespace rs
