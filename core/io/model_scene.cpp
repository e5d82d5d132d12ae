// core/io/model_scene.cpp: an OBJ model or a PNG/BMP image as a scene of its own, written
// as scene JSON and read by parseScene, so every check a scene file gets applies.
#include "core/io/model_scene.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "core/io/load_error.h"
#include "core/io/scene_json.h"

namespace rs {

Scene loadSceneOrModel(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    std::string name = std::filesystem::path(path).filename().string();
    if (ext == ".obj") {
        nlohmann::json j = {
            {"description", "The model " + name + ", centred and scaled to fit, Gouraud shaded under one point light."},
            {"lights", {{{"position", {5, 8, 6, 1}}}}},
            {"materials", {{"model", {{"ambient", {0.2, 0.2, 0.25}}, {"diffuse", {0.7, 0.7, 0.75}},
                                      {"specular", {0.5, 0.5, 0.5}}, {"shininess", 40}}}}},
            {"objects", {{{"shape", "obj"}, {"file", name}, {"material", "model"}}}}};
        Scene scene = parseScene(j.dump(), path);
        Mesh& mesh = scene.objects[0].mesh;
        glm::vec3 lo(INFINITY), hi(-INFINITY);
        for (const glm::vec3& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
        glm::vec3 centre = (lo + hi) * 0.5f;
        float radius = 0;
        for (const glm::vec3& p : mesh.positions) radius = std::max(radius, glm::length(p - centre));
        if (!(radius > 0) || !std::isfinite(radius))
            throw LoadError(path + ": the model has no extent (all its vertices at one point)");
        scene.objects[0].transform = glm::scale(glm::mat4(1.0f), glm::vec3(1.0f / radius)) *
                                     glm::translate(glm::mat4(1.0f), -centre);
        return scene;
    }
    if (ext == ".png" || ext == ".bmp") {
        nlohmann::json j = {
            {"description", "The image " + name + " as a texture on a square of its shape (decal, nearest)."},
            {"camera", {{"eye", {0, 0, 3.2}}, {"look", {0, 0, 0}}, {"up", {0, 1, 0}}, {"viewAngle", 40}}},
            {"textures", {{"image", {{"file", name}}}}},
            {"objects", {{{"shape", "polygon"},
                          {"vertices", {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}},
                          {"texcoords", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}},
                          {"texture", {{"name", "image"}, {"mode", "decal"}}}}}}};
        Scene scene = parseScene(j.dump(), path);
        const Texture& t = scene.textures[0];
        float aspect = float(t.columns) / float(std::max(t.rows, 1));
        glm::vec3 shape = aspect >= 1 ? glm::vec3(1.3f, 1.3f / aspect, 1) : glm::vec3(1.3f * aspect, 1.3f, 1);
        scene.objects[0].transform = glm::scale(glm::mat4(1.0f), shape);
        return scene;
    }
    return loadScene(path);
}

}  // namespace rs
