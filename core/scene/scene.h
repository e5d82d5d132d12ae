// core/scene/scene.h: what a scene holds, and only that ("model no more than a scene
// needs").
//
// A tiler lesson may be one polygon in screen coordinates with four vertex colors and
// no camera or light; a lit lesson adds a camera, lights and materials and 3D meshes.
// io/scene_json.h reads scenes from JSON; docs/scene-format.md documents every field
// and its default.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

#include "core/camera/camera.h"
#include "core/scene/mesh.h"
#include "core/math/portable_math.h"
#include "core/shading/light.h"
#include "core/shading/shading.h"
#include "core/texture/stepping.h"
#include "core/texture/texture.h"

namespace rs {

// How the color is found in each pixel (Topic 2).
enum class ShadingMode { flat, gouraud, phong };

// How values are interpolated across a polygon: as the convention says (textbook:
// linear in screen space; opengl: perspective-correct), or either one, by choice.
enum class Interpolation { byConvention, screen, perspective };

// A polygon given directly in screen coordinates: OpenGL window coordinates in pixels,
// (0, 0) the bottom-left corner of the image, y up. Never lit: it shows its colors.
struct ScreenPolygon {
    std::vector<glm::vec2> vertices;  // (x, y) in pixels
    std::vector<glm::vec3> colors;    // one RGB color per vertex, 0..1
};

// How a texture combines with the light (Topic 7): decal (GL_DECAL, GL_REPLACE), the
// pixel takes the texture's color, I = texture(s, t); modulate (GL_MODULATE), the
// texture scales the lit color, I = texture(s, t) * I.
enum class TextureMode { decal, modulate };

// An object's texture: which one, and how it is read and combined.
struct TextureUse {
    int texture = -1;                               // index into Scene::textures; -1: none
    TextureMode mode = TextureMode::modulate;       // OpenGL's default GL_TEXTURE_ENV_MODE
    TextureFilter filter = TextureFilter::nearest;  // the notes' setTexture: GL_NEAREST
    TextureWrap wrap = TextureWrap::repeat;         // GL_REPEAT, OpenGL's default
};

// How a lit color meets a texture. single (OpenGL's default GL_SINGLE_COLOR): one color,
// I = ambient + diffuse + specular, which modulate scales whole. separate (the notes'
// modulate, I = texture(s, t) * [Ia rho_a + Id rho_d lambert] + Isp rho_s phong^f;
// OpenGL's GL_SEPARATE_SPECULAR_COLOR): the specular part is kept apart, carried to the
// pixel beside the rest, and added after the texture, so a highlight stays the light's color.
enum class SpecularColor { single, separate };

// A mesh placed in the world.
struct Object {
    Mesh mesh;
    glm::mat4 transform{1.0f};  // model -> world: translate * rotate * scale
    int material = 0;           // index into Scene::materials
    TextureUse texture;         // none by default
    bool castsShadow = true;    // shadows (Topic 4): its faces cast them (the receiver never does)
    // Made by the pipeline, not read from a file: a caster's projected faces F' (Topic 4),
    // in world coordinates (no spin, no transform), lit by ambient light only.
    int shadowOf = -1;          // the caster whose faces these are (-1: an object of the scene)
};

// Topic 4's shadows: none; "shadows as texture", each caster's faces projected from a
// point light onto a receiving plane and drawn with ambient light only (core/shadow/projected.h);
// or the shadow buffer, a depth picture of the scene from the light, loaded first and then
// tested at every pixel the eye sees (core/shadow/shadow_buffer.h).
enum class ShadowMethod { none, projected, buffer };

struct ShadowSettings {
    ShadowMethod method = ShadowMethod::none;
    int light = 0;         // which of the scene's lights casts them (a point light)
    // Projected:
    int receiver = -1;     // the object whose plane receives them (its first face's plane)
    float offset = 0.001f; // F' is lifted this far off the plane (world units), so it wins the
                           // depth test against the plane it lies on; 0 shows the fighting
    // The shadow buffer:
    int resolution = 1024;     // d[i][j] has resolution x resolution elements (64..4096)
    float bias = 0.0005f;      // P is in shadow if d[i][j] < D - bias (pseudodepth, 0..1)
    float slopeBias = 1.0f;    // and each face is loaded that many times its depth slope
                               // further away (glPolygonOffset(slopeBias, 0) while loading)
    float nearDist = 0.5f;     // the light camera's near and far planes
    float farDist = 30.0f;
    float viewAngle = 0;       // its view angle (degrees); 0: just wide enough for the objects
};

struct Scene {
    std::string description;           // what the scene shows (free text; the app displays it)
    int width = 640;                   // image size in pixels
    int height = 480;
    glm::vec3 background{1, 1, 1};     // the clear color (the notes' initGL: white)
    Convention convention = Convention::opengl;
    ShadingMode shading = ShadingMode::gouraud;
    Interpolation interpolation = Interpolation::byConvention;
    bool renormalize = true;           // Phong shading: renormalize the lerped normal at each pixel
    // How (s, t) steps across a span (texture/stepping.h): hyperbolic needs 1/w, so a
    // textured scene stepped hyperbolically or corrected is perspective-correct throughout.
    // Default: affine in the textbook convention, hyperbolic in OpenGL's (GL_NICEST).
    TextureStepping stepping = TextureStepping::hyperbolic;
    bool steppingGiven = false;        // false: as the convention says
    int correctEvery = 16;             // corrected stepping: exact every this many pixels
    // Whether the specular part of a lit color is kept apart from the rest (below).
    // Default: separate in the textbook convention (the notes' modulate), single in OpenGL's.
    SpecularColor specular = SpecularColor::single;
    bool specularGiven = false;        // false: as the convention says

    Camera camera;                     // the notes' cam.set((4,4,4),(0,0,0),(0,1,0)) by default
    bool aspectFromImage = true;       // the camera's aspect follows width / height

    std::vector<Light> lights;         // none: 3D objects show their vertex colors, unlit
    glm::vec3 globalAmbient{0.2f};     // OpenGL's GL_LIGHT_MODEL_AMBIENT; textbook default 0
    std::vector<Material> materials = std::vector<Material>(1);  // [0] is the default material

    // The notes' Topic 7 spin: every object turned by glRotated(xAngle, 1, 0, 0) then
    // glRotated(yAngle, 0, 1, 0) before its own transform (their display(), inside
    // glPushMatrix), so a lesson or the app can turn the whole scene. Degrees.
    float xAngle = 0, yAngle = 0;

    ShadowSettings shadows;                   // Topic 4: none by default

    std::vector<Texture> textures;            // bitmaps (files, or procedural ones baked), by index
    std::vector<Object> objects;              // 3D meshes, drawn with the depth test
    std::vector<ScreenPolygon> screenPolygons;  // drawn after them, in order, no depth test
};

// The model matrix of object i: the scene's spin, then the object's own transform.
inline glm::mat4 modelMatrix(const Scene& scene, const Object& object) {
    if (object.shadowOf >= 0) return glm::mat4(1.0f);  // projected faces: made in world coordinates
    glm::mat4 spin(1.0f);
    if (scene.xAngle != 0) spin = portableRotate(spin, glm::radians(scene.xAngle), glm::vec3(1, 0, 0));
    if (scene.yAngle != 0) spin = portableRotate(spin, glm::radians(scene.yAngle), glm::vec3(0, 1, 0));
    return spin * object.transform;
}

// The stepping a scene's textures use: as given, else as its convention says.
inline TextureStepping textureStepping(const Scene& scene) {
    if (scene.steppingGiven) return scene.stepping;
    return scene.convention == Convention::textbook ? TextureStepping::affine : TextureStepping::hyperbolic;
}

// The specular mode a scene uses: as given, else as its convention says.
inline SpecularColor specularColor(const Scene& scene) {
    if (scene.specularGiven) return scene.specular;
    return scene.convention == Convention::textbook ? SpecularColor::separate : SpecularColor::single;
}

// Whether object i's lit colors keep their specular part apart. OpenGL's separate
// specular applies to every lit face; the textbook convention keeps it apart only where
// a texture modulates the color (the notes' formula; elsewhere their Gouraud shading
// lerps one color).
inline bool splitsSpecular(const Scene& scene, const Object& object) {
    if (scene.lights.empty() || specularColor(scene) != SpecularColor::separate) return false;
    if (scene.convention == Convention::opengl) return true;
    return object.texture.texture >= 0 && object.texture.mode == TextureMode::modulate;
}

// The largest image side a scene, `--size` or the app accepts, in pixels.
inline constexpr int kMaxImageSide = 8192;

// "WxH" (such as 640x480, each side 1..kMaxImageSide) as a size; false if it is not one.
bool parseSize(const std::string& text, glm::ivec2& size);

// The notes' camera: cam.set((4,4,4), (0,0,0), (0,1,0)); cam.setShape(30, aspect, 0.5, 50).
Camera defaultCamera(float aspect);

// Renders the same picture at another size: screen polygons are scaled with the image,
// and the camera's aspect follows the new size unless the scene fixed it.
void resize(Scene& scene, int width, int height);

}  // namespace rs
