// core/raster/tiler.cpp: the records the tiler reports: a polygon's before its loops, a
// scan line's, and what the fragment step knew at a pixel.
#include "core/raster/tiler.h"

namespace rs::tiler {

PolygonRecord polygonRecord(const RasterPolygon& polygon, const PolygonEdges& edges, const TilerSettings& s) {
    PolygonRecord r;
    r.object = polygon.object;
    r.face = polygon.face;
    r.part = polygon.part;
    r.ybott = edges.ybott;
    r.ytop = edges.ytop;
    r.cornerCount = int(polygon.corners.size());
    for (int i = 0; i < std::min(r.cornerCount, kMaxRecordedCorners); ++i) {
        const RasterVertex& v = polygon.corners[i];
        r.corners[i] = CornerRecord{v.screen, v.depth, glm::vec3(v.values.vec3(s.layout, Slot::color)),
                                    glm::vec3(v.values.vec3(s.layout, Slot::normal)), v.invW, v.faceCorner,
                                    glm::vec2(v.values.vec2(s.layout, Slot::texcoord)),
                                    glm::vec3(v.values.vec3(s.layout, Slot::specular))};
    }
    r.flatColor = polygon.flatColor;
    r.flatCorner = polygon.flatCorner;
    r.flatSpecular = polygon.flatSpecular;
    r.splitSpecular = polygon.splitSpecular;
    r.shadowOf = polygon.shadowOf;
    r.shadowTested = s.shadowBuffer != nullptr;
    r.depthOnly = !s.writeColor;
    r.flatAmbient = polygon.flatAmbient;
    r.clipped = polygon.clipped;
    r.perspective = s.perspective;
    r.textured = polygon.texture.texture >= 0 && s.layout.has(Slot::texcoord);
    r.stepping = s.stepping;
    r.correctEvery = s.correctEvery;
    r.depthTest = s.depthTest;
    r.lit = s.lit;
    r.noArea = edges.noArea;
    r.betweenRows = edges.betweenRows;
    return r;
}


ScanlineRecord scanlineRecord(int ys, const Span& span, const EdgePoint& left, const EdgePoint& right,
                              const ValueLayout& layout) {
    ScanlineRecord r;
    r.ys = ys;
    r.xleft = span.ends.xleft;
    r.xright = span.ends.xright;
    r.xl = float(left.x);
    r.xr = float(right.x);
    r.leftEdge = span.ends.leftEdge;
    r.rightEdge = span.ends.rightEdge;
    r.leftLower = left.crossing.lower;
    r.leftUpper = left.crossing.upper;
    r.rightLower = right.crossing.lower;
    r.rightUpper = right.crossing.upper;
    r.fleft = float(left.crossing.f);
    r.fright = float(right.crossing.f);
    Values l = divided(left.value, layout), rr = divided(right.value, layout);
    r.colorleft = glm::vec3(l.vec3(layout, Slot::color));
    r.colorright = glm::vec3(rr.vec3(layout, Slot::color));
    if (span.ends.xright > span.ends.xleft)
        r.colorinc = (r.colorright - r.colorleft) / float(span.ends.xright - span.ends.xleft);
    r.mleft = glm::vec3(l.vec3(layout, Slot::normal));
    r.mright = glm::vec3(rr.vec3(layout, Slot::normal));
    r.qleft = float(left.value.q);
    r.qright = float(right.value.q);
    r.q0 = span.kernel.q;
    r.qinc = span.kernel.qInc;
    r.cq0 = {span.kernel.c[0], span.kernel.c[1], span.kernel.c[2]};
    r.cqinc = {span.kernel.cInc[0], span.kernel.cInc[1], span.kernel.cInc[2]};
    r.g0 = float(span.g);
    r.ginc = float(span.dg);
    if (layout.has(Slot::texcoord)) {
        r.stleft = glm::vec2(l.vec2(layout, Slot::texcoord));
        r.stright = glm::vec2(rr.vec2(layout, Slot::texcoord));
        glm::dvec2 st0 = span.start.vec2(layout, Slot::texcoord), stinc = span.inc.vec2(layout, Slot::texcoord);
        r.stq0 = glm::dvec3(st0, span.start.q);
        r.stqinc = glm::dvec3(stinc, span.inc.q);
    }
    if (layout.has(Slot::specular)) {
        r.specleft = glm::vec3(l.vec3(layout, Slot::specular));
        r.specright = glm::vec3(rr.vec3(layout, Slot::specular));
        r.spq0 = span.spq0;
        r.spqinc = span.spqinc;
    }
    if (layout.has(Slot::lightClip) || layout.has(Slot::ambient)) {
        r.lcq0 = span.lcq0;
        r.lcqinc = span.lcqinc;
        r.amq0 = span.amq0;
        r.amqinc = span.amqinc;
        r.dq0 = span.spq0.w;
        r.dqinc = span.spqinc.w;
    }
    return r;
}

// What the fragment step knew at a pixel, as its record keeps it (record/records.h).
FragmentRecord fragmentRecord(const TilerSettings& s, const FragmentIn& in, const FragmentOut& out,
                              const ShadowLookup& look) {
    FragmentRecord f;
    f.m = out.m;
    f.P = in.P;
    f.shaded = out.shaded;
    f.specular = out.specular;
    f.st = in.st;
    f.texture = out.texture;
    f.texel = out.texel;
    if (s.shadowBuffer && s.layout.has(Slot::lightClip)) {
        f.shadow = std::uint8_t(kShadowTested | (look.inside ? kShadowInside : 0) | (look.shadowed ? kShadowed : 0));
        f.i = std::int16_t(look.i);
        f.j = std::int16_t(look.j);
        f.lightClip = glm::vec4(look.lightClip);
        glm::dvec4 world = s.lightClipToWorld * look.lightClip;
        if (world.w != 0 && std::isfinite(world.w)) {
            f.lightWorld = glm::vec3(glm::dvec3(world) / world.w);
            f.shadow |= kShadowLocated;
        }
        f.D = look.D;
        f.d = look.d;
    }
    return f;
}

}  // namespace rs::tiler
