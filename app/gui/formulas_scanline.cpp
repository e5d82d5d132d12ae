// app/gui/formulas_scanline.cpp: a scan line's formulas (formulas.h): where it crosses
// the edges, the lerps there, how the span steps.
#include "app/gui/formulas.h"

#include "app/gui/formulas_text.h"
#include "core/trace/span_values.h"

namespace rs::gui {

namespace {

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
        glm::vec2 st = (side.name[0] == 'l' ? s.left : s.right).vec2(s.layout, Slot::texcoord);
        if (!perspective)
            out.push_back(printf("  st%s = lerp(st%s, st%s, f) = lerp(%s, %s, %.3f) = %s", n, a, b, format2(lo.texcoord).c_str(),
                                 format2(hi.texcoord).c_str(), side.f, format2(st).c_str()));
        else
            out.push_back(printf("  st%s = lerp(st%s/w%s, st%s/w%s, f) / (1/w) = lerp(%s * %.5f, %s * %.5f, %.3f) / %.5f = %s",
                                 n, a, a, b, b, format2(lo.texcoord).c_str(), lo.invW, format2(hi.texcoord).c_str(),
                                 hi.invW, side.f, q, format2(st).c_str()));
    }
}

}  // namespace


Lines scanlineFormulas(const Scene& scene, const PolygonRecord& p, const ScanlineRecord& s) {
    Lines out;
    out.push_back(printf("scan line ys = %d, its center at y = %.1f", s.ys, s.ys + 0.5f));
    ShadingMode lerped = scene.shading == ShadingMode::phong && !p.lit ? ShadingMode::gouraud : scene.shading;
    if (p.depthOnly) lerped = ShadingMode::flat;  // loading the shadow buffer: only pseudodepth, no values
    const ValueLayout& l = s.layout;
    edgeLines(out, p, s,
              Side{"left", s.leftLower, s.leftUpper, s.fleft, s.xl, s.colorleft, s.left.vec3(l, Slot::normal), s.qleft,
                   s.left.vec3(l, Slot::specular)},
              lerped, p.perspective);
    edgeLines(out, p, s,
              Side{"right", s.rightLower, s.rightUpper, s.fright, s.xr, s.colorright, s.right.vec3(l, Slot::normal),
                   s.qright, s.right.vec3(l, Slot::specular)},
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
    glm::dvec2 st0 = s.start.vec2(l, Slot::texcoord), stinc = s.inc.vec2(l, Slot::texcoord);
    if (p.textured && s.xright >= s.xleft)
        out.push_back(printf("(s/w, t/w, 1/w) from xleft: (%.5f, %.5f, %.5f) + k * (%.6f, %.6f, %.6f), stepped %s",
                             st0.x, st0.y, s.start.q, stinc.x, stinc.y, s.inc.q,
                             p.stepping == TextureStepping::affine      ? "affine: s += sinc between the span's exact ends"
                             : p.stepping == TextureStepping::corrected ? "corrected: exact every few pixels, affine between"
                                                                        : "hyperbolic: divided at each pixel"));
    if (lerped == ShadingMode::gouraud && p.perspective && s.xright >= s.xleft)
        out.push_back(printf("across the span, from xleft: 1/w = %.5f + k * %.6f, color/w = %s + k * %s", s.q0, s.qinc,
                             format(s.cq0, 4).c_str(), format(s.cqinc, 5).c_str()));
    glm::dvec3 sp0 = s.start.vec3(l, Slot::specular), spinc = s.inc.vec3(l, Slot::specular);
    if (lerped == ShadingMode::gouraud && p.splitSpecular && s.xright >= s.xleft)
        out.push_back(printf("specular beside it, from xleft: (specular/w, 1/w) = (%.5f, %.5f, %.5f, %.5f) + k * (%.6f, "
                             "%.6f, %.6f, %.6f)", sp0.x, sp0.y, sp0.z, s.start.q, spinc.x, spinc.y, spinc.z, s.inc.q));
    return out;
}
}  // namespace rs::gui
