// app/cli/scene_options.h: the scene argument and the overrides render, trace, explain and
// bench share: --shading, --convention, --size.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "core/scene/scene.h"

namespace rs::cli {

struct SceneOptions {
    std::string scene;       // the scene file
    std::string shading;     // "flat", "gouraud", "phong", or empty for the scene's own
    std::string stepping;    // "affine", "hyperbolic", "corrected", or empty for the scene's own
    std::string convention;  // "textbook", "opengl", or empty for the scene's own
    std::string specular;    // "single", "separate", or empty for the scene's own
    std::string size;        // "WxH", or empty for the scene's own size
};

// Adds SCENE and the overrides to a verb (allShading: --shading also takes "all").
void addSceneOptions(CLI::App* verb, SceneOptions& options, bool allShading = false);

// Loads the scene and applies the overrides (a shading of "all" is left to the caller).
Scene loadWithOptions(const SceneOptions& options);

ShadingMode shadingMode(const std::string& name);
const char* shadingName(ShadingMode mode);

}  // namespace rs::cli
