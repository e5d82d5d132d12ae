// core/io/scene_json.cpp: JSON -> Scene, field by field, with defaults and checks.
#include "core/io/scene_json.h"
#include "core/math/portable_math.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>

#include <glm/gtc/matrix_transform.hpp>

#include "core/io/files.h"
#include "core/io/json_reader.h"
#include "core/io/obj.h"
#include "core/io/scene_shadows.h"
#include "core/io/scene_textures.h"

namespace rs {

namespace {


// Everything the object readers need to know about the rest of the file.
struct Context {
    std::filesystem::path folder;               // where relative mesh paths start
    std::map<std::string, int> materialByName;  // name -> index in Scene::materials
    std::map<std::string, int> textureByName;   // name -> index in Scene::textures
    Convention convention = Convention::opengl;
};

Material readMaterial(const Json& value, const JsonPlace& place, Convention convention) {
    FieldReader r(value, place);
    Material m;
    // GL_AMBIENT_AND_DIFFUSE style: one color for both, as the notes' colorBlue.
    if (r.has("ambientAndDiffuse")) {
        if (r.has("ambient") || r.has("diffuse"))
            r.place("ambientAndDiffuse").fail("give either ambientAndDiffuse or ambient/diffuse, not both");
        m.ambient = m.diffuse = r.color("ambientAndDiffuse", m.ambient);
    } else {
        m.ambient = r.color("ambient", m.ambient);
        m.diffuse = r.color("diffuse", m.diffuse);
    }
    m.specular = r.color("specular", m.specular);
    m.emission = r.color("emission", m.emission);
    // f: the notes allow 1..200; OpenGL's GL_SHININESS stops at 128. f <= 0 is refused.
    double fmax = maxShininess(convention);
    if (r.has("shininess")) {
        double f = readNumber(r.get("shininess"), r.place("shininess"), -HUGE_VAL, HUGE_VAL);
        if (!(f > 0 && f <= fmax))
            r.place("shininess").fail("expected a specular exponent f with 0 < f <= " +
                                      std::to_string(int(fmax)) +
                                      (fmax == 128 ? " (OpenGL's limit)" : "") + ", got " +
                                      r.get("shininess").dump());
        m.shininess = float(f);
    }
    r.finish();
    return m;
}

Light readLight(const Json& value, const JsonPlace& place) {
    FieldReader r(value, place);
    Light light;
    if (r.has("position")) {
        std::vector<double> p = readNumbers(r.get("position"), r.place("position"), 4);
        if (p[3] != 0 && p[3] != 1)
            r.place("position").index(3).fail("expected w = 1 (a point light) or w = 0 (a direction)");
        if (p[3] == 0 && p[0] == 0 && p[1] == 0 && p[2] == 0)
            r.place("position").fail("a directional light (w = 0) needs a nonzero direction");
        light.position = glm::vec4(p[0], p[1], p[2], p[3]);
    }
    light.ambient = r.color("ambient", light.ambient);
    light.diffuse = r.color("diffuse", light.diffuse);
    light.specular = r.color("specular", light.specular);
    if (r.has("attenuation")) {
        // Each 0, or from 1e-6 to 1e6 (a float's 1 / (kc + kl d + kq d^2) then stays
        // finite), and not all 0.
        std::vector<double> k = readNumbers(r.get("attenuation"), r.place("attenuation"), 3, 0, 0, 1e6);
        for (int i = 0; i < 3; ++i)
            if (k[i] != 0 && k[i] < 1e-6)
                r.place("attenuation").index(i).fail("expected 0 or a value from 1e-06 to 1e+06, got " + r.get("attenuation")[i].dump());
        if (k[0] + k[1] + k[2] <= 0)
            r.place("attenuation").fail("expected [constant, linear, quadratic], each >= 0, not all 0");
        light.constantAttenuation = float(k[0]);
        light.linearAttenuation = float(k[1]);
        light.quadraticAttenuation = float(k[2]);
    }
    r.finish();
    return light;
}

Camera readCamera(const Json& value, const JsonPlace& place, const Scene& scene, bool& aspectFromImage) {
    FieldReader r(value, place);
    glm::vec3 eye = r.vec3("eye", {4, 4, 4});
    glm::vec3 look = r.vec3("look", {0, 0, 0});
    glm::vec3 up = r.vec3("up", {0, 1, 0});
    double viewAngle = r.number("viewAngle", 30, 1e-3, 179.999);
    aspectFromImage = !r.has("aspect");
    double aspect = r.number("aspect", double(scene.width) / scene.height, 1e-3, 1e3);
    double nearDist = r.number("nearDist", 0.5, 1e-6, 1e9);
    double farDist = r.number("farDist", 50, 1e-6, 1e9);
    // (As the camera keeps them: floats, where 0.50000001 and 0.50000002 are one number.)
    if (!(float(farDist) > float(nearDist)))
        r.place("farDist").fail("expected farDist > nearDist (" + formatNumber(nearDist) + ") as a float, got " + formatNumber(farDist));
    r.finish();
    Camera camera;
    try {
        camera.set(eye, look, up);
    } catch (const std::invalid_argument& e) {
        place.fail(std::string(e.what()).substr(std::string("camera: ").size()));
    }
    camera.setShape(float(viewAngle), float(aspect), float(nearDist), float(farDist));
    return camera;
}

// A transform like glTranslate(translate); glRotate(each rotate); glScale(scale).
glm::mat4 readTransform(FieldReader& r) {
    glm::mat4 M(1.0f);
    M = glm::translate(M, r.vec3("translate", {0, 0, 0}));
    if (r.has("rotate")) {
        const Json& rotate = r.get("rotate");
        JsonPlace place = r.place("rotate");
        // One [angle, x, y, z], or a list of them applied left to right.
        bool many = rotate.is_array() && !rotate.empty() && rotate[0].is_array();
        std::size_t count = many ? rotate.size() : 1;
        for (std::size_t i = 0; i < count; ++i) {
            JsonPlace at = many ? place.index(i) : place;
            std::vector<double> a = readNumbers(many ? rotate[i] : rotate, at, 4);  // angle in degrees, axis
            glm::vec3 axis(a[1], a[2], a[3]);
            if (glm::length(axis) == 0) at.fail("expected [angle, x, y, z] with a nonzero axis");
            M = portableRotate(M, glm::radians(float(a[0])), axis);  // (the same on every platform)
        }
    }
    if (r.has("scale")) {
        const Json& s = r.get("scale");
        glm::vec3 scale = s.is_number()
            ? glm::vec3(float(readNumber(s, r.place("scale"), -1e6, 1e6)))
            : r.vec3("scale", {1, 1, 1});
        if (scale.x == 0 || scale.y == 0 || scale.z == 0) r.place("scale").fail("expected a nonzero scale");
        M = glm::scale(M, scale);
    }
    return M;
}

// One row of numbers (or one color) per vertex of an inline polygon; empty if absent.
// count = 0 takes any number of rows; width is 2 or 3 (colors: 3, or 4 with alpha).
// Each number lies within +-limit, checked as a double, before it becomes a float.
std::vector<glm::vec3> readRows(FieldReader& r, const std::string& name, std::size_t count,
                                std::size_t width, double limit, bool isColor = false) {
    std::vector<glm::vec3> out;
    if (!r.has(name)) return out;
    const Json& list = readArray(r.get(name), r.place(name));
    if (count && list.size() != count)
        r.place(name).fail("expected " + std::to_string(count) + " entries, one per vertex, got " +
                           std::to_string(list.size()));
    for (std::size_t i = 0; i < list.size(); ++i) {
        JsonPlace at = r.place(name).index(i);
        if (isColor) {
            out.push_back(readColor(list[i], at));
            continue;
        }
        std::vector<double> x = readNumbers(list[i], at, width, 0, -limit, limit);
        out.push_back(glm::vec3(x[0], x[1], width == 3 ? x[2] : 0.0));
    }
    return out;
}

std::vector<glm::vec2> toVec2(const std::vector<glm::vec3>& rows) {
    std::vector<glm::vec2> out;
    for (glm::vec3 row : rows) out.push_back(glm::vec2(row));
    return out;
}

ScreenPolygon readScreenPolygon(FieldReader& r) {
    ScreenPolygon polygon;
    readArray(r.get("vertices"), r.place("vertices"), 3);
    polygon.vertices = toVec2(readRows(r, "vertices", 0, 2, 1e7));  // pixels
    std::size_t n = polygon.vertices.size();
    polygon.colors = readRows(r, "colors", n, 3, 0, true);
    if (polygon.colors.empty()) polygon.colors.assign(n, glm::vec3(1));
    return polygon;
}

Mesh readInlinePolygon(FieldReader& r) {
    Mesh mesh;
    readArray(r.get("vertices"), r.place("vertices"), 3);
    mesh.positions = readRows(r, "vertices", 0, 3, 1e6);  // model coordinates
    std::size_t n = mesh.positions.size();
    mesh.normals = readRows(r, "normals", n, 3, kMaxCoordinate);
    mesh.colors = readRows(r, "colors", n, 3, 0, true);
    mesh.texcoords = toVec2(readRows(r, "texcoords", n, 2, 1e6));
    std::vector<int> face;
    for (std::size_t i = 0; i < n; ++i) face.push_back(int(i));
    mesh.faces.push_back(face);
    for (std::size_t i = 0; i < mesh.normals.size(); ++i)
        if (glm::length(mesh.normals[i]) == 0) r.place("normals").index(i).fail("expected a nonzero normal");
    if (mesh.normals.empty()) computeNormals(mesh);
    return mesh;
}

// The faces a scene may have in all, counted before a mesh is made: a small file must not
// ask for unbounded work (ten 512-division planes, 570 bytes, took 4.7 GB to record).
inline constexpr std::size_t kMaxSceneFaces = 500000;

void checkFaces(FieldReader& r, const char* field, std::size_t faces, std::size_t before) {
    if (before + faces > kMaxSceneFaces)
        r.place(field).fail("the scene would have " + std::to_string(before + faces) + " faces, more than the " +
                            std::to_string(kMaxSceneFaces) + " a scene may have");
}

Mesh readMesh(FieldReader& r, const std::string& shape, const Context& context, std::size_t facesBefore) {
    if (shape == "quad") return makeQuad();
    if (shape == "cube") return makeCube();
    if (shape == "sphere") {
        int segments = r.integer("segments", 24, 4, 512) / 2 * 2;
        checkFaces(r, "segments", std::size_t(segments) * std::size_t(segments / 2), facesBefore);
        return makeSphere(segments);
    }
    if (shape == "plane") {
        int divisions = r.integer("divisions", 1, 1, 512);
        checkFaces(r, "divisions", std::size_t(divisions) * std::size_t(divisions), facesBefore);
        return makePlane(divisions);
    }
    if (shape == "polygon") return readInlinePolygon(r);
    std::filesystem::path file = std::filesystem::path(assetsDirectory()) / "teapot.obj";
    if (shape == "obj") {
        file = readString(r.get("file"), r.place("file"));
        if (file.is_relative()) file = context.folder / file;
    }
    Mesh mesh = loadObj(file.string());
    checkFaces(r, shape == "obj" ? "file" : "shape", mesh.faces.size(), facesBefore);
    if (mesh.normals.empty()) computeNormals(mesh);
    return mesh;
}

int readObjectMaterial(FieldReader& r, Scene& scene, const Context& context) {
    if (!r.has("material")) return 0;
    const Json& value = r.get("material");
    if (value.is_string()) {
        auto found = context.materialByName.find(value.get<std::string>());
        if (found == context.materialByName.end())
            r.place("material").fail("no material named " + value.dump() + " in \"materials\"");
        return found->second;
    }
    scene.materials.push_back(readMaterial(value, r.place("material"), context.convention));
    return int(scene.materials.size()) - 1;
}

void readObject(const Json& value, const JsonPlace& place, Scene& scene, const Context& context) {
    FieldReader r(value, place);
    std::string shape = r.choice("shape", "", {"screen", "polygon", "quad", "cube", "sphere", "plane", "teapot", "obj"});
    if (shape.empty()) place.fail("missing the required field \"shape\"");
    if (shape == "screen") {
        scene.screenPolygons.push_back(readScreenPolygon(r));
    } else {
        Object object;
        std::size_t faces = 0;
        for (const Object& o : scene.objects) faces += o.mesh.faces.size();
        object.mesh = readMesh(r, shape, context, faces);
        // One color for every vertex (a polygon gives its own "colors"), shown when the
        // scene has no lights; white by default.
        std::size_t n = object.mesh.positions.size();
        if (shape != "polygon" && r.has("color")) object.mesh.colors.assign(n, readColor(r.get("color"), r.place("color")));
        if (object.mesh.colors.empty()) object.mesh.colors.assign(n, glm::vec3(1));
        object.material = readObjectMaterial(r, scene, context);
        object.transform = readTransform(r);
        // Shadows (Topic 4): whether its faces cast them, and whether it is the plane they fall on.
        object.castsShadow = r.boolean("castsShadow", true);
        if (r.boolean("receivesShadows", false)) {
            if (scene.shadows.receiver >= 0)
                r.place("receivesShadows").fail("a second receiver: only one object may receive projected shadows");
            scene.shadows.receiver = int(scene.objects.size());
            object.castsShadow = false;
        }
        if (r.has("texture")) {
            object.texture = readTextureUse(r.get("texture"), r.place("texture"), context.textureByName);
            if (object.mesh.texcoords.empty())
                r.place("texture").fail("this " + shape + " has no texture coordinates (give \"texcoords\")");
        }
        scene.objects.push_back(std::move(object));
    }
    r.finish();
}

}  // namespace

std::string assetsDirectory() {
    const char* fromEnvironment = std::getenv("RASTERSTEP_ASSETS");
    return fromEnvironment && *fromEnvironment ? fromEnvironment : dataDirectory();
}

namespace {


// The image and how it is drawn: size, background, convention, shading, camera.
void readImageSettings(FieldReader& r, Scene& scene) {
    scene.width = r.integer("width", scene.width, 1, kMaxImageSide);
    scene.height = r.integer("height", scene.height, 1, kMaxImageSide);
    scene.background = r.color("background", scene.background);
    bool textbook = r.choice("convention", "opengl", {"textbook", "opengl"}) == "textbook";
    scene.convention = textbook ? Convention::textbook : Convention::opengl;
    std::string shading = r.choice("shading", "gouraud", {"flat", "gouraud", "phong"});
    scene.shading = shading == "flat" ? ShadingMode::flat
                    : shading == "phong" ? ShadingMode::phong : ShadingMode::gouraud;
    std::string interpolation = r.choice("interpolation", "convention", {"convention", "screen", "perspective"});
    scene.interpolation = interpolation == "screen"        ? Interpolation::screen
                          : interpolation == "perspective" ? Interpolation::perspective
                                                           : Interpolation::byConvention;
    if (r.has("stepping")) {
        std::string stepping = r.choice("stepping", "hyperbolic", {"affine", "hyperbolic", "corrected"});
        scene.stepping = stepping == "affine"       ? TextureStepping::affine
                         : stepping == "corrected" ? TextureStepping::corrected
                                                   : TextureStepping::hyperbolic;
        scene.steppingGiven = true;
    }
    scene.correctEvery = r.integer("correctEvery", scene.correctEvery, 2, 1024);
    if (r.has("specular")) {
        bool separate = r.choice("specular", "single", {"single", "separate"}) == "separate";
        scene.specular = separate ? SpecularColor::separate : SpecularColor::single;
        scene.specularGiven = true;
    }
    scene.xAngle = float(r.number("xAngle", 0, -3600, 3600));
    scene.yAngle = float(r.number("yAngle", 0, -3600, 3600));
    if (r.has("renormalize")) {
        if (!r.get("renormalize").is_boolean())
            r.place("renormalize").fail("expected true or false, got " + describe(r.get("renormalize")));
        scene.renormalize = r.get("renormalize").get<bool>();
    }
    scene.camera = defaultCamera(float(scene.width) / scene.height);
    if (r.has("camera")) scene.camera = readCamera(r.get("camera"), r.place("camera"), scene, scene.aspectFromImage);
}

// The lights (GL_LIGHT0..7), the global ambient, and the named materials.
void readLighting(FieldReader& r, Scene& scene, Context& context) {
    scene.globalAmbient = glm::vec3(scene.convention == Convention::opengl ? 0.2f : 0.0f);
    scene.globalAmbient = r.color("globalAmbient", scene.globalAmbient);
    if (r.has("lights")) {
        const Json& lights = readArray(r.get("lights"), r.place("lights"));
        if (lights.size() > kMaxLights) r.place("lights").fail("expected at most 8 lights (GL_LIGHT0..GL_LIGHT7)");
        for (std::size_t i = 0; i < lights.size(); ++i)
            scene.lights.push_back(readLight(lights[i], r.place("lights").index(i)));
    }
    if (r.has("materials")) {
        const Json& materials = r.get("materials");
        if (!materials.is_object())
            r.place("materials").fail("expected an object of named materials, got " + describe(materials));
        for (const auto& item : materials.items()) {
            JsonPlace place = r.place("materials").field(item.key());
            scene.materials.push_back(readMaterial(item.value(), place, scene.convention));
            context.materialByName[item.key()] = int(scene.materials.size()) - 1;
        }
    }
}

}  // namespace

std::string sceneDescription(const std::string& path) {
    try {
        Json document = parseJson(readTextFile(path, "scene"), path);
        if (document.is_object() && document.contains("description") && document["description"].is_string())
            return document["description"].get<std::string>();
    } catch (const std::exception&) {
        // Not a scene we can read: no description.
    }
    return "";
}

Scene parseScene(const std::string& text, const std::string& file) {
    Json document = parseJson(text, file);
    Scene scene;
    FieldReader r(document, JsonPlace{file, ""});
    if (r.has("description"))  // free text for the lesson (the app shows it); not rendered
        scene.description = readText(r.get("description"), r.place("description"), 4000);
    readImageSettings(r, scene);
    Context context{std::filesystem::path(file).parent_path(), {}, {}, scene.convention};
    readLighting(r, scene, context);
    if (r.has("textures")) context.textureByName = readTextures(r.get("textures"), r.place("textures"), context.folder, scene);

    // The objects, in order.
    if (r.has("objects")) {
        const Json& objects = readArray(r.get("objects"), r.place("objects"));
        for (std::size_t i = 0; i < objects.size(); ++i)
            readObject(objects[i], r.place("objects").index(i), scene, context);
    }
    if (r.has("shadows")) readShadows(r.get("shadows"), r.place("shadows"), scene);
    r.finish();
    return scene;
}

Scene loadScene(const std::string& path) { return parseScene(readTextFile(path, "scene"), path); }

}  // namespace rs
