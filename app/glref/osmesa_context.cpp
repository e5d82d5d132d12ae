// app/glref/osmesa_context.cpp: an OSMesa context around glref draws.
#include "app/glref/osmesa_context.h"

#include <GL/osmesa.h>

#include <stdexcept>

#include "app/glref/glref.h"

namespace rs::glref {

OsmesaRenderer::OsmesaRenderer() {
    // RGBA color, a 24-bit depth buffer, an 8-bit stencil buffer, no accumulation buffer.
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);  // (8 stencil bits: projected shadows)
    if (!context_) throw std::runtime_error("OSMesa: cannot create an OpenGL context");
}

OsmesaRenderer::~OsmesaRenderer() {
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(context_);
}

void OsmesaRenderer::drawOnly(const Scene& scene) {
    buffer_.resize(std::size_t(scene.width) * scene.height * 4);
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, scene.width, scene.height))
        throw std::runtime_error("OSMesa: cannot make the context current at this size");
    draw(scene);  // ends with glFinish
}

Image OsmesaRenderer::render(const Scene& scene) {
    drawOnly(scene);
    return readPixels(scene.width, scene.height);
}

Image renderOsmesa(const Scene& scene) {
    OsmesaRenderer renderer;
    return renderer.render(scene);
}

}  // namespace rs::glref
