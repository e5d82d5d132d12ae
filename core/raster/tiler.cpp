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


void scanlineHead(int ys, const Span& span, const EdgePoint& left, const EdgePoint& right, const ValueLayout& layout,
                  ScanlineHead& r) {
    r.ys = ys;
    r.xleft = span.ends.xleft;
    r.xright = span.ends.xright;
    r.xl = float(left.x);
    r.xr = float(right.x);
    r.leftEdge = span.ends.leftEdge;
    r.rightEdge = span.ends.rightEdge;
    r.leftLower = left.crossing.lower;
    r.leftUpper = left.crossing.upper;
    r.rightLower = right.crossing.lower;
    r.rightUpper = right.crossing.upper;
    r.fleft = float(left.crossing.f);
    r.fright = float(right.crossing.f);
    // colorleft and colorright: the color's numbers where the line crosses the edges,
    // divided by their q as divided() divides them (values.h), in locals first (a record's
    // fields are only written).
    glm::vec3 colorleft(0), colorright(0);
    if (const int o = layout.offset[int(Slot::color)]; o >= 0) {
        const double wl = 1.0 / left.value.q, wr = 1.0 / right.value.q;
        for (int c = 0; c < 3; ++c) {
            colorleft[c] = float(left.value.a[std::size_t(o + c)] * wl);
            colorright[c] = float(right.value.a[std::size_t(o + c)] * wr);
        }
    }
    r.colorleft = colorleft;
    r.colorright = colorright;
    r.colorinc = span.ends.xright > span.ends.xleft
                     ? (colorright - colorleft) / float(span.ends.xright - span.ends.xleft)
                     : glm::vec3(0);
    r.qleft = float(left.value.q);
    r.qright = float(right.value.q);
    r.q0 = span.kernel.q;
    r.qinc = span.kernel.qInc;
    r.cq0 = {span.kernel.c[0], span.kernel.c[1], span.kernel.c[2]};
    r.cqinc = {span.kernel.cInc[0], span.kernel.cInc[1], span.kernel.cInc[2]};
    r.g0 = float(span.g);
    r.ginc = float(span.dg);
    r.layout = layout;
}

void packScanlineNumbers(const Span& span, const EdgePoint& left, const EdgePoint& right, const ValueLayout& layout,
                         std::byte* to) {
    const int n = layout.count;
    for (const Values* v : {&span.start, &span.inc}) {
        to = put(to, v->z);
        to = put(to, v->q);
        for (int i = 0; i < n; ++i) to = put(to, v->a[std::size_t(i)]);
    }
    // left and right divided by their q, as divided() divides them (values.h)
    for (const EdgePoint* e : {&left, &right}) {
        const double w = 1.0 / e->value.q;
        for (int i = 0; i < n; ++i) to = put(to, float(e->value.a[std::size_t(i)] * w));
    }
}

void scanlineRecord(int ys, const Span& span, const EdgePoint& left, const EdgePoint& right, const ValueLayout& layout,
                    ScanlineRecord& r) {
    scanlineHead(ys, span, left, right, layout, r);
    std::array<std::byte, kMaxScanlineNumberBytes> numbers;
    packScanlineNumbers(span, left, right, layout, numbers.data());
    unpackScanlineNumbers(numbers.data(), r);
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
