// app/gui/formulas_geometry.cpp: a vertex's, a projection step's and a polygon's formulas
// (formulas.h).
#include "app/gui/formulas.h"

#include "app/gui/formulas_text.h"
#include "core/trace/span_values.h"

namespace rs::gui {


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
}  // namespace rs::gui
