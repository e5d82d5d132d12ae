// app/cli/scene_options.cpp: SCENE [--shading M] [--convention C] [--size WxH] [--stepping S].
#include "app/cli/scene_options.h"

#include "app/cli/verbs.h"
#include "core/io/scene_json.h"

namespace rs::cli {

void addSceneOptions(CLI::App* verb, SceneOptions& options, bool allShading) {
    verb->add_option("scene", options.scene, "Scene file (JSON, see docs/scene-format.md)")->required();
    std::vector<std::string> modes = {"flat", "gouraud", "phong"};
    if (allShading) modes.push_back("all");
    verb->add_option("--shading", options.shading,
                     allShading ? "Shading mode instead of the scene's (all: one image per mode)"
                                : "Shading mode instead of the scene's")
        ->check(CLI::IsMember(modes));
    verb->add_option("--convention", options.convention, "textbook (the notes) or opengl, instead of the scene's")
        ->check(CLI::IsMember({"textbook", "opengl"}));
    verb->add_option("--size", options.size, "Render at WxH instead of the scene's size");
    verb->add_option("--stepping", options.stepping,
                     "How texture coordinates step across a span, instead of the scene's (Topic 3)")
        ->check(CLI::IsMember({"affine", "hyperbolic", "corrected"}));
    verb->add_option("--specular", options.specular,
                     "single (one lit color) or separate (the specular added after the texture, the notes' "
                     "modulate), instead of the scene's")
        ->check(CLI::IsMember({"single", "separate"}));
}

ShadingMode shadingMode(const std::string& name) {
    return name == "flat" ? ShadingMode::flat : name == "phong" ? ShadingMode::phong : ShadingMode::gouraud;
}

const char* shadingName(ShadingMode mode) {
    return mode == ShadingMode::flat ? "flat" : mode == ShadingMode::phong ? "phong" : "gouraud";
}

Scene loadWithOptions(const SceneOptions& options) {
    Scene scene = loadScene(options.scene);
    if (!options.size.empty()) {
        int width = 0, height = 0;
        parseSize(options.size, width, height);
        resize(scene, width, height);
    }
    if (!options.shading.empty() && options.shading != "all") scene.shading = shadingMode(options.shading);
    if (!options.convention.empty())
        scene.convention = options.convention == "textbook" ? Convention::textbook : Convention::opengl;
    if (!options.stepping.empty()) {
        scene.stepping = options.stepping == "affine"      ? TextureStepping::affine
                         : options.stepping == "corrected" ? TextureStepping::corrected
                                                           : TextureStepping::hyperbolic;
        scene.steppingGiven = true;
    }
    if (!options.specular.empty()) {
        scene.specular = options.specular == "separate" ? SpecularColor::separate : SpecularColor::single;
        scene.specularGiven = true;
    }
    return scene;
}

}  // namespace rs::cli
