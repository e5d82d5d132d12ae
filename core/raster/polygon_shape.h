// core/raster/polygon_shape.h: whether a polygon is one the notes' tiler can fill.
//
// Topic 2's tiler finds, on each scan line, one left and one right edge: that holds for a
// convex polygon only. Core fills a polygon as the pixels right of every left edge and
// left of every right edge (edges.h), which for a polygon with a dent is less than the
// polygon: the part past the dent is missing. The app says which case an edited polygon
// is, and shows what breaks.
#pragma once

#include <span>

#include <glm/glm.hpp>

namespace rs {

enum class PolygonShape {
    convex,      // every turn the same way, once around: filled exactly
    notConvex,   // a dent, or edges that cross: filled as the intersection of its edges' sides
    degenerate,  // fewer than 3 corners, a corner not finite, or no area
};

PolygonShape shapeOf(std::span<const glm::vec2> corners);

// How many edges the center line of row ys (y = ys + 0.5) crosses: 2 for a convex
// polygon's row, 4 or more where a non-convex one needs more than one span.
int crossings(std::span<const glm::vec2> corners, int ys);

}  // namespace rs
