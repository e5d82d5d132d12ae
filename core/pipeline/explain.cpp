// core/pipeline/explain.cpp: one pixel through the normal pipeline, and its shading terms.
#include "core/pipeline/explain.h"

#include <stdexcept>
#include <string>

#include "core/pipeline/pipeline.h"
#include "core/pipeline/vertex_stage.h"

namespace rs {

namespace {

// The terms at each corner of the face the winner came from.
std::vector<CornerShading> cornerShading(const Scene& scene, const Fragment& winner,
                                         const std::vector<Light>& eyeLights) {
    std::vector<CornerShading> out;
    int object = winner.polygon.object;
    if (object < 0 || scene.lights.empty()) return out;
    std::vector<VertexRecord> vertices = transformObject(scene, object, eyeLights);
    const Material& material = scene.materials[scene.objects[object].material];
    for (int index : scene.objects[object].mesh.faces[winner.polygon.face]) {
        const VertexRecord& v = vertices[index];
        out.push_back(CornerShading{index, v.eye, v.normal,
                                    shade(scene.convention, v.eye, v.normal, material,
                                          eyeLights.data(), int(eyeLights.size()), scene.globalAmbient)});
    }
    return out;
}

}  // namespace

Explanation explain(const Scene& scene, int x, int y) {
    if (x < 0 || y < 0 || x >= scene.width || y >= scene.height)
        throw std::out_of_range("pixel " + std::to_string(x) + "," + std::to_string(y) +
                                " is outside the " + std::to_string(scene.width) + " x " +
                                std::to_string(scene.height) + " image");
    // Run the scene, keeping only what reaches this pixel.
    Framebuffer fb(scene.width, scene.height, scene.background);
    PixelProbe probe;
    probe.x = x;
    probe.y = scene.height - 1 - y;
    runPipeline(scene, fb, probe);

    Explanation e;
    e.x = x;
    e.y = y;
    e.windowY = probe.y;
    e.fragments = std::move(probe.fragments);
    const std::uint8_t* c = fb.color.at(x, y);
    e.color = {c[0], c[1], c[2]};
    for (int i = int(e.fragments.size()) - 1; i >= 0 && e.winner < 0; --i)
        if (e.fragments[i].pixel.flags & kPixelWritten) e.winner = i;
    if (e.winner < 0) return e;

    // The shading terms behind the winner's color.
    const Fragment& w = e.fragments[e.winner];
    std::vector<Light> eyeLights = eyeSpaceLights(scene);
    if (scene.shading == ShadingMode::phong && w.polygon.object >= 0 && !scene.lights.empty()) {
        const Material& material = scene.materials[scene.objects[w.polygon.object].material];
        e.pixelShaded = true;
        e.shading = shade(scene.convention, w.detail.eye, w.detail.value, material, eyeLights.data(),
                          int(eyeLights.size()), scene.globalAmbient, scene.renormalize);
    } else {
        e.corners = cornerShading(scene, w, eyeLights);
    }
    return e;
}

}  // namespace rs
