// core/pipeline/shadow_cache.cpp: the light pass's fingerprint, and loading only on a change.
#include "core/pipeline/shadow_cache.h"

#include <cstring>

#include "core/pipeline/pipeline.h"

namespace rs {

namespace {

struct Fnv {
    std::uint64_t h = 1469598103934665603ull;
    void bytes(const void* p, std::size_t n) {
        const auto* b = static_cast<const unsigned char*>(p);
        for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
    }
    template <class T>
    void add(const T& v) { bytes(&v, sizeof v); }
};

}  // namespace

std::uint64_t lightPassKey(const Scene& scene) {
    Fnv f;
    const ShadowSettings& s = scene.shadows;
    f.add(s.light), f.add(s.resolution), f.add(s.slopeBias), f.add(s.nearDist), f.add(s.farDist), f.add(s.viewAngle);
    f.add(scene.convention);
    for (const Light& l : scene.lights) f.add(l.position);
    for (const Object& o : scene.objects) {
        glm::mat4 m = modelMatrix(scene, o);  // (the scene's spin included)
        f.add(m);
        f.bytes(o.mesh.positions.data(), o.mesh.positions.size() * sizeof(glm::vec3));
        for (const std::vector<int>& face : o.mesh.faces) f.bytes(face.data(), face.size() * sizeof(int)), f.add(face.size());
    }
    return f.h;
}

const Framebuffer& ShadowCache::buffer(const Scene& scene) {
    std::uint64_t key = lightPassKey(scene);
    if (!held_ || key != key_) {
        buffer_ = loadedShadowBuffer(scene);
        key_ = key;
        held_ = true;
        ++loads_;
    }
    return buffer_;
}

}  // namespace rs
