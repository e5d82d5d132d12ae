// core/raster/fragment.h: the fragment step, one pixel's color from its values.
//
// The tiler finds, at each pixel, the values its corners carried (values.h): the color
// (Gouraud), or the normal m and the eye-space point P (Phong). The fragment step turns
// them into the pixel's color, one small function per shading mode, as Topic 2 says:
//   flat:    c = the polygon's one color, found before the loops
//   Gouraud: c = the interpolated color
//   Phong:   m = the interpolated normal, made unit length again; c = the shading model at P
// then, on a textured face, reads texture(s, t) and combines it (Topic 7: decal,
// I = texture(s, t); modulate, I = texture(s, t) * I), adds the specular part where it
// is kept apart (the notes' I = texture(s, t) * [ambient + diffuse] + specular, OpenGL's
// GL_SEPARATE_SPECULAR_COLOR: c = min(1, c + specular)), and decides whether the pixel is written: the
// depth test, GL_LESS (screen polygons have none). A shadow test (Topic 4) is a further
// step of this function.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <glm/gtc/type_precision.hpp>

#include "core/raster/raster_polygon.h"
#include "core/shading/shading.h"
#include "core/shadow/shadow_buffer.h"

namespace rs {

// What the tiler hands the fragment step at one pixel.
struct FragmentIn {
    glm::vec3 color{0};       // the interpolated color (Gouraud; Phong with no lights)
    glm::vec3 m{0};           // Phong: the interpolated normal, not yet renormalized
    glm::vec3 P{0};           // Phong: the interpolated eye-space position
    glm::vec2 st{0};          // textured: the interpolated texture coordinates (s, t)
    glm::vec3 specular{0};    // Gouraud with the specular kept apart: its interpolated part
    glm::vec3 ambient{0};     // the shadow buffer, Gouraud: the interpolated ambient-only color
    bool shadowed = false;    // the shadow buffer's test found P in shadow: ambient light only
    std::uint32_t depth = 0;  // the fragment's depth, 24 bits
    std::uint32_t stored = 0; // what the depth buffer holds there
};

// What it gives back.
struct FragmentOut {
    glm::vec3 color{0};  // the pixel's color, before rounding to bytes
    glm::vec3 m{0};      // Phong: the normal it was shaded with (renormalized, or not)
    glm::vec3 shaded{0};     // c, shaded, before the texture and the specular part
    glm::vec3 specular{0};   // the specular part added after the texture (kept apart; else 0)
    glm::vec3 texture{0};    // textured: texture(s, t), what the read gave
    glm::i16vec2 texel{-1};  // textured with nearest filtering: the texel [c][r] read
    bool written = true; // the depth test passed (or there is none): the pixel takes the color
};

inline glm::vec3 flatColor(const RasterPolygon& polygon) { return polygon.flatColor; }

inline glm::vec3 gouraudColor(const FragmentIn& in) { return in.color; }

// Phong: shade P with the lerped normal (unless the scene has no lights: nothing to
// shade per pixel, so the colors are lerped as Gouraud does).
// With the specular kept apart, the color is the rest (primary) and specular its part.
inline glm::vec3 phongColor(const TilerSettings& s, const RasterPolygon& polygon, const FragmentIn& in,
                            glm::vec3& m, glm::vec3& specular) {
    m = in.m;
    if (!s.lit) return in.color;
    if (s.renormalize) {
        float length = glm::length(m);
        if (length > 0) m /= length;
    }
    const Material& material = (*s.materials)[polygon.material];
    Shading shading = shade(s.lighting, in.P, m, material, s.lights.data(), s.lightCount, s.globalAmbient,
                            s.renormalize);
    if (polygon.shadowOf >= 0 || in.shadowed) return shading.ambientOnly;  // a shadow: ambient light only
    if (!polygon.splitSpecular) return shading.color;
    specular = shading.secondary;
    return shading.primary;
}

// The shaded color c for this pixel, by the scene's shading mode, and (kept apart) its
// specular part.
inline glm::vec3 shadedColor(const TilerSettings& s, const RasterPolygon& polygon, const FragmentIn& in, glm::vec3& m,
                             glm::vec3& specular) {
    switch (s.shading) {
        case ShadingMode::flat:
            if (in.shadowed) return polygon.flatAmbient;  // in the shadow buffer's shadow: ambient only
            specular = polygon.flatSpecular;
            return flatColor(polygon);
        case ShadingMode::gouraud:
            if (in.shadowed) return in.ambient;
            specular = in.specular;
            return gouraudColor(in);
        case ShadingMode::phong: return phongColor(s, polygon, in, m, specular);
    }
    return glm::vec3(0);
}

// A textured face: texture(s, t) (into read), then decal (the texture's color) or
// modulate (it scales c). texel is the texel nearest filtering read ([c][r]), or -1.
inline glm::vec3 texturedColor(const TilerSettings& s, const RasterPolygon& polygon, glm::vec2 st, glm::vec3 c,
                               glm::i16vec2& texel, glm::vec3& read) {
    const TextureUse& use = polygon.texture;
    if (use.texture < 0 || !s.textures || use.texture >= int(s.textures->size())) return c;
    const Texture& t = (*s.textures)[std::size_t(use.texture)];
    if (use.filter == TextureFilter::nearest || use.wrap == TextureWrap::notes) {
        // the one texel, read once (the notes' wrap reads one whatever the filter)
        glm::ivec2 i = nearestTexel(t, st, use.wrap);
        texel = glm::i16vec2(i);
        read = texelColor(t, i);
    } else {
        read = sampleTexture(t, st, use.filter, use.wrap);
    }
    return use.mode == TextureMode::decal ? read : read * c;
}

// The texture a decal face with nearest filtering shows as it is (null for any other face):
// its pixels are their texels, whatever the shading (the fast path's shortcut).
inline const Texture* decalTexture(const TilerSettings& s, const RasterPolygon& polygon) {
    const TextureUse& use = polygon.texture;
    if (use.texture < 0 || !s.textures || use.texture >= int(s.textures->size())) return nullptr;
    if (use.mode != TextureMode::decal || use.filter != TextureFilter::nearest || polygon.splitSpecular) return nullptr;
    const Texture& t = (*s.textures)[std::size_t(use.texture)];
    return t.columns > 0 && t.rows > 0 ? &t : nullptr;
}

// The pixel's color: shaded, textured, and the specular kept apart added last.
inline glm::vec3 pixelColor(const TilerSettings& s, const RasterPolygon& polygon, const FragmentIn& in,
                            FragmentOut& out) {
    glm::vec3 c = out.shaded = shadedColor(s, polygon, in, out.m, out.specular);
    c = texturedColor(s, polygon, in.st, c, out.texel, out.texture);
    if (!polygon.splitSpecular) return c;
    return glm::min(c + out.specular, glm::vec3(1));
}

inline FragmentOut fragment(const TilerSettings& s, const RasterPolygon& polygon, const FragmentIn& in) {
    FragmentOut out;
    out.color = pixelColor(s, polygon, in, out);
    // Whether it goes into the pixel: the depth test.
    out.written = !s.depthTest || in.depth < in.stored;
    return out;
}

}  // namespace rs
