// app/glref/glref.cpp: a Scene through glLoadMatrixf, glLightfv, glMaterialfv, glBegin.
#include "app/glref/glref.h"
#include "core/shadow/projected.h"

#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

namespace rs::glref {

namespace {

void setColor(GLenum light, GLenum name, glm::vec3 c) {
    GLfloat rgba[4] = {c.r, c.g, c.b, 1.0f};
    glLightfv(light, name, rgba);
}

// The lights, given while the modelview matrix is V: OpenGL moves their positions into
// eye space with it, as core's toEyeSpace does.
void setLights(const Scene& scene) {
    GLfloat ambient[4] = {scene.globalAmbient.r, scene.globalAmbient.g, scene.globalAmbient.b, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    // The specular kept apart and added after the texture (OpenGL 1.2), or one color.
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL,
                  specularColor(scene) == SpecularColor::separate ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    for (int i = 0; i < kMaxLights; ++i) glDisable(GL_LIGHT0 + i);
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        GLenum id = GL_LIGHT0 + GLenum(i);
        glEnable(id);
        glLightfv(id, GL_POSITION, glm::value_ptr(light.position));
        setColor(id, GL_AMBIENT, light.ambient);
        setColor(id, GL_DIFFUSE, light.diffuse);
        setColor(id, GL_SPECULAR, light.specular);
        glLightf(id, GL_CONSTANT_ATTENUATION, light.constantAttenuation);
        glLightf(id, GL_LINEAR_ATTENUATION, light.linearAttenuation);
        glLightf(id, GL_QUADRATIC_ATTENUATION, light.quadraticAttenuation);
    }
}

void setMaterial(const Material& m) {
    auto set = [](GLenum name, glm::vec3 c) {
        GLfloat rgba[4] = {c.r, c.g, c.b, 1.0f};
        glMaterialfv(GL_FRONT_AND_BACK, name, rgba);
    };
    set(GL_AMBIENT, m.ambient);
    set(GL_DIFFUSE, m.diffuse);
    set(GL_SPECULAR, m.specular);
    set(GL_EMISSION, m.emission);
    // GL_SHININESS stops at 128; a textbook scene may ask for up to 200 (the notes).
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, std::min(m.shininess, 128.0f));
}

// Each face as GL_TRIANGLES, split with its provoking vertex last in every triangle: a
// quad as 0 1 3 and 1 2 3 (the last corner provokes, as in GL_QUADS), a larger polygon as
// the fan i, i+1, 0 (the first corner provokes, as in GL_POLYGON). GL_QUADS and
// GL_POLYGON leave the split to the implementation, and Mesa's depends on whether a
// draw needs clipping; naming it here keeps the oracle well defined.
std::vector<std::array<int, 3>> triangles(std::size_t corners) {
    if (corners == 3) return {{0, 1, 2}};
    if (corners == 4) return {{0, 1, 3}, {1, 2, 3}};
    std::vector<std::array<int, 3>> fan;
    for (int i = 1; i + 1 < int(corners); ++i) fan.push_back({i, i + 1, 0});
    return fan;
}

void drawMesh(const Mesh& mesh, bool lit) {
    glBegin(GL_TRIANGLES);
    for (const auto& face : mesh.faces) {
        if (face.size() < 3) continue;
        for (const auto& triangle : triangles(face.size())) {
            for (int corner : triangle) {
                int index = face[corner];
                // A mesh made in code may lack normals or colors: OpenGL's current ones stand.
                if (lit && !mesh.normals.empty()) glNormal3fv(glm::value_ptr(mesh.normals[index]));
                if (!lit) {
                    if (mesh.colors.empty()) glColor3f(1, 1, 1);
                    else glColor3fv(glm::value_ptr(mesh.colors[index]));
                }
                if (!mesh.texcoords.empty()) glTexCoord2fv(glm::value_ptr(mesh.texcoords[index]));
                glVertex3fv(glm::value_ptr(mesh.positions[index]));
            }
        }
    }
    glEnd();
}

// The scene's textures as OpenGL textures (the notes' setTexture: glTexImage2D, GL_RGB
// bytes, row 0 the bottom), one name each.
std::vector<GLuint> loadTextures(const Scene& scene) {
    std::vector<GLuint> names(scene.textures.size());
    if (names.empty()) return names;
    glGenTextures(GLsizei(names.size()), names.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (std::size_t i = 0; i < names.size(); ++i) {
        const Texture& t = scene.textures[i];
        glBindTexture(GL_TEXTURE_2D, names[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, t.columns, t.rows, 0, GL_RGB, GL_UNSIGNED_BYTE, t.texels.data());
    }
    // Hyperbolic interpolation of (s, t), as the notes ask of OpenGL.
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    return names;
}

// An object's texture: bound, filtered, wrapped and combined as it says (or none).
void bindTexture(const TextureUse& use, const std::vector<GLuint>& names) {
    if (use.texture < 0 || use.texture >= int(names.size())) {
        glDisable(GL_TEXTURE_2D);
        return;
    }
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, names[std::size_t(use.texture)]);
    GLint filter = use.filter == TextureFilter::linear ? GL_LINEAR : GL_NEAREST;
    GLint wrap = use.wrap == TextureWrap::clamp ? GL_CLAMP_TO_EDGE : GL_REPEAT;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, use.mode == TextureMode::decal ? GL_DECAL : GL_MODULATE);
}

// Topic 4's shadows as texture, the classic way: each caster drawn again through the
// shadow matrix M = (P.L) I - L P^T, which projects from the light L = (S, 1) onto the
// plane P = (n, -n.A) (lifted by the scene's offset, as core's F' is), with the receiver's
// material under ambient light only (each light's diffuse and specular set to 0 meanwhile).
void drawProjectedShadows(const Scene& scene, const glm::mat4& V, bool lit) {
    ShadowPlane plane = receiverPlane(scene);
    const ShadowSettings& s = scene.shadows;
    if (!plane.valid || s.light < 0 || s.light >= int(scene.lights.size())) return;
    glm::vec4 L = scene.lights[std::size_t(s.light)].position;
    if (L.w == 0 || glm::dot(plane.n, glm::vec3(L) / L.w - plane.A) <= 0) return;  // (core draws none then)
    glm::vec3 A = plane.A + plane.n * s.offset;
    glm::vec4 P(plane.n, -glm::dot(plane.n, A));
    float d = glm::dot(P, L);
    glm::mat4 M(0.0f);
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row) M[col][row] = (row == col ? d : 0.0f) - L[row] * P[col];
    if (lit)
        for (std::size_t i = 0; i < scene.lights.size(); ++i) {
            setColor(GL_LIGHT0 + GLenum(i), GL_DIFFUSE, glm::vec3(0));
            setColor(GL_LIGHT0 + GLenum(i), GL_SPECULAR, glm::vec3(0));
        }
    glDisable(GL_TEXTURE_2D);
    for (const Object& caster : scene.objects) {
        if (!caster.castsShadow || caster.shadowOf >= 0 || &caster == &scene.objects[std::size_t(s.receiver)]) continue;
        glLoadMatrixf(glm::value_ptr(V * M * modelMatrix(scene, caster)));
        if (lit) setMaterial(scene.materials[scene.objects[std::size_t(s.receiver)].material]);
        drawMesh(caster.mesh, lit);
    }
    if (lit)
        for (std::size_t i = 0; i < scene.lights.size(); ++i) {
            setColor(GL_LIGHT0 + GLenum(i), GL_DIFFUSE, scene.lights[i].diffuse);
            setColor(GL_LIGHT0 + GLenum(i), GL_SPECULAR, scene.lights[i].specular);
        }
}

void drawObjects(const Scene& scene) {
    bool lit = !scene.lights.empty();
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(glm::value_ptr(scene.camera.projectionMatrix()));
    glMatrixMode(GL_MODELVIEW);
    glm::mat4 V = scene.camera.viewMatrix();
    glLoadMatrixf(scene.camera.modelViewArray().data());  // the notes' setModelViewMatrix
    if (lit) {
        glEnable(GL_LIGHTING);
        setLights(scene);
    } else {
        glDisable(GL_LIGHTING);
    }
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    std::vector<GLuint> names = loadTextures(scene);
    bool projected = scene.shadows.method == ShadowMethod::projected;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& object = scene.objects[i];
        if (object.shadowOf >= 0) continue;  // (core's own F'; OpenGL makes its own below)
        glLoadMatrixf(glm::value_ptr(V * modelMatrix(scene, object)));
        if (lit) setMaterial(scene.materials[object.material]);
        bindTexture(object.texture, names);
        drawMesh(object.mesh, lit);
        if (projected && int(i) == scene.shadows.receiver) drawProjectedShadows(scene, V, lit);
    }
    glDisable(GL_TEXTURE_2D);
    if (!names.empty()) glDeleteTextures(GLsizei(names.size()), names.data());
}

// Screen polygons: window coordinates straight through an orthographic projection.
void drawScreenPolygons(const Scene& scene) {
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, scene.width, 0, scene.height, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    for (const auto& polygon : scene.screenPolygons) {
        if (polygon.vertices.size() < 3) continue;
        for (const auto& triangle : triangles(polygon.vertices.size())) {
            for (int i : triangle) {
                glColor3fv(glm::value_ptr(polygon.colors[i]));
                glVertex2fv(glm::value_ptr(polygon.vertices[i]));
            }
        }
    }
    glEnd();
}

}  // namespace

void draw(const Scene& scene) {
    // The frame: viewport, no dithering, cleared color and depth.
    glViewport(0, 0, scene.width, scene.height);
    glDisable(GL_DITHER);
    glDisable(GL_CULL_FACE);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_NORMALIZE);
    glShadeModel(scene.shading == ShadingMode::flat ? GL_FLAT : GL_SMOOTH);
    glClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    drawObjects(scene);
    drawScreenPolygons(scene);
    glFinish();
}

Image readPixels(int width, int height) {
    // glReadPixels gives the bottom row first; Image wants the top row first.
    Image upsideDown(width, height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, upsideDown.rgb.data());
    Image image(width, height);
    std::size_t row = std::size_t(width) * 3;
    for (int y = 0; y < height; ++y)
        std::copy_n(&upsideDown.rgb[std::size_t(height - 1 - y) * row], row, &image.rgb[std::size_t(y) * row]);
    return image;
}

}  // namespace rs::glref
