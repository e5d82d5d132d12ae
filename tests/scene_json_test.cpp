// Scene files: defaults, the notes' Topic 6 example, and one clear line for bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/io/image_io.h"
#include "core/io/load_error.h"
#include "core/io/json_reader.h"
#include "core/io/scene_json.h"
#include "core/io/scene_writer.h"

namespace rs {
namespace {

const std::string kScenes = std::string(RASTERSTEP_SOURCE_DIR) + "/assets/scenes/";

std::string readFileBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// The message parseScene gives for text, or "" if it loads.
std::string errorFor(const std::string& text) {
    try {
        parseScene(text, "bad.json");
    } catch (const LoadError& e) {
        return e.what();
    }
    return "";
}

// The error names the file and the field and says what it expected, on one line.
void expectError(const std::string& text, const std::string& path, const std::string& expected) {
    std::string message = errorFor(text);
    ASSERT_FALSE(message.empty()) << text << " loaded, but should not";
    EXPECT_EQ(message.rfind("bad.json: " + path, 0), 0u) << message;
    EXPECT_NE(message.find(expected), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(SceneJson, EmptySceneTakesDocumentedDefaults) {
    Scene scene = parseScene("{}", "empty.json");
    EXPECT_EQ(scene.width, 640);
    EXPECT_EQ(scene.height, 480);
    EXPECT_EQ(scene.background, glm::vec3(1));
    EXPECT_EQ(scene.convention, Convention::opengl);
    EXPECT_EQ(scene.shading, ShadingMode::gouraud);
    EXPECT_EQ(scene.globalAmbient, glm::vec3(0.2f));
    EXPECT_TRUE(scene.lights.empty());
    EXPECT_TRUE(scene.objects.empty());
    // The notes' camera, cam.set((4,4,4), (0,0,0), (0,1,0)), aspect from the image.
    EXPECT_EQ(scene.camera.eye(), glm::vec3(4));
    EXPECT_FLOAT_EQ(scene.camera.aspect(), 640.0f / 480.0f);
    EXPECT_FLOAT_EQ(scene.camera.viewAngle(), 30.0f);
}

TEST(SceneJson, TextbookSceneHasNoGlobalAmbient) {
    Scene scene = parseScene(R"({"convention": "textbook"})", "t.json");
    EXPECT_EQ(scene.globalAmbient, glm::vec3(0));
}

// The specular kept apart: separate in the textbook convention (the notes' modulate),
// single in OpenGL's (its default), either when given; anything else is refused by name.
TEST(SceneJson, SpecularFollowsTheConventionUnlessGiven) {
    EXPECT_EQ(specularColor(parseScene(R"({"convention": "textbook"})", "t.json")), SpecularColor::separate);
    EXPECT_EQ(specularColor(parseScene("{}", "o.json")), SpecularColor::single);
    EXPECT_EQ(specularColor(parseScene(R"({"specular": "separate"})", "o.json")), SpecularColor::separate);
    EXPECT_EQ(specularColor(parseScene(R"({"convention": "textbook", "specular": "single"})", "t.json")),
              SpecularColor::single);
    expectError(R"({"specular": "apart"})", "specular", "expected one of single, separate");
    expectError(R"({"specular": true})", "specular", "expected");
}

// Projected shadows need a point light and one receiver; each mistake is named by its field.
TEST(SceneJson, ShadowsAreChecked) {
    const std::string floor = R"({"shape": "plane", "receivesShadows": true})", box = R"({"shape": "cube"})";
    const std::string point = R"("lights": [{"position": [0, 4, 0, 1]}])";
    Scene ok = parseScene("{" + point + R"(, "shadows": {"method": "projected", "offset": 0.01}, "objects": [)" + floor +
                              ", " + box + "]}", "s.json");
    EXPECT_EQ(ok.shadows.method, ShadowMethod::projected);
    EXPECT_EQ(ok.shadows.receiver, 0);
    EXPECT_FALSE(ok.objects[0].castsShadow);
    EXPECT_TRUE(ok.objects[1].castsShadow);
    EXPECT_FLOAT_EQ(ok.shadows.offset, 0.01f);
    expectError("{" + point + R"(, "shadows": {"method": "projected"}, "objects": [)" + box + "]}", "shadows",
                "receivesShadows");
    expectError(R"({"lights": [{"position": [0, 1, 0, 0]}], "shadows": {"method": "projected"}, "objects": [)" + floor + "]}",
                "shadows.light", "point light");
    expectError(R"({"shadows": {"method": "projected", "light": 0}, "objects": [)" + floor + "]}", "shadows.light",
                "no lights");
    expectError("{" + point + R"(, "objects": [)" + floor + ", " + floor + "]}", "objects[1].receivesShadows", "second receiver");
    expectError("{" + point + R"(, "shadows": {"method": "buffered"}})", "shadows.method", "expected one of");
    expectError("{" + point + R"(, "shadows": {"offset": -1}})", "shadows.offset", "");
    expectError(R"({"objects": [{"shape": "cube", "castsShadow": 1}]})", "objects[0].castsShadow", "expected true or false");
}

TEST(SceneJson, NotesTopic6ExampleLoadsAsWritten) {
    Scene scene = loadScene(kScenes + "topic6-triangle.json");
    ASSERT_EQ(scene.lights.size(), 1u);
    EXPECT_EQ(scene.lights[0].position, glm::vec4(3, 6, 5, 1));
    EXPECT_EQ(scene.lights[0].ambient, glm::vec3(0.2f, 0.4f, 0.6f));  // amb0
    EXPECT_EQ(scene.lights[0].diffuse, glm::vec3(0.8f, 0.9f, 0.5f));  // diff0
    EXPECT_EQ(scene.lights[0].specular, glm::vec3(1.0f, 0.8f, 1.0f)); // spec0
    ASSERT_EQ(scene.objects.size(), 1u);
    const Object& triangle = scene.objects[0];
    const Material& blue = scene.materials[triangle.material];
    EXPECT_EQ(blue.ambient, glm::vec3(0, 0, 1));  // GL_AMBIENT_AND_DIFFUSE colorBlue
    EXPECT_EQ(blue.diffuse, glm::vec3(0, 0, 1));
    ASSERT_EQ(triangle.mesh.positions.size(), 3u);
    EXPECT_EQ(triangle.mesh.positions[1], glm::vec3(0, -1, 0));
    // No normals given: the face's own, (0, 0, 1), as OpenGL's default normal.
    EXPECT_EQ(triangle.mesh.normals[0], glm::vec3(0, 0, 1));
}

TEST(SceneJson, EveryExampleSceneLoads) {
    int count = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(kScenes)) {  // failures/ too
        if (entry.path().extension() != ".json") continue;
        EXPECT_NO_THROW(loadScene(entry.path().string())) << entry.path();
        ++count;
    }
    EXPECT_GE(count, 25);
}

TEST(SceneJson, TransformAppliesTranslateRotateScaleInGlOrder) {
    Scene scene = parseScene(R"({"objects": [{"shape": "quad", "translate": [1, 0, 0],
        "rotate": [90, 0, 0, 1], "scale": 2}]})", "t.json");
    // (1, 0, 0) scaled to (2, 0, 0), turned 90 degrees about z to (0, 2, 0), moved to (1, 2, 0).
    glm::vec4 p = scene.objects[0].transform * glm::vec4(1, 0, 0, 1);
    EXPECT_NEAR(p.x, 1, 1e-6f);
    EXPECT_NEAR(p.y, 2, 1e-6f);
}

TEST(SceneJson, MalformedJsonNamesTheFile) {
    std::string message = errorFor("{\"width\": 64,,}");
    EXPECT_EQ(message.rfind("bad.json: malformed JSON", 0), 0u) << message;
    EXPECT_NE(message.find("line 1"), std::string::npos) << message;
}

TEST(SceneJson, UnknownFieldIsAnError) {
    expectError(R"({"widht": 64})", "widht", "unknown field");
    expectError(R"({"objects": [{"shape": "cube", "colour": [1, 0, 0]}]})", "objects[0].colour", "unknown field");
    expectError(R"({"objects": [{"shape": "cube", "segments": 8}]})", "objects[0].segments", "unknown field");
    expectError(R"({"objects": [{"shape": "screen", "vertices": [[0, 0], [1, 0], [0, 1]], "material": "m"}]})",
                "objects[0].material", "unknown field; expected one of: colors, shape, vertices");
}

TEST(SceneJson, WrongTypeIsAnError) {
    expectError(R"({"width": "big"})", "width", "expected a whole number");
    expectError(R"({"lights": {"position": [1, 2, 3, 1]}})", "lights", "expected an array");
    expectError(R"({"background": [1, 0]})", "background", "expected an array of 3 or 4 numbers");
    expectError(R"({"shading": "smooth"})", "shading", "expected one of flat, gouraud, phong");
}

TEST(SceneJson, OutOfRangeSizesAreRefused) {
    expectError(R"({"width": -5})", "width", "from 1 to 8192");
    expectError(R"({"height": 0})", "height", "from 1 to 8192");
    expectError(R"({"width": 8193})", "width", "from 1 to 8192");
    expectError(R"({"width": 64.5})", "width", "expected a whole number");
}

TEST(SceneJson, ShininessMustBePositiveAndWithinRange) {
    auto with = [](const std::string& convention, const std::string& f) {
        return R"({"convention": ")" + convention + R"(", "materials": {"m": {"shininess": )" + f + "}}}";
    };
    expectError(with("opengl", "0"), "materials.m.shininess", "0 < f <= 128");
    expectError(with("opengl", "-3"), "materials.m.shininess", "0 < f <= 128");
    expectError(with("opengl", "150"), "materials.m.shininess", "OpenGL's limit");
    expectError(with("textbook", "201"), "materials.m.shininess", "0 < f <= 200");
    EXPECT_EQ(errorFor(with("textbook", "150")), "");  // the notes allow up to 200
}

TEST(SceneJson, NonFiniteOrNegativeValuesAreRefused) {
    // JSON has no NaN or infinity; a number too large for a double is refused as it is read.
    expectError(R"({"camera": {"eye": [1e999, 0, 0]}})", "malformed JSON", "1e999");
    expectError(R"({"camera": {"eye": [NaN, 0, 0]}})", "malformed JSON", "line 1, column 21");
    expectError(R"({"lights": [{"diffuse": [1, -0.5, 1]}]})", "lights[0].diffuse[1]", "from 0 to 1000");
    expectError(R"({"objects": [{"shape": "screen", "vertices": [[0, 0], [1e8, 0], [0, 5]]}]})",
                "objects[0].vertices[1][0]", "expected a number from -1e+07 to 1e+07, got 1e+08");
    // 1e39 is a finite double but an infinite float: refused before it becomes one.
    expectError(R"({"objects": [{"shape": "polygon", "vertices": [[0, 0, 0], [1e39, 0, 0], [0, 1, 0]]}]})",
                "objects[0].vertices[1][0]", "expected a number from -1e+06 to 1e+06, got 1e+39");
}

// Finite doubles that overflow a float, and values a float keeps but its arithmetic
// cannot use, are refused with their field path before they become floats.
TEST(SceneJson, NumbersAreCheckedAtTheFloatRangeTheyAreUsedIn) {
    expectError(R"({"background": [1e39, 0, 0]})", "background[0]", "from 0 to 1000, got 1e+39");
    expectError(R"({"objects": [{"shape": "polygon", "vertices": [[0,0,0],[1,0,0],[0,1,0]], "colors": [[1,0,0],[0,1e39,0],[0,0,1]]}]})",
                "objects[0].colors[1][1]", "from 0 to 1000");
    expectError(R"({"lights": [{"specular": [1, 1, 1e39]}]})", "lights[0].specular[2]", "from 0 to 1000");
    expectError(R"({"lights": [{"position": [1e39, 0, 0, 1]}]})", "lights[0].position[0]", "from -1e+07 to 1e+07");
    expectError(R"({"objects": [{"shape": "polygon", "vertices": [[0,0,0],[1,0,0],[0,1,0]], "normals": [[0,0,1],[0,0,1e39],[0,0,1]]}]})",
                "objects[0].normals[1][2]", "from -1e+07 to 1e+07");
    expectError(R"({"objects": [{"shape": "cube", "translate": [0, 1e39, 0]}]})", "objects[0].translate[1]", "from -1e+07 to 1e+07");
    expectError(R"({"objects": [{"shape": "cube", "scale": [1, 1, 1e39]}]})", "objects[0].scale[2]", "from -1e+07 to 1e+07");
    expectError(R"({"objects": [{"shape": "cube", "rotate": [1e39, 0, 1, 0]}]})", "objects[0].rotate[0]", "from -1e+07 to 1e+07");
    // 1e-320 is not 0 as a double, but it is as a float: 1 / (kc + kl d + kq d^2) would divide by 0.
    expectError(R"({"lights": [{"attenuation": [1e-320, 0, 0]}]})", "lights[0].attenuation[0]", "expected 0 or a value from 1e-06");
    // An eye 1e20 away is too far for a float, and said so (not "up is parallel").
    expectError(R"({"camera": {"eye": [1e20, 0, 0]}})", "camera.eye[0]", "from -1e+07 to 1e+07, got 1e+20");
}

TEST(SceneJson, MessagesSayWhatWasGiven) {
    // A width of 2^64 - 1 is not "-1", nor 2^63 a negative number.
    expectError(R"({"width": 18446744073709551615})", "width", "got 18446744073709551615");
    expectError(R"({"width": 9223372036854775808})", "width", "got 9223372036854775808");
    expectError(R"({"width": -9223372036854775808})", "width", "got -9223372036854775808");
    // Strings with NUL or a thousand characters are quoted and cut, never echoed raw.
    std::string nul = R"({"shading": "flat\u0000x"})";  // JSON's escape for a NUL inside a string
    std::string e = errorFor(nul);
    EXPECT_NE(e.find(R"(got "flat\x00x")"), std::string::npos) << e;
    e = errorFor(R"({"shading": ")" + std::string(1000, 'g') + R"("})");
    EXPECT_NE(e.find("... (1000 characters)"), std::string::npos) << e;
    EXPECT_LT(e.size(), 300u) << e;
    e = errorFor(R"({")" + std::string(1000, 'k') + R"(": 1})");
    EXPECT_NE(e.find("... (1000 characters)"), std::string::npos) << e;
    EXPECT_LT(e.size(), 600u) << e;
}

TEST(SceneJson, CameraUpParallelToViewIsRefused) {
    expectError(R"({"camera": {"eye": [0, 5, 0], "look": [0, 0, 0], "up": [0, 1, 0]}})", "camera", "parallel");
    expectError(R"({"camera": {"eye": [1, 1, 1], "look": [1, 1, 1]}})", "camera", "same point");
    expectError(R"({"camera": {"nearDist": 5, "farDist": 2}})", "camera.farDist", "farDist > nearDist");
}

TEST(SceneJson, ObjectsAreChecked) {
    expectError(R"({"objects": [{"shape": "torus"}]})", "objects[0].shape", "expected one of");
    expectError(R"({"objects": [{}]})", "objects[0]", "\"shape\"");
    expectError(R"({"objects": [{"shape": "screen", "vertices": [[0, 0], [1, 1]]}]})",
                "objects[0].vertices", "at least 3");
    expectError(R"({"objects": [{"shape": "screen", "vertices": [[0, 0], [1, 1], [0, 2]], "colors": [[1, 0, 0]]}]})",
                "objects[0].colors", "one per vertex");
    expectError(R"({"objects": [{"shape": "cube", "material": "gold"}]})", "objects[0].material", "no material named");
    expectError(R"({"objects": [{"shape": "sphere", "segments": 2}]})", "objects[0].segments", "from 4 to 512");
    expectError(R"({"lights": [{}, {}, {}, {}, {}, {}, {}, {}, {}]})", "lights", "at most 8");
    expectError(R"({"lights": [{"position": [1, 1, 1, 2]}]})", "lights[0].position[3]", "w = 1");
}

TEST(SceneJson, AmbientAndDiffuseExcludesTheSeparateColors) {
    expectError(R"({"materials": {"m": {"ambientAndDiffuse": [0, 0, 1], "diffuse": [1, 0, 0]}}})",
                "materials.m.ambientAndDiffuse", "not both");
}

TEST(SceneJson, MissingMeshFileIsNamed) {
    std::string message = errorFor(R"({"objects": [{"shape": "obj", "file": "nowhere.obj"}]})");
    EXPECT_NE(message.find("nowhere.obj: cannot open the mesh file"), std::string::npos) << message;
}

TEST(SceneJson, TeapotComesFromTheAssets) {
    Scene scene = parseScene(R"({"objects": [{"shape": "teapot"}]})", "t.json");
    ASSERT_EQ(scene.objects.size(), 1u);
    EXPECT_EQ(scene.objects[0].mesh.positions.size(), 792u);  // as assets/teapot.obj says
    EXPECT_EQ(scene.objects[0].mesh.faces.size(), 992u);
}

// The polygon editor's save: a scene of screen polygons written and read back is the
// same scene, to the bit (9 digits a float); a description with quotes survives; a scene
// with objects is refused.
TEST(SceneJson, ScreenScenesWriteAndReadBackTheSame) {
    Scene s = parseScene(R"({ "width": 40, "height": 30, "shading": "flat", "convention": "textbook",
        "objects": [ { "shape": "screen", "vertices": [[1, 2], [30.123457, 3], [20, 25.5], [2, 20]],
                       "colors": [[1, 0, 0], [0, 1, 0], [0, 0, 1], [0.333333343, 1, 0]] } ] })", "in.json");
    s.description = "edited: \"a dent\" \\ here";
    s.screenPolygons[0].vertices[1] = {31.0000019f, 3.25f};
    Scene back = parseScene(screenSceneJson(s), "out.json");
    EXPECT_EQ(back.width, 40);
    EXPECT_EQ(back.height, 30);
    EXPECT_EQ(back.shading, ShadingMode::flat);
    EXPECT_EQ(back.convention, Convention::textbook);
    EXPECT_EQ(back.description, s.description);
    ASSERT_EQ(back.screenPolygons.size(), 1u);
    EXPECT_EQ(back.screenPolygons[0].vertices, s.screenPolygons[0].vertices);
    EXPECT_EQ(back.screenPolygons[0].colors, s.screenPolygons[0].colors);
    Scene withObject = loadScene(std::string(RASTERSTEP_SOURCE_DIR) + "/assets/scenes/lit-sphere.json");
    EXPECT_THROW(screenSceneJson(withObject), std::invalid_argument);
}

// Textures: named, procedural or from a file (PNG or the notes' 24-bit BMP), and an
// object's use of one; every mistake is one line naming the field.
TEST(SceneJson, TexturesAreNamedCheckedAndRead) {
    Scene s = parseScene(R"({ "textures": {
            "checker": { "procedural": "checkerboard", "size": 16, "check": 4, "colors": [[1, 0, 0], [0, 0, 1]] },
            "sphere": { "procedural": "fakesphere", "size": [32, 16] },
            "mandrill": { "file": "mandrill.bmp" } },
        "objects": [ { "shape": "quad", "texture": "checker" },
                     { "shape": "cube", "texture": { "name": "mandrill", "mode": "decal", "filter": "linear", "wrap": "clamp" } } ] })",
                         kScenes + "in.json");
    ASSERT_EQ(s.textures.size(), 3u);
    auto named = [&](const std::string& name) -> const Texture& {
        for (const Texture& t : s.textures)
            if (t.name == name) return t;
        throw std::runtime_error("no texture " + name);
    };
    EXPECT_EQ(s.objects[0].texture.texture, 0);
    EXPECT_EQ(s.objects[0].texture.mode, TextureMode::modulate);
    EXPECT_EQ(s.objects[0].texture.filter, TextureFilter::nearest);
    const Texture& mandrill = s.textures[std::size_t(s.objects[1].texture.texture)];
    EXPECT_EQ(mandrill.columns, 128);
    EXPECT_EQ(mandrill.rows, 128);
    EXPECT_EQ(s.objects[1].texture.mode, TextureMode::decal);
    EXPECT_EQ(s.objects[1].texture.filter, TextureFilter::linear);
    EXPECT_EQ(s.objects[1].texture.wrap, TextureWrap::clamp);
    const Texture& sphere = named("sphere");
    EXPECT_EQ(sphere.columns, 32);
    EXPECT_EQ(sphere.rows, 16);
    EXPECT_EQ(named("checker").texel(4, 0), glm::u8vec3(0, 0, 255));
    EXPECT_EQ(s.textures[std::size_t(s.objects[0].texture.texture)].name, "checker");
    // The BMP and the PNG of the mandrill are one picture: row 0 is its bottom either way.
    Scene png = parseScene(R"({ "textures": { "m": { "file": "mandrill.png" } } })", kScenes + "in.json");
    EXPECT_EQ(png.textures[0].texels, mandrill.texels);

    expectError(R"({ "objects": [ { "shape": "quad", "texture": "nowhere" } ] })", "objects[0].texture",
                "no texture named \"nowhere\"");
    expectError(R"({ "textures": { "t": { "file": "no-such.png" } } })", "textures.t.file", "no-such.png");
    // A name too long for the file system is one more file that is not there (fuzz_lesson
    // found the same in the lesson loader: std::filesystem threw instead).
    expectError(R"({ "textures": { "t": { "file": ")" + std::string(5000, 'x') + R"(.png" } } })", "textures.t.file", "xxxx");
    expectError(R"({ "textures": { "t": { } } })", "textures.t", "either \"file\" or \"procedural\"");
    expectError(R"({ "textures": { "t": { "procedural": "marble" } } })", "textures.t.procedural", "expected one of");
    expectError(R"({ "textures": { "t": { "procedural": "checkerboard", "size": 5000 } } })", "textures.t.size", "4096");
    expectError(R"({ "textures": { "t": { "procedural": "fakesphere", "size": [2.5, 3] } } })", "textures.t.size", "whole");
    expectError(R"({ "textures": { "a": { "procedural": "checkerboard", "size": 4096 },
                                   "b": { "procedural": "checkerboard", "size": 4096 },
                                   "c": { "procedural": "checkerboard", "size": 4096 },
                                   "d": { "procedural": "checkerboard", "size": 4096 },
                                   "e": { "procedural": "checkerboard", "size": 16 } } })",
                "textures.e", "more than 64 M texels");
    expectError(R"({ "textures": { "t": { "procedural": "checkerboard", "colors": [[1, 0, 0]] } } })",
                "textures.t.colors", "at least 2");
    expectError(R"({ "textures": { "t": { "procedural": "fakesphere" } },
                    "objects": [ { "shape": "polygon", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "texture": "t" } ] })",
                "objects[0].texture", "no texture coordinates");
    expectError(R"({ "textures": { "t": { "procedural": "fakesphere" } },
                    "objects": [ { "shape": "quad", "texture": { "name": "t", "mode": "blend" } } ] })",
                "objects[0].texture.mode", "expected one of");
}

// A truncated image file is one line naming the file; a 4097-texel image is refused.
TEST(SceneJson, BrokenOrOversizedTextureFilesAreNamed) {
    std::string dir = std::filesystem::temp_directory_path().string();
    std::string truncated = dir + "/rasterstep-truncated.bmp";
    {
        std::string bytes = readFileBytes(kScenes + "../mandrill.bmp");
        std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 3);
    }
    std::string message = errorFor(R"({ "textures": { "t": { "file": ")" + truncated + R"(" } } })");
    EXPECT_NE(message.find(truncated), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    std::filesystem::remove(truncated);
    std::string wide = dir + "/rasterstep-wide.png";
    writePng(wide, Image(4097, 1));
    message = errorFor(R"({ "textures": { "t": { "file": ")" + wide + R"(" } } })");
    EXPECT_NE(message.find("4097 x 1 texels; a texture has at most 4096 a side"), std::string::npos) << message;
    std::filesystem::remove(wide);
}

}  // namespace
}  // namespace rs

namespace rs {
namespace {

// Issue 27's messages: each names its field, and a limit is written as it is.
TEST(SceneJson, NearAndFarThatAreOneFloatAreRefusedAtFarDist) {
    expectError(R"({"camera": {"nearDist": 0.50000001, "farDist": 0.50000002}})", "camera.farDist",
                "expected farDist > nearDist (0.50000001) as a float, got 0.50000002");
}

TEST(SceneJson, LimitsAreWrittenWithTheDigitsThatTellThemApart) {
    expectError(R"({"camera": {"viewAngle": 179.9991}})", "camera.viewAngle", "to 179.999, got 179.9991");
    expectError(R"({"camera": {"eye": [10000001, 0, 0]}})", "camera.eye[0]", "to 1e+07, got 10000001");
    EXPECT_EQ(formatNumber(0.5), "0.5");
    EXPECT_EQ(formatNumber(1000001), "1000001");
    EXPECT_EQ(formatNumber(1e6), "1e+06");
}

TEST(SceneJson, AScenesFacesAreCappedBeforeAnyMeshIsMade) {
    // One 512-division plane is 262,144 faces: one loads, two are refused at the second's field.
    std::string plane = R"({"shape": "plane", "divisions": 512})";
    EXPECT_EQ(errorFor(R"({"objects": [)" + plane + "]}"), "");
    expectError(R"({"objects": [)" + plane + ", " + plane + "]}", "objects[1].divisions",
                "the scene would have 524288 faces, more than the 500000 a scene may have");
    std::string sphere = R"({"shape": "sphere", "segments": 512})";  // 512 x 256 faces
    EXPECT_EQ(errorFor(R"({"objects": [)" + plane + ", " + sphere + "]}"), "");
    expectError(R"({"objects": [)" + plane + ", " + sphere + ", " + sphere + "]}", "objects[2].segments", "524288 faces");
}

}  // namespace
}  // namespace rs

namespace rs {
namespace {

// A file's own text echoed in an error cannot reach the terminal raw: an escape sequence
// and a NUL in a texture's path come out as \xNN, and a path of 100,000 characters is cut,
// the message keeping its file and field.
TEST(SceneJson, EchoedTextIsMadePrintableAndCut) {
    std::string path = "\\u001b[31mred\\u0000" + std::string(100000, 'a') + ".png";
    std::string message = errorFor(R"({"textures": {"t": {"file": ")" + path + R"("}}})");
    ASSERT_FALSE(message.empty());
    EXPECT_EQ(message.find('\x1b'), std::string::npos);
    EXPECT_EQ(message.find('\0'), std::string::npos);
    EXPECT_EQ(message.find('\n'), std::string::npos);
    EXPECT_NE(message.find("\\x1b[31mred\\x00aaa"), std::string::npos) << message.substr(0, 200);
    EXPECT_LT(message.size(), kMaxErrorChars + 40);
    EXPECT_NE(message.find("more characters)"), std::string::npos);
    EXPECT_EQ(printableLine("plain"), "plain");
}

}  // namespace
}  // namespace rs
