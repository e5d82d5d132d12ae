// app/gui/window.h: the GLFW window, its OpenGL context and Dear ImGui on top of it.
//
// The context is OpenGL 3.0 compatibility: ImGui's OpenGL3 renderer needs 3.0, and glref
// needs the fixed-function calls a core profile drops. Frames are begun and ended here;
// the panels draw in between. A screenshot reads the finished frame's back buffer.
#pragma once

#include <string>
#include <utility>

#include "app/gui/keys.h"
#include "core/image/image.h"

struct GLFWwindow;

namespace rs::gui {

class Window {
public:
    // Opens the window (throws std::runtime_error when there is no display or no GL).
    Window(int width, int height, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    bool shouldClose() const;
    // Waits for input: up to `seconds` (0: just polls). Idle frames wait; playing ones poll.
    void waitEvents(double seconds);
    void beginFrame(float fontScale, bool pointer = true);  // pointer false: as if the mouse were away (screenshots)
    void endFrame();        // renders ImGui into the back buffer
    void present();         // swaps buffers
    Image screenshot() const;  // the back buffer after endFrame(), top row first

    // The key presses since the last call (taken once a frame).
    KeyPresses takeKeyPresses() { return std::exchange(keys_, {}); }

    void setFullscreen(bool on);
    void setSize(int width, int height);  // the window's size, in screen coordinates
    bool fullscreen() const { return fullscreen_; }
    int framebufferWidth() const;
    int framebufferHeight() const;

private:
    void buildFont(float scale);
    GLFWwindow* window_ = nullptr;
    bool fullscreen_ = false;
    KeyPresses keys_;      // filled by GLFW's key callback
    float fontScale_ = 0;  // the scale the font atlas was built for (0: not yet)
    int windowedX_ = 0, windowedY_ = 0, windowedW_ = 0, windowedH_ = 0;
};

}  // namespace rs::gui
