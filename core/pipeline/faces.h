// core/pipeline/faces.h: from a mesh face to the polygons the tiler fills.
//
// The face's corners are taken from the vertex stage, with the values the pass carries
// (values.h); its flat color is chosen (textbook: the first corner's, "the color of one
// of the vertices"; opengl: the provoking vertex, the last of a triangle or quad, the
// first of a larger polygon); in the opengl convention it is split into OpenGL's
// triangles; each piece is clipped and divided by w, for the pass's view.
#pragma once

#include <vector>

#include "core/pipeline/clip.h"
#include "core/pipeline/pass.h"
#include "core/raster/raster_polygon.h"
#include "core/record/records.h"

namespace rs {

// Space reused from face to face (so that the fast path does not allocate per face).
struct FaceScratch {
    std::vector<ClipVertex> corners, polygon, scratch;
    std::vector<std::vector<int>> pieces;
    std::vector<std::uint8_t> inside;     // each corner: inside every plane
    std::vector<ClipPlane> volumePlanes;  // for a view of volumeSize
    glm::ivec2 volumeSize{0, 0};
    std::vector<ClipPlane> guardPlanes;   // screen polygons: the guard band of an image of guardSize
    glm::ivec2 guardSize{0, 0};
};

// A vertex's values, the slots the pass carries (settings.layout), from what the vertex
// stage found there and the pass's lights (in its eye space).
Values cornerValues(const VertexRecord& v, const TilerSettings& settings);
void cornerValues(const VertexRecord& v, const TilerSettings& settings, Values& into);  // (in place)

// The polygons of face `face` of object `object` seen through `view`, appended to out
// (which is cleared first).
void facePolygons(const Scene& scene, const View& view, const TilerSettings& settings, int object, int face,
                  const std::vector<VertexRecord>& vertices, FaceScratch& scratch, std::vector<RasterPolygon>& out);

// The polygons of screen polygon `index` (given in window coordinates, so never divided
// by w, and cut only if it reaches past the guard band), appended to out (cleared first).
void screenPolygons(const Scene& scene, const TilerSettings& settings, int index, FaceScratch& scratch,
                    std::vector<RasterPolygon>& out);

// The guard band, in pixels beyond each side of the image.
inline constexpr float kGuardPixels = 1 << 20;

}  // namespace rs
