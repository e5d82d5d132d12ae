// core/raster/depth_plane.h: a triangle's depth set up as llvmpipe sets it up, for the
// shadow buffer's light pass.
//
// Mesa's llvmpipe (the OpenGL the oracle runs) finds a triangle's depth at a pixel from a
// plane through its corners worked out in float. One corner is the origin of the
// differences: the first, or the second when the triangle winds clockwise (it then swaps
// its first two corners). The plane is kept as its value at pixel (0, 0) and its steps per
// pixel, so a pixel's depth is z0 + dzdx x + dzdy y at its integer (x, y), each product
// added with one rounding (a fused multiply-add). glPolygonOffset's push is added per pixel,
// then the depth is clamped to 0..1 and rounded to the nearest of 2^24 - 1 steps.
//
// Every step rounds to float, so these depths stray from the exact plane by a unit or two
// of the 24-bit buffer, as OpenGL's do; the light pass takes them so that d[i][j] is
// OpenGL's to within a unit (tests/shadow_oracle_test.cpp). The eye pass keeps the exact
// planes (tiler.h), whose depths only decide which face is in front.
#pragma once

#include <cstdint>

#include "core/raster/raster_polygon.h"

namespace rs {

struct DepthPlane {
    bool valid = false;  // false: not a triangle with area (the tiler keeps its own planes)
    float z0 = 0, dzdx = 0, dzdy = 0;  // depth at pixel (x, y) = z0 + dzdx x + dzdy y
    float offset = 0;    // glPolygonOffset(factor, 0): factor times max(|dz/dx|, |dz/dy|)
};

// The plane of a triangle's corners (window coordinates, y up), pushed back by
// slopeFactor times its largest depth slope.
DepthPlane depthPlane(const RasterPolygon& triangle, float slopeFactor);

}  // namespace rs
