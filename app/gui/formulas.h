// app/gui/formulas.h: a record's numbers, written in the notes' own formulas.
//
// The values panel and the pixel inspector show each step as the notes write it, with
// the numbers filled in: "f = (ys + 0.5 - y1) / (y4 - y1) = 0.600", "colorleft =
// lerp(color1, color4, f) = (1.00, 0.60, 0.00)", "I = Ia*rho_a + Id*rho_d*lambert +
// Isp*rho_s*phong^f". Corners are named as the face numbers them, from 1 (cornerLabel). The text
// is ASCII (the app's font has no Greek letters). Nothing here re-runs an algorithm or
// re-derives geometry: the numbers come from records (which corners an edge joins, the
// fractions, how a span steps), from core's functions of records (spanColorAt) or from
// core's shade(); the only arithmetic is the line a formula shows, done on the record's
// own numbers (colorright - colorleft, 1/w at a pixel).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/pipeline/explain.h"
#include "core/scene/scene.h"
#include "core/shadow/shadow_buffer.h"
#include "core/shading/shading.h"
#include "core/record/records.h"

namespace rs::gui {

using Lines = std::vector<std::string>;

// A number printed as all zeros keeps no minus sign: "-0.00" reads "0.00", "-0" "0".
std::string noNegativeZero(std::string text);
std::string format(glm::vec3 v, int decimals = 2);  // "(0.42, 0.13, 0.80)"

// The name of a polygon record's corner i, as the notes number the face's corners: its
// number in the face ("1".."n", so the second triangle of a quad split for OpenGL has
// corners 1, 3, 4), or a letter ("a", "b", ...) for a corner that clipping made.
std::string cornerLabel(const PolygonRecord& p, int i);

// A formula line broken into lines no wider than `width` (as `measure` says), at spaces,
// but never inside a value (a group of numbers in parentheses such as (0.42, 0.13,
// 0.80)) or a number; a continuation is indented four spaces past the line's own indent.
// A word or value wider than the width stays whole on its own line.
Lines wrapFormula(const std::string& line, float width, const std::function<float(const std::string&)>& measure);

// A vertex through the vertex stage: model -> world -> eye -> clip -> screen, and its
// lighting terms (by core's shade(), for the object's material and the scene's lights).
Lines vertexFormulas(const Scene& scene, const VertexRecord& v);

// A polygon begins: ybott, ytop, its corners and (flat shading) its one color.
Lines polygonFormulas(const Scene& scene, const PolygonRecord& p);

// A projection step (Topic 4): V -> V' from the light onto the plane, or the face F' made.
Lines projectionFormulas(const ProjectionRecord& r);

// A scan line begins: where its center ys + 0.5 crosses the left and right edges, the
// fractions f, xleft and xright, and colorleft, colorright, colorinc (or mleft, mright).
Lines scanlineFormulas(const Scene& scene, const PolygonRecord& p, const ScanlineRecord& s);

// A pixel is decided: its value (c = colorleft + (x - xleft) * colorinc, or the
// perspective-correct value, at full precision from the scan-line record; Phong: m and P
// from the pixel's side data), the depth test (objects only), and the old and new color.
// shadow: the shadow buffer's test at this pixel (a polygon whose record says
// shadowTested), looked up by core from the scan line's record and the loaded buffer.
Lines pixelFormulas(const Scene& scene, const PolygonRecord& p, const ScanlineRecord& s, const PixelRecord& px,
                    const FragmentRecord* side, const ShadowLookup* shadow = nullptr);

// The shading terms: per light s, m, v, r (or h), lambert, phong, phong^f, and the sum
// I = emission + global ambient + sum over lights of (ambient + diffuse + specular).
Lines shadingFormulas(Convention convention, const Shading& shading);

// The same content as `rasterstep-cli explain`: every fragment at the pixel, the winner,
// and the shading terms behind its color.
Lines explanationFormulas(const Scene& scene, const Explanation& e);

}  // namespace rs::gui
