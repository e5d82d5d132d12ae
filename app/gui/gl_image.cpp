// app/gui/gl_image.cpp: texture upload, and glref into a framebuffer object.
#include "app/gui/gl_image.h"

#ifdef __EMSCRIPTEN__
#include <filesystem>

#include "core/io/image_io.h"
#include "core/io/scene_json.h"
#include "core/scene/fingerprint.h"
#else
#include <GL/glext.h>

#include "app/glref/glref.h"
#endif

namespace rs::gui {

GlTexture::~GlTexture() {
    if (id_) glDeleteTextures(1, &id_);
}

void GlTexture::upload(const Image& image) {
    if (!id_) glGenTextures(1, &id_);
    glBindTexture(GL_TEXTURE_2D, id_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    // The same size again: replace the pixels; a new size: a new image.
    if (image.width == width_ && image.height == height_)
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, image.rgb.data());
    else
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, image.width, image.height, 0, GL_RGB, GL_UNSIGNED_BYTE,
                     image.rgb.empty() ? nullptr : image.rgb.data());
    width_ = image.width;
    height_ = image.height;
}

#ifdef __EMSCRIPTEN__

GlrefTarget::~GlrefTarget() = default;

void GlrefTarget::resize(int, int) {}

std::string shippedPicturePath(const Scene& scene) {
    return assetsDirectory() + "/gl/" + fingerprintName(sceneFingerprint(scene)) + ".png";
}

Image GlrefTarget::draw(const Scene& scene) {
    lookedFor_ = shippedPicturePath(scene);
    std::error_code ec;
    shipped_ = std::filesystem::exists(lookedFor_, ec);
    if (!shipped_) return Image(0, 0);
    try {
        Image image = readImage(lookedFor_);
        shipped_ = image.width == scene.width && image.height == scene.height;
        return shipped_ ? image : Image(0, 0);
    } catch (const std::exception&) {
        shipped_ = false;
        return Image(0, 0);
    }
}

#else

GlrefTarget::~GlrefTarget() {
    if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
    if (color_) glDeleteRenderbuffers(1, &color_);
    if (depth_) glDeleteRenderbuffers(1, &depth_);
}

void GlrefTarget::resize(int width, int height) {
    if (!framebuffer_) {
        glGenFramebuffers(1, &framebuffer_);
        glGenRenderbuffers(1, &color_);
        glGenRenderbuffers(1, &depth_);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);  // (glref's projected shadows use the stencil)
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_);
    width_ = width;
    height_ = height;
}

Image GlrefTarget::draw(const Scene& scene) {
    if (scene.width != width_ || scene.height != height_) resize(scene.width, scene.height);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    // ImGui's renderer leaves scissoring and blending as it found them, but glClear and
    // glref's fixed-function drawing must not see either.
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    glUseProgram(0);
    glref::draw(scene);
    Image image = glref::readPixels(scene.width, scene.height);
    // Back to the window, as ImGui's renderer expects to find it.
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    return image;
}

#endif

}  // namespace rs::gui
