// core/raster/polygon_shape.cpp: the turns of a polygon's corners, and its area.
#include "core/raster/polygon_shape.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace rs {

PolygonShape shapeOf(std::span<const glm::vec2> given) {
    // Repeated corners in a row are one corner (they turn nothing).
    std::vector<glm::dvec2> corners;
    for (glm::vec2 c : given) {
        if (!std::isfinite(c.x) || !std::isfinite(c.y)) return PolygonShape::degenerate;
        if (corners.empty() || glm::dvec2(c) != corners.back()) corners.push_back(glm::dvec2(c));
    }
    while (corners.size() > 1 && corners.front() == corners.back()) corners.pop_back();
    std::size_t n = corners.size();
    if (n < 3) return PolygonShape::degenerate;
    // No area at all: every corner on the line through the first two.
    double extent = 0, off = 0;
    for (std::size_t i = 1; i < n; ++i) extent = std::max(extent, glm::length(corners[i] - corners[0]));
    glm::dvec2 d = corners[1] - corners[0];
    for (std::size_t i = 2; i < n; ++i) {
        glm::dvec2 e = corners[i] - corners[0];
        off = std::max(off, std::abs(d.x * e.y - d.y * e.x) / std::max(glm::length(d), 1e-300));
    }
    if (off <= 1e-9 * std::max(extent, 1.0)) return PolygonShape::degenerate;
    // Convex: every turn (the cross product of two edges in turn) the same way, and the
    // edge directions once around (a star turns the same way, but twice).
    double turned = 0;
    int sign = 0;
    for (std::size_t i = 0; i < n; ++i) {
        glm::dvec2 e1 = corners[(i + 1) % n] - corners[i], e2 = corners[(i + 2) % n] - corners[(i + 1) % n];
        double cross = e1.x * e2.y - e1.y * e2.x;
        if (std::abs(cross) > 1e-12 * glm::length(e1) * glm::length(e2)) {
            int s = cross > 0 ? 1 : -1;
            if (sign != 0 && s != sign) return PolygonShape::notConvex;
            sign = s;
        }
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
