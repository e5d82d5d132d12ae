// core/shadow/shadow_buffer.cpp: the light camera, and the test at one pixel.
#include "core/shadow/shadow_buffer.h"

#include <algorithm>
#include <cmath>

namespace rs {

bool usesShadowBuffer(const Scene& scene) {
    const ShadowSettings& s = scene.shadows;
    return s.method == ShadowMethod::buffer && s.light >= 0 && s.light < int(scene.lights.size()) &&
           scene.lights[std::size_t(s.light)].position.w != 0;
}

Camera lightCamera(const Scene& scene) {
    const ShadowSettings& s = scene.shadows;
    glm::vec4 p = s.light >= 0 && s.light < int(scene.lights.size()) ? scene.lights[std::size_t(s.light)].position
                                                                     : glm::vec4(0, 10, 0, 1);
    glm::vec3 eye = p.w != 0 ? glm::vec3(p) / p.w : glm::vec3(p) * 10.0f;
    // The objects' middle and the radius around it that holds them all.
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const Object& o : scene.objects) {
        glm::mat4 m = modelMatrix(scene, o);
        for (glm::vec3 v : o.mesh.positions) {
            glm::vec3 w(m * glm::vec4(v, 1));
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
        }
    }
    glm::vec3 middle = scene.objects.empty() ? glm::vec3(0) : (lo + hi) * 0.5f;
    float radius = scene.objects.empty() ? 1.0f : glm::length(hi - lo) * 0.5f;
    glm::vec3 n = eye - middle;
    if (glm::length(n) < 1e-6f) n = glm::vec3(0, 0, 1), middle = eye - n;
    glm::vec3 up = std::abs(glm::normalize(n).y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    Camera c;
    c.set(eye, middle, up);
    float angle = s.viewAngle;
    if (angle <= 0) {  // the cone from the light that holds the objects' sphere, and a little more
        float d = glm::length(n);
        angle = d > radius ? 2.0f * glm::degrees(std::asin(std::min(1.0f, radius / d))) * 1.05f : 160.0f;
        angle = std::clamp(angle, 1.0f, 160.0f);
    }
    c.setShape(angle, 1.0f, s.nearDist, s.farDist);
    return c;
}

ShadowLookup lookUpShadow(const glm::dvec4& lightClip, const Framebuffer& buffer, double bias) {
    ShadowLookup r;
    r.bias = bias;
    if (!(lightClip.w > 0)) return r;  // behind the light
    glm::dvec3 ndc = glm::dvec3(lightClip) / lightClip.w;
    double x = (ndc.x * 0.5 + 0.5) * buffer.width(), y = (ndc.y * 0.5 + 0.5) * buffer.height();
    r.D = ndc.z * 0.5 + 0.5;
    if (!(x >= 0 && y >= 0 && x < buffer.width() && y < buffer.height() && r.D >= 0 && r.D <= 1)) return r;
    r.inside = true;
    r.i = int(x);
    r.j = int(y);
    r.d = double(buffer.depthAt(r.i, r.j)) / double(kDepthFar);
    r.shadowed = r.d < r.D - bias;
    return r;
}

ShadowLookup recordedLookup(const FragmentRecord& fragment, double bias) {
    ShadowLookup r;
    if (!(fragment.shadow & kShadowTested)) return r;
    r.bias = bias;
    r.inside = fragment.shadow & kShadowInside;
    r.shadowed = fragment.shadow & kShadowed;
    r.i = fragment.i;
    r.j = fragment.j;
    r.D = fragment.D;
    r.d = fragment.d;
    r.lightClip = glm::dvec4(fragment.vec4(Slot::lightClip));
    r.P = glm::dvec3(fragment.lightWorld);
    r.located = fragment.shadow & kShadowLocated;
    return r;
}

}  // namespace rs
