// The OBJ reader under libFuzzer: any bytes as a mesh file, then the smooth normals the
// scene loader makes for a mesh without its own (computeNormals once read out of bounds
// on a mesh with empty index fields). A finding is a crash, a sanitizer report, a hang,
// or an exception other than LoadError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/io/load_error.h"
#include "core/io/obj.h"
#include "core/scene/mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        rs::Mesh mesh = rs::parseObj(std::string(reinterpret_cast<const char*>(data), size), "fuzz.obj");
        if (mesh.normals.empty()) rs::computeNormals(mesh);
    } catch (const rs::LoadError&) {
        // A refused mesh.
    }
    return 0;
}
