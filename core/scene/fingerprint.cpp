// core/scene/fingerprint.cpp: FNV-1a over a scene's fields.
#include "core/scene/fingerprint.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <type_traits>

namespace rs {

namespace {

class Hash {
public:
    void bytes(const void* data, std::size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i) value = (value ^ p[i]) * 0x100000001b3ull;
    }
    template <class T>
    void add(T x) {
        static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>);
        if constexpr (std::is_floating_point_v<T>)
            if (x == 0) x = 0;  // -0 and +0 draw alike
        if constexpr (std::is_integral_v<T> && sizeof(T) > 1) {
            std::int64_t wide = std::int64_t(x);  // (a size is 4 bytes in wasm, 8 on the desktop)
            bytes(&wide, sizeof wide);
        } else {
            bytes(&x, sizeof x);
        }
    }
    template <int N, class T, glm::qualifier Q>
    void add(const glm::vec<N, T, Q>& v) {
        for (int i = 0; i < N; ++i) add(v[i]);
    }
    void add(const glm::mat4& m) {
        for (int c = 0; c < 4; ++c) add(m[c]);
    }
    void add(const std::string& s) {
        add(s.size());
        bytes(s.data(), s.size());
    }
    template <class T>
    void add(const std::vector<T>& list) {
        add(list.size());
        for (const T& x : list) add(x);
    }
    std::uint64_t value = 0xcbf29ce484222325ull;
};

void add(Hash& h, const Mesh& m) {
    h.add(m.positions), h.add(m.normals), h.add(m.colors), h.add(m.texcoords);
    h.add(m.faces.size());
    for (const std::vector<int>& f : m.faces) h.add(f);
}

}  // namespace

std::uint64_t sceneFingerprint(const Scene& s) {
    Hash h;
    h.add(s.description);
    h.add(s.width), h.add(s.height), h.add(s.background);
    h.add(s.convention), h.add(s.shading), h.add(s.interpolation), h.add(s.renormalize);
    h.add(s.stepping), h.add(s.steppingGiven), h.add(s.correctEvery), h.add(s.specular), h.add(s.specularGiven);
    const Camera& c = s.camera;
    h.add(c.keepOrthonormal), h.add(c.eye()), h.add(c.u()), h.add(c.v()), h.add(c.n());
    h.add(c.viewAngle()), h.add(c.aspect()), h.add(c.nearDist()), h.add(c.farDist());
    h.add(s.aspectFromImage);
    h.add(s.lights.size());
    for (const Light& l : s.lights) {
        h.add(l.position), h.add(l.ambient), h.add(l.diffuse), h.add(l.specular);
        h.add(l.constantAttenuation), h.add(l.linearAttenuation), h.add(l.quadraticAttenuation);
    }
    h.add(s.globalAmbient);
    h.add(s.materials.size());
    for (const Material& m : s.materials)
        h.add(m.ambient), h.add(m.diffuse), h.add(m.specular), h.add(m.emission), h.add(m.shininess);
    h.add(s.xAngle), h.add(s.yAngle);
    const ShadowSettings& w = s.shadows;
    h.add(w.method), h.add(w.light), h.add(w.receiver), h.add(w.offset), h.add(w.resolution), h.add(w.bias);
    h.add(w.slopeBias), h.add(w.nearDist), h.add(w.farDist), h.add(w.viewAngle);
    h.add(s.textures.size());
    for (const Texture& t : s.textures) {
        h.add(t.name), h.add(t.columns), h.add(t.rows);
        h.add(t.texels.size());
        if (!t.texels.empty()) h.bytes(t.texels.data(), t.texels.size() * sizeof t.texels[0]);
    }
    h.add(s.objects.size());
    for (const Object& o : s.objects) {
        add(h, o.mesh);
        h.add(o.transform), h.add(o.material);
        h.add(o.texture.texture), h.add(o.texture.mode), h.add(o.texture.filter), h.add(o.texture.wrap);
        h.add(o.castsShadow), h.add(o.shadowOf);
    }
    h.add(s.screenPolygons.size());
    for (const ScreenPolygon& p : s.screenPolygons) h.add(p.vertices), h.add(p.colors);
    return h.value;
}

std::string fingerprintName(std::uint64_t fingerprint) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", (unsigned long long)fingerprint);
    return text;
}

}  // namespace rs
