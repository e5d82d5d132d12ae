// core/pipeline/pipeline.h: a whole scene through its passes (pass.h), each a vertex
// stage and the tiler.
//
// Each pass runs two stages and reports them to one sink (record/sink.h):
//   vertex: every vertex of every object, model -> world -> eye -> clip -> screen, lit;
//   raster: each face cut by the near and far planes, divided by w, and filled by the
//           tiler into the pass's target; then the screen polygons, in order, with no
//           depth test.
// In the opengl convention a face is first split into triangles, as OpenGL fills it (a
// quad into 0 1 3 and 1 2 3, a larger polygon into a fan around corner 0; glref hands
// OpenGL the same triangles), so that Gouraud colors are interpolated over the same
// triangles llvmpipe fills; the textbook convention fills the whole face, as the notes'
// tiler does.
// The fast path (render) and the recorder (record) walk the same passes in the same
// order with the same code: runPipeline, with a NullSink or a Recorder.
#pragma once

#include <string>
#include <vector>

#include "core/pipeline/pass.h"
#include "core/image/framebuffer.h"
#include "core/scene/scene.h"
#include "core/trace/stream.h"
#include "core/trace/timeline.h"

namespace rs {

// Runs the scene's passes into targets (clearedTargets(scene), or frames drawn since)
// and reports to sink. With the NullSink the tiler fills the image a band of rows at a
// time on `threads` threads (0: one per processor, at most 8); the image is the same,
// bit for bit, whatever the number of threads, and the same as a recording's.
// Instantiated for NullSink, Recorder and PixelProbe.
// loaded: a shadow buffer already loaded for this scene (ShadowCache): the light pass is
// not run again, its target takes this.
// clearFirst: targets are of the right sizes but hold an earlier frame; each is cleared by
// the first pass that draws into it (on threads, each band by the thread that fills it).
template <class Sink>
void runPipeline(const Scene& scene, std::vector<Framebuffer>& targets, Sink& sink, int threads = 1,
                 const Framebuffer* loaded = nullptr, bool clearFirst = false);

// The scene a run of its passes draws: the scene itself or, where a projection pass runs
// first (projected shadows), the scene with the faces F' that pass makes, each an object
// of its own: the objects a recording's records name.
Scene drawnScene(const Scene& scene);

// The fast path: the scene's final image.
// The shadow buffer d[i][j] of a scene drawn with one (its light pass's target), loaded by
// the fast path; an empty Framebuffer for a scene without.
Framebuffer loadedShadowBuffer(const Scene& scene);

Image render(const Scene& scene, int threads = 0);
// The same into targets kept from frame to frame (a viewer playing, a benchmark): where
// they are of the scene's sizes their memory is reused, each cleared in the pass that
// draws into it, else they are made anew. The image is targets[0].color, the same as
// render(scene) gives.
const Image& render(const Scene& scene, std::vector<Framebuffer>& targets, int threads = 0);
// The same with the shadow buffer from a cache: loaded only when what the light sees changed.
class ShadowCache;
Image render(const Scene& scene, ShadowCache& cache, int threads = 0);

// The same run, recorded: every step of every stage, ready to step through. A recording
// stops at the timeline's memory budget (Timeline::budget): then the timeline holds the
// steps that fitted, and says truncated().
Timeline record(const Scene& scene);
// The same, into an existing timeline, reusing its memory (and keeping its budget).
void record(const Scene& scene, Timeline& into);

// The same run, one step at a time, handed to `see` as it happens and kept nowhere; the
// run stops as soon as `see` returns false (stream.h).
void stream(const Scene& scene, const std::function<bool(const StreamStep&)>& see);

// For a truncated recording: one line saying where it stopped and what the whole would
// take, e.g. "the recording stopped after 67371268 of 263169002 steps: the whole would
// take 6439 MB, over its budget of 2048 MB".
std::string budgetMessage(const Scene& scene, const Timeline& timeline);

// The same run, counted: how many records of each kind it makes, the image's fill counts,
// and how many bytes a Timeline of it would take. Memory: one byte per image pixel.
RunCounts countRun(const Scene& scene);

}  // namespace rs
