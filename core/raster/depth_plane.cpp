// core/raster/depth_plane.cpp: llvmpipe's float set-up of a triangle's depth plane.
#include "core/raster/depth_plane.h"

#include <cmath>

namespace rs {

namespace {

// Snapped to the 1/256 grid llvmpipe's edges use (the winding is decided there).
std::int64_t snapped(float v) { return std::llround(double(v - 0.5f) * 256.0); }

}  // namespace

DepthPlane depthPlane(const RasterPolygon& triangle, float slopeFactor) {
    DepthPlane plane;
    if (triangle.corners.size() != 3) return plane;
    const RasterVertex* v[3] = {&triangle.corners[0], &triangle.corners[1], &triangle.corners[2]};
    // The winding, from the snapped corners: clockwise swaps the first two.
    std::int64_t X[3], Y[3];
    for (int i = 0; i < 3; ++i) X[i] = snapped(v[i]->screen.x), Y[i] = snapped(v[i]->screen.y);
    std::int64_t area = (X[0] - X[1]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[0] - Y[1]);
    if (area == 0) return plane;
    if (area < 0) std::swap(v[0], v[1]);
    // Differences from corner 0, and one over the (float) area.
    float x0 = v[0]->screen.x, y0 = v[0]->screen.y, z0 = v[0]->depth;
    float dx01 = x0 - v[1]->screen.x, dy01 = y0 - v[1]->screen.y, dz01 = z0 - v[1]->depth;
    float dx20 = v[2]->screen.x - x0, dy20 = v[2]->screen.y - y0, dz20 = v[2]->depth - z0;
    float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
    if (!std::isfinite(ooa)) return plane;
    // glPolygonOffset's slope: the cross product's x and y over the area.
    float dzdx = std::abs((dz20 * dy01 - dy20 * dz01) * ooa);
    float dzdy = std::abs((dx20 * dz01 - dz20 * dx01) * ooa);
    plane.offset = 0.0f + (dzdx > dzdy || std::isnan(dzdx) ? dzdx : dzdy) * slopeFactor;
    // The plane's steps, and its value at pixel (0, 0), whose center is at (0.5, 0.5).
    float dy20ooa = dy20 * ooa, dy01ooa = dy01 * ooa, dx20ooa = dx20 * ooa, dx01ooa = dx01 * ooa;
    float da01 = z0 - v[1]->depth, da20 = v[2]->depth - z0;
    plane.dzdx = da01 * dy20ooa - da20 * dy01ooa;
    plane.dzdy = da20 * dx01ooa - da01 * dx20ooa;
    plane.z0 = z0 - (plane.dzdx * (x0 - 0.5f) + plane.dzdy * (y0 - 0.5f));
    plane.valid = std::isfinite(plane.z0) && std::isfinite(plane.dzdx) && std::isfinite(plane.dzdy) &&
                  std::isfinite(plane.offset);
    return plane;
}

}  // namespace rs
