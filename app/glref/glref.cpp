// app/glref/glref.cpp: a Scene through glLoadMatrixf, glLightfv, glMaterialfv, glBegin.
#include "app/glref/glref.h"
#include "core/shadow/projected.h"
#include "core/shadow/shadow_buffer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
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
    GLint wrap = use.wrap == TextureWrap::clamp ? GL_CLAMP_TO_EDGE : GL_REPEAT;  // (OpenGL has no notes' wrap)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, use.mode == TextureMode::decal ? GL_DECAL : GL_MODULATE);
}

// Every light's diffuse and specular set to 0 (ambient light only: a shadow), or back to
// the scene's.
void ambientOnly(const Scene& scene, bool only) {
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        setColor(GL_LIGHT0 + GLenum(i), GL_DIFFUSE, only ? glm::vec3(0) : scene.lights[i].diffuse);
        setColor(GL_LIGHT0 + GLenum(i), GL_SPECULAR, only ? glm::vec3(0) : scene.lights[i].specular);
    }
}

// Topic 4's shadows as texture, the classic way: each caster drawn again through the
// shadow matrix M = (P.L) I - L P^T, which projects from the light L = (S, 1) onto the
// plane P = (n, -n.A) (lifted by the scene's offset, as core's F' is), with the receiver's
// material under ambient light only (each light's diffuse and specular set to 0 meanwhile).
// OpenGL decides for itself where a shadow falls, by its own means (not core's checks):
// - the stencil buffer, 1 wherever the receiver was drawn, keeps F' on the receiving
//   face's own pixels (the classic planar-shadow recipe);
// - a clip plane drops what is under the plane: M goes into the projection matrix, so the
//   clip plane (in eye coordinates) cuts the caster's own geometry before it is projected;
// - what is above the light projects to w < 0 and OpenGL's clipping removes it; a light
//   under the plane sees only what is under it, which the clip plane removes.
void drawProjectedShadows(const Scene& scene, const glm::mat4& V, bool lit) {
    ShadowPlane plane = receiverPlane(scene);
    const ShadowSettings& s = scene.shadows;
    if (!plane.valid || s.light < 0 || s.light >= int(scene.lights.size())) return;
    glm::vec4 L = scene.lights[std::size_t(s.light)].position;
    if (L.w == 0) return;  // (the scene reader refuses a directional light here)
    L /= L.w;
    glm::vec3 A = plane.A + plane.n * s.offset;
    glm::vec4 P(plane.n, -glm::dot(plane.n, A));
    float d = glm::dot(P, L);
    glm::mat4 M(0.0f);
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row) M[col][row] = (row == col ? d : 0.0f) - L[row] * P[col];
    // (Mesa turns an eye-space clip plane into clip space with the projection's inverse, and
    // M is singular: M + eps n P^T is not, and moves a projected point off the plane by eps
    // times its caster point's height over w, at most a thousandth of the offset here.)
    const float eps = 1e-4f;
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 3; ++row) M[col][row] += eps * plane.n[row] * P[col];
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(glm::value_ptr(scene.camera.projectionMatrix() * V * M * glm::inverse(V)));
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(glm::value_ptr(V));
    GLdouble above[4] = {plane.n.x, plane.n.y, plane.n.z, -double(glm::dot(plane.n, plane.A))};
    glClipPlane(GL_CLIP_PLANE0, above);  // (world coordinates, stored in eye coordinates)
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    if (lit) ambientOnly(scene, true);
    glDisable(GL_TEXTURE_2D);
    for (const Object& caster : scene.objects) {
        if (!caster.castsShadow || caster.shadowOf >= 0 || &caster == &scene.objects[std::size_t(s.receiver)]) continue;
        glLoadMatrixf(glm::value_ptr(V * modelMatrix(scene, caster)));
        if (lit) setMaterial(scene.materials[scene.objects[std::size_t(s.receiver)].material]);
        drawMesh(caster.mesh, lit);
    }
    if (lit) ambientOnly(scene, false);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_CLIP_PLANE0);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(glm::value_ptr(scene.camera.projectionMatrix()));
    glMatrixMode(GL_MODELVIEW);
}

// How drawObjects draws: the whole scene as it is, or (the shadow buffer's two passes)
// first under ambient light only, then fully lit over the same depths where the shadow
// test passes, the shadow texture left bound.
enum class Lighting { full, ambientOnly, litWhereTestPasses };

void drawObjects(const Scene& scene, Lighting lighting = Lighting::full) {
    bool lit = !scene.lights.empty();
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(glm::value_ptr(scene.camera.projectionMatrix()));
    glMatrixMode(GL_MODELVIEW);
    glm::mat4 V = scene.camera.viewMatrix();
    glLoadMatrixf(scene.camera.modelViewArray().data());  // the notes' setModelViewMatrix
    if (lit) {
        glEnable(GL_LIGHTING);
        setLights(scene);
        if (lighting == Lighting::ambientOnly) ambientOnly(scene, true);
    } else {
        glDisable(GL_LIGHTING);
    }
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(lighting == Lighting::litWhereTestPasses ? GL_EQUAL : GL_LESS);
    std::vector<GLuint> names = lighting == Lighting::litWhereTestPasses ? std::vector<GLuint>() : loadTextures(scene);
    bool projected = scene.shadows.method == ShadowMethod::projected;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& object = scene.objects[i];
        if (object.shadowOf >= 0) continue;  // (core's own F'; OpenGL makes its own below)
        glLoadMatrixf(glm::value_ptr(V * modelMatrix(scene, object)));
        if (lit) setMaterial(scene.materials[object.material]);
        if (lighting != Lighting::litWhereTestPasses) bindTexture(object.texture, names);
        bool receiver = projected && int(i) == scene.shadows.receiver;
        if (receiver) {  // (its pixels marked 1 in the stencil: where its shadows may fall)
            glEnable(GL_STENCIL_TEST);
            glStencilFunc(GL_ALWAYS, 1, 0xff);
            glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
        }
        drawMesh(object.mesh, lit);
        if (receiver) {
            glDisable(GL_STENCIL_TEST);
            drawProjectedShadows(scene, V, lit);
        }
    }
    if (lighting != Lighting::litWhereTestPasses) glDisable(GL_TEXTURE_2D);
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

// The rule of framebuffer completeness a status names (glCheckFramebufferStatus; the notes'
// glCheckFramebufferStatusEXT is the same entry point under OpenGL 3.0's name, which both
// OSMesa and the window's libGL export).
const char* incompleteRule(GLenum status) {
    switch (status) {
        case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT_EXT: return "an attachment is not attachment complete (its size or format)";
        case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT_EXT: return "no image is attached (missing attachment)";
        case GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS_EXT: return "the attached images differ in size";
        case GL_FRAMEBUFFER_INCOMPLETE_FORMATS_EXT: return "the color attachments differ in format";
        case GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER_EXT: return "a draw buffer names an attachment with no image";
        case GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER_EXT: return "the read buffer names an attachment with no image";
        case GL_FRAMEBUFFER_UNSUPPORTED: return "this combination of formats is not supported";
        default: return "an unknown status";
    }
}

// The shadow matrix of the light's eye linear texture generation: window coordinates of
// the light camera (x, y in 0..1 across the buffer, r its pseudodepth less the bias).
glm::mat4 shadowTextureMatrix(const Scene& scene) {
    Camera light = lightCamera(scene);
    glm::mat4 bias(0.5f);
    bias[3] = glm::vec4(0.5f, 0.5f, 0.5f - scene.shadows.bias, 1.0f);
    return bias * light.projectionMatrix() * light.viewMatrix();
}

// The shadow buffer's two passes with OpenGL's own shadow mapping: the depth texture
// from the loaded buffer, compared with r (GL_COMPARE_R_TO_TEXTURE, GL_LEQUAL: lit where
// r <= d), its result as alpha; the scene under ambient light only, then fully lit over the
// same depths (GL_EQUAL) where the alpha test passes.
void drawWithShadowBuffer(const Scene& scene) {
    int n = scene.shadows.resolution;
    std::vector<std::uint32_t> d24 = loadShadowBuffer(scene);
    std::vector<GLuint> d32(d24.size());
    for (std::size_t i = 0; i < d24.size(); ++i) d32[i] = (d24[i] << 8) | (d24[i] >> 16);  // 24 bits to 32
    glViewport(0, 0, scene.width, scene.height);
    drawObjects(scene, Lighting::ambientOnly);

    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, n, n, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, d32.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    GLfloat far[4] = {1, 1, 1, 1};  // outside the buffer: depth 1.0, lit (as core says)
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, far);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    // Eye linear planes given under the camera's V: OpenGL keeps them times V's inverse, so
    // they act on world coordinates.
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(glm::value_ptr(scene.camera.viewMatrix()));
    glm::mat4 T = shadowTextureMatrix(scene);
    GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q}, gens[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q};
    for (int i = 0; i < 4; ++i) {
        GLfloat plane[4] = {T[0][i], T[1][i], T[2][i], T[3][i]};
        glTexGeni(coords[i], GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
        glTexGenfv(coords[i], GL_EYE_PLANE, plane);
        glEnable(gens[i]);
    }
    glAlphaFunc(GL_GREATER, 0.5f);
    glEnable(GL_ALPHA_TEST);
    glDepthMask(GL_FALSE);
    drawObjects(scene, Lighting::litWhereTestPasses);
    glDepthMask(GL_TRUE);
    glDisable(GL_ALPHA_TEST);
    for (GLenum g : gens) glDisable(g);
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &texture);
}

}  // namespace

std::vector<std::uint32_t> loadShadowBuffer(const Scene& scene) {
    int n = scene.shadows.resolution;
    GLint previous = 0, viewport[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    glGetIntegerv(GL_VIEWPORT, viewport);
    GLuint fbo = 0, depth = 0;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(1, &depth);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, n, n);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    std::vector<std::uint32_t> out;
    try {
        requireComplete("the shadow buffer");
        // Every element from 1.0; each face tested on pseudodepth alone, pushed back by its slope.
        glViewport(0, 0, n, n);
        glClearDepth(1.0);
        glClear(GL_DEPTH_BUFFER_BIT);
        glDisable(GL_LIGHTING);
        glDisable(GL_TEXTURE_2D);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(scene.shadows.slopeBias, 0);
        Camera light = lightCamera(scene);
        glMatrixMode(GL_PROJECTION);
        glLoadMatrixf(glm::value_ptr(light.projectionMatrix()));
        glMatrixMode(GL_MODELVIEW);
        for (const Object& object : scene.objects) {
            if (object.shadowOf >= 0) continue;
            glLoadMatrixf(glm::value_ptr(light.viewMatrix() * modelMatrix(scene, object)));
            drawMesh(object.mesh, false);
        }
        glDisable(GL_POLYGON_OFFSET_FILL);
        std::vector<GLuint> read(std::size_t(n) * std::size_t(n));
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        glReadPixels(0, 0, n, n, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, read.data());
        out.resize(read.size());
        for (std::size_t i = 0; i < read.size(); ++i) out[i] = read[i] >> 8;  // 32 bits to the 24 kept
    } catch (...) {
        glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
        glDeleteRenderbuffers(1, &depth);
        glDeleteFramebuffers(1, &fbo);
        throw;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
    glDeleteRenderbuffers(1, &depth);
    glDeleteFramebuffers(1, &fbo);
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    return out;
}

void requireComplete(const char* what) {
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error(std::string("glref: ") + what + ": the framebuffer object is incomplete: " +
                                 incompleteRule(status));
}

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
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    if (usesShadowBuffer(scene)) drawWithShadowBuffer(scene);
    else drawObjects(scene);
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
