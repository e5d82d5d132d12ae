// core/io/obj.h: Wavefront OBJ meshes (v, vt, vn and f lines; the rest is skipped).
//
// Faces may be written v, v/vt, v//vn or v/vt/vn, with 1-based or negative indices.
// Each OBJ corner becomes its own vertex when it carries vt or vn; a plain "f 1 2 3"
// mesh (as assets/teapot.obj) keeps its shared vertices, so smooth normals can be made.
// A bad line throws LoadError naming the file and the line number.
#pragma once

#include <string>

#include "core/scene/mesh.h"

namespace rs {

Mesh loadObj(const std::string& path);
Mesh parseObj(const std::string& text, const std::string& file);

}  // namespace rs
