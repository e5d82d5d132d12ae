// core/pipeline/clip.h: cutting a convex polygon by planes in clip space (Sutherland-Hodgman).
//
// After the projection, a point (x, y, z, w) is in the view volume when -w <= x, y, z <= w.
// A polygon that crosses the near plane must be cut there before the divide by w: a
// corner behind the eye has w <= 0, and dividing by it would fold the polygon through
// infinity. Like llvmpipe, the sides of the view volume are not cut at the image's edge
// but at a guard band far outside it (the tiler skips pixels off the image), so the
// edges keep the corners they were given.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "core/math/values.h"

namespace rs {

// A corner on its way through the clipper: its clip-space position and the values it
// carries (values.h), lerped with it when an edge is cut.
struct ClipVertex {
    glm::vec4 clip{0, 0, 0, 1};
    Values values;
    int faceCorner = -1;  // which corner of the face (0-based); -1: made where an edge was cut
    // A vertex's own corner (w > 0): its window coordinates as the vertex stage found them
    // (toWindow of the same clip position and view), so a face need not divide again.
    glm::vec3 window{0};
    bool windowed = false;
};

// A plane as a . p >= 0 for the points kept.
using ClipPlane = glm::vec4;

// The near and far planes, and the guard band: |x| <= gx w, |y| <= gy w.
std::vector<ClipPlane> viewVolumePlanes(float gx, float gy);

// Whether a corner is inside (on the kept side of) every plane.
inline bool insideAll(const ClipVertex& v, const std::vector<ClipPlane>& planes) {
    bool inside = true;
    for (const ClipPlane& plane : planes) inside &= glm::dot(plane, v.clip) >= 0;  // (no branch per test)
    return inside;
}

// Cuts polygon (in place) by each plane in turn; true if any plane cut it. A polygon
// wholly outside comes back empty. scratch is reused between calls.
bool clipPolygon(std::vector<ClipVertex>& polygon, const std::vector<ClipPlane>& planes,
                 const ValueLayout& layout, std::vector<ClipVertex>& scratch);

}  // namespace rs
