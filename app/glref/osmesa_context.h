// app/glref/osmesa_context.h: headless OpenGL (Mesa's llvmpipe on the CPU) for glref.
#pragma once

#include "core/image/image.h"
#include "core/scene/scene.h"

namespace rs::glref {

// Draws the scene with glref in a fresh OSMesa context of the scene's size and returns
// the picture, top row first. Throws std::runtime_error if no context can be made.
Image renderOsmesa(const Scene& scene);

}  // namespace rs::glref
