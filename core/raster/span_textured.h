// core/raster/span_textured.h: the fast path's textured spans eight pixels at a time
// (AVX2 intrinsics, chosen at run time, as span_kernel.h's untextured ones).
//
// A face read nearest, with (s, t) stepped hyperbolic (or affine) and wrapped by repeat
// or clamp: each pixel's texel found as nearestTexel finds it at texcoordAt's (s, t), eight
// at once; the decal's color is the texel, the modulated face's the texel times the
// kernel's Gouraud color, plus the specular part kept apart (fragment()'s expression for
// such a face, as modulatedColor in span_fast.h writes it out). The same numbers as those
// one-pixel forms, bit for bit (tests/span_kernel_test.cpp).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>

#include "core/raster/span_kernel.h"
#include "core/texture/stepping.h"
#include "core/texture/texture.h"

namespace rs {

struct TexturedSpan {
    const Texture* texture = nullptr;
    TextureWrap wrap = TextureWrap::repeat;
    TextureStepping stepping = TextureStepping::hyperbolic;
    glm::dvec3 stq0{0, 0, 1}, stqinc{0};  // (s/w, t/w, 1/w) at pixel 0 and per pixel (TexcoordStepper's)
    bool modulate = false;                // else decal
    bool splitSpecular = false;           // modulate: the specular part added after, the sum clamped to 1
    bool hasSpecular = false;             // ... carried by the pass (else it is 0)
    double specular0[3] = {0, 0, 0}, specularInc[3] = {0, 0, 0};  // times q, at pixel 0 and per pixel
};

// The span's n pixels: the depth test against stored (null: none), then the color of each
// pixel that passed into pixels (3 bytes a pixel; roomAfter as spanEightAtATime's). False,
// doing nothing, where it does not apply: no AVX2, a depth from a plane, the notes' wrap,
// corrected stepping, an empty texture; the caller then fills the span pixel by pixel.
bool texturedEightAtATime(const TexturedSpan& t, const SpanInput& in, int n, std::uint32_t* stored,
                          std::uint8_t* pixels, int roomAfter);

}  // namespace rs
