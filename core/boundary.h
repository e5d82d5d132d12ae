// core/boundary.h: force-included into every core source file by core/CMakeLists.txt.
//
// core/ must know nothing of OpenGL, GLFW, OSMesa or Dear ImGui. The core targets do not
// link those libraries, but their headers sit in /usr/include where any file could reach
// them; so we poison one name that each of those headers declares. Including one of them
// from core then stops the compiler with "attempt to use poisoned ...".
// tests/CMakeLists.txt holds a test that proves it (CoreCannotIncludeOpenGL).
#pragma once
#pragma GCC poison glBegin glClear glfwInit OSMesaCreateContext ImGui
