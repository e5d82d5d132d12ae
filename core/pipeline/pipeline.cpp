// core/pipeline/pipeline.cpp: the vertex stage for every object, then the tiler for every face.
#include "core/pipeline/pipeline.h"

#include "core/pipeline/explain.h"
#include "core/pipeline/faces.h"
#include "core/pipeline/vertex_stage.h"
#include "core/raster/tiler.h"
#include "core/trace/timeline.h"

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

Image render(const Scene& scene) {
    Framebuffer fb(scene.width, scene.height, scene.background);
    NullSink sink;
    runPipeline(scene, fb, sink);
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
