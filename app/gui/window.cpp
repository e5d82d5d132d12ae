// app/gui/window.cpp: GLFW + ImGui set-up and the frame around the panels.
#include "app/gui/window.h"

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#else
#include <GL/gl.h>
#endif
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <cfloat>
#include <cmath>
#include <stdexcept>
#include <vector>

#ifndef __EMSCRIPTEN__
#include "app/glref/glref.h"
#endif

namespace rs::gui {

namespace {
std::string glfwError() {
#ifdef __EMSCRIPTEN__
    return "the browser gave no WebGL 2 context";  // (emscripten's GLFW is 3.2: no glfwGetError)
#else
    const char* text = nullptr;
    glfwGetError(&text);
    return text ? text : "unknown GLFW error";
#endif
}
}  // namespace

Window::Window(int width, int height, const std::string& title) {
    if (!glfwInit()) throw std::runtime_error("cannot open a window: " + glfwError());
#ifndef __EMSCRIPTEN__
    // OpenGL 3.0, compatibility: ImGui's renderer and glref's fixed function, together.
    // (In the browser: WebGL 2, as the link options ask; glref's pictures are shipped.)
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
#endif
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
        std::string why = glfwError();
        glfwTerminate();
        throw std::runtime_error("cannot open a window: " + why +
                                 " (with no display, tools/run runs the app under Xvfb and saves a PNG)");
    }
    glfwMakeContextCurrent(window_);
    // Every key press kept for the shortcuts; installed before ImGui's, which chains to it.
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) {
        if (action == GLFW_RELEASE) return;
        auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w));
        self->keys_.push_back(KeyPress{key, (mods & GLFW_MOD_SHIFT) != 0, (mods & GLFW_MOD_CONTROL) != 0});
    });
    glfwSwapInterval(1);  // ignored under Xvfb: the main loop caps the frame rate itself

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // the layout is computed; nothing to save
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window_, true);
#ifdef __EMSCRIPTEN__
    ImGui_ImplOpenGL3_Init("#version 300 es");
#else
    ImGui_ImplOpenGL3_Init("#version 130");
#endif
    ImGui_ImplOpenGL3_CreateDeviceObjects();  // now, so that buildFont's atlas is the one kept
}

Window::~Window() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window_);
    // No glfwTerminate(): the window goes only as the process ends, and terminating would
    // close the X display and unload Mesa's GLX driver, whose still-referenced blocks
    // LeakSanitizer then reports with no stack a suppression could name.
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }

void Window::waitEvents(double seconds) {
    if (seconds > 0) glfwWaitEventsTimeout(seconds);
    else glfwPollEvents();
}

void Window::beginFrame(float fontScale, bool pointer) {
    if (fontScale != fontScale_) buildFont(fontScale);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    if (!pointer) ImGui::GetIO().MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
    ImGui::NewFrame();
}

// The font atlas at the size the lecture hall asked for: ImGui's own font rasterized at
// 13 pixels times the scale (crisp at any scale, unlike scaling the 13-pixel glyphs),
// with nearest filtering. The window backgrounds sample the atlas's white texel too, and
// under llvmpipe bilinear filtering there costs more than the rest of the frame.
void Window::buildFont(float scale) {
    ImGuiIO& io = ImGui::GetIO();
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    io.Fonts->Clear();
    ImFontConfig config;
    config.SizePixels = std::round(13.0f * scale);
    io.Fonts->AddFontDefault(&config);
    ImGui_ImplOpenGL3_CreateFontsTexture();
    glBindTexture(GL_TEXTURE_2D, GLuint(intptr_t(io.Fonts->TexID)));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    ImGui::GetStyle() = ImGuiStyle();
    ImGui::StyleColorsDark();
    ImGui::GetStyle().ScaleAllSizes(scale);
    fontScale_ = scale;
}

void Window::endFrame() {
    ImGui::Render();
    int w = framebufferWidth(), h = framebufferHeight();
    glViewport(0, 0, w, h);
    ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];  // the panels' background
    glClearColor(bg.x, bg.y, bg.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void Window::present() { glfwSwapBuffers(window_); }

Image Window::screenshot() const {
#ifdef __EMSCRIPTEN__
    // (The page's screenshots are the browser's; this reads the canvas, top row first.)
    int w = framebufferWidth(), h = framebufferHeight();
    std::vector<unsigned char> rgba(std::size_t(w) * std::size_t(h) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) image.at(x, h - 1 - y)[c] = rgba[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 4 + std::size_t(c)];
    return image;
#else
    glReadBuffer(GL_BACK);
    return glref::readPixels(framebufferWidth(), framebufferHeight());
#endif
}

void Window::setSize(int width, int height) { glfwSetWindowSize(window_, width, height); }

void Window::setFullscreen(bool on) {
    if (on == fullscreen_) return;
#ifdef __EMSCRIPTEN__
    // A page may go full screen only from a click's own handler: the page's button does.
    fullscreen_ = on;
    return;
#endif
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    if (on && monitor) {
        glfwGetWindowPos(window_, &windowedX_, &windowedY_);
        glfwGetWindowSize(window_, &windowedW_, &windowedH_);
        const GLFWvidmode* mode = glfwGetVideoMode(monitor);
        glfwSetWindowMonitor(window_, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
        fullscreen_ = true;
    } else if (!on) {
        glfwSetWindowMonitor(window_, nullptr, windowedX_, windowedY_, windowedW_, windowedH_, 0);
        fullscreen_ = false;
    }
}

int Window::framebufferWidth() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return w;
}

int Window::framebufferHeight() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return h;
}

}  // namespace rs::gui
