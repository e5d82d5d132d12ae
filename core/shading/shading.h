// core/shading/shading.h: the shading model of Topic 1, in both conventions.
//
// Textbook (the notes): for each light,
//     I = Ia rho_a + Id rho_d * lambert + Isp rho_s * phong^f         per channel
//     lambert = max(0, s.m / (|s||m|)),  phong = max(0, r.v / (|r||v|))
// with r the mirror direction of s about m, and v from P towards the eye (local viewer).
// OpenGL (fixed function, section 2.14.1 of the OpenGL 2.1 specification):
//     c = emission + globalAmbient rho_a
//         + sum over lights of att * (Ia rho_a + Id rho_d * lambert + Isp rho_s * (n.h)^f)
// with Blinn's halfway vector h = normalize(s + v) and v = (0, 0, 1) (non-local viewer),
// specular only where s.m > 0, att = 1 / (kc + kl d + kq d^2) for point lights.
// Both clamp the sum to [0, 1]. The textbook convention also skips the specular term
// where s.m <= 0 (a light behind the face puts no highlight on it).
//
// All vectors are in eye space: the eye at the origin looking down -z.
// shade() returns every term, not only the sum, so the app and `explain` can show them.
#pragma once

#include <array>
#include <glm/glm.hpp>

#include "core/shading/light.h"

namespace rs {

// Which of the two conventions (CONVENTIONS.md) a computation follows.
enum class Convention { textbook, opengl };

// One light's share of the color at a point, with everything used to compute it.
struct LightTerms {
    glm::vec3 s{0};         // unit vector from P towards the light
    glm::vec3 m{0};         // unit surface normal
    glm::vec3 v{0};         // unit vector towards the viewer
    glm::vec3 r{0};         // textbook: mirror direction of s about m; opengl: halfway h
    glm::vec3 h{0};         // Blinn's halfway normalize(s + v) with the local viewer's v, either convention
    float blinn = 0;        // max(0, m.h) with that h, either convention (shown beside phong)
    float lambert = 0;      // max(0, s.m)
    float phong = 0;        // max(0, r.v) (textbook) or max(0, m.h) (opengl); 0 if s.m <= 0
    float phongf = 0;       // phong raised to the material's shininess f
    float attenuation = 1;  // opengl point lights: 1 / (kc + kl d + kq d^2); else 1
    glm::vec3 ambient{0};   // att * Ia rho_a
    glm::vec3 diffuse{0};   // att * Id rho_d lambert
    glm::vec3 specular{0};  // att * Isp rho_s phong^f
};

// The color at a point and all its parts.
struct Shading {
    glm::vec3 emission{0};       // the material's emission (opengl only)
    glm::vec3 globalAmbient{0};  // globalAmbient * rho_a
    int lightCount = 0;          // how many entries of lights[] are used
    std::array<LightTerms, kMaxLights> lights{};
    glm::vec3 sum{0};    // every term added, before clamping
    glm::vec3 color{0};  // sum clamped to [0, 1] per channel
    // The same sum in two parts, for a specular kept apart (scene.h, SpecularColor):
    glm::vec3 primary{0};    // emission + global + sum(Ia rho_a + Id rho_d lambert), clamped
    glm::vec3 secondary{0};  // sum(Isp rho_s phong^f), clamped
    glm::vec3 ambientOnly{0};  // emission + global + sum(Ia rho_a), clamped: a point in shadow (Topic 4)
};

// The largest specular exponent f a convention allows: the notes' 200 ("usually lies
// between 1 and 200"), OpenGL's 128 (GL_SHININESS's limit).
inline float maxShininess(Convention convention) { return convention == Convention::opengl ? 128.0f : 200.0f; }

// One channel of the notes' formula (achromatic light is exactly this, once):
// I = Ia rho_a + Id rho_d * lambert + Isp rho_s * phong^f.
float shadeChannel(float Ia, float rhoA, float Id, float rhoD, float Isp, float rhoS,
                   float lambert, float phongf);

// Shade point P with normal m (both in eye space; m need not be unit length: it is
// normalized first, unless normalizeM is false, which shows what Phong shading does
// when the lerped normal is not renormalized).
// lights must be in eye space too (see toEyeSpace) and number at most kMaxLights.
Shading shade(Convention convention, glm::vec3 P, glm::vec3 m, const Material& material,
              const Light* lights, int lightCount, glm::vec3 globalAmbient,
              bool normalizeM = true);

// A light's position moved into eye space by the view matrix V, as glLightfv does with
// the modelview matrix current when it is called.
Light toEyeSpace(const Light& light, const glm::mat4& V);

}  // namespace rs
