// core/raster/scan_line.cpp: a scan line's record, whole or packed as a timeline keeps it.
#include "core/raster/scan_line.h"

#include <array>
#include <cstring>
#include <utility>

namespace rs::tiler {

namespace {

// A scan line record's head (written in place: the sink's slot for it, r).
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
        for (; i + 2 <= n; i += 2, to += 2 * sizeof(float)) {
            const std::array<float, 2> two{float(a[i] * w), float(a[i + 1] * w)};
            std::memcpy(to, two.data(), sizeof two);
        }
        if (i < n) {
            const float one = float(a[i] * w);
            std::memcpy(to, &one, sizeof one);
            to += sizeof one;
        }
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

void scanlineRecord(int ys, const Span& span, const EdgePoint& left, const EdgePoint& right, const ValueLayout& layout,
                    ScanlineRecord& r) {
    scanlineHead(ys, span, left, right, layout, r);
    std::array<std::byte, kMaxScanlineNumberBytes> numbers;
    packNumbers(span, left, right, layout.count, numbers.data());
    unpackScanlineNumbers(numbers.data(), r);
}

}  // namespace rs::tiler
