// core/raster/tiler_settings.h: what the tiler is told for one pass of a scene, in two
// parts: the raster rules (which pixels a face covers, how values are interpolated, the
// depth test and the depth a target keeps) and the fragment settings (what fragment()
// does at each pixel: shading, lights, textures and their stepping, the shadow test).
#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "core/image/framebuffer.h"
#include "core/math/values.h"
#include "core/scene/scene.h"
#include "core/shading/light.h"
#include "core/texture/stepping.h"

namespace rs {

// The raster rules: the choices of CONVENTIONS.md that decide which pixels a face covers,
// how its values reach them, and what the depth buffer does.
struct RasterRules {
    Convention ownership = Convention::opengl;  // opengl: pixel centers, OpenGL's rule;
                                                // textbook: the notes' <= loops
    bool perspective = true;       // perspective-correct (true) or screen-linear values
    ValueLayout layout{Slot::color};  // the slots carried from the corners to the pixels
    bool depthTest = true;         // objects: GL_LESS; screen polygons: none
    bool writeColor = true;        // false: a depth-only target (no fragment step)
    double depthSlopeOffset = 0;   // the light pass: glPolygonOffset(factor, 0)
    bool openglDepth = false;      // the light pass: a triangle's depth set up as llvmpipe's
                                   // (depth_plane.h), so d[i][j] is OpenGL's to the unit
};

// Whether a fragment of depth `depth` is written where the depth buffer holds `stored`.
inline bool depthPasses(const RasterRules& r, std::uint32_t depth, std::uint32_t stored) {
    return !r.depthTest || depth < stored;
}

// The fragment settings: what fragment() (fragment.h) does with a pixel's values.
struct FragmentSettings {
    ShadingMode shading = ShadingMode::gouraud;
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
    // The shadow buffer (Topic 4): the eye pass tests each pixel against the loaded buffer.
    const Framebuffer* shadowBuffer = nullptr;  // set for the eye pass while it runs
    int shadowTarget = -1;         // which target holds it (-1: no shadow test)
    double shadowBias = 0;         // P is in shadow if d[i][j] < D - shadowBias
    glm::dmat4 lightClipToWorld{1.0};  // the eye pass: (light P x light V)^-1, for the records
    // The records: the parts of a FragmentRecord the pass's stage keeps (0: none), and the
    // slots it keeps (the stage's, the same for its objects and its screen polygons).
    std::uint8_t fragmentParts = 0;
    ValueLayout recordLayout;
};

// Both, for one pass: the tiler reads the rules, fragment() the fragment settings.
struct TilerSettings : RasterRules, FragmentSettings {};

}  // namespace rs
