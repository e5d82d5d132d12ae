// core/pipeline/faces.cpp: choose the flat color, split as OpenGL does, clip, divide by w.
#include "core/pipeline/faces.h"

#include "core/pipeline/vertex_stage.h"

namespace rs {

namespace {

// The corners of each piece: opengl splits quads and polygons into triangles, each with
// the face's provoking vertex last (quad: 0 1 3 and 1 2 3; polygon: a fan i, i+1, 0), as
// glref hands them to OpenGL.
std::vector<std::vector<int>> pieces(std::size_t n, Convention convention) {
    std::vector<std::vector<int>> out;
    if (convention == Convention::textbook || n == 3) {
        std::vector<int> all(n);
        for (std::size_t i = 0; i < n; ++i) all[i] = int(i);
        out.push_back(all);
    } else if (n == 4) {
        out = {{0, 1, 3}, {1, 2, 3}};
    } else {
        for (int i = 1; i + 1 < int(n); ++i) out.push_back({i, i + 1, 0});
    }
    return out;
}

// Which corner gives flat shading its color.
std::size_t flatCorner(std::size_t n, Convention convention) {
    if (convention == Convention::textbook) return 0;
    return n == 3 || n == 4 ? n - 1 : 0;
}

// A clipped piece to the tiler's corners: divide by w and apply the viewport (3D), or
// keep the window coordinates as given (screen polygons).
void toRaster(const std::vector<ClipVertex>& clipped, const Scene& scene, bool divide, RasterPolygon& out) {
    out.corners.clear();
    for (const ClipVertex& c : clipped) {
        RasterVertex v;
        if (divide) {
            if (!(c.clip.w > 0)) { out.corners.clear(); return; }
            glm::vec3 window = toWindow(c.clip, scene.width, scene.height);
            v.screen = glm::vec2(window);
            v.depth = window.z;
            v.invW = 1.0f / c.clip.w;
        } else {
            v.screen = glm::vec2(c.clip);
            v.depth = 0.5f;  // glOrtho(..., -1, 1) puts z = 0 at window depth 0.5
        }
        v.color = c.color;
        v.normal = c.normal;
        v.eye = c.eye;
        out.corners.push_back(v);
    }
}

// Split, clip and convert; `proto` carries the ids and the flat color.
void assemble(const std::vector<ClipVertex>& corners, const Scene& scene, bool divide,
              const RasterPolygon& proto, FaceScratch& scratch, std::vector<RasterPolygon>& out) {
    std::vector<std::vector<int>> parts = pieces(corners.size(), scene.convention);
    for (std::size_t p = 0; p < parts.size(); ++p) {
        scratch.polygon.clear();
        for (int k : parts[p]) scratch.polygon.push_back(corners[k]);
        RasterPolygon polygon = proto;
        polygon.part = int(p);
        polygon.clipped = clipPolygon(scratch.polygon, scratch.planes, scratch.scratch);
        toRaster(scratch.polygon, scene, divide, polygon);
        if (!polygon.corners.empty()) out.push_back(std::move(polygon));
    }
}

}  // namespace

void facePolygons(const Scene& scene, int object, int face, const std::vector<VertexRecord>& vertices,
                  FaceScratch& scratch, std::vector<RasterPolygon>& out) {
    out.clear();
    const std::vector<int>& face_ = scene.objects[object].mesh.faces[face];
    if (face_.size() < 3) return;
    // The view volume: near and far planes, and the guard band around the image.
    float gx = 1 + 2 * kGuardPixels / scene.width, gy = 1 + 2 * kGuardPixels / scene.height;
    scratch.planes = viewVolumePlanes(gx, gy);

    std::vector<ClipVertex> corners;
    for (int index : face_) {
        const VertexRecord& r = vertices[index];
        corners.push_back(ClipVertex{r.clip, r.eye, r.normal, r.color});
    }
    RasterPolygon proto;
    proto.object = object;
    proto.face = face;
    proto.material = scene.objects[object].material;
    proto.flatColor = corners[flatCorner(corners.size(), scene.convention)].color;
    assemble(corners, scene, true, proto, scratch, out);
}

void screenPolygons(const Scene& scene, int index, FaceScratch& scratch, std::vector<RasterPolygon>& out) {
    out.clear();
    const ScreenPolygon& given = scene.screenPolygons[index];
    if (given.vertices.size() < 3) return;
    // Window coordinates as clip coordinates with w = 1; the guard band in pixels.
    float W = float(scene.width), H = float(scene.height);
    scratch.planes = {{1, 0, 0, kGuardPixels}, {-1, 0, 0, W + kGuardPixels},
                      {0, 1, 0, kGuardPixels}, {0, -1, 0, H + kGuardPixels}};
    std::vector<ClipVertex> corners;
    for (std::size_t i = 0; i < given.vertices.size(); ++i)
        corners.push_back(ClipVertex{glm::vec4(given.vertices[i], 0, 1), glm::vec3(0),
                                     glm::vec3(0, 0, 1), given.colors[i]});
    RasterPolygon proto;
    proto.object = -1;
    proto.face = index;
    proto.flatColor = corners[flatCorner(corners.size(), scene.convention)].color;
    assemble(corners, scene, false, proto, scratch, out);
}

}  // namespace rs
