// core/shadow/shadow_buffer.h: Topic 4's shadow buffer, a depth picture from the light.
//
// Loading: a camera at the light (the project's own Camera, looking at the objects'
// middle, setShape wide enough for them) sees the scene; every element d[i][j] starts at
// 1.0, the largest pseudodepth, and the same tiler rasterizes each face testing only
// pseudodepth, each element keeping the smallest seen. That is a pass of its own into a
// depth-only target (pipeline/pass.h), each face pushed back by slopeBias times its depth
// slope as it is loaded (glPolygonOffset).
// Using: for each pixel the eye sees, the point P on it carries its position as the light
// camera sees it (light clip coordinates, interpolated like any value); from them the
// element [i][j] it falls in and its pseudodepth D from the source. If d[i][j] < D - bias,
// something nearer the light hides P: P is in shadow and lit by ambient light only.
// Everything here is GLM only; the pipeline runs the two passes.
#pragma once

#include <glm/glm.hpp>

#include "core/camera/camera.h"
#include "core/image/framebuffer.h"
#include "core/record/records.h"
#include "core/scene/scene.h"

namespace rs {

// The light camera: at the scene's shadow light, looking at the middle of the objects,
// its view angle the scene's, or (0) just wide enough to hold every object, square.
Camera lightCamera(const Scene& scene);

// Whether the scene is drawn with a shadow buffer (method buffer, a point light, lights on).
bool usesShadowBuffer(const Scene& scene);

// One pixel's shadow test: where P falls in the buffer and what it finds there.
struct ShadowLookup {
    bool inside = false;    // P lies in the light camera's view (else it is lit: the buffer knows nothing)
    int i = 0, j = 0;       // the element [i][j] (column, row from the bottom)
    double D = 0;           // P's pseudodepth from the source, 0..1 (window depth in the light's view)
    double d = 1;           // d[i][j], the smallest pseudodepth loaded there, 0..1
    double bias = 0;        // the scene's constant bias
    bool shadowed = false;  // d < D - bias: something nearer the light hides P
    bool located = false;   // P below is filled (by shadowTestAt; the tiler's own test leaves it out)
    glm::dvec4 lightClip{0};  // P in the light camera's clip coordinates, as the pixel carries them
    glm::dvec3 P{0};          // P in world coordinates: those clip coordinates carried back
};

// The test for P at light clip coordinates lightClip, against the loaded buffer.
ShadowLookup lookUpShadow(const glm::dvec4& lightClip, const Framebuffer& buffer, double bias);

// The test as a pixel's fragment record kept it (record/records.h), with the scene's bias:
// what the app and explain print.
ShadowLookup recordedLookup(const FragmentRecord& fragment, double bias);

}  // namespace rs
