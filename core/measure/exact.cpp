// core/measure/exact.cpp: ray-traced references, in double, GLM only.
#include "core/measure/exact.h"

#include <algorithm>
#include <cmath>

#include "core/shading/shading.h"

namespace rs {

namespace {

// The eye-space direction of the ray through window point (x, y) (pixels, y up).
glm::dvec3 rayThrough(const Scene& scene, double x, double y) {
    double tanHalf = std::tan(glm::radians(double(scene.camera.viewAngle())) / 2);
    double aspect = double(scene.camera.aspect());
    double nx = x / scene.width * 2 - 1, ny = y / scene.height * 2 - 1;
    return {nx * tanHalf * aspect, ny * tanHalf, -1};
}

void put(Image& image, int x, int y, glm::vec3 c) {  // window (x, y), y up
    std::uint8_t* p = image.at(x, image.height - 1 - y);
    for (int k = 0; k < 3; ++k) p[k] = toByte(c[k]);
}

Reference blank(const Scene& scene) {
    Reference r{Image(scene.width, scene.height), std::vector<std::uint8_t>(std::size_t(scene.width) * scene.height, 0)};
    for (int y = 0; y < scene.height; ++y)
        for (int x = 0; x < scene.width; ++x) put(r.image, x, y, scene.background);
    return r;
}

}  // namespace

Reference exactSphere(const Scene& scene) {
    Reference r = blank(scene);
    if (scene.objects.empty()) return r;
    const Object& o = scene.objects[0];
    glm::dmat4 MV = glm::dmat4(scene.camera.viewMatrix()) * glm::dmat4(modelMatrix(scene, o));
    glm::dvec3 c(MV * glm::dvec4(0, 0, 0, 1));        // the center, in eye space
    double radius = glm::length(glm::dvec3(MV[0]));   // a uniform scale: any column's length
    std::vector<Light> lights;
    for (const Light& l : scene.lights) lights.push_back(toEyeSpace(l, scene.camera.viewMatrix()));
    int lightCount = int(std::min<std::size_t>(lights.size(), kMaxLights));
    const Material& material = scene.materials[std::size_t(std::clamp(o.material, 0, int(scene.materials.size()) - 1))];
    for (int y = 0; y < scene.height; ++y)
        for (int x = 0; x < scene.width; ++x) {
            // Where the ray t d meets |P - c| = radius: the nearer root of a t^2 + b t + k = 0.
            glm::dvec3 d = rayThrough(scene, x + 0.5, y + 0.5);
            double a = glm::dot(d, d), b = -2 * glm::dot(d, c), k = glm::dot(c, c) - radius * radius;
            double disc = b * b - 4 * a * k;
            if (disc < 0) continue;  // the ray misses the sphere
            double t = (-b - std::sqrt(disc)) / (2 * a);
            if (t <= 0) continue;
            glm::dvec3 P = d * t, m = P - c;  // the exact point and normal
            glm::vec3 color = lights.empty() ? glm::vec3(1)
                                             : shade(scene.convention, glm::vec3(P), glm::vec3(m), material,
                                                     lights.data(), lightCount, scene.globalAmbient).color;
            put(r.image, x, y, color);
            r.covered[std::size_t(y) * scene.width + x] = 1;
        }
    return r;
}

Reference exactTexturedFace(const Scene& scene, int samples, TextureFilter filter, int textureIndex) {
    Reference r = blank(scene);
    if (scene.objects.empty() || scene.textures.empty()) return r;
    const Object& o = scene.objects[0];
    glm::dmat4 MV = glm::dmat4(scene.camera.viewMatrix()) * glm::dmat4(modelMatrix(scene, o));
    auto eye = [&](int i) { return glm::dvec3(MV * glm::dvec4(glm::dvec3(o.mesh.positions[std::size_t(i)]), 1)); };
    glm::dvec3 P0 = eye(0), U = eye(1) - P0, V = eye(3) - P0, N = glm::cross(U, V);
    double uu = glm::dot(U, U), uv = glm::dot(U, V), vv = glm::dot(V, V), det = uu * vv - uv * uv;
    int which = textureIndex >= 0 && textureIndex < int(scene.textures.size()) ? textureIndex : std::max(o.texture.texture, 0);
    const Texture& texture = scene.textures[std::size_t(which)];
    samples = std::max(samples, 1);
    for (int y = 0; y < scene.height; ++y)
        for (int x = 0; x < scene.width; ++x) {
            glm::dvec3 sum(0);
            bool all = true;
            for (int j = 0; j < samples && all; ++j)
                for (int i = 0; i < samples && all; ++i) {
                    // The ray through this point of the pixel, where it meets the face's plane,
                    // and that point's (s, t): X = P0 + s U + t V.
                    glm::dvec3 d = rayThrough(scene, x + (i + 0.5) / samples, y + (j + 0.5) / samples);
                    double along = glm::dot(N, d);
                    if (std::abs(along) < 1e-15) { all = false; break; }
                    glm::dvec3 X = d * (glm::dot(N, P0) / along) - P0;
                    double xu = glm::dot(X, U), xv = glm::dot(X, V);
                    glm::dvec2 st((xu * vv - xv * uv) / det, (xv * uu - xu * uv) / det);
                    if (!(st.x >= 0 && st.x <= 1 && st.y >= 0 && st.y <= 1)) { all = false; break; }
                    sum += glm::dvec3(sampleTexture(texture, glm::vec2(st), filter, o.texture.wrap));
                }
            if (!all) continue;
            put(r.image, x, y, glm::vec3(sum / double(samples * samples)));
            r.covered[std::size_t(y) * scene.width + x] = 1;
        }
    return r;
}

ImageError imageError(const Image& image, const Reference& reference, const glm::vec3& background, bool countDrawn) {
    ImageError e;
    if (image.width != reference.image.width || image.height != reference.image.height) return e;
    std::uint8_t bg[3] = {toByte(background.r), toByte(background.g), toByte(background.b)};
    double sum = 0;
    for (int row = 0; row < image.height; ++row)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* a = image.at(x, row);
            const std::uint8_t* b = reference.image.at(x, row);
            bool covered = reference.covered[std::size_t(image.height - 1 - row) * image.width + x] != 0;
            bool drawn = a[0] != bg[0] || a[1] != bg[1] || a[2] != bg[2];
            if (!covered && !(countDrawn && drawn)) continue;
            int worst = 0;
            for (int k = 0; k < 3; ++k) {
                int d = std::abs(int(a[k]) - int(b[k]));
                sum += double(d) * d;
                worst = std::max(worst, d);
            }
            e.max = std::max(e.max, double(worst));
            e.differing += worst > 2;
            ++e.pixels;
        }
    e.rmse = e.pixels ? std::sqrt(sum / (3.0 * double(e.pixels))) : 0;
    return e;
}

}  // namespace rs
