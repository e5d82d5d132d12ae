// app/glref/osmesa_context.h: headless OpenGL (Mesa's llvmpipe on the CPU) for glref.
#pragma once

#include <memory>
#include <vector>

#include "core/image/image.h"
#include "core/scene/scene.h"

struct osmesa_context;

namespace rs::glref {

// One OSMesa context, kept across renders so that Mesa compiles its shaders once.
// Throws std::runtime_error if no context can be made.
class OsmesaRenderer {
public:
    OsmesaRenderer();
    ~OsmesaRenderer();
    OsmesaRenderer(const OsmesaRenderer&) = delete;
    OsmesaRenderer& operator=(const OsmesaRenderer&) = delete;

    // Draws the scene with glref at the scene's size; the picture, top row first.
    Image render(const Scene& scene);

    // Draws the scene and waits for OpenGL to finish (glFinish), without reading the
    // picture back: what `bench` times.
    void drawOnly(const Scene& scene);

private:
    osmesa_context* context_ = nullptr;
    std::vector<unsigned char> buffer_;  // RGBA, what OSMesa draws into
};

// A one-off render in a fresh context.
Image renderOsmesa(const Scene& scene);

}  // namespace rs::glref
