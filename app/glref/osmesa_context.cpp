// app/glref/osmesa_context.cpp: an OSMesa context around one glref draw.
#include "app/glref/osmesa_context.h"

#include <GL/osmesa.h>

#include <memory>
#include <stdexcept>
#include <vector>

#include "app/glref/glref.h"

namespace rs::glref {

Image renderOsmesa(const Scene& scene) {
    // RGBA color, a 24-bit depth buffer, no stencil or accumulation buffer.
    std::unique_ptr<osmesa_context, void (*)(OSMesaContext)> context(
        OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr), OSMesaDestroyContext);
    if (!context) throw std::runtime_error("OSMesa: cannot create an OpenGL context");
    std::vector<unsigned char> buffer(std::size_t(scene.width) * scene.height * 4);
    if (!OSMesaMakeCurrent(context.get(), buffer.data(), GL_UNSIGNED_BYTE, scene.width, scene.height))
        throw std::runtime_error("OSMesa: cannot make the context current at this size");
    draw(scene);
    Image image = readPixels(scene.width, scene.height);
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    return image;
}

}  // namespace rs::glref
