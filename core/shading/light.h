// core/shading/light.h: light sources and materials, named as the notes name them.
//
// A Light is the notes' GL_LIGHT0 example (Topic 6): a position with w (w = 1 a local
// source at (x, y, z), w = 0 an infinitely remote source in direction (x, y, z)) and three
// colors: ambient (Ia), diffuse (Id), specular (Isp). A Material holds the nine
// reflection coefficients of Topic 1 (rho_a, rho_d, rho_s per channel), plus OpenGL's
// emission, and the specular exponent f (GL_SHININESS).
// Defaults follow OpenGL's GL_LIGHT0 and its default material, except shininess (see below).
#pragma once

#include <glm/glm.hpp>

namespace rs {

struct Light {
    glm::vec4 position{0, 0, 1, 0};  // w = 1: a point; w = 0: the direction towards the light
    glm::vec3 ambient{0, 0, 0};      // Ia per channel
    glm::vec3 diffuse{1, 1, 1};      // Id per channel
    glm::vec3 specular{1, 1, 1};     // Isp per channel
    // OpenGL's distance attenuation 1 / (kc + kl d + kq d^2), for point lights only;
    // the textbook convention ignores it (the notes have none).
    float constantAttenuation = 1;
    float linearAttenuation = 0;
    float quadraticAttenuation = 0;
};

struct Material {
    glm::vec3 ambient{0.2f, 0.2f, 0.2f};  // rho_a per channel
    glm::vec3 diffuse{0.8f, 0.8f, 0.8f};  // rho_d per channel
    glm::vec3 specular{0, 0, 0};          // rho_s per channel
    glm::vec3 emission{0, 0, 0};          // light the surface gives off (OpenGL only)
    // The specular exponent f. The notes: "usually lies between 1 and 200"; OpenGL caps
    // GL_SHININESS at 128. Default 1, not OpenGL's 0, so that f > 0 always holds.
    float shininess = 1;
};

// Most light sources OpenGL fixed function has (GL_LIGHT0 .. GL_LIGHT7).
inline constexpr int kMaxLights = 8;

}  // namespace rs
