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

bool parseSize(const std::string& text, glm::ivec2& size) {
    // Digits, an x, digits: at most five digits a side, so the numbers cannot overflow.
    std::size_t x = text.find('x');
    auto side = [](const std::string& digits, int& out) {
        if (digits.empty() || digits.size() > 5) return false;
        for (char c : digits)
            if (c < '0' || c > '9') return false;
        out = std::stoi(digits);
        return out >= 1 && out <= kMaxImageSide;
    };
    if (x == std::string::npos) return false;
    return side(text.substr(0, x), size.x) && side(text.substr(x + 1), size.y);
}

}  // namespace rs
