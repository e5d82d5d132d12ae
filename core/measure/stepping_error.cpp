// core/measure/stepping_error.cpp: recorded (s, t) against ray-plane intersections.
#include "core/measure/stepping_error.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/pipeline/pipeline.h"
#include "core/texture/procedural.h"
#include "core/trace/span_values.h"

namespace rs {

Scene tiltedFace(double degrees, int size, int texels, TextureStepping stepping, int correctEvery) {
    Scene s;
    s.width = s.height = size;
    s.background = glm::vec3(0);
    s.camera.set({0, 0, 0}, {0, 0, -1}, {0, 1, 0});
    s.camera.setShape(60, 1.0f, 0.1f, 100);
    s.textures.push_back(makeCheckerboard(texels, std::max(texels / 8, 1), glm::vec3(0.9f, 0.2f, 0.1f), glm::vec3(1)));
    Object o;
    o.mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    o.mesh.texcoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    o.mesh.colors.assign(4, glm::vec3(1));
    o.mesh.faces = {{0, 1, 2, 3}};
    o.transform = glm::rotate(glm::translate(glm::mat4(1), glm::vec3(0, 0, -3)), glm::radians(float(degrees)),
                              glm::vec3(0, 1, 0));
    o.texture.texture = 0;
    o.texture.mode = TextureMode::decal;
    s.objects.push_back(o);
    s.stepping = stepping;
    s.steppingGiven = true;
    s.correctEvery = correctEvery;
    return s;
}

SteppingError steppingError(const Scene& scene) {
    SteppingError e;
    if (scene.objects.empty() || scene.textures.empty()) return e;
    // The face in eye space: corner 0 and its two edges, along s and along t.
    const Object& o = scene.objects[0];
    glm::dmat4 MV = glm::dmat4(scene.camera.viewMatrix()) * glm::dmat4(modelMatrix(scene, o));
    auto eye = [&](int i) { return glm::dvec3(MV * glm::dvec4(glm::dvec3(o.mesh.positions[std::size_t(i)]), 1)); };
    glm::dvec3 P0 = eye(0), U = eye(1) - P0, V = eye(3) - P0, N = glm::cross(U, V);
    double tanHalf = std::tan(glm::radians(double(scene.camera.viewAngle())) / 2), aspect = double(scene.camera.aspect());
    const Texture& tex = scene.textures[0];
    double sum = 0;
    Timeline t = record(scene);
    ScanlineRecord line;  // (the current pixel's, unpacked once a line)
    int lineIndex = -1;
    for (std::int64_t step = 0; step < t.stepCount(); ++step) {
        StepInfo info = t.at(step);
        if (info.kind != StepKind::pixel) continue;
        const PixelRecord& px = t.pixels()[info.pixel];
        if (info.scanline != lineIndex) line = t.scanlines()[std::size_t(lineIndex = info.scanline)];
        glm::vec2 read = spanTexcoordAt(t.polygons()[info.polygon], line, px.x);
        // The ray through the pixel's center, and where it meets the face's plane.
        double nx = (px.x + 0.5) / scene.width * 2 - 1, ny = (px.y + 0.5) / scene.height * 2 - 1;
        glm::dvec3 d(nx * tanHalf * aspect, ny * tanHalf, -1);
        double along = glm::dot(N, d);
        if (std::abs(along) < 1e-15) continue;
        glm::dvec3 X = d * (glm::dot(N, P0) / along) - P0;
        // (s, t) of X on the face: solve X = s U + t V (U and V span the plane).
        double uu = glm::dot(U, U), uv = glm::dot(U, V), vv = glm::dot(V, V), xu = glm::dot(X, U), xv = glm::dot(X, V);
        double det = uu * vv - uv * uv;
        glm::dvec2 exact((xu * vv - xv * uv) / det, (xv * uu - xu * uv) / det);
        glm::dvec2 off = (glm::dvec2(read) - exact) * glm::dvec2(tex.columns, tex.rows);
        double texels = glm::length(off);
        sum += texels * texels;
        e.max = std::max(e.max, texels);
        ++e.pixels;
    }
    e.rmse = e.pixels ? std::sqrt(sum / double(e.pixels)) : 0;
    return e;
}

}  // namespace rs
