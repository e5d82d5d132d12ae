// app/gui/gl_image.h: core Images as OpenGL textures, and glref drawn offscreen.
//
// GlTexture holds one texture with nearest filtering (a big pixel stays a crisp
// square when the stage view zooms). GlrefTarget is a framebuffer object of the final
// image's size, with a 24-bit depth buffer like core's: glref draws the scene into it
// with OpenGL 1.x fixed function, in the app's own compatibility context, and the
// pixels are read back for the OpenGL view and its difference heat map.
//
// In the browser (docs/web.md) there is no OpenGL 1.x to run glref: GlrefTarget there
// reads the picture the desktop build's glref made of the same scene, shipped with the
// page and named by the scene's fingerprint (core/scene/fingerprint.h), or none.
#pragma once

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#else
#include <GL/gl.h>
#endif
#include <string>

#include "core/image/image.h"
#include "core/scene/scene.h"

namespace rs::gui {

class GlTexture {
public:
    GlTexture() = default;
    GlTexture(const GlTexture&) = delete;
    GlTexture& operator=(const GlTexture&) = delete;
    ~GlTexture();

    void upload(const Image& image);  // any size (0 x 0 leaves the texture empty)
    GLuint id() const { return id_; }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    GLuint id_ = 0;
    int width_ = 0, height_ = 0;
};

#ifdef __EMSCRIPTEN__
// Where the page keeps the desktop build's OpenGL picture of a scene (whether or not one is
// there): the shipped data's gl/FINGERPRINT.png.
std::string shippedPicturePath(const Scene& scene);
#endif

class GlrefTarget {
public:
    GlrefTarget() = default;
    GlrefTarget(const GlrefTarget&) = delete;
    GlrefTarget& operator=(const GlrefTarget&) = delete;
    ~GlrefTarget();

    // glref's picture of the scene at the scene's size. Leaves the window's framebuffer
    // bound again, with the state ImGui's renderer expects.
    // In the browser: the shipped picture, or a 0 x 0 image when none was made of this
    // scene (an edited one); shipped() says which, and where it was looked for.
    Image draw(const Scene& scene);
    bool shipped() const { return shipped_; }
    const std::string& lookedFor() const { return lookedFor_; }

private:
    bool shipped_ = true;
    std::string lookedFor_;
    void resize(int width, int height);
#ifndef __EMSCRIPTEN__
    GLuint framebuffer_ = 0, color_ = 0, depth_ = 0;
    int width_ = 0, height_ = 0;
#endif
};

}  // namespace rs::gui
