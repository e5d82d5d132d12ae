// core/pipeline/vertex_stage.cpp: model -> world -> eye -> clip -> screen, and lighting.
#include "core/pipeline/vertex_stage.h"

#include <cmath>

namespace rs {

glm::vec3 toWindow(glm::vec4 clip, int width, int height) {
    // Divide by w, then the viewport: x from -1..1 to 0..width, y to 0..height, z to 0..1.
    float invW = 1.0f / clip.w;
    glm::vec3 ndc = glm::vec3(clip) * invW;
    float halfW = 0.5f * float(width), halfH = 0.5f * float(height);
    return {std::fma(ndc.x, halfW, halfW), std::fma(ndc.y, halfH, halfH), std::fma(ndc.z, 0.5f, 0.5f)};
}

glm::vec4 toClip(const glm::mat4& mvp, glm::vec4 p) {
    glm::vec4 c = mvp[0] * p.x;
    c = mvp[1] * p.y + c;
    c = mvp[2] * p.z + c;
    return mvp[3] * p.w + c;
}

std::vector<VertexRecord> transformObject(const Scene& scene, const View& view, int object,
                                          const std::vector<Light>& eyeLights, const glm::mat4* lightViewProjection) {
    std::vector<VertexRecord> out(scene.objects[object].mesh.positions.size());
    transformVertices(scene, view, object, eyeLights, lightViewProjection, 0, out.size(), out);
    return out;
}

void transformVertices(const Scene& scene, const View& view, int object, const std::vector<Light>& eyeLights,
                       const glm::mat4* lightViewProjection, std::size_t begin, std::size_t end,
                       std::vector<VertexRecord>& out) {
    const Object& o = scene.objects[object];
    const Mesh& mesh = o.mesh;
    // The matrices: modelview MV = V * model, MVP = P * MV, and the normal matrix.
    glm::mat4 model = modelMatrix(scene, o);
    glm::mat4 modelView = view.V * model;
    glm::mat4 mvp = view.P * modelView;
    glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(modelView)));
    const Material& material = scene.materials[o.material];
    bool lit = !scene.lights.empty();
    bool split = splitsSpecular(scene, o);

    for (std::size_t i = begin; i < end; ++i) {
        VertexRecord& r = out[i];
        glm::vec4 p(mesh.positions[i], 1.0f);
        r.object = object;
        r.shadowOf = o.shadowOf;
        r.vertex = int(i);
        r.model = mesh.positions[i];
        r.world = glm::vec3(model * p);
        r.eye = glm::vec3(modelView * p);
        r.clip = toClip(mvp, p);
        r.screen = r.clip.w > 0 ? toWindow(r.clip, view.width, view.height) : glm::vec3(0);
        if (lightViewProjection) r.lightClip = *lightViewProjection * glm::vec4(r.world, 1.0f);
        // The normal in eye space, unit length (a mesh without normals faces +z).
        glm::vec3 n = mesh.normals.empty() ? glm::vec3(0, 0, 1) : mesh.normals[i];
        glm::vec3 m = normalMatrix * n;
        float length = glm::length(m);
        r.normal = length > 0 ? m / length : glm::vec3(0);
        r.texcoord = mesh.texcoords.empty() ? glm::vec2(0) : mesh.texcoords[i];
        // The color: lit in eye space, or the vertex's own color (white if none).
        // With the specular kept apart, the color is the rest and the specular its own.
        if (lit) {
            Shading s = shade(scene.convention, r.eye, r.normal, material, eyeLights.data(),
                              int(eyeLights.size()), scene.globalAmbient);
            r.splitSpecular = split;
            r.color = o.shadowOf >= 0 ? s.ambientOnly : split ? s.primary : s.color;  // a shadow: ambient only
            r.specular = split ? s.secondary : glm::vec3(0);
            r.ambient = s.ambientOnly;
        } else
            r.color = mesh.colors.empty() ? glm::vec3(1) : glm::clamp(mesh.colors[i], 0.0f, 1.0f);
    }
}

}  // namespace rs
