// core/raster/raster_polygon.h: a polygon as the tiler receives it, after the vertex stage.
//
// Corners are in window coordinates (pixels, y up) with their depth, 1/w for
// perspective-correct interpolation, and the values the shading modes interpolate:
// the color (flat, Gouraud) or the eye-space normal and position (Phong shading).
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "core/scene/scene.h"
#include "core/shading/light.h"

namespace rs {

struct RasterVertex {
    glm::vec2 screen{0};  // window x, y in pixels
    float depth = 0;      // window depth, 0 at the near plane .. 1 at the far plane
    float invW = 1;       // 1 / w_clip (1 for screen polygons)
    glm::vec3 color{0};   // lit (or given) color, clamped to 0..1
    glm::vec3 normal{0};  // unit normal in eye space
    glm::vec3 eye{0};     // position in eye space
};

struct RasterPolygon {
    std::vector<RasterVertex> corners;  // convex, either winding
    glm::vec3 flatColor{0};  // flat shading's one color, chosen before the loops
    int object = -1;         // index into Scene::objects; -1 for a screen polygon
    int face = 0;            // face index in its mesh, or the screen polygon's index
    int part = 0;            // opengl: which triangle of the face this is
    int material = 0;        // index into Scene::materials (Phong shading)
    bool clipped = false;    // the near or far plane (or the guard band) cut it
};

// How the tiler fills: the choices of CONVENTIONS.md, resolved for one scene.
struct TilerSettings {
    Convention ownership = Convention::opengl;  // opengl: pixel centers, OpenGL's rule;
                                                // textbook: the notes' <= loops
    bool perspective = true;       // perspective-correct (true) or screen-linear values
    ShadingMode shading = ShadingMode::gouraud;
    bool depthTest = true;         // objects: GL_LESS; screen polygons: none
    bool renormalize = true;       // Phong shading: make the lerped normal unit length again
    bool lit = false;              // Phong shading: shade each pixel (false: lerp colors)
    Convention lighting = Convention::opengl;  // Phong shading: which shading model
    const std::vector<Material>* materials = nullptr;
    const Light* lights = nullptr;  // in eye space
    int lightCount = 0;
    glm::vec3 globalAmbient{0};
};

}  // namespace rs
