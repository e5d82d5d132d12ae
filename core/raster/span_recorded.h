// core/raster/span_recorded.h: the notes' loop of a recording, a run of pixels at a time.
//
// A recording keeps a record of every pixel (record/records.h): where it is, what it held
// and holds, its depth and what the depth buffer held, and, in a stage that keeps them,
// what the fragment step knew (the pixel's values, the shaded color, the texture read, the
// texel). The notes' loop (fillSpanStepped, tiler.h) finds each pixel's numbers as
// c = colorleft + k colorinc and fragment(), one pixel after the other, and writes its
// records. For the faces the fast path's eight-at-a-time fills know (span_kernel.h,
// span_textured.h): a depth-only target, flat or Gouraud faces, untextured or a decal or
// modulated texture read nearest, with no shadow test, this finds the same numbers for
// eight pixels at once, each pixel's from its own k with the same arithmetic (AVX2,
// chosen at run time), and writes the records of a run of pixels together: the same
// records, byte for byte (tests/span_recorded_test.cpp holds it to that). A sink that
// takes runs (the Recorder; record/sink.h) gives the places for them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>

#include "core/math/values.h"
#include "core/record/records.h"
#include "core/raster/span.h"
#include "core/raster/span_fast.h"
#include "core/raster/span_kernel.h"
#include "core/raster/span_textured.h"

namespace rs {

// What a run of a span's pixels needs, the same all along the span.
struct RecordedSpan {
    enum Kind { depthOnly, oneColor, gouraud, decal, modulated } kind = gouraud;
    const SpanInput* kernel = nullptr;  // the depth and the Gouraud color, as the kernel steps them (the span's)
    TexturedSpan textured; // (s, t) (wherever the pass carries it) and, decal and modulated, the texture
    int count = 0;         // the span's pixels, xright - xleft + 1
    int x0 = 0, y = 0;     // pixel k is (x0 + k, y)
    std::uint8_t flat[3] = {0, 0, 0};  // oneColor: the color's bytes
    // The fragment records (sideBytes > 0): the values times q at pixel 0 and per pixel,
    // `numbers` of them (the layout's), and q; where (s, t) and the specular part lie
    // among them (-1: not carried); (s, t) stepped affine (not divided at each pixel).
    const double* start = nullptr;
    const double* inc = nullptr;
    double q0 = 1, qInc = 0;
    int numbers = 0, texcoordAt = -1, specularAt = -1;
    bool affine = false;
    // The shaded color and the specular part a flat face's fragment step gives every pixel
    // (oneColor, and a flat decal face); Gouraud gives the kernel's color (none on a decal
    // face, which reads no color), and the specular part only where it is kept apart.
    bool flatShading = false;
    glm::vec3 flatColor{0}, flatSpecular{0};
    bool splitSpecular = false;  // modulated: the specular part added after the texture
    std::size_t sideBytes = 0;   // each pixel's fragment record (0: the stage keeps none)
};

// Pixels kBegin .. kEnd - 1 of the span: the depth test against stored (the depth buffer at
// pixel 0 of the span; null: none), each pixel that passed into pixels (the color buffer at
// pixel 0, 3 bytes a pixel; null: a depth-only target; roomAfter: the row's pixels after
// the span's last), and the records: records[0 .. kEnd - kBegin - 1] and, where sideBytes
// is not 0, as many fragment records of sideBytes each at sides (the values, then the color
// part: records.h, fragmentBytes(kFragmentColor, layout)). Only where recordedFace and
// recordedSpan said yes.
void recordEightAtATime(const RecordedSpan& r, int kBegin, int kEnd, std::uint32_t* stored, std::uint8_t* pixels,
                        int roomAfter, PixelRecord* records, std::byte* sides, std::size_t sideBytes);

namespace tiler {

// Whether the polygon's spans can be recorded a run at a time (into r, what is the same
// for all of them), or must go pixel by pixel: the processor has AVX2, the fast path knows
// the face's fill (plan: fastPlan(polygon, s)), there is no shadow test or lit Phong
// shading, the record's slots are the settings' and its parts the color part at most.
inline bool recordedFace(const RasterPolygon& polygon, const TilerSettings& s, const FastPlan& plan, RecordedSpan& r) {
    if (!hasEightAtATime() || s.shadowBuffer || s.shading == ShadingMode::phong) return false;
    if (!(s.layout == s.recordLayout) || (s.fragmentParts != 0 && s.fragmentParts != kFragmentColor)) return false;
    if (!s.writeColor && s.fragmentParts) return false;
    const ValueLayout& layout = s.layout;
    switch (plan.kind) {
        case FastPlan::depthOnly: r.kind = RecordedSpan::depthOnly; break;
        case FastPlan::oneColor: r.kind = RecordedSpan::oneColor; break;
        case FastPlan::kernel: r.kind = RecordedSpan::gouraud; break;
        case FastPlan::texel: r.kind = RecordedSpan::decal; break;
        case FastPlan::modulated: r.kind = RecordedSpan::modulated; break;
        case FastPlan::general: return false;
    }
    const bool textured = r.kind == RecordedSpan::decal || r.kind == RecordedSpan::modulated;
    if (textured && (polygon.texture.wrap == TextureWrap::notes || !layout.has(Slot::texcoord))) return false;
    for (int i = 0; i < 3; ++i) r.flat[i] = plan.flat[i];
    TexturedSpan& t = r.textured;
    t.texture = plan.texture;
    t.wrap = polygon.texture.wrap;
    t.stepping = s.stepping;
    r.numbers = layout.count;
    r.texcoordAt = layout.offset[int(Slot::texcoord)];
    r.specularAt = layout.offset[int(Slot::specular)];
    r.flatShading = s.shading == ShadingMode::flat;
    r.flatColor = polygon.flatColor, r.flatSpecular = polygon.flatSpecular;
    r.splitSpecular = polygon.splitSpecular;
    r.sideBytes = s.fragmentParts ? fragmentBytes(s.fragmentParts, s.recordLayout) : 0;
    return true;
}

// The span's own part (into r, whose face part recordedFace set), or false where this span
// must go pixel by pixel: its depth from a triangle's float plane (the light pass), or
// (s, t), where the pass carries it, stepped corrected along more than one pixel.
inline bool recordedSpan(const TilerSettings& s, int ys, const Span& span, RecordedSpan& r) {
    r.count = span.ends.xright - span.ends.xleft + 1;
    const bool carriesTexcoords = r.texcoordAt >= 0;
    if (span.kernel.plane || (carriesTexcoords && s.stepping == TextureStepping::corrected && r.count > 1)) return false;
    r.kernel = &span.kernel;
    r.x0 = span.ends.xleft, r.y = ys;
    if (carriesTexcoords) r.textured.stq0 = span.st.stq0, r.textured.stqinc = span.st.stqinc;
    r.start = span.start.a.data(), r.inc = span.inc.a.data();
    r.q0 = span.start.q, r.qInc = span.inc.q;
    r.affine = carriesTexcoords && s.stepping == TextureStepping::affine && r.count > 1;
    return true;
}

}  // namespace tiler
}  // namespace rs
