// core/measure/shadow_reference.cpp: rays from the eye and towards the light, in double.
#include "core/measure/shadow_reference.h"

#include <cmath>
#include <limits>

#include "core/pipeline/pipeline.h"
#include "core/shadow/shadow_buffer.h"

namespace rs {

namespace {

struct Triangle {
    glm::dvec3 a, b, c;
};

// Each object's faces as triangles in world coordinates, with a bounding sphere per object
// so a ray can pass most objects by.
struct World {
    struct Part {
        std::vector<Triangle> triangles;
        glm::dvec3 center{0};
        double radius = 0;
    };
    std::vector<Part> parts;
};

World worldOf(const Scene& scene) {
    World w;
    for (const Object& o : scene.objects) {
        World::Part part;
        glm::dmat4 m(modelMatrix(scene, o));
        std::vector<glm::dvec3> p;
        for (glm::vec3 v : o.mesh.positions) p.push_back(glm::dvec3(m * glm::dvec4(glm::dvec3(v), 1)));
        if (p.empty()) continue;
        glm::dvec3 lo = p[0], hi = p[0];
        for (const glm::dvec3& v : p) lo = glm::min(lo, v), hi = glm::max(hi, v);
        part.center = (lo + hi) * 0.5;
        part.radius = glm::length(hi - lo) * 0.5 + 1e-9;
        for (const std::vector<int>& f : o.mesh.faces)
            for (std::size_t i = 1; i + 1 < f.size(); ++i)
                part.triangles.push_back({p[std::size_t(f[0])], p[std::size_t(f[i])], p[std::size_t(f[i + 1])]});
        w.parts.push_back(std::move(part));
    }
    return w;
}

// The ray o + t d against one triangle (Moller-Trumbore): t, or infinity if it misses.
double hit(const Triangle& tri, const glm::dvec3& o, const glm::dvec3& d) {
    glm::dvec3 e1 = tri.b - tri.a, e2 = tri.c - tri.a, p = glm::cross(d, e2);
    double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-14) return std::numeric_limits<double>::infinity();
    glm::dvec3 s = o - tri.a;
    double u = glm::dot(s, p) / det;
    if (u < 0 || u > 1) return std::numeric_limits<double>::infinity();
    glm::dvec3 q = glm::cross(s, e1);
    double v = glm::dot(d, q) / det;
    if (v < 0 || u + v > 1) return std::numeric_limits<double>::infinity();
    double t = glm::dot(e2, q) / det;
    return t > 0 ? t : std::numeric_limits<double>::infinity();
}

// The nearest hit of the ray beyond tMin and before tMax (infinity: none).
double nearest(const World& w, const glm::dvec3& o, const glm::dvec3& d, double tMin, double tMax, bool any) {
    double best = std::numeric_limits<double>::infinity();
    double dd = glm::dot(d, d);
    for (const World::Part& part : w.parts) {
        // The bounding sphere: the ray's closest approach to its center.
        glm::dvec3 oc = part.center - o;
        double along = glm::dot(oc, d) / dd;
        glm::dvec3 closest = o + d * along - part.center;
        if (glm::dot(closest, closest) > part.radius * part.radius) continue;
        for (const Triangle& tri : part.triangles) {
            double t = hit(tri, o, d);
            if (t > tMin && t < tMax && t < best) {
                best = t;
                if (any) return best;
            }
        }
    }
    return best;
}

}  // namespace

std::vector<std::int8_t> shadowReference(const Scene& scene) {
    std::vector<std::int8_t> out(std::size_t(scene.width) * std::size_t(scene.height), -1);
    World w = worldOf(scene);
    glm::dmat4 inverse = glm::inverse(glm::dmat4(scene.camera.projectionMatrix()) * glm::dmat4(scene.camera.viewMatrix()));
    glm::dvec3 eye(scene.camera.eye());
    glm::vec4 L = scene.lights.empty() ? glm::vec4(0, 1, 0, 0) : scene.lights[std::size_t(scene.shadows.light)].position;
    glm::dvec3 S = glm::dvec3(glm::vec3(L) / (L.w != 0 ? L.w : 1.0f));
    for (int y = 0; y < scene.height; ++y)
        for (int x = 0; x < scene.width; ++x) {
            // The pixel center on the near plane, back into the world.
            glm::dvec4 ndc((x + 0.5) / scene.width * 2 - 1, (y + 0.5) / scene.height * 2 - 1, -1, 1);
            glm::dvec4 p = inverse * ndc;
            glm::dvec3 d = glm::dvec3(p) / p.w - eye;
            double t = nearest(w, eye, d, 1e-9, std::numeric_limits<double>::infinity(), false);
            if (!std::isfinite(t)) continue;
            glm::dvec3 P = eye + d * t;
            // Towards the light: anything between P and S (not P's own face: a small margin)?
            glm::dvec3 toLight = S - P;
            double blocked = nearest(w, P, toLight, 1e-6, 1 - 1e-9, true);
            out[std::size_t(y) * std::size_t(scene.width) + std::size_t(x)] = std::isfinite(blocked) ? 1 : 0;
        }
    return out;
}

std::vector<std::int8_t> shadowVerdicts(const Scene& scene) {
    std::vector<std::int8_t> out(std::size_t(scene.width) * std::size_t(scene.height), -1);
    stream(scene, [&](const StreamStep& step) {
        if (step.kind != StepKind::pixel || step.stage->role != Role::image || !step.polygonRecord || step.polygonRecord->object < 0)
            return true;
        const PixelRecord& px = *step.pixel;
        bool shadowed = (px.flags & kPixelShadowed) || step.polygonRecord->shadowOf >= 0;
        if (px.flags & kPixelWritten) out[std::size_t(px.y) * std::size_t(scene.width) + std::size_t(px.x)] = shadowed ? 1 : 0;
        return true;
    });
    return out;
}

ShadowErrors shadowErrors(const Scene& scene) { return compareShadows(shadowVerdicts(scene), shadowReference(scene)); }

ShadowErrors compareShadows(const std::vector<std::int8_t>& verdicts, const std::vector<std::int8_t>& truth) {
    ShadowErrors e;
    for (std::size_t i = 0; i < verdicts.size() && i < truth.size(); ++i) {
        if (verdicts[i] < 0 || truth[i] < 0) continue;
        ++e.visible;
        e.acne += verdicts[i] == 1 && truth[i] == 0;
        e.missed += verdicts[i] == 0 && truth[i] == 1;
    }
    return e;
}

}  // namespace rs
