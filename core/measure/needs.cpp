// core/measure/needs.cpp: faces and texels against the pixels they land on.
#include "core/measure/needs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rs {

std::vector<ModellingNote> modellingNotes(const Scene& scene) {
    std::vector<ModellingNote> notes;
    glm::mat4 PV = scene.camera.projectionMatrix() * scene.camera.viewMatrix();
    for (int k = 0; k < int(scene.objects.size()); ++k) {
        const Object& o = scene.objects[std::size_t(k)];
        if (o.shadowOf >= 0) continue;
        glm::mat4 M = PV * modelMatrix(scene, o);
        std::vector<glm::vec3> window;  // x, y in pixels; z < 0: behind the eye
        window.reserve(o.mesh.positions.size());
        for (const glm::vec3& p : o.mesh.positions) {
            glm::vec4 c = M * glm::vec4(p, 1);
            if (c.w <= 1e-6f) { window.emplace_back(0, 0, -1); continue; }
            window.emplace_back((c.x / c.w * 0.5f + 0.5f) * float(scene.width), (c.y / c.w * 0.5f + 0.5f) * float(scene.height), 1);
        }
        std::int64_t onScreen = 0, tiny = 0;
        double area = 0;  // pixels the faces facing the eye cover
        for (const std::vector<int>& face : o.mesh.faces) {
            if (face.size() < 3) continue;
            bool visible = true;
            glm::vec2 lo(1e30f), hi(-1e30f);
            double twice = 0;  // twice the signed area, by the shoelace formula
            for (std::size_t i = 0; i < face.size(); ++i) {
                const glm::vec3& a = window[std::size_t(face[i])];
                const glm::vec3& b = window[std::size_t(face[(i + 1) % face.size()])];
                if (a.z < 0) visible = false;
                lo = glm::min(lo, glm::vec2(a)), hi = glm::max(hi, glm::vec2(a));
                twice += double(a.x) * b.y - double(b.x) * a.y;
            }
            if (!visible || hi.x < 0 || hi.y < 0 || lo.x > scene.width || lo.y > scene.height) continue;
            ++onScreen;
            tiny += std::abs(twice) / 2 < 1.0;
            if (twice > 0) area += twice / 2;
        }
        if (onScreen >= 100 && tiny * 2 > onScreen) {
            double would = std::max(100.0, std::round(area / 4 * 2));  // faces of about 4 pixels, front and back
            char text[240];
            std::snprintf(text, sizeof text,
                          "object %d: %lld of its %lld faces on screen cover under a pixel each; about %.0f faces "
                          "would show the same at %d x %d",
                          k, (long long)tiny, (long long)onScreen, would, scene.width, scene.height);
            notes.push_back({k, text});
        }
        if (o.texture.texture >= 0 && o.texture.texture < int(scene.textures.size()) && area > 0) {
            const Texture& t = scene.textures[std::size_t(o.texture.texture)];
            double texels = double(t.columns) * t.rows;
            if (texels > 16 * area) {
                int shrink = 1;  // halve both sides until the texels are within 4x the pixels
                while (texels / double(shrink * shrink) > 4 * area && t.columns / (shrink * 2) >= 1 && t.rows / (shrink * 2) >= 1)
                    shrink *= 2;
                char text[240];
                std::snprintf(text, sizeof text,
                              "object %d: its texture has %d x %d texels for about %.0f pixels on screen; %d x %d would do",
                              k, t.columns, t.rows, area, t.columns / shrink, t.rows / shrink);
                notes.push_back({k, text});
            }
        }
    }
    return notes;
}

}  // namespace rs
