// core/raster/fragment.h: the fragment step, one pixel's color from its values.
//
// The tiler finds, at each pixel, the values its corners carried (math/values.h), every
// slot the pass carries, and hands them over as one FragmentIn. fragment() turns them into
// the pixel's color, in steps, as the notes order them:
//   the shadow test (Topic 4): P's light clip coordinates against the loaded buffer;
//   the shaded color c, one small function per shading mode (Topic 2):
//     flat:    c = the polygon's one color, found before the loops
//     Gouraud: c = the interpolated color
//     Phong:   m = the interpolated normal, made unit length again; c = the shading model at P
//     (in shadow: ambient light only);
//   on a textured face, texture(s, t) and its blend (Topic 7: decal, I = texture(s, t);
//     modulate, I = texture(s, t) * I);
//   the specular part where it is kept apart (the notes' I = texture(s, t) * [ambient +
//     diffuse] + specular, OpenGL's GL_SEPARATE_SPECULAR_COLOR: c = min(1, c + specular)).
// Both of the tiler's paths call it for every pixel, but where the fast path's
// specialisations (tiler.h) know its answer beforehand. Whether the pixel is written (the
// depth test) is a raster rule, the tiler's.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <glm/gtc/type_precision.hpp>

#include "core/raster/raster_polygon.h"
#include "core/raster/tiler_settings.h"
#include "core/shading/shading.h"
#include "core/shadow/shadow_buffer.h"

namespace rs {

// What the tiler hands the fragment step at one pixel: the pixel's values (every slot the
// pass carries, divided by 1/w: the normal m and the point P, (s, t), the specular part,
// P's light clip coordinates, ...) and the color as the span kernel steps it in float.
struct FragmentIn {
    const ValueLayout* layout = nullptr;  // which slots `values` holds (the pass's)
    Values values{Values::Unset{}};       // the values at the pixel (only the layout's are set)
    glm::vec3 color{0};  // the interpolated color (Gouraud; Phong with no lights), by the kernel

    [[gnu::always_inline]] glm::vec2 vec2(Slot s) const { return glm::vec2(values.vec2(*layout, s)); }
    [[gnu::always_inline]] glm::vec3 vec3(Slot s) const { return glm::vec3(values.vec3(*layout, s)); }
    glm::dvec4 dvec4(Slot s) const { return values.vec4(*layout, s); }
};

// What the shadow test found at the pixel (core/shadow/shadow_buffer.h's ShadowLookup, the
// parts the fragment step and its record use).
// (Only tested and shadowed are set where no test ran: the rest is read only where one did.)
struct FragmentShadow {
    bool tested = false;    // the shadow buffer's test ran
    bool shadowed = false;  // d[i][j] < D - bias: ambient light only
    bool inside;            // P lay in the light camera's view
    int i, j;               // the element
    double D, d;            // P's pseudodepth, and d[i][j]
};

// What it gives back.
struct FragmentOut {
    glm::vec3 color;         // the pixel's color, before rounding to bytes
    glm::vec3 m;             // Phong: the normal it was shaded with (renormalized, or not)
    glm::vec3 shaded;        // c, shaded, before the texture and the specular part
    glm::vec3 specular;      // the specular part added after the texture (kept apart; else 0)
    glm::vec3 texture;       // textured: texture(s, t), what the read gave
    glm::i16vec2 texel;      // textured with nearest filtering: the texel [c][r] read
    FragmentShadow shadow;   // the shadow test, where it ran

    // (color and shaded are always set by fragment(); the rest start as none.)
    FragmentOut() : m(0), specular(0), texture(0), texel(-1) {}
};

inline glm::vec3 flatColor(const RasterPolygon& polygon) { return polygon.flatColor; }

inline glm::vec3 gouraudColor(const FragmentIn& in) { return in.color; }

// Phong: shade P with the lerped normal (unless the scene has no lights: nothing to
// shade per pixel, so the colors are lerped as Gouraud does).
// With the specular kept apart, the color is the rest (primary) and specular its part.
inline glm::vec3 phongColor(const FragmentSettings& s, const RasterPolygon& polygon, const FragmentIn& in,
                            bool shadowed, glm::vec3& m, glm::vec3& specular) {
    m = in.vec3(Slot::normal);
    if (!s.lit) return in.color;
    if (s.renormalize) {
        float length = glm::length(m);
        if (length > 0) m /= length;
    }
    const Material& material = (*s.materials)[polygon.material];
    Shading shading = shade(s.lighting, in.vec3(Slot::eye), m, material, s.lights.data(), s.lightCount,
                            s.globalAmbient, s.renormalize);
    if (polygon.shadowOf >= 0 || shadowed) return shading.ambientOnly;  // a shadow: ambient light only
    if (!polygon.splitSpecular) return shading.color;
    specular = shading.secondary;
    return shading.primary;
}

// The shaded color c for this pixel, by the scene's shading mode, and (kept apart) its
// specular part; in the shadow buffer's shadow, ambient light only.
[[gnu::always_inline]] inline glm::vec3 shadedColor(const FragmentSettings& s, const RasterPolygon& polygon,
                                                    const FragmentIn& in, bool shadowed, glm::vec3& m,
                                                    glm::vec3& specular) {
    switch (s.shading) {
        case ShadingMode::flat:
            if (shadowed) return polygon.flatAmbient;
            specular = polygon.flatSpecular;
            return flatColor(polygon);
        case ShadingMode::gouraud:
            if (shadowed) return in.vec3(Slot::ambient);
            if (polygon.splitSpecular) specular = in.vec3(Slot::specular);  // (else none: 0)
            return gouraudColor(in);
        case ShadingMode::phong: return phongColor(s, polygon, in, shadowed, m, specular);
    }
    return glm::vec3(0);
}

// The texture a face is drawn with (null: none, or an index the settings do not hold).
inline const Texture* faceTexture(const FragmentSettings& s, const RasterPolygon& polygon) {
    int i = polygon.texture.texture;
    return i < 0 || !s.textures || i >= int(s.textures->size()) ? nullptr : &(*s.textures)[std::size_t(i)];
}

// A textured face: texture(s, t) (into read), then decal (the texture's color) or
// modulate (it scales c). texel is the texel nearest filtering read ([c][r]), or -1.
// (Always inlined, as fragment() is, and its results made in registers before they are
// stored: the recording's loop packs them straight from there.)
[[gnu::always_inline]] inline glm::vec3 texturedColor(const FragmentSettings& s, const RasterPolygon& polygon,
                                                      glm::vec2 st, glm::vec3 c, glm::i16vec2& texel, glm::vec3& read) {
    const TextureUse& use = polygon.texture;
    const Texture* bound = faceTexture(s, polygon);
    if (!bound) return c;
    const Texture& t = *bound;
    glm::vec3 r;
    if (use.filter == TextureFilter::nearest || use.wrap == TextureWrap::notes) {
        // the one texel, read once (the notes' wrap reads one whatever the filter)
        glm::ivec2 i = nearestTexel(t, st, use.wrap);
        texel = glm::i16vec2(i);
        r = texelColor(t, i);
    } else {
        r = sampleTexture(t, st, use.filter, use.wrap);
    }
    read = r;
    return use.mode == TextureMode::decal ? r : r * c;
}

// The texture a decal face with nearest filtering shows as it is (null for any other face):
// its pixels are their texels, whatever the shading (the fast path's shortcut).
inline const Texture* decalTexture(const FragmentSettings& s, const RasterPolygon& polygon) {
    const TextureUse& use = polygon.texture;
    const Texture* t = faceTexture(s, polygon);
    if (!t || use.mode != TextureMode::decal || use.filter != TextureFilter::nearest || polygon.splitSpecular) return nullptr;
    return t->columns > 0 && t->rows > 0 ? t : nullptr;
}

// The fragment step, in its order: the shadow test (Topic 4: P's light clip coordinates
// against the loaded buffer, core/shadow/), the shaded color, the texture read and its
// blend (Topic 7), and the specular part kept apart added last. The depth test is the
// tiler's (a raster rule), before or after.

[[gnu::always_inline]] inline void fragment(const FragmentSettings& s, const RasterPolygon& polygon,
                                            const FragmentIn& in, FragmentOut& out) {
    // (Each part made in a local, then stored once.)
    glm::vec3 m(0), specular(0), read(0);
    glm::i16vec2 texel(-1);
    bool shadowed = false;
    if (s.shadowBuffer && in.layout->has(Slot::lightClip)) {
        ShadowLookup look = lookUpShadow(in.dvec4(Slot::lightClip), *s.shadowBuffer, s.shadowBias);
        out.shadow = FragmentShadow{true, look.shadowed, look.inside, look.i, look.j, look.D, look.d};
        shadowed = look.shadowed;
    } else {
        out.shadow.tested = out.shadow.shadowed = false;
    }
    glm::vec3 shaded = shadedColor(s, polygon, in, shadowed, m, specular);
    glm::vec3 c = shaded;
    if (polygon.texture.texture >= 0) c = texturedColor(s, polygon, in.vec2(Slot::texcoord), c, texel, read);
    out.color = polygon.splitSpecular ? glm::min(c + specular, glm::vec3(1)) : c;
    out.m = m;
    out.shaded = shaded;
    out.specular = specular;
    out.texture = read;
    out.texel = texel;
}
inline FragmentOut fragment(const FragmentSettings& s, const RasterPolygon& polygon, const FragmentIn& in) {
    FragmentOut out;
    fragment(s, polygon, in, out);
    return out;
}

}  // namespace rs
