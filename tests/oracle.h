// tests/oracle.h: the OpenGL oracle the oracle tests share (glref under OSMesa, one
// context for the whole test binary).
#pragma once

#include <string>

#include "app/glref/osmesa_context.h"

namespace rs {

inline const std::string kScenes = std::string(RASTERSTEP_SOURCE_DIR) + "/assets/scenes/";

inline glref::OsmesaRenderer& gl() {
    static glref::OsmesaRenderer renderer;
    return renderer;
}

}  // namespace rs
