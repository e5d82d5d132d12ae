// core/pipeline/explain.cpp: one pixel through the normal pipeline, and its shading terms.
#include "core/pipeline/explain.h"

#include <stdexcept>
#include <string>

#include "core/pipeline/pass.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/vertex_stage.h"
#include "core/shadow/projected.h"
#include "core/trace/span_values.h"

namespace rs {

namespace {

// The terms at each corner of the face the winner came from.
std::vector<CornerShading> cornerShading(const Scene& scene, const Fragment& winner) {
    std::vector<CornerShading> out;
    int object = winner.polygon.object;
    if (object < 0 || scene.lights.empty()) return out;
    View view = cameraView(scene);
    std::vector<VertexRecord> vertices = transformObject(scene, view, object, eyeSpaceLights(scene, view));
    for (int index : scene.objects[object].mesh.faces[winner.polygon.face]) {
        const VertexRecord& v = vertices[index];
        out.push_back(CornerShading{index, v.eye, v.normal, vertexShading(scene, v)});
    }
    return out;
}

// An object's material: a projected shadow's (an index past the scene's own objects, for a
// scene given without its shadows) is its receiver's.
const Material& objectMaterial(const Scene& scene, int object) {
    if (object >= 0 && object < int(scene.objects.size())) return scene.materials[scene.objects[std::size_t(object)].material];
    int r = scene.shadows.receiver;
    if (r >= 0 && r < int(scene.objects.size())) return scene.materials[scene.objects[std::size_t(r)].material];
    return scene.materials[0];
}

}  // namespace

Shading vertexShading(const Scene& scene, const VertexRecord& v) {
    std::vector<Light> eyeLights = eyeSpaceLights(scene, cameraView(scene));
    const Material& material = objectMaterial(scene, v.object);
    return shade(scene.convention, v.eye, v.normal, material, eyeLights.data(), int(eyeLights.size()),
                 scene.globalAmbient);
}

Shading pixelShading(const Scene& scene, const PolygonRecord& polygon, const FragmentRecord& side) {
    std::vector<Light> eyeLights = eyeSpaceLights(scene, cameraView(scene));
    const Material& material = objectMaterial(scene, polygon.object);
    return shade(scene.convention, side.vec3(Slot::eye), side.m, material, eyeLights.data(), int(eyeLights.size()),
                 scene.globalAmbient, scene.renormalize);
}

Explanation explain(const Scene& given, int x, int y) {
    // The objects the passes draw: with projected shadows, their faces F' too.
    const Scene scene = drawnScene(given);
    if (x < 0 || y < 0 || x >= scene.width || y >= scene.height)
        throw std::out_of_range("pixel " + std::to_string(x) + "," + std::to_string(y) +
                                " is outside the " + std::to_string(scene.width) + " x " +
                                std::to_string(scene.height) + " image");
    // Run the scene, keeping only what reaches this pixel.
    std::vector<Framebuffer> targets = clearedTargets(scene);
    PixelProbe probe;
    probe.x = x;
    probe.y = scene.height - 1 - y;
    runPipeline(scene, targets, probe);
    const Framebuffer& fb = targets[std::size_t(targetOf(Role::image))];

    Explanation e;
    e.x = x;
    e.y = y;
    e.windowY = probe.y;
    e.fragments = std::move(probe.fragments);
    for (Fragment& f : e.fragments)  // the shadow buffer's test, as the fragment step made it
        if (f.polygon.shadowTested) f.shadow = recordedLookup(f.side, scene.shadows.bias);
    const std::uint8_t* c = fb.color.at(x, y);
    e.color = {c[0], c[1], c[2]};
    for (int i = int(e.fragments.size()) - 1; i >= 0 && e.winner < 0; --i)
        if (e.fragments[i].pixel.flags & kPixelWritten) e.winner = i;
    if (e.winner < 0) return e;

    // The shading terms behind the winner's color.
    const Fragment& w = e.fragments[e.winner];
    if (scene.shading == ShadingMode::phong && w.polygon.object >= 0 && !scene.lights.empty()) {
        e.pixelShaded = true;
        e.shading = pixelShading(scene, w.polygon, w.side);
    } else {
        e.corners = cornerShading(scene, w);
    }
    return e;
}

}  // namespace rs
