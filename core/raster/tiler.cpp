// core/raster/tiler.cpp: the records the tiler reports: a polygon's before its loops, a
// scan line's, and what the fragment step knew at a pixel.
#include "core/raster/tiler.h"

#include <cstddef>
#include <cstring>
#include <utility>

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
    r.qleft = float(left.value.q);
    r.qright = float(right.value.q);
    r.g0 = float(span.g);
    r.ginc = float(span.dg);
    r.layout = layout;
}

namespace {

// The value set packed (record/records.h), count the layout's numbers (values.h, Fixed).
template <class Count>
[[gnu::always_inline]] inline void packNumbers(const Span& span, const EdgePoint& left, const EdgePoint& right,
                                               Count count, std::byte* to) {
    const int n = count;
    // start's and inc's z, q and numbers, one after the other in a Values, 16 bytes at a time
    static_assert(offsetof(Values, q) == sizeof(double) && offsetof(Values, a) == 2 * sizeof(double));
    const std::size_t bytes = (2 + std::size_t(n)) * sizeof(double);
    for (const Values* v : {&span.start, &span.inc}) {
        const auto* from = reinterpret_cast<const std::byte*>(v);
        std::size_t b = 0;
#pragma GCC unroll 16
        for (; b + 16 <= bytes; b += 16) std::memcpy(to + b, from + b, 16);
        if (b < bytes) std::memcpy(to + b, from + b, 8);
        to += bytes;
    }
    // left and right divided by their q, as divided() divides them (values.h), two at a time
    for (const EdgePoint* e : {&left, &right}) {
        const double w = e->w;
        const double* a = e->value.a.data();
        int i = 0;
#pragma GCC unroll 16
        for (; i + 2 <= n; i += 2) to = put(to, std::array<float, 2>{float(a[i] * w), float(a[i + 1] * w)});
        if (i < n) to = put(to, float(a[i] * w));
    }
}

template <int N>
void packedLine(const LineSetUp& l, int ys, const DepthPlane& zPlane, Span& span, EdgePoint& left, EdgePoint& right,
                ScanlineHead& head, std::byte* numbers) {
    lineAlongEdges(l, ys, Fixed<N>{}, span, left, right);
    if (zPlane.valid) usePlaneDepth(span, zPlane, ys);
    scanlineHead(ys, span, left, right, l.layout, head);
    packNumbers(span, left, right, Fixed<N>{}, numbers);
}

template <int... N>
constexpr std::array<PackedLine, sizeof...(N)> packedLines(std::integer_sequence<int, N...>) {
    return {&packedLine<N>...};
}
constexpr auto kPackedLines = packedLines(std::make_integer_sequence<int, kMaxSlotNumbers + 1>{});

}  // namespace

PackedLine packedLineFor(const ValueLayout& layout) { return kPackedLines[std::size_t(layout.count)]; }

void packScanlineNumbers(const Span& span, const EdgePoint& left, const EdgePoint& right, const ValueLayout& layout,
                         std::byte* to) {
    packNumbers(span, left, right, layout.count, to);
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
