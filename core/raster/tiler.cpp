// core/raster/tiler.cpp: the polygon record the tiler reports before its loops.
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

}  // namespace rs::tiler
