// app/gui/formulas_pixel.cpp: a pixel's formulas (formulas.h): its value, the fragment
// step's texture, specular part and shadow test as its record keeps them, the depth test.
#include "app/gui/formulas.h"

#include "app/gui/formulas_text.h"
#include "core/trace/span_values.h"

namespace rs::gui {

namespace {

// The shaded c a texture combines with, as the fragment step had it: its fragment record's
// (a stage keeps one wherever c is more than the flat or the lerped color: lit Phong, a
// texture, the specular kept apart, a shadow test), else the polygon's flat color or the
// lerped color of the scan line's record.
glm::vec3 shadedAt(const Scene& scene, const PolygonRecord& p, const ScanlineRecord& s, const PixelRecord& px,
                   const FragmentRecord* side) {
    if (side) return side->shaded;
    return scene.shading == ShadingMode::flat ? p.flatColor : spanColorAt(s, px.x);
}

// A textured pixel: its (s, t) by the polygon's stepping, the texel read, texture(s, t)
// and how it combines with c (shaded). Gives back c after the texture.
glm::vec3 textureLines(Lines& out, const Scene& scene, const PolygonRecord& p, const ScanlineRecord& s,
                       const PixelRecord& px, const FragmentRecord* side, glm::vec3 shaded) {
    if (!p.textured || !side || p.object < 0 || p.object >= int(scene.objects.size())) return shaded;
    const TextureUse& use = scene.objects[std::size_t(p.object)].texture;
    if (use.texture < 0 || use.texture >= int(scene.textures.size())) return shaded;
    const Texture& t = scene.textures[std::size_t(use.texture)];
    glm::vec2 st = side->vec2(Slot::texcoord);  // what the fragment step read at, stepped as the polygon says
    glm::ivec2 texel(side->texel);
    int k = px.x - s.xleft, n = s.xright - s.xleft;
    if (p.stepping == TextureStepping::hyperbolic)
        out.push_back(printf("(s, t) = (s/w, t/w) / (1/w) at k = %d = %s  (hyperbolic)", k, format2(st).c_str()));
    else if (p.stepping == TextureStepping::affine)
        out.push_back(printf("(s, t) = lerp((s, t) at xleft, at xright, %d / %d) = %s  (affine)", k, std::max(n, 1),
                             format2(st).c_str()));
    else
        out.push_back(printf("(s, t) = lerp of the exact (s, t) at every %dth pixel, at k = %d = %s  (corrected)",
                             p.correctEvery, k, format2(st).c_str()));
    const char* wrap = use.wrap == TextureWrap::repeat ? "repeat: the fractional part"
                       : use.wrap == TextureWrap::clamp  ? "clamp to 0..1"
                                                         : "as printed: no wrap, txtr[c][r] at element c * R + r";
    if (use.wrap == TextureWrap::notes) {
        glm::ivec2 as = notesTexel(st.x, st.y, t.columns, t.rows);  // the index as printed, before it reads
        if (texel.x < 0)
            out.push_back(printf("texel = [(int)(s * C)][(int)(t * R)] with C = %d, R = %d = [%d][%d]: past the end of the "
                                 "array (undefined in C; drawn magenta)", t.columns, t.rows, as.x, as.y));
        else
            out.push_back(printf("texel = [(int)(s * C)][(int)(t * R)] with C = %d, R = %d (%s) = [%d][%d], which reads "
                                 "[%d][%d]", t.columns, t.rows, wrap, as.x, as.y, texel.x, texel.y));
    } else if (use.filter == TextureFilter::nearest) {
        out.push_back(printf("texel = [(int)(s * C)][(int)(t * R)] with C = %d, R = %d (%s) = [%d][%d]", t.columns,
                             t.rows, wrap, texel.x, texel.y));
    } else {
        out.push_back(printf("bilinear: the 4 texels around (s * C - 0.5, t * R - 0.5) with C = %d, R = %d (%s)",
                             t.columns, t.rows, wrap));
    }
    glm::vec3 read = side->texture;
    out.push_back("texture(s, t) = " + format(read, 3) + " from " + t.name);
    if (use.mode == TextureMode::decal) {
        out.push_back("decal: c = texture(s, t) = " + format(read, 3));
        return read;
    }
    out.push_back("modulate: c = texture(s, t) * c = " + format(read * shaded, 3));
    return read * shaded;
}

}  // namespace


Lines pixelFormulas(const Scene& scene, const PolygonRecord& p, const ScanlineRecord& s, const PixelRecord& px,
                    const FragmentRecord* side, const ShadowLookup* shadow) {
    Lines out;
    out.push_back(printf("pixel (x, ys) = (%d, %d)", px.x, px.y));
    bool passed = px.flags & kPixelWritten;
    if (p.depthOnly) {  // loading the shadow buffer: only pseudodepth
        double D = px.depth() / double(kDepthFar), d = px.oldDepth() / double(kDepthFar);
        out.push_back(printf("loading the shadow buffer: element [i][j] = [%d][%d], D = %.6f (%u of 2^24 - 1), "
                             "d[i][j] was %.6f (%u)", px.x, px.y, D, px.depth(), d, px.oldDepth()));
        out.push_back(passed ? "D < d[i][j]? yes: d[i][j] = D, the nearest seen so far"
                             : "D < d[i][j]? no: d[i][j] keeps the nearer pseudodepth it has");
        return out;
    }
    float g = spanFractionAt(s, px.x);
    bool lerped = scene.shading == ShadingMode::gouraud || (scene.shading == ShadingMode::phong && !p.lit);
    bool inShadow = p.shadowTested && (px.flags & kPixelShadowed);
    if (p.shadowTested && shadow) {
        if (shadow->located)
            out.push_back(printf("P = (%.4f, %.4f, %.4f) in world coordinates, (%.4f, %.4f, %.4f, %.4f) in the light "
                                 "camera's clip coordinates", shadow->P.x, shadow->P.y, shadow->P.z,
                                 shadow->lightClip.x, shadow->lightClip.y, shadow->lightClip.z, shadow->lightClip.w));
        if (!shadow->inside)
            out.push_back("shadow test: P lies outside the light camera's view, so the buffer knows nothing of it: lit");
        else
            out.push_back(printf("shadow test: P falls in element [i][j] = [%d][%d], D = %.6f from the source, d[i][j] = "
                                 "%.6f: d < D - bias (%.4f)? %s", shadow->i, shadow->j, shadow->D, shadow->d, shadow->bias,
                                 inShadow ? "yes: P is in shadow, lit by ambient light only" : "no: P is lit"));
    }
    if (inShadow) {  // the color under ambient light only
        glm::vec3 c = shadedAt(scene, p, s, px, side);
        out.push_back("in shadow: c = " + std::string(scene.convention == Convention::opengl ? "emission + global + " : "") +
                      "sum(Ia*rho_a) = " + format(c, 3) +
                      (scene.shading == ShadingMode::gouraud ? "  (lerped from the corners' ambient-only colors)" : ""));
    } else if (scene.shading == ShadingMode::flat) {
        out.push_back("flat: c = the polygon's one color " + format(p.flatColor, 3));
    } else if (lerped && scene.shading == ShadingMode::phong) {
        // Phong with no lights: nothing to shade at a pixel, so the colors are lerped as
        // Gouraud does, and the picture is Gouraud's.
        glm::vec3 c = spanColorAt(s, px.x);
        out.push_back("no lights: nothing to shade at this pixel, so Phong shading lerps the colors as Gouraud does");
        out.push_back("c = " + format(c, 3));
    } else if (lerped && !p.perspective) {
        glm::vec3 c = spanColorAt(s, px.x);  // the tiler's own number, from the record
        out.push_back(printf("c = colorleft + (x - xleft) * colorinc = %s + %d * %s", format(s.colorleft).c_str(),
                             px.x - s.xleft, format(s.colorinc, 4).c_str()));
        out.push_back("  = " + format(c, 3));
    } else if (lerped) {
        glm::vec3 c = spanColorAt(s, px.x);
        int k = px.x - s.xleft;
        out.push_back(printf("g = (x + 0.5 - xl) / (xr - xl) = %.3f across the span", g));
        out.push_back(printf("1/w = q0 + (x - xleft) * qinc = %.5f + %d * %.6f = %.5f", s.q0, k, s.qinc,
                             spanInverseWAt(s, px.x)));
        out.push_back("c = lerp(color/w) / lerp(1/w) = " + format(c, 3) + "  (perspective-correct)");
    } else {
        out.push_back(printf("g = (x + 0.5 - xl) / (xr - xl) = %.3f", g));
        if (side)
            out.push_back("m = lerp(mleft, mright, g) = " + format(side->m, 3) + ", P = " + format(side->vec3(Slot::eye), 3) +
                          ", shaded at this pixel");
        if (side && p.lit && p.object >= 0) {  // s lerped from the corners, beside the s shade() takes at P
            glm::vec3 s = side->vec3(Slot::toLight);
            out.push_back("s lerped from the corners' unit s = " + format(s, 3) +
                          printf(", |s| = %.4f (shading takes s at P itself, below)", glm::length(s)));
        }
        if (side && p.shadowOf >= 0 && p.object >= 0)  // a projected shadow: the ambient terms alone
            out.push_back("F' takes ambient light only: c = " +
                          std::string(scene.convention == Convention::opengl ? "emission + global + " : "") +
                          "sum(Ia*rho_a) = " + format(pixelShading(scene, p, *side).ambientOnly, 3));
    }
    glm::vec3 c = textureLines(out, scene, p, s, px, side, shadedAt(scene, p, s, px, side));
    if (p.splitSpecular && !inShadow && side) {  // the specular kept apart, added after the texture
        glm::vec3 specular = side->specular;
        out.push_back("specular = " + format(specular, 3) + "  (kept apart)");
        out.push_back("c = min(1, c + specular) = " + format(glm::min(c + specular, glm::vec3(1)), 3));
    }
    if (p.depthTest)
        out.push_back(printf("depth test: %u < %u (stored)? %s", px.depth(), px.oldDepth(),
                             passed ? "yes: the pixel takes the color" : "no: the pixel keeps its color"));
    // The framebuffer keeps bytes; every number above is the tiler's full-precision float.
    out.push_back("pixel bytes (c * 255, rounded): " + bytes(px.oldColor) + " -> " + bytes(px.newColor));
    return out;
}
}  // namespace rs::gui
