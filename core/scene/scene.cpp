// core/scene/scene.cpp: the scene's defaults and resizing.
#include "core/scene/scene.h"

namespace rs {

Camera defaultCamera(float aspect) {
    Camera camera;
    camera.set({4, 4, 4}, {0, 0, 0}, {0, 1, 0});
    camera.setShape(30.0f, aspect, 0.5f, 50.0f);
    return camera;
}

void resize(Scene& scene, int width, int height) {
    glm::vec2 scale(float(width) / scene.width, float(height) / scene.height);
    for (auto& polygon : scene.screenPolygons)
        for (auto& vertex : polygon.vertices) vertex *= scale;
    if (scene.aspectFromImage)
        scene.camera.setShape(scene.camera.viewAngle(), float(width) / height,
                              scene.camera.nearDist(), scene.camera.farDist());
    scene.width = width;
    scene.height = height;
}

}  // namespace rs
