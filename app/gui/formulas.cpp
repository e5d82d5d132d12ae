// app/gui/formulas.cpp: the notes' formulas with a record's numbers filled in.
#include "app/gui/formulas.h"

#include <cstdarg>
#include <cstdio>

#include "core/trace/span_values.h"

namespace rs::gui {

namespace {

std::string printf(const char* f, ...) __attribute__((format(printf, 1, 2)));
std::string printf(const char* f, ...) {
    char buffer[512];
    va_list args;
    va_start(args, f);
    std::vsnprintf(buffer, sizeof buffer, f, args);
    va_end(args);
    return noNegativeZero(buffer);
}

std::string format2(glm::vec2 v) { return printf("(%.4f, %.4f)", v.x, v.y); }
std::string format4(glm::vec4 v) { return printf("(%.3f, %.3f, %.3f, %.3f)", v.x, v.y, v.z, v.w); }
std::string bytes(const std::array<std::uint8_t, 3>& c) { return printf("(%d, %d, %d)", c[0], c[1], c[2]); }

// One side of a scan line: the corners of the edge it crosses, as the tiler recorded
// them (lower end first), and the values found there.
struct Side {
    const char* name;    // "left" or "right"
    int lower, upper;    // indices into the polygon record's corners
    float f, x;          // the fraction along the edge, and where the line crosses it
    glm::vec3 color, normal;
    float q;             // 1/w there, as the tiler lerped it
    glm::vec3 specular;  // the specular part there, where it is kept apart
};

// A recorded corner, or a zero corner for an index the record could not keep (polygons
// of more than kMaxRecordedCorners corners keep the first ones).
const CornerRecord& cornerOf(const PolygonRecord& p, int i) {
    static const CornerRecord none;
    return i >= 0 && i < std::min(p.cornerCount, kMaxRecordedCorners) ? p.corners[i] : none;
}

// "xl = lerp(x1, x4, f) = 10.25 with f = (ys + 0.5 - y1) / (y4 - y1) = (20.5 - 6.25) / (30.00 - 6.25) = 0.600"
void edgeLines(Lines& out, const PolygonRecord& p, const ScanlineRecord& s, const Side& side, ShadingMode mode,
               bool perspective) {
    const CornerRecord &lo = cornerOf(p, side.lower), &hi = cornerOf(p, side.upper);
    std::string as = cornerLabel(p, side.lower), bs = cornerLabel(p, side.upper);
    const char *a = as.c_str(), *b = bs.c_str();
    const char* n = side.name;
    out.push_back(printf("%s edge: corner %s -> corner %s", n, a, b));
    out.push_back(printf("  f%s = (ys + 0.5 - y%s) / (y%s - y%s) = (%.2f - %.2f) / (%.2f - %.2f) = %.3f", n, a, b, a,
                         s.ys + 0.5f, lo.screen.y, hi.screen.y, lo.screen.y, side.f));
    out.push_back(printf("  x%c = lerp(x%s, x%s, f) = lerp(%.2f, %.2f, %.3f) = %.2f", n[0], a, b, lo.screen.x,
                         hi.screen.x, side.f, side.x));
    // Perspective-correct: the values over w are lerped along the edge, then divided by
    // the lerped 1/w.
    float q = side.q;
    auto value = [&](const char* name, glm::vec3 low, glm::vec3 high, glm::vec3 result) {
        if (!perspective)
            out.push_back(printf("  %s%s = lerp(%s%s, %s%s, f) = lerp(%s, %s, %.3f) = %s", name, n, name, a, name, b,
                                 format(low).c_str(), format(high).c_str(), side.f, format(result).c_str()));
        else
            out.push_back(printf("  %s%s = lerp(%s%s/w%s, %s%s/w%s, f) / (1/w) = lerp(%s * %.5f, %s * %.5f, %.3f) / %.5f = %s",
                                 name, n, name, a, a, name, b, b, format(low).c_str(), lo.invW, format(high).c_str(),
                                 hi.invW, side.f, q, format(result).c_str()));
    };
    if (perspective)
        out.push_back(printf("  1/w = lerp(1/w%s, 1/w%s, f) = lerp(%.5f, %.5f, %.3f) = %.5f", a, b, lo.invW, hi.invW,
                             side.f, q));
    if (mode == ShadingMode::gouraud) value("color", lo.color, hi.color, side.color);
    if (mode == ShadingMode::gouraud && p.splitSpecular) value("specular", lo.specular, hi.specular, side.specular);
    if (mode == ShadingMode::phong) value("m", lo.normal, hi.normal, side.normal);
    if (p.textured) {  // (s, t) along the edge, lerped as the values are
        glm::vec2 st = side.name[0] == 'l' ? s.stleft : s.stright;
        if (!perspective)
            out.push_back(printf("  st%s = lerp(st%s, st%s, f) = lerp(%s, %s, %.3f) = %s", n, a, b, format2(lo.texcoord).c_str(),
                                 format2(hi.texcoord).c_str(), side.f, format2(st).c_str()));
        else
            out.push_back(printf("  st%s = lerp(st%s/w%s, st%s/w%s, f) / (1/w) = lerp(%s * %.5f, %s * %.5f, %.3f) / %.5f = %s",
                                 n, a, a, b, b, format2(lo.texcoord).c_str(), lo.invW, format2(hi.texcoord).c_str(),
                                 hi.invW, side.f, q, format2(st).c_str()));
    }
}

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
    glm::vec2 st = side->st;  // what the fragment step read at, stepped as the polygon says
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

std::string cornerLabel(const PolygonRecord& p, int i) {
    int n = std::min(p.cornerCount, kMaxRecordedCorners);
    if (i < 0 || i >= n) return "?";
    if (p.corners[i].faceCorner >= 0) return std::to_string(p.corners[i].faceCorner + 1);
    int cut = 0;  // the corners clipping made, lettered in the order the record keeps them
    for (int k = 0; k < i; ++k) cut += p.corners[k].faceCorner < 0;
    return std::string(1, char('a' + cut % 26));
}

std::string noNegativeZero(std::string text) {
    auto digit = [&](std::size_t i) { return i < text.size() && text[i] >= '0' && text[i] <= '9'; };
    for (std::size_t i = text.find('-'); i != std::string::npos; i = text.find('-', i + 1)) {
        if (i > 0 && (digit(i - 1) || text[i - 1] == '.' || text[i - 1] == 'e')) continue;  // a minus between numbers, an exponent
        std::size_t j = i + 1;
        bool zeros = digit(j);
        while (digit(j) || text[j] == '.') zeros = zeros && (text[j] == '0' || text[j] == '.'), ++j;
        if (zeros && !(j < text.size() && (text[j] == 'e' || text[j] == 'E'))) text.erase(i, 1);
    }
    return text;
}

std::string format(glm::vec3 v, int decimals) {
    return printf("(%.*f, %.*f, %.*f)", decimals, v.x, decimals, v.y, decimals, v.z);
}

Lines wrapFormula(const std::string& line, float width, const std::function<float(const std::string&)>& measure) {
    std::size_t indent = line.find_first_not_of(' ');
    if (indent == std::string::npos) return {line};
    // A value is a group in parentheses of numbers only, such as (0.42, 0.13, 0.80): no
    // line break inside it. Any other space may break the line.
    std::vector<bool> inValue(line.size(), false);
    for (std::size_t open = line.find('('); open != std::string::npos; open = line.find('(', open + 1)) {
        std::size_t close = line.find(')', open);
        if (close == std::string::npos) break;
        std::string inside = line.substr(open + 1, close - open - 1);
        bool numbers = !inside.empty() && inside.find_first_not_of("0123456789.,+- einaf") == std::string::npos &&
                       inside.find('(') == std::string::npos;
        if (numbers)
            for (std::size_t i = open; i <= close; ++i) inValue[i] = true;
    }
    std::vector<std::string> words;
    std::string word;
    for (std::size_t i = indent; i < line.size(); ++i) {
        if (line[i] == ' ' && !inValue[i]) {
            if (!word.empty()) words.push_back(std::move(word));
            word.clear();
        } else {
            word += line[i];
        }
    }
    if (!word.empty()) words.push_back(std::move(word));
    Lines out;
    std::string current(indent, ' ');
    bool empty = true;
    for (const std::string& w : words) {
        std::string longer = empty ? current + w : current + " " + w;
        if (!empty && measure(longer) > width) {
            out.push_back(current);
            current = std::string(indent + 4, ' ') + w;
        } else {
            current = longer;
        }
        empty = false;
    }
    out.push_back(current);
    return out;
}

Lines vertexFormulas(const Scene& scene, const VertexRecord& v) {
    Lines out;
    if (v.fromLight) {  // the shadow buffer's light pass: where the light camera sees the vertex
        out.push_back(printf("vertex %d of object %d, seen from the light camera (loading the shadow buffer)", v.vertex + 1,
                             v.object));
        out.push_back("model  " + format(v.model, 3));
        out.push_back("world  = M * model      = " + format(v.world, 3));
        out.push_back("eye    = Vlight * world = " + format(v.eye, 3));
        out.push_back("clip   = Plight * eye   = " + format4(v.clip));
        out.push_back(printf("screen = viewport(clip / w) in the %d x %d buffer = (%.2f, %.2f), pseudodepth %.4f",
                             scene.shadows.resolution, scene.shadows.resolution, v.screen.x, v.screen.y, v.screen.z));
        return out;
    }
    out.push_back(printf("vertex %d of object %d", v.vertex + 1, v.object));
    out.push_back("model  " + format(v.model, 3));
    out.push_back("world  = M * model      = " + format(v.world, 3));
    out.push_back("eye    = V * world      = " + format(v.eye, 3));
    out.push_back("clip   = P * eye        = " + format4(v.clip));
    out.push_back(printf("screen = viewport(clip / w) = (%.2f, %.2f), depth %.4f", v.screen.x, v.screen.y,
                         v.screen.z));
    out.push_back("m (eye-space normal)    = " + format(v.normal, 3));
    if (v.object < 0 || scene.lights.empty()) {
        out.push_back("no lights: the vertex shows its own color " + format(v.color));
        return out;
    }
    Shading s = vertexShading(scene, v);
    for (std::string& line : shadingFormulas(scene.convention, s)) out.push_back(std::move(line));
    if (v.shadowOf >= 0)
        out.push_back(printf("a corner of F', the shadow of object %d: ambient light only, color = ", v.shadowOf) +
                      std::string(scene.convention == Convention::opengl ? "emission + global + " : "") +
                      "sum(Ia*rho_a) = " + format(v.color, 3));
    if (v.splitSpecular)
        out.push_back("kept apart, each clamped: color = " + std::string(scene.convention == Convention::opengl ? "emission + global + " : "") +
                      "sum(Ia*rho_a + Id*rho_d*lambert) = " + format(v.color, 3) +
                      ", specular = sum(Isp*rho_s*phong^f) = " + format(v.specular, 3));
    return out;
}

Lines projectionFormulas(const ProjectionRecord& r) {
    Lines out;
    if (r.face) {
        out.push_back(printf("face %d of object %d: F' is done", r.faceIndex, r.object));
        if (r.lightBelow)
            out.push_back(printf("the light is not above the plane (n.(A - S) = %.4f >= 0): no shadow falls on its front, "
                                 "nothing to draw", r.numerator));
        else if (r.corners < 3)
            out.push_back("no part of the face lies between the plane and the light's height: it casts nothing");
        else if (r.degenerate)
            out.push_back(printf("F' has %d corners but no area: the face is edge-on to the light, nothing to draw", r.corners));
        else
            out.push_back(printf("F' has %d corners: drawn as face %d of object %d, after the plane, with ambient light only",
                                 r.corners, r.shadowFace, r.shadowObject));
        if (r.clippedToReceiver)
            out.push_back(printf("F' ran off the receiving face: cut to it, %d corners before, %d after", r.beforeClip, r.corners));
        return out;
    }
    std::string corner = r.corner >= 0 ? printf("corner %d", r.corner + 1) : std::string("a corner made by the cut");
    out.push_back(printf("face %d of object %d, %s: V = %s", r.faceIndex, r.object, corner.c_str(), format(r.V, 3).c_str()));
    out.push_back("light S = " + format(r.S, 3) + "; plane through A = " + format(r.A, 4) + " with n = " + format(r.n, 3));
    out.push_back(printf("n.(A - S) = %.4f, n.(V - S) = %.4f", r.numerator, r.denominator));
    switch (r.outcome) {
        case ProjectionOutcome::level:
            out.push_back("n.(V - S) = 0: V is level with the light, the ray runs along the plane and never meets it");
            break;
        case ProjectionOutcome::beyond:
            out.push_back(printf("t = n.(A - S) / n.(V - S) = %.4f < 0: V is above the light, and the ray meets the plane "
                                 "behind S; that would mirror the shadow, so the face is cut just below the light",
                                 r.numerator / r.denominator));
            break;
        case ProjectionOutcome::below:
            out.push_back(printf("t = %.4f < 1: V is under the plane and casts nothing onto its front; the face is cut "
                                 "at the plane", r.numerator / r.denominator));
            break;
        case ProjectionOutcome::hit:
        case ProjectionOutcome::made:
            out.push_back(printf("t = n.(A - S) / n.(V - S) = %.4f / %.4f = %.4f", r.numerator, r.denominator, r.t));
            out.push_back("V' = S + (V - S) t = " + format(r.S, 3) + " + " + format(r.V - r.S, 3) + printf(" * %.4f", r.t) +
                          " = " + format(r.Vp, 4));
            break;
    }
    return out;
}

Lines polygonFormulas(const Scene& scene, const PolygonRecord& p) {
    Lines out;
    // In the opengl convention a face is split into triangles (part: which one).
    std::string part = scene.convention == Convention::opengl ? printf(", triangle %d", p.part + 1) : "";
    if (p.object < 0) out.push_back(printf("screen polygon %d%s", p.face, part.c_str()));
    else if (p.shadowOf >= 0)
        out.push_back(printf("object %d, face %d%s%s: F', the shadow of object %d, ambient light only", p.object, p.face,
                             part.c_str(), p.clipped ? " (clipped)" : "", p.shadowOf));
    else out.push_back(printf("object %d, face %d%s%s", p.object, p.face, part.c_str(), p.clipped ? " (clipped)" : ""));
    if (p.ytop >= p.ybott)
        out.push_back(printf("for ys = ybott = %d to ytop = %d  (%d scan lines; one with no pixel center between its "
                             "edges is passed over, with no step of its own)", p.ybott, p.ytop, p.ytop - p.ybott + 1));
    else if (p.noArea)
        out.push_back("no scan line to fill: the polygon has no area (its corners are on one line, or repeated)");
    else if (p.betweenRows)
        out.push_back(printf("no scan line to fill: the polygon lies between two rows' centers, so ybott = %d > ytop = %d "
                             "(no pixel center y + 0.5 is inside it)", p.ybott, p.ytop));
    else
        out.push_back("no scan line to fill: every row of the polygon is below the image or above it "
                      "(the viewport clips it)");
    int n = std::min(p.cornerCount, kMaxRecordedCorners);
    for (int i = 0; i < n; ++i) {
        const CornerRecord& c = p.corners[i];
        std::string line = printf("corner %s%s: (%.2f, %.2f) depth %.4f", cornerLabel(p, i).c_str(),
                                  c.faceCorner < 0 ? " (cut by clipping)" : "", c.screen.x, c.screen.y, c.depth);
        if (scene.shading == ShadingMode::phong) line += "  m " + format(c.normal);
        else line += "  color " + format(c.color);
        if (scene.shading == ShadingMode::gouraud && p.splitSpecular) line += "  specular " + format(c.specular);
        out.push_back(line);
    }
    if (p.cornerCount > n) out.push_back(printf("(and %d corners more)", p.cornerCount - n));
    if (p.depthOnly) {
        out.push_back("loaded into the shadow buffer from the light: only pseudodepth is tested, no color "
                      "(the face pushed back by its depth slope as it loads)");
        return out;
    }
    if (scene.shading == ShadingMode::flat)
        out.push_back("flat shading: every pixel gets one color " + format(p.flatColor) +
                      printf(scene.convention == Convention::textbook ? " (corner %d's)" : " (corner %d's, the provoking vertex)",
                             p.flatCorner + 1));
    if (scene.shading == ShadingMode::flat && p.splitSpecular)
        out.push_back("and one specular part, kept apart and added after the texture: " + format(p.flatSpecular) +
                      " (the same corner's)");
    return out;
}

Lines scanlineFormulas(const Scene& scene, const PolygonRecord& p, const ScanlineRecord& s) {
    Lines out;
    out.push_back(printf("scan line ys = %d, its center at y = %.1f", s.ys, s.ys + 0.5f));
    ShadingMode lerped = scene.shading == ShadingMode::phong && !p.lit ? ShadingMode::gouraud : scene.shading;
    if (p.depthOnly) lerped = ShadingMode::flat;  // loading the shadow buffer: only pseudodepth, no values
    edgeLines(out, p, s, Side{"left", s.leftLower, s.leftUpper, s.fleft, s.xl, s.colorleft, s.mleft, s.qleft, s.specleft},
              lerped, p.perspective);
    edgeLines(out, p, s,
              Side{"right", s.rightLower, s.rightUpper, s.fright, s.xr, s.colorright, s.mright, s.qright, s.specright},
              lerped, p.perspective);
    if (scene.convention == Convention::textbook)
        out.push_back(printf("xleft = ceil(xl - 0.5) = %d, xright = floor(xr - 0.5) = %d  (centers in the closed polygon)",
                             s.xleft, s.xright));
    else
        out.push_back(printf("xleft = %d, xright = %d  (centers on a left edge in, on a right edge out)", s.xleft,
                             s.xright));
    int width = p.depthOnly ? scene.shadows.resolution : scene.width;  // (the light pass fills the buffer)
    if (s.xleft == 0 && s.xl < 0.5f) out.push_back("xleft is held at column 0: the polygon goes on past the image's left side");
    if (s.xright == width - 1 && s.xr - 0.5f > float(width - 1))
        out.push_back(printf("xright is held at the image's last column, %d: the polygon goes on past its right side",
                             width - 1));
    if (s.xright < s.xleft) out.push_back("no pixel center lies between the edges: nothing to fill");
    if (lerped == ShadingMode::gouraud && !p.perspective && s.xright > s.xleft)
        out.push_back(printf("colorinc = (colorright - colorleft) / (xright - xleft) = %s / %d = %s",
                             format(s.colorright - s.colorleft).c_str(), s.xright - s.xleft,
                             format(s.colorinc, 4).c_str()));
    if (lerped == ShadingMode::gouraud && !p.perspective && s.xright == s.xleft)
        out.push_back("one pixel: c = colorleft, no colorinc");
    if (p.textured && s.xright >= s.xleft)
        out.push_back(printf("(s/w, t/w, 1/w) from xleft: (%.5f, %.5f, %.5f) + k * (%.6f, %.6f, %.6f), stepped %s",
                             s.stq0.x, s.stq0.y, s.stq0.z, s.stqinc.x, s.stqinc.y, s.stqinc.z,
                             p.stepping == TextureStepping::affine      ? "affine: s += sinc between the span's exact ends"
                             : p.stepping == TextureStepping::corrected ? "corrected: exact every few pixels, affine between"
                                                                        : "hyperbolic: divided at each pixel"));
    if (lerped == ShadingMode::gouraud && p.perspective && s.xright >= s.xleft)
        out.push_back(printf("across the span, from xleft: 1/w = %.5f + k * %.6f, color/w = %s + k * %s", s.q0, s.qinc,
                             format(s.cq0, 4).c_str(), format(s.cqinc, 5).c_str()));
    if (lerped == ShadingMode::gouraud && p.splitSpecular && s.xright >= s.xleft)
        out.push_back(printf("specular beside it, from xleft: (specular/w, 1/w) = (%.5f, %.5f, %.5f, %.5f) + k * (%.6f, "
                             "%.6f, %.6f, %.6f)", s.spq0.x, s.spq0.y, s.spq0.z, s.spq0.w, s.spqinc.x, s.spqinc.y,
                             s.spqinc.z, s.spqinc.w));
    return out;
}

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
            out.push_back("m = lerp(mleft, mright, g) = " + format(side->m, 3) + ", P = " + format(side->P, 3) +
                          ", shaded at this pixel");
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

Lines shadingFormulas(Convention convention, const Shading& shading) {
    Lines out;
    bool textbook = convention == Convention::textbook;
    for (int i = 0; i < shading.lightCount; ++i) {
        const LightTerms& t = shading.lights[i];
        out.push_back(printf("light %d: s = %s  m = %s  v = %s", i, format(t.s).c_str(), format(t.m).c_str(),
                             format(t.v).c_str()));
        out.push_back(printf("  %s = %s  lambert = max(0, s.m) = %.3f  phong = %s = %.3f  phong^f = %.4f",
                             textbook ? "r" : "h", format(t.r).c_str(), t.lambert,
                             textbook ? "max(0, r.v)" : "max(0, m.h)", t.phong, t.phongf));
        out.push_back(printf("  att = %.3f: Ia*rho_a = %s  Id*rho_d*lambert = %s  Isp*rho_s*phong^f = %s",
                             t.attenuation, format(t.ambient, 3).c_str(), format(t.diffuse, 3).c_str(),
                             format(t.specular, 3).c_str()));
    }
    if (!textbook)
        out.push_back("emission " + format(shading.emission, 3) + " + global ambient * rho_a " +
                      format(shading.globalAmbient, 3));
    out.push_back("I = " + std::string(textbook ? "" : "emission + global + ") +
                  "sum(Ia*rho_a + Id*rho_d*lambert + Isp*rho_s*phong^f) = " + format(shading.sum, 3));
    out.push_back("clamped to [0, 1]: " + format(shading.color, 3));
    return out;
}

Lines explanationFormulas(const Scene& scene, const Explanation& e) {
    Lines out;
    out.push_back(printf("pixel (x, ys) = (%d, %d) in window coordinates (y up): color (%d, %d, %d)", e.x, e.windowY,
                         e.color[0], e.color[1], e.color[2]));
    out.push_back(printf("(row %d from the top in the PNG file)", e.y));
    if (e.fragments.empty()) out.push_back("no polygon covers this pixel: it shows the background");
    else if (e.winner < 0) out.push_back("polygons reach this pixel but none passed the depth test");
    for (std::size_t i = 0; i < e.fragments.size(); ++i) {
        const Fragment& f = e.fragments[i];
        out.push_back(printf("-- fragment %zu%s", i + 1, int(i) == e.winner ? " (the winner)" : ""));
        for (std::string& line : polygonFormulas(scene, f.polygon)) out.push_back("  " + line);
        for (std::string& line : scanlineFormulas(scene, f.polygon, f.scanline)) out.push_back("  " + line);
        for (std::string& line : pixelFormulas(scene, f.polygon, f.scanline, f.pixel, &f.side, &f.shadow))
            out.push_back("  " + line);
    }
    if (e.pixelShaded) {
        out.push_back("-- Phong shading at this pixel, P = " + format(e.fragments[e.winner].detail.eye, 3));
        for (std::string& line : shadingFormulas(scene.convention, e.shading)) out.push_back("  " + line);
    }
    for (const CornerShading& c : e.corners) {
        out.push_back(printf("-- vertex %d: eye %s, m %s", c.vertex, format(c.eye, 3).c_str(),
                             format(c.normal, 3).c_str()));
        for (std::string& line : shadingFormulas(scene.convention, c.shading)) out.push_back("  " + line);
    }
    return out;
}

}  // namespace rs::gui
