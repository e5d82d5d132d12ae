// app/glref/glref.h: the oracle. Draws a core Scene with OpenGL 1.x fixed function.
//
// The camera's own matrices go in with glLoadMatrixf, the lights with glLightfv, the
// materials with glMaterialfv, the shading mode with glShadeModel. It needs only a
// current OpenGL context: an OSMesa one (osmesa_context.h) for the CLI and tests, or the
// app's GLFW window. It always draws as OpenGL does, whatever the scene's convention
// (Blinn specular, perspective-correct colors, pixel centers), using the scene's values
// (global ambient included); Phong shading, which OpenGL lacks, is drawn as GL_SMOOTH.
#pragma once

#include <cstdint>
#include <vector>

#include "core/image/image.h"
#include "core/scene/scene.h"

namespace rs::glref {

// Clears and draws the whole scene into the current framebuffer, viewport (0, 0, w, h).
void draw(const Scene& scene);

// The shadow buffer (Topic 4) loaded by OpenGL, as the notes' questions name it: a
// framebuffer object (glGenFramebuffersEXT) with a 24-bit depth renderbuffer
// (glFramebufferRenderbufferEXT), checked complete (glCheckFramebufferStatusEXT), drawn
// from the light camera with glPolygonOffset(slopeBias, 0), read back with
// glReadPixels(GL_DEPTH_COMPONENT). 24-bit depths, window order (row 0 at the bottom).
// Leaves the framebuffer binding and viewport as they were.
std::vector<std::uint32_t> loadShadowBuffer(const Scene& scene);

// Throws std::runtime_error naming the rule of completeness the bound framebuffer object
// breaks, if it breaks one.
void requireComplete(const char* what);

// The current framebuffer's pixels as an Image, top row first.
Image readPixels(int width, int height);

}  // namespace rs::glref
