// core/pipeline/pass.h: the pipeline as a list of passes, each a view into a target.
//
// A pass runs the vertex stage and the tiler over the scene as seen from one view (V, P
// and a size: the eye's camera, or a camera at a light) into one target (the image with
// its depth buffer, or a depth-only buffer such as a shadow buffer). The fast path and
// the recorder walk the same list (pipeline.h), so a new pass is one more entry here.
// The list: with a shadow buffer (Topic 4), first "light", the scene through the light
// camera into a depth-only target, the buffer d[i][j]; then "eye", the scene through its
// camera into the image (testing each pixel against the buffer, when there is one).
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "core/image/framebuffer.h"
#include "core/raster/raster_polygon.h"
#include "core/raster/tiler_settings.h"
#include "core/scene/scene.h"
#include "core/record/records.h"

namespace rs {

// Where a pass looks from and how big its picture is.
struct View {
    glm::mat4 V{1.0f};  // world -> eye (the notes' setModelViewMatrix)
    glm::mat4 P{1.0f};  // eye -> clip (setShape)
    int width = 0;      // the picture in pixels
    int height = 0;
};

// What a pass does: draws the scene into its target (the vertex stage, then the tiler),
// or (projected shadows, Topic 4) projects each caster's faces from the light onto the
// receiving plane, V -> V', making the faces F' the passes after it draw as objects.
enum class PassKind : std::uint8_t { draw, project };

struct Pass {
    PassKind kind = PassKind::draw;
    View view;
    Role role = Role::image;   // what it draws: the picture, or the shadow buffer
    int target = 0;            // index into the run's targets (clearedTargets): targetOf(role)
    bool objects = true;       // draws the scene's 3D objects (vertex stage, then the tiler)
    bool screenPolygons = true;  // then its screen polygons, with no depth test
    TilerSettings objectSettings;  // how the tiler fills the objects' faces
    TilerSettings screenSettings;  // and the screen polygons
    std::vector<Light> eyeLights;  // the scene's lights in the view's eye space (the vertex stage lights with them)
    std::uint8_t pixelSides = 0;  // the parts of a FragmentRecord its pixel records keep (0: none)
    // The shadow buffer's eye pass: the light camera's P * V, so each vertex knows where the
    // light sees it (the objects' settings say which target holds the loaded buffer).
    bool shadowTest = false;
    glm::mat4 lightViewProjection{1.0f};
};

// The scene's camera as a view of the scene's own size.
View cameraView(const Scene& scene);

// The scene's lights in a view's eye space (glLightfv under the view's modelview matrix).
std::vector<Light> eyeSpaceLights(const Scene& scene, const View& view);

// The passes of a scene, in the order they run: with projected shadows first the projection
// pass (unless the scene already holds its faces F'), then, with a shadow buffer, the light
// pass, then the eye pass.
std::vector<Pass> passes(const Scene& scene);

// The targets those passes draw into, cleared: [0] is the image, the scene's size,
// cleared to its background.
std::vector<Framebuffer> clearedTargets(const Scene& scene);

}  // namespace rs
