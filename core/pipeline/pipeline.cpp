// core/pipeline/pipeline.cpp: each pass's vertex stage, then the tiler for every face.
#include "core/pipeline/pipeline.h"

#include "core/pipeline/explain.h"
#include "core/pipeline/faces.h"
#include "core/pipeline/vertex_stage.h"
#include "core/pipeline/workers.h"
#include "core/raster/tiler.h"
#include "core/shadow/projected.h"
#include "core/pipeline/shadow_cache.h"
#include "core/shadow/shadow_buffer.h"
#include "core/trace/timeline.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace rs {

namespace {

// Every polygon of a pass, in drawing order: each object's faces (clipped, divided by
// w), then the screen polygons. Each is handed to fill(polygon, settings) as it is made,
// and filled at once (on threads, into the thread's own bands of rows); none is kept.
// (Fill is whatever function the caller passes; the order lives here, once.)
// wanted(object, face) says whether a face is to be made at all (a thread skips the faces
// that cannot reach its rows).
template <class Fill, class Wanted>
void eachPolygon(const Scene& scene, const Pass& pass, const TilerSettings& objectSettings,
                 const std::vector<std::vector<VertexRecord>>& vertices, Fill&& fill, Wanted&& wanted) {
    FaceScratch scratch;
    std::vector<RasterPolygon> pieces;
    if (pass.objects)
        for (int o : drawingOrder(scene))  // (projected shadows right after their receiver)
            for (std::size_t f = 0; f < scene.objects[std::size_t(o)].mesh.faces.size(); ++f) {
                if (!wanted(o, int(f))) continue;
                facePolygons(scene, pass.view, pass.objectSettings, o, int(f), vertices[std::size_t(o)], scratch,
                             pieces);
                for (RasterPolygon& polygon : pieces) fill(polygon, objectSettings);
            }
    if (pass.screenPolygons)
        for (std::size_t i = 0; i < scene.screenPolygons.size(); ++i) {
            screenPolygons(scene, pass.screenSettings, int(i), scratch, pieces);
            for (RasterPolygon& polygon : pieces) fill(polygon, pass.screenSettings);
        }
}

// Rows per band. Every thread sets a polygon up again for each of its bands the polygon
// crosses, so bands are tall: on the teapot at 1024 x 1024 two threads took 2.95 ms with
// bands of 32 rows, 2.71 with 64 and 2.62 with 128.
constexpr int kBandRows = 128;

// Rows ymin .. ymax, margin rows more each way; every row where they go beyond the guard
// band or are not finite (corners lie within it, faces.h; the tiler keeps to the image).
inline std::pair<int, int> rowsAround(float ymin, float ymax, int margin) {
    if (!(ymin >= -2 * kGuardPixels && ymax <= 2 * kGuardPixels)) return {0, 1 << 30};
    return {int(std::floor(ymin)) - margin, int(std::ceil(ymax)) + margin};
}

// The rows a face can reach, from its vertices before it is clipped, for the bands: where
// every vertex is in front of the eye (w > 0), whatever clipping makes of the face lies on
// its edges, so within its vertices' rows (two more each way, for the rounding of the
// window coordinates the clipped corners get). Otherwise every row.
inline std::pair<int, int> faceRowsReached(const Scene& scene, int object, int face,
                                           const std::vector<VertexRecord>& vertices) {
    const std::vector<int>& indices = scene.objects[std::size_t(object)].mesh.faces[std::size_t(face)];
    float ymin = 0, ymax = 0;
    for (std::size_t i = 0; i < indices.size(); ++i) {
        const VertexRecord& v = vertices[std::size_t(indices[i])];
        if (!(v.clip.w > 0)) return {0, 1 << 30};
        ymin = i == 0 ? v.screen.y : std::min(ymin, v.screen.y);
        ymax = i == 0 ? v.screen.y : std::max(ymax, v.screen.y);
    }
    return rowsAround(ymin, ymax, 2);
}

// The rows a polygon can reach (a row more each way than its corners say), for the bands.
inline std::pair<int, int> rowsReached(const RasterPolygon& polygon) {
    float ymin = polygon.corners.empty() ? 0.0f : polygon.corners[0].screen.y, ymax = ymin;
    for (const RasterVertex& v : polygon.corners) {
        ymin = std::min(ymin, v.screen.y);
        ymax = std::max(ymax, v.screen.y);
    }
    return rowsAround(ymin, ymax, 1);
}

// The fast path on several threads: the image in bands of kBandRows rows, band b filled
// by thread b mod threads. Every thread makes every polygon, in the scene's order, and
// fills only the rows of its own bands that the polygon reaches; so each pixel sees the
// same polygons in the same order as on one thread, and the image is the same. Making the
// polygons (clipping, dividing by w) is done once per thread, and nothing is stored: the
// memory is what one thread takes.
// clear: the target is cleared first, each band by its own thread.
void fillOnThreads(const Scene& scene, const Pass& pass, const TilerSettings& objectSettings,
                   const std::vector<std::vector<VertexRecord>>& vertices, Framebuffer& fb, int threads, bool clear) {
    int bands = (fb.height() + kBandRows - 1) / kBandRows;
    threads = std::max(1, std::min({threads, bands, kMaxParts}));
    auto work = [&](int mine) {
        if (clear)
            for (int b = mine; b < bands; b += threads) fb.clearRows(b * kBandRows, b * kBandRows + kBandRows - 1);
        TilerScratch scratch;
        NullSink sink;
        // This thread's bands among those rows lo..hi cross, each handed to band(b).
        auto eachOfMine = [&](std::pair<int, int> rows, auto&& band) {
            int lo = std::max(rows.first, 0), hi = std::min(rows.second, fb.height() - 1);
            for (int b = lo / kBandRows; b <= hi / kBandRows && lo <= hi; ++b)
                if (b % threads == mine) band(b);
        };
        eachPolygon(
            scene, pass, objectSettings, vertices,
            [&](const RasterPolygon& polygon, const TilerSettings& settings) {
                eachOfMine(rowsReached(polygon), [&](int b) {
                    fillPolygon(polygon, settings, fb, scratch, sink, b * kBandRows, b * kBandRows + kBandRows - 1);
                });
            },
            [&](int object, int face) {
                bool reached = false;
                eachOfMine(faceRowsReached(scene, object, face, vertices[std::size_t(object)]), [&](int) { reached = true; });
                return reached;
            });
    };
    runParts(threads, work);
}

// Objects with at least this many vertices are transformed on the fast path's threads,
// a part each (fewer are not worth waking the helpers for).
constexpr std::size_t kVerticesToShare = 256;

// The vertex records kept from pass to pass may have room for twice an object's vertices
// and this many more (64 KB of 156-byte records) before their memory is let go.
constexpr std::size_t kSpareVertexRecords = 420;

// clear: the pass's target is cleared before it draws (a target reused from an earlier frame).
template <class Sink>
void runPass(const Scene& scene, const Pass& pass, int passIndex, std::vector<Framebuffer>& targets, Sink& sink,
             int threads, bool clear) {
    Framebuffer& target = targets[pass.target];
    // The eye pass of a shadow buffer tests against the target the light pass loaded.
    TilerSettings objectSettings = pass.objectSettings;
    if (objectSettings.shadowTarget >= 0) objectSettings.shadowBuffer = &targets[std::size_t(objectSettings.shadowTarget)];
    // The vertex stage: every vertex of every object, through every space, lit.
    sink.stage(StageRecord{StageKind::vertex, passIndex, pass.target, 0, pass.role, ValueLayout{}});
    if (threads <= 0) threads = int(std::min(8u, std::max(1u, std::thread::hardware_concurrency())));
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
    threads = 1;  // the browser's page (docs/web.md): one thread, no std::thread to start
#endif
    // (The records' memory is kept from pass to pass on this thread, each record set afresh
    // to its defaults: new memory for them each frame cost page faults every frame. It is
    // at most twice what this pass's objects need and kSpareVertexRecords more: an object's
    // list that has room for far more is let go, and made anew at its size.)
    static thread_local std::vector<std::vector<VertexRecord>> kept;
    std::vector<std::vector<VertexRecord>>& vertices = kept;
    vertices.resize(pass.objects ? scene.objects.size() : 0);
    for (std::size_t o = 0; o < vertices.size(); ++o) {
        const glm::mat4* lightViewProjection = pass.shadowTest ? &pass.lightViewProjection : nullptr;
        const std::size_t count = scene.objects[o].mesh.positions.size();
        if (vertices[o].capacity() > 2 * count + kSpareVertexRecords) std::vector<VertexRecord>().swap(vertices[o]);
        vertices[o].assign(count, VertexRecord{});
        if (!Sink::records && threads > 1 && count >= kVerticesToShare) {  // the fast path: a part per thread
            const int parts = std::min(threads, kMaxParts);
            runParts(parts, [&](int part) {
                transformVertices(scene, pass.view, int(o), pass.eyeLights, lightViewProjection,
                                  count * std::size_t(part) / std::size_t(parts),
                                  count * std::size_t(part + 1) / std::size_t(parts), vertices[o]);
            });
        } else {
            transformVertices(scene, pass.view, int(o), pass.eyeLights, lightViewProjection, 0, count, vertices[o]);
        }
        if (pass.role == Role::shadowBuffer)  // the light pass: positions only (its tiler tests pseudodepth alone)
            for (VertexRecord& r : vertices[o]) r.fromLight = true, r.color = r.ambient = r.specular = glm::vec3(0);
        if constexpr (Sink::records)
            for (const VertexRecord& r : vertices[o]) sink.vertex(r);
    }

    // The raster stage: each face clipped, divided by w and tiled, then the screen polygons.
    sink.stage(StageRecord{StageKind::raster, passIndex, pass.target, pass.pixelSides, pass.role, pass.objectSettings.layout});
    if (Sink::records || threads == 1) {  // one polygon at a time, as it is made
        if (clear) target.clearRows(0, target.height() - 1);
        TilerScratch scratch;
        eachPolygon(
            scene, pass, objectSettings, vertices,
            [&](const RasterPolygon& polygon, const TilerSettings& settings) {
                fillPolygon(polygon, settings, target, scratch, sink);
            },
            [](int, int) { return true; });
    } else {  // several threads, each filling its own bands of rows
        fillOnThreads(scene, pass, objectSettings, vertices, target, threads, clear);
    }
}

}  // namespace

template <class Sink>
void runPipeline(const Scene& given, std::vector<Framebuffer>& targets, Sink& sink, int threads, const Framebuffer* loaded,
                 bool clearFirst) {
    std::vector<char> toClear(targets.size(), clearFirst ? 1 : 0);  // targets not yet cleared
    // Each pass in turn. A projection pass (projected shadows, Topic 4) makes the faces F',
    // which the passes after it draw as objects of their own, right after their receiver.
    std::vector<Pass> list = passes(given);
    Scene projected;
    const Scene* scene = &given;  // the scene the passes draw
    for (std::size_t p = 0; p < list.size(); ++p) {
        if (list[p].kind == PassKind::project) {
            std::vector<ProjectionRecord> steps;
            projected = withShadows(given, &steps);
            scene = &projected;
            sink.stage(StageRecord{StageKind::projection, int(p), list[p].target, 0, list[p].role, ValueLayout{}});
            if constexpr (Sink::records)
                for (const ProjectionRecord& r : steps) sink.projection(r);
            continue;
        }
        if (loaded && list[p].role == Role::shadowBuffer) {  // the cache's buffer: no loading
            targets[std::size_t(list[p].target)] = *loaded;
            continue;
        }
        bool clear = toClear[std::size_t(list[p].target)] != 0;
        toClear[std::size_t(list[p].target)] = 0;
        runPass(*scene, list[p], int(p), targets, sink, threads, clear);
    }
}

template void runPipeline<NullSink>(const Scene&, std::vector<Framebuffer>&, NullSink&, int, const Framebuffer*, bool);
template void runPipeline<Recorder>(const Scene&, std::vector<Framebuffer>&, Recorder&, int, const Framebuffer*, bool);
template void runPipeline<PixelProbe>(const Scene&, std::vector<Framebuffer>&, PixelProbe&, int, const Framebuffer*, bool);
template void runPipeline<StreamSink>(const Scene&, std::vector<Framebuffer>&, StreamSink&, int, const Framebuffer*, bool);
template void runPipeline<CountSink>(const Scene&, std::vector<Framebuffer>&, CountSink&, int, const Framebuffer*, bool);

Image render(const Scene& scene, ShadowCache& cache, int threads) {
    if (!usesShadowBuffer(scene)) return render(scene, threads);
    const Framebuffer& loaded = cache.buffer(scene);
    std::vector<Framebuffer> targets = clearedTargets(scene);
    NullSink sink;
    runPipeline(scene, targets, sink, threads, &loaded);
    return std::move(targets[0].color);
}

Scene drawnScene(const Scene& scene) {
    for (const Pass& pass : passes(scene))
        if (pass.kind == PassKind::project) return withShadows(scene);
    return scene;
}

Framebuffer loadedShadowBuffer(const Scene& scene) {
    std::vector<Framebuffer> targets = clearedTargets(scene);
    std::size_t buffer = std::size_t(targetOf(Role::shadowBuffer));
    if (targets.size() <= buffer) return Framebuffer();
    NullSink sink;
    runPipeline(scene, targets, sink, 1);
    return std::move(targets[buffer]);
}

namespace {

// Targets made for this scene before (clearedTargets'): the same sizes, kinds and clear color.
bool reusable(const Scene& scene, const std::vector<Framebuffer>& targets) {
    bool shadow = usesShadowBuffer(scene);
    if (targets.size() != (shadow ? 2u : 1u)) return false;
    const Framebuffer& image = targets[0];
    std::array<std::uint8_t, 3> c{toByte(scene.background.r), toByte(scene.background.g), toByte(scene.background.b)};
    if (image.width() != scene.width || image.height() != scene.height || !image.hasColor() || image.clearColor() != c)
        return false;
    int n = scene.shadows.resolution;
    return !shadow || (!targets[1].hasColor() && targets[1].width() == n && targets[1].height() == n);
}

}  // namespace

const Image& render(const Scene& scene, std::vector<Framebuffer>& targets, int threads) {
    NullSink sink;
    if (reusable(scene, targets)) {
        runPipeline(scene, targets, sink, threads, nullptr, true);
    } else {
        targets = clearedTargets(scene);
        runPipeline(scene, targets, sink, threads);
    }
    return targets[0].color;
}

Image render(const Scene& scene, int threads) {
    std::vector<Framebuffer> targets = clearedTargets(scene);
    NullSink sink;
    runPipeline(scene, targets, sink, threads);
    return std::move(targets[0].color);
}

void record(const Scene& scene, Timeline& into) {
    // (Into the frames of the last recording, cleared, where they are this scene's sizes.)
    std::vector<Framebuffer>& targets = into.drawnInto();
    if (reusable(scene, targets)) {
        for (Framebuffer& t : targets) t.clearRows(0, t.height() - 1);
    } else {
        targets = clearedTargets(scene);
    }
    into.reset(targets);
    Recorder recorder{into, targets};
    try {
        runPipeline(scene, targets, recorder);
    } catch (const RecordingOverBudget&) {
        // The timeline keeps every step committed before the budget ran out.
    }
}

void stream(const Scene& scene, const std::function<bool(const StreamStep&)>& see) {
    std::vector<Framebuffer> targets = clearedTargets(scene);
    StreamSink sink;
    sink.see = see;
    try {
        runPipeline(scene, targets, sink);
    } catch (const StreamEnd&) {
        // `see` had seen enough.
    }
}

std::string budgetMessage(const Scene& scene, const Timeline& timeline) {
    RunCounts whole = countRun(scene);
    auto mb = [](std::int64_t bytes) { return std::to_string((bytes + (1 << 20) - 1) >> 20) + " MB"; };
    return "the recording stopped after " + std::to_string(timeline.stepCount()) + " of " +
           std::to_string(whole.steps) + " steps: the whole would take " + mb(whole.bytes) + ", over its budget of " +
           mb(timeline.budget);
}

RunCounts countRun(const Scene& scene) {
    std::vector<Framebuffer> targets = clearedTargets(scene);
    CountSink sink;
    sink.width = scene.width;
    sink.writes.assign(std::size_t(scene.width) * scene.height, 0);
    runPipeline(scene, targets, sink);
    RunCounts c = sink.counts;
    addPixelsWritten(sink.writes, c.fills);
    std::int64_t events = c.steps - c.fills.pixelRecords;
    c.bytes = Timeline::bytesFor(events, c.vertices, c.projections, c.polygons, c.scanlines, c.scanlineNumberBytes,
                                 c.fills.pixelRecords, c.sideBytes, targets);
    return c;
}

Timeline record(const Scene& scene) {
    Timeline timeline;
    record(scene, timeline);
    return timeline;
}

}  // namespace rs
