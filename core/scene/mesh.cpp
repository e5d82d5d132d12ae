// core/scene/mesh.cpp: the built-in shapes, vertex by vertex.
#include "core/scene/mesh.h"
#include "core/math/portable_math.h"

#include <array>
#include <cmath>
#include <map>

namespace rs {

namespace {
constexpr float kPi = 3.14159265f;

// Adds a vertex with its normal and texture coordinates; returns its index.
int addVertex(Mesh& mesh, glm::vec3 p, glm::vec3 normal, glm::vec2 st) {
    mesh.positions.push_back(p);
    mesh.normals.push_back(normal);
    mesh.texcoords.push_back(st);
    return int(mesh.positions.size()) - 1;
}
}  // namespace

Mesh makeQuad() {
    Mesh mesh;
    glm::vec3 normal(0, 0, 1);
    int a = addVertex(mesh, {-1, -1, 0}, normal, {0, 0});
    int b = addVertex(mesh, {1, -1, 0}, normal, {1, 0});
    int c = addVertex(mesh, {1, 1, 0}, normal, {1, 1});
    int d = addVertex(mesh, {-1, 1, 0}, normal, {0, 1});
    mesh.faces.push_back({a, b, c, d});
    return mesh;
}

Mesh makeCube() {
    Mesh mesh;
    // Each face: its normal and two in-plane axes (right, up) seen from outside.
    const glm::vec3 faces[6][3] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    };
    for (const auto& f : faces) {
        glm::vec3 normal = f[0], right = f[1], up = f[2];
        int a = addVertex(mesh, normal - right - up, normal, {0, 0});
        int b = addVertex(mesh, normal + right - up, normal, {1, 0});
        int c = addVertex(mesh, normal + right + up, normal, {1, 1});
        int d = addVertex(mesh, normal - right + up, normal, {0, 1});
        mesh.faces.push_back({a, b, c, d});
    }
    return mesh;
}

Mesh makeSphere(int segments) {
    Mesh mesh;
    int around = segments, rings = segments / 2;
    // Vertices: ring i from the south pole (i = 0) to the north pole (i = rings).
    for (int i = 0; i <= rings; ++i) {
        float phi = -kPi / 2 + kPi * i / rings;  // latitude
        for (int j = 0; j <= around; ++j) {
            float theta = 2 * kPi * j / around;  // longitude
            glm::vec3 p(portableCos(phi) * portableSin(theta), portableSin(phi), portableCos(phi) * portableCos(theta));
            addVertex(mesh, p, p, {float(j) / around, float(i) / rings});
        }
    }
    // Faces: quads between rings, triangles at the poles.
    auto index = [&](int i, int j) { return i * (around + 1) + j; };
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < around; ++j) {
            int a = index(i, j), b = index(i, j + 1), c = index(i + 1, j + 1), d = index(i + 1, j);
            if (i == 0) mesh.faces.push_back({a, c, d});
            else if (i == rings - 1) mesh.faces.push_back({a, b, d});
            else mesh.faces.push_back({a, b, c, d});
        }
    return mesh;
}

Mesh makePlane(int divisions) {
    Mesh mesh;
    glm::vec3 normal(0, 1, 0);
    for (int i = 0; i <= divisions; ++i)
        for (int j = 0; j <= divisions; ++j) {
            float s = float(j) / divisions, t = float(i) / divisions;
            addVertex(mesh, {-1 + 2 * s, 0, 1 - 2 * t}, normal, {s, t});
        }
    auto index = [&](int i, int j) { return i * (divisions + 1) + j; };
    for (int i = 0; i < divisions; ++i)
        for (int j = 0; j < divisions; ++j)
            mesh.faces.push_back({index(i, j), index(i, j + 1), index(i + 1, j + 1), index(i + 1, j)});
    return mesh;
}

void computeNormals(Mesh& mesh) {
    // Vertices at the same position share one normal, so a mesh stored in patches (the
    // teapot) shows no seams. Each gets an index into the list of distinct positions.
    std::map<std::array<float, 3>, int> distinct;
    std::vector<int> slot(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        glm::vec3 p = mesh.positions[i];
        slot[i] = distinct.emplace(std::array<float, 3>{p.x, p.y, p.z}, int(distinct.size())).first->second;
    }

    // Newell's method: each face adds twice its area times its unit normal.
    std::vector<glm::vec3> sum(distinct.size(), glm::vec3(0));
    for (const auto& face : mesh.faces) {
        glm::vec3 normal(0);
        for (std::size_t k = 0; k < face.size(); ++k)
            normal += glm::cross(mesh.positions[face[k]], mesh.positions[face[(k + 1) % face.size()]]);
        for (int index : face) sum[slot[index]] += normal;
    }

    mesh.normals.resize(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        float length = glm::length(sum[slot[i]]);
        mesh.normals[i] = length > 0 ? sum[slot[i]] / length : glm::vec3(0, 0, 1);
    }
}

}  // namespace rs
