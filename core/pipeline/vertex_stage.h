// core/pipeline/vertex_stage.h: each vertex from model to screen, and its lit color.
//
// model -> world (the object's transform) -> eye (the view matrix V, the notes'
// setModelViewMatrix) -> clip (setShape's projection) -> screen (divide by w, then the
// viewport), for one view (pass.h: the eye's camera, or a light's). Normals go to eye
// space by the inverse transpose of the modelview matrix and are made unit length
// (GL_NORMALIZE). Lighting happens per vertex, in eye space, for
// flat and Gouraud shading (Phong shading lights pixels instead, in the tiler).
#pragma once

#include <vector>

#include "core/pipeline/pass.h"
#include "core/scene/scene.h"
#include "core/record/records.h"

namespace rs {

// Every vertex of object `object` as `view` sees it, through every space, lit (when the
// scene has lights; eyeLights are the lights in the view's eye space).
// lightViewProjection (the shadow buffer's eye pass): each vertex's light clip coordinates too.
std::vector<VertexRecord> transformObject(const Scene& scene, const View& view, int object,
                                          const std::vector<Light>& eyeLights,
                                          const glm::mat4* lightViewProjection = nullptr);

// The same for the object's vertices begin .. end - 1 only, into out[begin .. end - 1]
// (out holds a record for every vertex): the fast path's threads each take a part.
void transformVertices(const Scene& scene, const View& view, int object, const std::vector<Light>& eyeLights,
                       const glm::mat4* lightViewProjection, std::size_t begin, std::size_t end,
                       std::vector<VertexRecord>& out);

// The window position of a clip-space point, as OpenGL's viewport transform does it: the
// coordinates times 1/w, then scaled and moved with one rounding (llvmpipe's fused
// multiply-add).
glm::vec3 toWindow(glm::vec4 clip, int width, int height);

// A point times the modelview-projection matrix as Mesa's vertex program does it:
// column 0 times x, then columns 1, 2 and 3 added in turn (each product rounded).
glm::vec4 toClip(const glm::mat4& mvp, glm::vec4 p);

}  // namespace rs
