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
#include "core/raster/values.h"
#include "core/scene/scene.h"
#include "core/shading/light.h"
#include "core/texture/stepping.h"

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

// How the tiler fills: the choices of CONVENTIONS.md, resolved for one pass of a scene.
struct TilerSettings {
    Convention ownership = Convention::opengl;  // opengl: pixel centers, OpenGL's rule;
                                                // textbook: the notes' <= loops
    bool perspective = true;       // perspective-correct (true) or screen-linear values
    ShadingMode shading = ShadingMode::gouraud;
    ValueLayout layout{Slot::color};  // the slots carried from the corners to the pixels
    bool depthTest = true;         // objects: GL_LESS; screen polygons: none
    bool writeColor = true;        // false: a depth-only target (no fragment step)
    bool renormalize = true;       // Phong shading: make the lerped normal unit length again
    bool lit = false;              // Phong shading: shade each pixel (false: lerp colors)
    Convention lighting = Convention::opengl;  // Phong shading: which shading model
    const std::vector<Material>* materials = nullptr;
    const std::vector<Texture>* textures = nullptr;  // the scene's, for texture(s, t)
    TextureStepping stepping = TextureStepping::hyperbolic;  // how (s, t) steps across a span
    int correctEvery = 16;         // corrected stepping: exact every this many pixels
    std::array<Light, kMaxLights> lights{};  // in this pass's eye space
    int lightCount = 0;
    glm::vec3 globalAmbient{0};
    // The shadow buffer (Topic 4). The eye pass tests each pixel against the loaded buffer;
    // the light pass loads it, each face pushed back by depthSlopeOffset times its depth slope.
    const Framebuffer* shadowBuffer = nullptr;  // set for the eye pass while it runs
    int shadowTarget = -1;         // which target holds it (-1: no shadow test)
    double shadowBias = 0;         // P is in shadow if d[i][j] < D - shadowBias
    glm::dmat4 lightClipToWorld{1.0};  // the eye pass: (light P x light V)^-1, for the records
    std::uint8_t fragmentParts = 0;  // the parts of a FragmentRecord the pass's stage keeps (0: none)
    double depthSlopeOffset = 0;   // the light pass: glPolygonOffset(factor, 0)
    bool openglDepth = false;      // the light pass: a triangle's depth set up as llvmpipe's
                                   // (depth_plane.h), so d[i][j] is OpenGL's to the unit
};

}  // namespace rs
