// core/raster/span_fast.h: the fast path's fill of one span (render, the NullSink).
//
// The same pixels as the notes' loop (fillSpanStepped, tiler.h) and the same numbers,
// bit for bit, found a chunk of up to 64 pixels at a time (span_kernel.h). What kind of
// fill a polygon's spans take is decided once per polygon (FastPlan): where the fragment
// step's answer is known beforehand (one color, the kernel's color, a texel), it is
// written straight; everywhere else each pixel goes through fragment().
#pragma once

#include <algorithm>
#include <cstdint>
#include <glm/glm.hpp>

#include "core/image/framebuffer.h"
#include "core/raster/fragment.h"
#include "core/raster/span.h"
#include "core/raster/span_kernel.h"
#include "core/raster/span_textured.h"
#include "core/texture/texture.h"

namespace rs::tiler {

// fragment()'s color at pixel k of a modulated Gouraud face (FastPlan::modulated): the
// texel times the kernel's color, plus the specular part kept apart, with only the numbers
// it reads divided (as valuesAt divides them, numberAt) and (s, t) stepped as
// fragmentInAt steps them.
inline glm::vec3 modulatedColor(const Span& span, const TilerSettings& s, const RasterPolygon& polygon,
                                const Texture& t, int k) {
    const ValueLayout& layout = s.layout;
    double dk = double(k), w = 1.0 / (span.start.q + dk * span.inc.q);
    auto divided = [&](Slot slot, int i) {
        return float(numberAt(span.start, span.inc, dk, w, layout.offset[int(slot)] + i));
    };
    glm::vec2 st = s.stepping == TextureStepping::hyperbolic
                       ? glm::vec2(divided(Slot::texcoord, 0), divided(Slot::texcoord, 1))
                       : texcoordAt(span, k);
    float kw = wAt(span.kernel, k);
    glm::vec3 color(colorAt(span.kernel, 0, k, kw), colorAt(span.kernel, 1, k, kw), colorAt(span.kernel, 2, k, kw));
    glm::vec3 c = texelColor(t, nearestTexel(t, st, polygon.texture.wrap)) * color;
    if (!polygon.splitSpecular) return c;
    glm::vec3 specular(0);
    if (layout.has(Slot::specular))
        specular = glm::vec3(divided(Slot::specular, 0), divided(Slot::specular, 1), divided(Slot::specular, 2));
    return glm::min(c + specular, glm::vec3(1));
}

// How the fast path fills a polygon's spans, decided once for the polygon: where the
// fragment step's answer is not known beforehand, each pixel goes through it (general);
// else the specialisations: a depth-only target, the depth test alone; flat, its one
// color; Gouraud (and Phong with no lights), the kernel's color; a decal face with
// nearest filtering (and no specular kept apart), its texel; a Gouraud face modulated by
// its texture, read nearest, the kernel's color times the texel (plus the specular part,
// kept apart), as fragment() finds it for such a face.
struct FastPlan {
    enum Kind { depthOnly, texel, kernel, oneColor, modulated, general } kind = general;
    std::uint8_t flat[3] = {0, 0, 0};  // flat: the color's bytes
    const Texture* texture = nullptr;  // texel, modulated: the face's texture
};

// A Gouraud face modulated by a texture read nearest, with no shadow test: its texture.
inline const Texture* modulatedTexture(const TilerSettings& s, const RasterPolygon& polygon) {
    const TextureUse& use = polygon.texture;
    const Texture* t = faceTexture(s, polygon);
    if (!t || s.shading != ShadingMode::gouraud || s.shadowBuffer || !s.layout.has(Slot::texcoord)) return nullptr;
    if (use.mode != TextureMode::modulate || !(use.filter == TextureFilter::nearest || use.wrap == TextureWrap::notes))
        return nullptr;
    return t->columns > 0 && t->rows > 0 ? t : nullptr;
}

inline FastPlan fastPlan(const RasterPolygon& polygon, const TilerSettings& s) {
    FastPlan plan;
    const bool general = polygon.texture.texture >= 0 || polygon.splitSpecular || s.shadowBuffer ||
                         (s.shading == ShadingMode::phong && s.lit);
    const Texture *decal = decalTexture(s, polygon), *modulated = modulatedTexture(s, polygon);
    if (!s.writeColor) plan.kind = FastPlan::depthOnly;
    else if (decal) plan.kind = FastPlan::texel, plan.texture = decal;
    else if (modulated) plan.kind = FastPlan::modulated, plan.texture = modulated;
    else if (s.shading == ShadingMode::gouraud && !general) plan.kind = FastPlan::kernel;
    else if (s.shading == ShadingMode::flat && !general) plan.kind = FastPlan::oneColor;
    for (int i = 0; i < 3; ++i) plan.flat[i] = toByte(polygon.flatColor[i]);
    return plan;
}

// A short span of a depth-only, one-color or Gouraud plan (a sliver's, a small
// triangle's): its few pixels one at a time, with the kernels' arithmetic (span_kernel.h)
// but not their set-up. pixel and stored: the color and depth buffers at the span's first
// pixel (null: none written, no depth test).
[[gnu::always_inline]] inline void shortSpanFast(const FastPlan& plan, const SpanInput& in, int count,
                                                 std::uint8_t* pixel, std::uint32_t* stored) {
    for (int k = 0; k < count; ++k) {
        std::int32_t d = depthAt(in, k);
        if (stored) {
            if (!(d < std::int32_t(stored[k]))) continue;  // GL_LESS
            stored[k] = std::uint32_t(d);
        }
        if (!pixel) continue;
        std::uint8_t* p = pixel + 3 * k;
        if (plan.kind == FastPlan::kernel) {
            float w = wAt(in, k);
            for (int c = 0; c < 3; ++c) p[c] = std::uint8_t(byteValue(colorAt(in, c, k, w)));
        } else {
            p[0] = plan.flat[0], p[1] = plan.flat[1], p[2] = plan.flat[2];
        }
    }
}

// The same loop on the fast path: the depths, depth tests and (Gouraud) colors of up to
// kChunk pixels at once, then each pixel's write in order (a loop per kind of plan).
inline void fillSpanFast(const RasterPolygon& polygon, const TilerSettings& s, const FastPlan& plan, int ys,
                         const Span& span, Framebuffer& fb) {
    const int xleft = span.ends.xleft, count = span.ends.xright - xleft + 1;
    std::uint8_t* pixel = s.writeColor ? fb.pixel(xleft, ys) : nullptr;
    std::uint32_t* stored = s.depthTest ? &fb.depthAt(xleft, ys) : nullptr;
    const Texture* texture = plan.texture;
    const std::uint8_t* flat = plan.flat;
    // Depth only, one color or Gouraud, with a stepped depth: the whole span eight pixels
    // at a time, where the processor can (span_kernel.h); a span of one pixel (a sliver's)
    // costs less alone, below.
    constexpr int kShortSpan = 8, kFewPixels = 1;
    if (count > kFewPixels &&
        (plan.kind == FastPlan::depthOnly || plan.kind == FastPlan::kernel || plan.kind == FastPlan::oneColor)) {
        SpanFill fill = plan.kind == FastPlan::kernel    ? SpanFill::gouraud
                        : plan.kind == FastPlan::oneColor ? SpanFill::oneColor
                                                          : SpanFill::depthOnly;
        if (spanEightAtATime(fill, span.kernel, count, stored, pixel, flat, fb.width() - 1 - span.ends.xright)) return;
    }
    // A decal or modulated face read nearest: the whole span eight pixels at a time, where
    // the processor can and the stepping and wrap allow (span_textured.h).
    if ((plan.kind == FastPlan::texel || plan.kind == FastPlan::modulated) && count > kFewPixels) {
        TexturedSpan t;
        t.texture = texture;
        t.wrap = polygon.texture.wrap;
        t.stepping = span.st.stepping;
        t.stq0 = span.st.stq0, t.stqinc = span.st.stqinc;
        t.modulate = plan.kind == FastPlan::modulated;
        t.splitSpecular = polygon.splitSpecular;
        const int o = s.layout.offset[int(Slot::specular)];
        t.hasSpecular = o >= 0;
        for (int i = 0; i < 3 && o >= 0; ++i) {
            t.specular0[i] = span.start.a[std::size_t(o + i)];
            t.specularInc[i] = span.inc.a[std::size_t(o + i)];
        }
        if (texturedEightAtATime(t, span.kernel, count, stored, pixel, fb.width() - 1 - span.ends.xright)) return;
    }
    // A short span (a sliver's, a small triangle's): its few pixels one at a time, with the
    // chunk kernels' arithmetic (span_kernel.h) but not their set-up.
    if (count <= kShortSpan &&
        (plan.kind == FastPlan::depthOnly || plan.kind == FastPlan::kernel || plan.kind == FastPlan::oneColor)) {
        shortSpanFast(plan, span.kernel, count, pixel, stored);
        return;
    }
    ChunkValues chunk;
    FragmentIn in;
    for (int k0 = 0; k0 < count; k0 += kChunk) {
        int n = std::min(kChunk, count - k0);
        std::uint32_t* storedHere = stored ? stored + k0 : nullptr;
        std::uint8_t* p = pixel ? pixel + 3 * k0 : nullptr;
        if (plan.kind == FastPlan::depthOnly) {  // a depth-only target: the depth test is all
            depthChunk(span.kernel, k0, n, storedHere, chunk);
        } else if (plan.kind == FastPlan::texel) {  // decal, nearest: the texel is the color; nothing else to find
            depthChunk(span.kernel, k0, n, storedHere, chunk);
            for (int k = 0; k < n; ++k, p += 3) {
                if (!chunk.passed[k]) continue;
                glm::u8vec3 c = texelBytes(*texture, nearestTexel(*texture, texcoordAt(span, k0 + k), polygon.texture.wrap));
                p[0] = c.r, p[1] = c.g, p[2] = c.b;
            }
        } else if (plan.kind == FastPlan::kernel) {
            gouraudChunk(span.kernel, k0, n, storedHere, chunk);
            for (int k = 0; k < n; ++k, p += 3)
                if (chunk.passed[k])
                    p[0] = std::uint8_t(chunk.r[k]), p[1] = std::uint8_t(chunk.g[k]), p[2] = std::uint8_t(chunk.b[k]);
        } else if (plan.kind == FastPlan::modulated) {  // c = texel times the kernel's color (+ specular)
            depthChunk(span.kernel, k0, n, storedHere, chunk);
            for (int k = 0; k < n; ++k, p += 3) {
                if (!chunk.passed[k]) continue;
                glm::vec3 c = modulatedColor(span, s, polygon, *texture, k0 + k);
                p[0] = toByte(c.r), p[1] = toByte(c.g), p[2] = toByte(c.b);
            }
        } else if (plan.kind == FastPlan::oneColor) {
            depthChunk(span.kernel, k0, n, storedHere, chunk);
            for (int k = 0; k < n; ++k, p += 3)
                if (chunk.passed[k]) p[0] = flat[0], p[1] = flat[1], p[2] = flat[2];
        } else {
            // Lit Phong, textured, the specular kept apart or shadow-tested: the depth test
            // for the chunk, then each passing pixel's values and the fragment step.
            depthChunk(span.kernel, k0, n, storedHere, chunk);
            for (int k = 0; k < n; ++k, p += 3) {
                if (!chunk.passed[k]) continue;
                fragmentInAt(span, s, k0 + k, in);
                glm::vec3 c = fragment(s, polygon, in).color;
                p[0] = toByte(c.r), p[1] = toByte(c.g), p[2] = toByte(c.b);
            }
        }
    }
}

}  // namespace rs::tiler
