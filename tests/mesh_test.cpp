// Built-in shapes and normals: counts and directions worked out by hand.
#include <gtest/gtest.h>

#include "core/scene/mesh.h"

namespace rs {
namespace {

// The face's normal by Newell's method, normalized: which way it winds.
glm::vec3 faceNormal(const Mesh& mesh, const std::vector<int>& face) {
    glm::vec3 sum(0);
    for (std::size_t k = 0; k < face.size(); ++k)
        sum += glm::cross(mesh.positions[face[k]], mesh.positions[face[(k + 1) % face.size()]]);
    return glm::normalize(sum);
}

TEST(Mesh, CubeFacesWindCounterClockwiseFromOutside) {
    Mesh cube = makeCube();
    ASSERT_EQ(cube.faces.size(), 6u);
    ASSERT_EQ(cube.positions.size(), 24u);  // four corners of its own per face
    for (const auto& face : cube.faces) {
        glm::vec3 n = faceNormal(cube, face);
        EXPECT_NEAR(glm::dot(n, cube.normals[face[0]]), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::dot(n, cube.positions[face[0]]), 1.0f, 1e-6f);  // the face is 1 from the center
    }
}

TEST(Mesh, SphereHasQuadBandsAndTriangleCaps) {
    Mesh sphere = makeSphere(8);  // 8 around, 4 bands from pole to pole
    ASSERT_EQ(sphere.faces.size(), 32u);
    int triangles = 0;
    for (const auto& face : sphere.faces) {
        triangles += face.size() == 3;
        // Outward: the winding agrees with the position (= normal on a unit sphere).
        glm::vec3 center(0);
        for (int i : face) center += sphere.positions[i];
        EXPECT_GT(glm::dot(faceNormal(sphere, face), center), 0.0f);
    }
    EXPECT_EQ(triangles, 16);  // 8 at each pole
    for (std::size_t i = 0; i < sphere.positions.size(); ++i)
        EXPECT_NEAR(glm::length(sphere.positions[i]), 1.0f, 1e-6f);
}

TEST(Mesh, PlaneFacesUp) {
    Mesh plane = makePlane(3);
    EXPECT_EQ(plane.faces.size(), 9u);
    EXPECT_EQ(plane.positions.size(), 16u);
    for (const auto& face : plane.faces) EXPECT_NEAR(faceNormal(plane, face).y, 1.0f, 1e-6f);
}

TEST(Mesh, ComputedNormalsAverageAroundSharedPosition) {
    // Two triangles folded 90 degrees along the x axis, stored with separate vertices
    // at the fold (as the teapot's patches are): the fold's normal is halfway.
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, 0, 1}, {1, 0, 0}};
    mesh.faces = {{0, 1, 2}, {3, 4, 5}};  // normals +z and +y
    computeNormals(mesh);
    float h = std::sqrt(0.5f);
    for (int i : {0, 1, 3, 5}) {
        EXPECT_NEAR(mesh.normals[i].y, h, 1e-6f) << "vertex " << i;
        EXPECT_NEAR(mesh.normals[i].z, h, 1e-6f) << "vertex " << i;
    }
    EXPECT_NEAR(mesh.normals[2].z, 1.0f, 1e-6f);  // only on the first face
    EXPECT_NEAR(mesh.normals[4].y, 1.0f, 1e-6f);  // only on the second
}

TEST(Mesh, ZeroAreaFaceGetsADefinedNormal) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};  // collinear
    mesh.faces = {{0, 1, 2}};
    computeNormals(mesh);
    for (glm::vec3 n : mesh.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

}  // namespace
}  // namespace rs
