// core/shading/shading.cpp: Topic 1's I = ambient + diffuse + specular, term by term.
#include "core/shading/shading.h"

#include <algorithm>
#include <cmath>

namespace rs {

float shadeChannel(float Ia, float rhoA, float Id, float rhoD, float Isp, float rhoS,
                   float lambert, float phongf) {
    return Ia * rhoA + Id * rhoD * lambert + Isp * rhoS * phongf;
}

namespace {

// The per-light geometry: s, m, v, r (or h), lambert, phong, phong^f, attenuation.
LightTerms lightGeometry(Convention convention, glm::vec3 P, glm::vec3 m, const Light& light,
                         float f, bool normalizeM) {
    LightTerms t;
    // m and s made unit length; a zero normal, or a light sitting exactly at P, has no
    // direction: it stays the zero vector and lights nothing (never a NaN).
    auto unit = [](glm::vec3 a) {
        float length = glm::length(a);
        return length > 0 ? a / length : glm::vec3(0);
    };
    t.m = normalizeM ? unit(m) : m;

    // s: towards a local source, or along a remote source's direction (w = 0).
    glm::vec3 toLight = glm::vec3(light.position);
    if (light.position.w != 0) toLight = glm::vec3(light.position) / light.position.w - P;
    float d = glm::length(toLight);
    t.s = unit(toLight);
    t.lambert = std::max(0.0f, glm::dot(t.s, t.m));

    // Blinn's halfway vector between s and the local viewer's v, in both conventions, for
    // showing beside r (the textbook's mirror direction) in Topic 1's shading-model view.
    t.h = unit(t.s + unit(-P));
    t.blinn = std::max(0.0f, glm::dot(t.m, t.h));
    if (convention == Convention::textbook) {
        // v points from P to the eye at the origin; r is s mirrored about m.
        t.v = unit(-P);
        t.r = 2 * glm::dot(t.s, t.m) * t.m - t.s;
        float rLength = glm::length(t.r);
        t.phong = rLength > 0 ? std::max(0.0f, glm::dot(t.r, t.v) / rLength) : 0.0f;
    } else {
        // Non-local viewer: v = (0, 0, 1); Blinn's halfway vector h = normalize(s + v).
        t.v = glm::vec3(0, 0, 1);
        t.r = unit(t.s + t.v);  // zero only when s = -v, a light straight behind
        t.phong = std::max(0.0f, glm::dot(t.m, t.r));
        if (light.position.w != 0)
            t.attenuation = 1.0f / (light.constantAttenuation + light.linearAttenuation * d +
                                    light.quadraticAttenuation * d * d);
    }
    // Specular only where the light reaches the front of the face (s.m > 0).
    if (glm::dot(t.s, t.m) <= 0) t.phong = 0;
    t.phongf = t.phong > 0 ? std::pow(t.phong, f) : 0.0f;
    return t;
}

}  // namespace

Shading shade(Convention convention, glm::vec3 P, glm::vec3 m, const Material& material,
              const Light* lights, int lightCount, glm::vec3 globalAmbient, bool normalizeM) {
    Shading out;
    bool opengl = convention == Convention::opengl;
    if (opengl) out.emission = material.emission;
    out.globalAmbient = globalAmbient * material.ambient;
    out.sum = out.emission + out.globalAmbient;
    out.lightCount = std::min(lightCount, kMaxLights);

    // Each light: the geometric terms once, then the notes' formula per channel.
    for (int i = 0; i < out.lightCount; ++i) {
        const Light& light = lights[i];
        LightTerms t = lightGeometry(convention, P, m, light, material.shininess, normalizeM);
        t.ambient = t.attenuation * light.ambient * material.ambient;
        t.diffuse = t.attenuation * light.diffuse * material.diffuse * t.lambert;
        t.specular = t.attenuation * light.specular * material.specular * t.phongf;
        for (int c = 0; c < 3; ++c)
            out.sum[c] += t.attenuation * shadeChannel(light.ambient[c], material.ambient[c],
                                                       light.diffuse[c], material.diffuse[c],
                                                       light.specular[c], material.specular[c],
                                                       t.lambert, t.phongf);
        out.lights[i] = t;
    }
    out.color = glm::clamp(out.sum, 0.0f, 1.0f);
    glm::vec3 primary = out.emission + out.globalAmbient, specular(0), ambient = primary;
    for (int i = 0; i < out.lightCount; ++i) {
        primary += out.lights[i].ambient + out.lights[i].diffuse;
        specular += out.lights[i].specular;
        ambient += out.lights[i].ambient;
    }
    out.ambientOnly = glm::clamp(ambient, 0.0f, 1.0f);
    out.primary = glm::clamp(primary, 0.0f, 1.0f);
    out.secondary = glm::clamp(specular, 0.0f, 1.0f);
    return out;
}

Light toEyeSpace(const Light& light, const glm::mat4& V) {
    Light eye = light;
    eye.position = V * light.position;
    return eye;
}

}  // namespace rs
