// OBJ meshes: face forms, indices, and bad lines named by number.
#include <gtest/gtest.h>

#include "core/io/load_error.h"
#include "core/io/obj.h"

namespace rs {
namespace {

std::string errorFor(const std::string& text) {
    try {
        parseObj(text, "m.obj");
    } catch (const LoadError& e) {
        return e.what();
    }
    return "";
}

TEST(Obj, PlainFacesShareVertices) {
    Mesh mesh = parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n", "m.obj");
    EXPECT_EQ(mesh.positions.size(), 4u);
    ASSERT_EQ(mesh.faces.size(), 2u);
    EXPECT_EQ(mesh.faces[1], (std::vector<int>{1, 3, 2}));
}

TEST(Obj, CornersWithNormalsAndTexcoordsBecomeVertices) {
    Mesh mesh = parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.5 0.25\nvn 0 0 1\nf 1/1/1 2/1/1 -1/1/-1\n", "m.obj");
    ASSERT_EQ(mesh.positions.size(), 3u);
    EXPECT_EQ(mesh.positions[2], glm::vec3(0, 1, 0));  // -1 is the last v
    EXPECT_EQ(mesh.texcoords[1], glm::vec2(0.5f, 0.25f));
    EXPECT_EQ(mesh.normals[0], glm::vec3(0, 0, 1));
}

TEST(Obj, BadLinesAreNamedByNumber) {
    EXPECT_EQ(errorFor("v 0 0 0\nv 1 0\n").rfind("m.obj: line 2: expected 3 finite numbers", 0), 0u);
    EXPECT_EQ(errorFor("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n").rfind("m.obj: line 4: index 9 is out of range", 0), 0u);
    EXPECT_EQ(errorFor("v 0 0 0\nv 1 0 0\nf 1 2\n").rfind("m.obj: line 3: a face needs at least 3", 0), 0u);
    EXPECT_EQ(errorFor("v 0 0 0\n").rfind("m.obj: no faces", 0), 0u);
    EXPECT_EQ(errorFor("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 x 3\n").rfind("m.obj: line 4: bad index \"x\"", 0), 0u);
}

// Every corner form the OBJ format has, with negative indices too.
TEST(Obj, ReadsEveryCornerForm) {
    std::string head = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n";
    Mesh plain = parseObj(head + "f 1 2 3\n", "m.obj");
    EXPECT_EQ(plain.positions.size(), 3u);
    Mesh withVt = parseObj(head + "f 1/1 2/2 3/3\n", "m.obj");
    EXPECT_EQ(withVt.texcoords[1], glm::vec2(1, 0));
    EXPECT_TRUE(withVt.normals.empty());
    Mesh withVn = parseObj(head + "f 1//1 2//1 3//1\n", "m.obj");
    EXPECT_EQ(withVn.normals[2], glm::vec3(0, 0, 1));
    EXPECT_TRUE(withVn.texcoords.empty());
    Mesh all = parseObj(head + "f -3/-3/-1 -2/-2/-1 -1/-1/-1\n", "m.obj");
    EXPECT_EQ(all.positions[0], glm::vec3(0, 0, 0));
    EXPECT_EQ(all.texcoords[2], glm::vec2(0, 1));
}

// Empty index fields once read out of bounds (a segfault, or a null reference in
// computeNormals under UBSan), and a face mixing forms came out silently wrong.
TEST(Obj, EmptyAndMixedIndexFieldsAreRefusedWithTheirLine) {
    std::string head = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\n";
    EXPECT_EQ(errorFor(head + "f 1/ 2/ 3/\n").rfind("m.obj: line 5: corner \"1/\": expected v, v/vt, v//vn or v/vt/vn", 0), 0u)
        << errorFor(head + "f 1/ 2/ 3/\n");
    EXPECT_EQ(errorFor(head + "f 1/1 2 3\n").rfind("m.obj: line 5: corner \"2\" has another form", 0), 0u)
        << errorFor(head + "f 1/1 2 3\n");
    EXPECT_EQ(errorFor(head + "f 1/1/ 2/1/ 3/1/\n").rfind("m.obj: line 5: corner \"1/1/\"", 0), 0u);
    EXPECT_EQ(errorFor(head + "f /1 2 3\n").rfind("m.obj: line 5: corner \"/1\"", 0), 0u);
    EXPECT_EQ(errorFor(head + "f 1///1 2 3\n").rfind("m.obj: line 5: corner \"1///1\"", 0), 0u);
    EXPECT_EQ(errorFor(head + "f 1 2 3\nf 1/1 2/1 3/1\n").rfind("m.obj: line 6: mixes plain", 0), 0u);
}

// A scene may name any path as its mesh: a device such as /dev/zero never ends, and is
// refused before it is read.
TEST(Obj, ADeviceIsNotAMeshFile) {
    try {
        loadObj("/dev/zero");
        FAIL() << "/dev/zero loaded as a mesh";
    } catch (const LoadError& e) {
        EXPECT_NE(std::string(e.what()).find("is not a regular file"), std::string::npos) << e.what();
    }
}

TEST(Obj, AFolderIsSaidToBeAFolder) {
    try {
        loadObj(std::string(RASTERSTEP_SOURCE_DIR) + "/assets");
        FAIL() << "a folder loaded as a mesh";
    } catch (const LoadError& e) {
        EXPECT_NE(std::string(e.what()).find("is a folder, not a mesh file"), std::string::npos) << e.what();
    }
}

TEST(Obj, NonFiniteCoordinatesAreRefused) {
    // strtod reads "nan" and "inf", and 1e39 overflows a float: none may reach the tiler.
    EXPECT_EQ(errorFor("v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").rfind("m.obj: line 1: expected 3 finite numbers", 0), 0u);
    EXPECT_EQ(errorFor("v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n").rfind("m.obj: line 2: expected 3 finite numbers", 0), 0u);
    EXPECT_EQ(errorFor("v 0 0 0\nv 1 0 0\nv 0 1e39 0\nf 1 2 3\n").rfind("m.obj: line 3: expected 3 finite numbers", 0), 0u);
}

}  // namespace
}  // namespace rs

#include "core/io/model_scene.h"

namespace rs {
namespace {

// The Open box's models and images: the teapot centred and scaled to a radius of 1 (its
// farthest vertex from the box's centre at distance 1 after the transform), lit by one
// light; the mandrill a decal square of its shape; a missing file named in the error.
TEST(ModelScene, AnObjIsFittedAndAnImageIsADecalSquare) {
    const std::string assets = std::string(RASTERSTEP_SOURCE_DIR) + "/assets/";
    Scene teapot = loadSceneOrModel(assets + "teapot.obj");
    ASSERT_EQ(teapot.objects.size(), 1u);
    EXPECT_EQ(teapot.lights.size(), 1u);
    glm::vec3 lo(1e30f), hi(-1e30f);
    std::vector<glm::vec3> placed;
    for (glm::vec3 p : teapot.objects[0].mesh.positions) placed.push_back(glm::vec3(teapot.objects[0].transform * glm::vec4(p, 1)));
    for (glm::vec3 p : placed) lo = glm::min(lo, p), hi = glm::max(hi, p);
    float farthest = 0;
    for (glm::vec3 p : placed) farthest = std::max(farthest, glm::length(p - (lo + hi) * 0.5f));
    EXPECT_NEAR(farthest, 1.0f, 1e-4f);
    EXPECT_NEAR(glm::length((lo + hi) * 0.5f), 0.0f, 1e-4f);
    Scene mandrill = loadSceneOrModel(assets + "mandrill.png");
    ASSERT_EQ(mandrill.textures.size(), 1u);
    ASSERT_EQ(mandrill.objects.size(), 1u);
    EXPECT_EQ(mandrill.objects[0].texture.mode, TextureMode::decal);
    const Texture& t = mandrill.textures[0];
    glm::vec4 corner = mandrill.objects[0].transform * glm::vec4(1, 1, 0, 1);
    EXPECT_NEAR(corner.x / corner.y, float(t.columns) / float(t.rows), 1e-5f);  // the square has the image's shape
    try {
        loadSceneOrModel(assets + "no-such-model.obj");
        ADD_FAILURE() << "a missing model loaded";
    } catch (const LoadError& e) {
        EXPECT_NE(std::string(e.what()).find("no-such-model.obj"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace rs
