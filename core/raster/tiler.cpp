// core/raster/tiler.cpp: the records the tiler reports: a polygon's before its loops, a
// scan line's, and what the fragment step knew at a pixel.
#include "core/raster/tiler.h"

#include <cstring>

namespace rs::tiler {

PolygonRecord polygonRecord(const RasterPolygon& polygon, const PolygonEdges& edges, const TilerSettings& s) {
    PolygonRecord r;
    r.object = polygon.object;
    r.face = polygon.face;
    r.part = polygon.part;
    r.ybott = edges.ybott;
    r.ytop = edges.ytop;
    r.cornerCount = int(polygon.corners.size());
    for (int i = 0; i < std::min(r.cornerCount, kMaxRecordedCorners); ++i) {
        const RasterVertex& v = polygon.corners[i];
        r.corners[i] = CornerRecord{v.screen, v.depth, glm::vec3(v.values.vec3(s.layout, Slot::color)),
                                    glm::vec3(v.values.vec3(s.layout, Slot::normal)), v.invW, v.faceCorner,
                                    glm::vec2(v.values.vec2(s.layout, Slot::texcoord)),
                                    glm::vec3(v.values.vec3(s.layout, Slot::specular))};
    }
    r.flatColor = polygon.flatColor;
    r.flatCorner = polygon.flatCorner;
    r.flatSpecular = polygon.flatSpecular;
    r.splitSpecular = polygon.splitSpecular;
    r.shadowOf = polygon.shadowOf;
    r.shadowTested = s.shadowBuffer != nullptr;
    r.depthOnly = !s.writeColor;
    r.flatAmbient = polygon.flatAmbient;
    r.clipped = polygon.clipped;
    r.perspective = s.perspective;
    r.textured = polygon.texture.texture >= 0 && s.layout.has(Slot::texcoord);
    r.stepping = s.stepping;
    r.correctEvery = s.correctEvery;
    r.depthTest = s.depthTest;
    r.lit = s.lit;
    r.noArea = edges.noArea;
    r.betweenRows = edges.betweenRows;
    return r;
}

std::byte* packValuesOfOtherLayout(const TilerSettings& s, const FragmentIn& in, std::byte* to) {
    SlotValues v;
    for (int slot = 0; slot < kSlotCount; ++slot) {
        int from = s.layout.offset[std::size_t(slot)], at = s.recordLayout.offset[std::size_t(slot)];
        if (from < 0 || at < 0) continue;
        for (int i = 0; i < kSlots[slot].size; ++i) v.a[std::size_t(at + i)] = float(in.values.a[std::size_t(from + i)]);
    }
    std::memcpy(to, v.a.data(), std::size_t(s.recordLayout.count) * sizeof(float));
    return to + std::size_t(s.recordLayout.count) * sizeof(float);
}

// The shadow part as FragmentRecord lays it out: its fields set in a record, then copied.
std::byte* putShadow(const TilerSettings& s, const FragmentIn& in, const FragmentShadow& look, std::byte* to) {
    FragmentRecord f;
    f.shadow = look.tested ? std::uint8_t(kShadowTested | (look.inside ? kShadowInside : 0) | (look.shadowed ? kShadowed : 0)) : 0;
    f.i = std::int16_t(look.tested ? look.i : 0);
    f.j = std::int16_t(look.tested ? look.j : 0);
    f.lightWorld = glm::vec3(0);
    f.D = look.tested ? look.D : 0.0;
    f.d = look.tested ? look.d : 1.0;
    if (look.tested) {
        glm::dvec4 world = s.lightClipToWorld * in.dvec4(Slot::lightClip);
        if (world.w != 0 && std::isfinite(world.w)) {
            f.lightWorld = glm::vec3(glm::dvec3(world) / world.w);
            f.shadow |= kShadowLocated;
        }
    }
    const FragmentPart& part = kFragmentParts[2];
    std::memcpy(to, reinterpret_cast<const std::byte*>(&f) + part.begin, part.end - part.begin);
    return to + (part.end - part.begin);
}

}  // namespace rs::tiler
