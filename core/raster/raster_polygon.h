// core/raster/raster_polygon.h: a polygon as the tiler receives it, after the vertex stage.
//
// Corners are in window coordinates (pixels, y up) with their depth, 1/w for
// perspective-correct interpolation, and the values the pass carries (values.h): the
// color (flat, Gouraud) or the eye-space normal and position (Phong shading).
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <vector>

#include "core/image/framebuffer.h"
#include "core/math/values.h"
#include "core/scene/scene.h"

namespace rs {

struct RasterVertex {
    glm::vec2 screen{0};  // window x, y in pixels
    float depth = 0;      // window depth, 0 at the near plane .. 1 at the far plane
    float invW = 1;       // 1 / w_clip (1 for screen polygons)
    Values values;        // the carried slots (not yet divided by w); z and q unused here
    int faceCorner = -1;  // which corner of the face this is (0-based), -1: made by clipping
};

struct RasterPolygon {
    std::vector<RasterVertex> corners;  // convex, either winding
    glm::vec3 flatColor{0};  // flat shading's one color, chosen before the loops
    int flatCorner = 0;      // which corner of the face gave it (0-based)
    glm::vec3 flatSpecular{0};  // flat shading's specular part, when kept apart
    glm::vec3 flatAmbient{0};   // flat shading's color in shadow (the shadow buffer), ambient only
    bool splitSpecular = false; // its lit color keeps the specular apart (scene.h)
    int shadowOf = -1;          // a projected shadow F' (Topic 4), lit by ambient light only: its caster
    int object = -1;         // index into Scene::objects; -1 for a screen polygon
    int face = 0;            // face index in its mesh, or the screen polygon's index
    int part = 0;            // opengl: which triangle of the face this is
    int material = 0;        // index into Scene::materials (Phong shading)
    TextureUse texture;      // its object's texture (texture -1: none)
    bool clipped = false;    // the near or far plane (or the guard band) cut it
};

}  // namespace rs
