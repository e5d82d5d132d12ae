// app/gui/keys.h: the key presses of one frame, as GLFW reported them.
//
// Dear ImGui 1.86 sees a key only if it is still down when a frame begins, so a quick
// tap (or a script's) between two frames would be lost; the window keeps every press
// and repeat from GLFW's key callback instead, and the shortcuts read them here.
#pragma once

#include <vector>

namespace rs::gui {

struct KeyPress {
    int key = 0;         // a GLFW_KEY_* code
    bool shift = false;  // with Shift held
    bool ctrl = false;   // with Control held
};

using KeyPresses = std::vector<KeyPress>;

// How many times `key` was pressed (or repeated) this frame with Shift as asked
// (shift < 0: either way) and without Control.
inline int presses(const KeyPresses& keys, int key, int shift = -1) {
    int n = 0;
    for (const KeyPress& k : keys)
        if (k.key == key && !k.ctrl && (shift < 0 || k.shift == (shift == 1))) ++n;
    return n;
}

}  // namespace rs::gui
