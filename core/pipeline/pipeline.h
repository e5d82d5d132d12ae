// core/pipeline/pipeline.h: a whole scene through the vertex stage and the tiler.
//
// The stages run in order and report to one sink (trace/sink.h):
//   vertex: every vertex of every object, model -> world -> eye -> clip -> screen, lit;
//   raster: each face cut by the near and far planes, divided by w, and filled by the
//           tiler; then the screen polygons, in order, with no depth test.
// In the opengl convention a face is first split into triangles, as OpenGL fills it (a
// quad into 0 1 3 and 1 2 3, a larger polygon into a fan around corner 0; glref hands
// OpenGL the same triangles), so that Gouraud colors are interpolated over the same
// triangles llvmpipe fills; the textbook convention fills the whole face, as the notes'
// tiler does.
#pragma once

#include "core/raster/framebuffer.h"
#include "core/raster/raster_polygon.h"
#include "core/scene/scene.h"
#include "core/trace/timeline.h"

namespace rs {

// The tiler's settings for this scene's 3D objects (screenPolygons: for its screen polygons).
TilerSettings tilerSettings(const Scene& scene, const std::vector<Light>& eyeLights,
                            bool screenPolygons);

// Runs the scene into fb (already cleared to the background) and reports to sink.
// Instantiated for NullSink, Recorder and PixelProbe.
template <class Sink>
void runPipeline(const Scene& scene, Framebuffer& fb, Sink& sink);

// The fast path: the scene's final image. It fills the image a band of rows at a time,
// on `threads` threads (0: one per processor, at most 8); the image is the same, bit for
// bit, whatever the number of threads, and the same as runPipeline's.
Image render(const Scene& scene, int threads = 0);
// The same into fb, which must be the scene's size and already cleared.
void renderInto(const Scene& scene, Framebuffer& fb, int threads = 0);

// The same run, recorded: every step of every stage, ready to step through.
Timeline record(const Scene& scene);
// The same, into an existing timeline, reusing its memory.
void record(const Scene& scene, Timeline& into);

}  // namespace rs
