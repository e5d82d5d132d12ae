// core/pipeline/pipeline.cpp: the vertex stage for every object, then the tiler for every face.
#include "core/pipeline/pipeline.h"

#include "core/pipeline/explain.h"
#include "core/pipeline/faces.h"
#include "core/pipeline/vertex_stage.h"
#include "core/raster/tiler.h"
#include "core/trace/timeline.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace rs {

TilerSettings tilerSettings(const Scene& scene, const std::vector<Light>& eyeLights,
                            bool screenPolygons) {
    TilerSettings s;
    s.ownership = scene.convention;
    s.perspective = scene.interpolation == Interpolation::byConvention
                        ? scene.convention == Convention::opengl
                        : scene.interpolation == Interpolation::perspective;
    s.shading = scene.shading;
    s.depthTest = !screenPolygons;
    s.renormalize = scene.renormalize;
    s.lit = !screenPolygons && !scene.lights.empty();
    s.lighting = scene.convention;
    s.materials = &scene.materials;
    s.lights = eyeLights.data();
    s.lightCount = int(eyeLights.size());
    s.globalAmbient = scene.globalAmbient;
    return s;
}

template <class Sink>
void runPipeline(const Scene& scene, Framebuffer& fb, Sink& sink) {
    // The vertex stage: every vertex of every object, through every space, lit.
    std::vector<Light> eyeLights = eyeSpaceLights(scene);
    std::vector<std::vector<VertexRecord>> vertices(scene.objects.size());
    sink.stage(Stage::vertex);
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        vertices[o] = transformObject(scene, int(o), eyeLights);
        if constexpr (Sink::records)
            for (const VertexRecord& r : vertices[o]) sink.vertex(r);
    }

    // The raster stage: each face clipped, divided by w and tiled, then the screen polygons.
    sink.stage(Stage::raster);
    FaceScratch scratch;
    TilerScratch edges;
    std::vector<RasterPolygon> polygons;
    TilerSettings objectSettings = tilerSettings(scene, eyeLights, false);
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        for (std::size_t f = 0; f < scene.objects[o].mesh.faces.size(); ++f) {
            facePolygons(scene, int(o), int(f), vertices[o], scratch, polygons);
            for (const RasterPolygon& polygon : polygons)
                fillPolygon(polygon, objectSettings, fb, edges, sink);
        }
    }
    TilerSettings screenSettings = tilerSettings(scene, eyeLights, true);
    for (std::size_t i = 0; i < scene.screenPolygons.size(); ++i) {
        screenPolygons(scene, int(i), scratch, polygons);
        for (const RasterPolygon& polygon : polygons) fillPolygon(polygon, screenSettings, fb, edges, sink);
    }
}

template void runPipeline<NullSink>(const Scene&, Framebuffer&, NullSink&);
template void runPipeline<Recorder>(const Scene&, Framebuffer&, Recorder&);
template void runPipeline<PixelProbe>(const Scene&, Framebuffer&, PixelProbe&);

namespace {

// A polygon ready to fill, with the settings it is filled with and the rows it can reach.
struct FastPolygon {
    RasterPolygon polygon;
    const TilerSettings* settings;
    int rowLo, rowHi;
};

// Every polygon of the scene, in drawing order, after the vertex stage and clipping.
std::vector<FastPolygon> assembleAll(const Scene& scene, const TilerSettings& objects,
                                     const TilerSettings& screen, const std::vector<Light>& eyeLights) {
    std::vector<FastPolygon> all;
    FaceScratch scratch;
    std::vector<RasterPolygon> pieces;
    auto add = [&](const TilerSettings& settings) {
        for (RasterPolygon& p : pieces) {
            float ymin = p.corners[0].screen.y, ymax = ymin;
            for (const RasterVertex& v : p.corners) {
                ymin = std::min(ymin, v.screen.y);
                ymax = std::max(ymax, v.screen.y);
            }
            all.push_back(FastPolygon{std::move(p), &settings, int(std::floor(ymin)) - 1, int(std::ceil(ymax)) + 1});
        }
    };
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        std::vector<VertexRecord> vertices = transformObject(scene, int(o), eyeLights);
        for (std::size_t f = 0; f < scene.objects[o].mesh.faces.size(); ++f) {
            facePolygons(scene, int(o), int(f), vertices, scratch, pieces);
            add(objects);
        }
    }
    for (std::size_t i = 0; i < scene.screenPolygons.size(); ++i) {
        screenPolygons(scene, int(i), scratch, pieces);
        add(screen);
    }
    return all;
}

constexpr int kBandRows = 32;  // rows per band: a band's color and depth stay in the cache

}  // namespace

void renderInto(const Scene& scene, Framebuffer& fb, int threads) {
    // The vertex stage and clipping, once, for every polygon.
    std::vector<Light> eyeLights = eyeSpaceLights(scene);
    TilerSettings objects = tilerSettings(scene, eyeLights, false);
    TilerSettings screen = tilerSettings(scene, eyeLights, true);
    std::vector<FastPolygon> all = assembleAll(scene, objects, screen, eyeLights);

    // The tiler, a band of rows at a time: every polygon that reaches the band, in the
    // scene's order, fills its scan lines there. Each pixel sees the same polygons in the
    // same order as in one pass over the image, so the image is the same; bands are
    // shared out between threads (band b to thread b mod threads), which write only
    // their own rows.
    if (threads <= 0) threads = int(std::min(8u, std::max(1u, std::thread::hardware_concurrency())));
    int bandRows = threads == 1 ? fb.height() : kBandRows;  // one thread: one band, the image
    int bands = (fb.height() + bandRows - 1) / bandRows;
    threads = std::min(threads, bands);
    auto work = [&](int first) {
        TilerScratch scratch;
        NullSink sink;
        for (int b = first; b < bands; b += threads) {
            int rowMin = b * bandRows, rowMax = rowMin + bandRows - 1;
            for (const FastPolygon& p : all)
                if (p.rowHi >= rowMin && p.rowLo <= rowMax)
                    fillPolygon(p.polygon, *p.settings, fb, scratch, sink, rowMin, rowMax);
        }
    };
    std::vector<std::thread> helpers;
    for (int t = 1; t < threads; ++t) helpers.emplace_back(work, t);
    work(0);
    for (std::thread& h : helpers) h.join();
}

Image render(const Scene& scene, int threads) {
    Framebuffer fb(scene.width, scene.height, scene.background);
    renderInto(scene, fb, threads);
    return std::move(fb.color);
}

void record(const Scene& scene, Timeline& into) {
    Framebuffer fb(scene.width, scene.height, scene.background);
    into.reset(fb);
    Recorder recorder{into, fb};
    runPipeline(scene, fb, recorder);
}

Timeline record(const Scene& scene) {
    Timeline timeline;
    record(scene, timeline);
    return timeline;
}

}  // namespace rs
