// core/pipeline/clip.cpp: Sutherland-Hodgman, one plane at a time.
#include "core/pipeline/clip.h"

namespace rs {

std::vector<ClipPlane> viewVolumePlanes(float gx, float gy) {
    return {
        {0, 0, 1, 1},    // near: z + w >= 0
        {0, 0, -1, 1},   // far: w - z >= 0
        {1, 0, 0, gx},   // guard band, left: x + gx w >= 0
        {-1, 0, 0, gx},  // right
        {0, 1, 0, gy},   // bottom
        {0, -1, 0, gy},  // top
    };
}

namespace {

ClipVertex lerpVertex(const ClipVertex& a, const ClipVertex& b, float t, const ValueLayout& layout) {
    ClipVertex r;
    r.clip = a.clip + (b.clip - a.clip) * t;
    r.values = lerp(a.values, b.values, t, layout);
    return r;
}

// One plane: walk the edges, keep the corners inside, add a corner where an edge crosses.
bool clipByPlane(const std::vector<ClipVertex>& in, ClipPlane plane, const ValueLayout& layout,
                 std::vector<ClipVertex>& out) {
    out.clear();
    bool cut = false;
    for (std::size_t i = 0; i < in.size(); ++i) {
        const ClipVertex& a = in[i];
        const ClipVertex& b = in[(i + 1) % in.size()];
        float da = glm::dot(plane, a.clip), db = glm::dot(plane, b.clip);
        if (da >= 0) out.push_back(a);
        if ((da >= 0) != (db >= 0)) {
            // The crossing, always computed from the inside corner, so that a shared
            // edge cut in two polygons gets the same new corner.
            out.push_back(da >= 0 ? lerpVertex(a, b, da / (da - db), layout) : lerpVertex(b, a, db / (db - da), layout));
            cut = true;
        }
        if (da < 0) cut = true;
    }
    return cut;
}

}  // namespace

bool clipPolygon(std::vector<ClipVertex>& polygon, const std::vector<ClipPlane>& planes,
                 const ValueLayout& layout, std::vector<ClipVertex>& scratch) {
    // Most polygons are wholly inside: nothing to cut.
    bool inside = true;
    for (const ClipVertex& v : polygon) inside &= insideAll(v, planes);
    if (inside) return false;

    bool cut = false;
    for (const ClipPlane& plane : planes) {
        if (polygon.empty()) break;
        cut |= clipByPlane(polygon, plane, layout, scratch);
        polygon.swap(scratch);
    }
    if (polygon.size() < 3) polygon.clear();
    return cut;
}

}  // namespace rs
