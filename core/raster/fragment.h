// core/raster/fragment.h: the fragment step, one pixel's color from its values.
//
// The tiler finds, at each pixel, the values its corners carried (values.h): the color
// (Gouraud), or the normal m and the eye-space point P (Phong). The fragment step turns
// them into the pixel's color, one small function per shading mode, as Topic 2 says:
//   flat:    c = the polygon's one color, found before the loops
//   Gouraud: c = the interpolated color
//   Phong:   m = the interpolated normal, made unit length again; c = the shading model at P
// then, on a textured face, reads texture(s, t) and combines it (Topic 7: decal,
// I = texture(s, t); modulate, I = texture(s, t) * I, the whole lit color as OpenGL's
// GL_MODULATE does, specular included), and decides whether the pixel is written: the
// depth test, GL_LESS (screen polygons have none). A shadow test (Topic 4) is a further
// step of this function.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <glm/gtc/type_precision.hpp>

#include "core/raster/raster_polygon.h"
#include "core/shading/shading.h"

namespace rs {

// What the tiler hands the fragment step at one pixel.
struct FragmentIn {
    glm::vec3 color{0};       // the interpolated color (Gouraud; Phong with no lights)
    glm::vec3 m{0};           // Phong: the interpolated normal, not yet renormalized
    glm::vec3 P{0};           // Phong: the interpolated eye-space position
    glm::vec2 st{0};          // textured: the interpolated texture coordinates (s, t)
    std::uint32_t depth = 0;  // the fragment's depth, 24 bits
    std::uint32_t stored = 0; // what the depth buffer holds there
};

// What it gives back.
struct FragmentOut {
    glm::vec3 color{0};  // the pixel's color, before rounding to bytes
    glm::vec3 m{0};      // Phong: the normal it was shaded with (renormalized, or not)
    glm::i16vec2 texel{-1};  // textured with nearest filtering: the texel [c][r] read
    bool written = true; // the depth test passed (or there is none): the pixel takes the color
};

inline glm::vec3 flatColor(const RasterPolygon& polygon) { return polygon.flatColor; }

inline glm::vec3 gouraudColor(const FragmentIn& in) { return in.color; }

// Phong: shade P with the lerped normal (unless the scene has no lights: nothing to
// shade per pixel, so the colors are lerped as Gouraud does).
inline glm::vec3 phongColor(const TilerSettings& s, const RasterPolygon& polygon, const FragmentIn& in,
                            glm::vec3& m) {
    m = in.m;
    if (!s.lit) return in.color;
    if (s.renormalize) {
        float length = glm::length(m);
        if (length > 0) m /= length;
    }
    const Material& material = (*s.materials)[polygon.material];
    return shade(s.lighting, in.P, m, material, s.lights.data(), s.lightCount, s.globalAmbient, s.renormalize).color;
}

// The shaded color c for this pixel, by the scene's shading mode.
inline glm::vec3 shadedColor(const TilerSettings& s, const RasterPolygon& polygon, const FragmentIn& in, glm::vec3& m) {
    switch (s.shading) {
        case ShadingMode::flat: return flatColor(polygon);
        case ShadingMode::gouraud: return gouraudColor(in);
        case ShadingMode::phong: return phongColor(s, polygon, in, m);
    }
    return glm::vec3(0);
}

// A textured face: texture(s, t), then decal (the texture's color) or modulate (it
// scales c). texel is the texel nearest filtering read ([c][r]), or -1.
inline glm::vec3 texturedColor(const TilerSettings& s, const RasterPolygon& polygon, glm::vec2 st, glm::vec3 c,
                               glm::i16vec2& texel) {
    const TextureUse& use = polygon.texture;
    if (use.texture < 0 || !s.textures || use.texture >= int(s.textures->size())) return c;
    const Texture& t = (*s.textures)[std::size_t(use.texture)];
    glm::vec3 read;
    if (use.filter == TextureFilter::nearest) {  // the one texel, read once
        glm::ivec2 i = nearestTexel(t, st, use.wrap);
        texel = glm::i16vec2(i);
        read = texelColor(t, i);
    } else {
        read = sampleTexture(t, st, use.filter, use.wrap);
    }
    return use.mode == TextureMode::decal ? read : read * c;
}

inline FragmentOut fragment(const TilerSettings& s, const RasterPolygon& polygon, const FragmentIn& in) {
    FragmentOut out;
    // The color c for this pixel, and the texture's part in it.
    out.color = shadedColor(s, polygon, in, out.m);
    out.color = texturedColor(s, polygon, in.st, out.color, out.texel);
    // Whether it goes into the pixel: the depth test.
    out.written = !s.depthTest || in.depth < in.stored;
    return out;
}

}  // namespace rs
