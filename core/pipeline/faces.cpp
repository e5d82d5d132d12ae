// core/pipeline/faces.cpp: choose the flat color, split as OpenGL does, clip, divide by w.
#include "core/pipeline/faces.h"

#include "core/pipeline/vertex_stage.h"

namespace rs {

namespace {

// The corners of each piece: opengl splits quads and polygons into triangles, each with
// the face's provoking vertex last (quad: 0 1 3 and 1 2 3; polygon: a fan i, i+1, 0), as
// glref hands them to OpenGL. (pieces keeps its capacity from face to face.)
void splitFace(std::size_t n, Convention convention, std::vector<std::vector<int>>& pieces) {
    if (convention == Convention::textbook || n == 3) {
        pieces.resize(1);
        pieces[0].resize(n);
        for (std::size_t i = 0; i < n; ++i) pieces[0][i] = int(i);
    } else if (n == 4) {
        pieces.resize(2);
        pieces[0].assign({0, 1, 3});
        pieces[1].assign({1, 2, 3});
    } else {
        pieces.resize(n - 2);
        for (int i = 1; i + 1 < int(n); ++i) pieces[i - 1].assign({i, i + 1, 0});
    }
}

// Which corner gives flat shading its color.
std::size_t flatCorner(std::size_t n, Convention convention) {
    if (convention == Convention::textbook) return 0;
    return n == 3 || n == 4 ? n - 1 : 0;
}

// A clipped piece to the tiler's corners: divide by w and apply the viewport (3D), or
// keep the window coordinates as given (screen polygons). False if a corner has w <= 0.
// (out's corners are kept from polygon to polygon, and only z, q and the layout's numbers
// of each value set are copied.)
// pick: which of `clipped` are the polygon's corners, in order (null: all of them).
bool toRaster(const std::vector<ClipVertex>& clipped, const std::vector<int>* pick, glm::ivec2 size, bool divide,
              const ValueLayout& layout, RasterPolygon& out) {
    const std::size_t n = pick ? pick->size() : clipped.size();
    out.corners.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const ClipVertex& c = clipped[pick ? std::size_t((*pick)[i]) : i];
        RasterVertex& v = out.corners[i];
        if (divide) {
            if (!(c.clip.w > 0)) return false;
            glm::vec3 window = c.windowed ? c.window : toWindow(c.clip, size.x, size.y);
            v.screen = glm::vec2(window);
            v.depth = window.z;
            v.invW = 1.0f / c.clip.w;
        } else {
            v.screen = glm::vec2(c.clip);
            v.depth = 0.5f;  // glOrtho(..., -1, 1) puts z = 0 at window depth 0.5
            v.invW = 1;
        }
        v.values.z = c.values.z, v.values.q = c.values.q;
        for (int k = 0; k < layout.count; ++k) v.values.a[std::size_t(k)] = c.values.a[std::size_t(k)];
        v.faceCorner = c.faceCorner;
    }
    return !out.corners.empty();
}

// Split, clip and convert the face in scratch.corners; `proto` carries the ids and the
// flat color. out's polygons are reused, so their corner lists keep their memory.
void assemble(Convention convention, glm::ivec2 size, bool divide, const std::vector<ClipPlane>& planes,
              const ValueLayout& layout, const RasterPolygon& proto, FaceScratch& scratch,
              std::vector<RasterPolygon>& out) {
    splitFace(scratch.corners.size(), convention, scratch.pieces);
    std::size_t count = 0;
    // One piece that is the face itself (a triangle; the textbook's whole polygon) is
    // clipped where it lies, with no copy of its corners.
    bool whole = scratch.pieces.size() == 1 && scratch.pieces[0].size() == scratch.corners.size();
    for (std::size_t k = 0; whole && k < scratch.pieces[0].size(); ++k) whole = scratch.pieces[0][k] == int(k);
    // Which corners are inside every plane: a piece made of those alone needs no clipping,
    // and is converted from the face's corners where they lie.
    scratch.inside.resize(scratch.corners.size());
    for (std::size_t k = 0; k < scratch.corners.size(); ++k) scratch.inside[k] = insideAll(scratch.corners[k], planes);
    for (std::size_t p = 0; p < scratch.pieces.size(); ++p) {
        const std::vector<int>& piece = scratch.pieces[p];
        bool pieceInside = true;
        for (int k : piece) pieceInside &= bool(scratch.inside[std::size_t(k)]);
        bool clipped = false;
        const std::vector<ClipVertex>* from = &scratch.polygon;
        const std::vector<int>* pick = nullptr;
        if (pieceInside) {
            from = &scratch.corners, pick = whole ? nullptr : &piece;
        } else {
            if (whole) {
                scratch.polygon.swap(scratch.corners);  // (scratch.corners is made anew for the next face)
            } else {
                scratch.polygon.clear();
                for (int k : piece) scratch.polygon.push_back(scratch.corners[std::size_t(k)]);
            }
            clipped = clipPolygon(scratch.polygon, planes, layout, scratch.scratch);
        }
        if (out.size() <= count) out.emplace_back();
        RasterPolygon& polygon = out[count];
        if (!toRaster(*from, pick, size, divide, layout, polygon)) continue;
        polygon.flatColor = proto.flatColor;
        polygon.flatCorner = proto.flatCorner;
        polygon.flatSpecular = proto.flatSpecular;
        polygon.flatAmbient = proto.flatAmbient;
        polygon.splitSpecular = proto.splitSpecular;
        polygon.shadowOf = proto.shadowOf;
        polygon.object = proto.object;
        polygon.face = proto.face;
        polygon.material = proto.material;
        polygon.texture = proto.texture;
        polygon.part = int(p);
        polygon.clipped = clipped;
        ++count;
    }
    out.resize(count);
}

}  // namespace

void cornerValues(const VertexRecord& v, const TilerSettings& settings, Values& values) {
    const ValueLayout& layout = settings.layout;
    values.z = 0, values.q = 1;
    for (int i = 0; i < layout.count; ++i) values.a[std::size_t(i)] = 0;
    values.set(layout, Slot::color, v.color);
    values.set(layout, Slot::normal, v.normal);
    values.set(layout, Slot::eye, v.eye);
    values.set2(layout, Slot::texcoord, v.texcoord);  // the vertex's glTexCoord2f
    values.set(layout, Slot::specular, v.specular);
    values.set4(layout, Slot::lightClip, glm::dvec4(v.lightClip));
    values.set(layout, Slot::ambient, v.ambient);
    if (layout.has(Slot::toLight) && settings.lightCount > 0) {  // s at the corner, unit length
        const glm::vec4& L = settings.lights[0].position;
        glm::vec3 s = L.w != 0 ? glm::vec3(L) / L.w - v.eye : glm::vec3(L);
        float length = glm::length(s);
        values.set(layout, Slot::toLight, length > 0 ? s / length : s);
    }
}
Values cornerValues(const VertexRecord& v, const TilerSettings& settings) {
    Values values;
    cornerValues(v, settings, values);
    return values;
}

void facePolygons(const Scene& scene, const View& view, const TilerSettings& settings, int object, int face,
                  const std::vector<VertexRecord>& vertices, FaceScratch& scratch, std::vector<RasterPolygon>& out) {
    const ValueLayout& layout = settings.layout;
    const std::vector<int>& indices = scene.objects[object].mesh.faces[face];
    if (indices.size() < 3) { out.clear(); return; }
    // The view volume: near and far planes, and the guard band around the view's picture.
    glm::ivec2 size(view.width, view.height);
    if (scratch.volumeSize != size) {
        float gx = 1 + 2 * kGuardPixels / float(size.x), gy = 1 + 2 * kGuardPixels / float(size.y);
        scratch.volumePlanes = viewVolumePlanes(gx, gy);
        scratch.volumeSize = size;
    }
    scratch.corners.resize(indices.size());  // (kept from face to face: each corner written in place)
    for (std::size_t i = 0; i < indices.size(); ++i) {
        const VertexRecord& r = vertices[indices[i]];
        ClipVertex& c = scratch.corners[i];
        c.clip = r.clip;
        cornerValues(r, settings, c.values);
        c.faceCorner = int(i);
        c.window = r.screen;  // (the vertex stage's toWindow(r.clip) for this view, where w > 0)
        c.windowed = r.clip.w > 0;
    }
    RasterPolygon proto;
    proto.object = object;
    proto.face = face;
    proto.material = scene.objects[object].material;
    proto.texture = scene.objects[object].texture;
    proto.flatCorner = int(flatCorner(indices.size(), scene.convention));
    proto.flatColor = vertices[indices[proto.flatCorner]].color;
    proto.flatSpecular = vertices[indices[proto.flatCorner]].specular;
    proto.flatAmbient = vertices[indices[proto.flatCorner]].ambient;
    proto.splitSpecular = splitsSpecular(scene, scene.objects[object]);
    proto.shadowOf = scene.objects[object].shadowOf;
    assemble(scene.convention, size, true, scratch.volumePlanes, layout, proto, scratch, out);
}

void screenPolygons(const Scene& scene, const TilerSettings& settings, int index, FaceScratch& scratch,
                    std::vector<RasterPolygon>& out) {
    const ValueLayout& layout = settings.layout;
    const ScreenPolygon& given = scene.screenPolygons[index];
    if (given.vertices.size() < 3) { out.clear(); return; }
    // Window coordinates as clip coordinates with w = 1; the guard band in pixels.
    glm::ivec2 size(scene.width, scene.height);
    if (scratch.guardSize != size || scratch.guardPlanes.empty()) {
        float W = float(scene.width), H = float(scene.height);
        scratch.guardPlanes = {{1, 0, 0, kGuardPixels}, {-1, 0, 0, W + kGuardPixels},
                               {0, 1, 0, kGuardPixels}, {0, -1, 0, H + kGuardPixels}};
        scratch.guardSize = size;
    }
    scratch.corners.resize(given.vertices.size());
    VertexRecord v;
    v.normal = glm::vec3(0, 0, 1);
    for (std::size_t i = 0; i < given.vertices.size(); ++i) {
        v.color = given.colors[i];
        ClipVertex& c = scratch.corners[i];
        c.clip = glm::vec4(given.vertices[i], 0, 1);
        cornerValues(v, settings, c.values);
        c.faceCorner = int(i);
        c.windowed = false;
    }
    RasterPolygon proto;
    proto.object = -1;
    proto.face = index;
    proto.flatCorner = int(flatCorner(given.vertices.size(), scene.convention));
    proto.flatColor = given.colors[proto.flatCorner];
    assemble(scene.convention, size, false, scratch.guardPlanes, layout, proto, scratch, out);
}

}  // namespace rs
