// app/cli/verb_render.cpp: `rasterstep-cli render SCENE.json -o OUT.png [--shading M|all]
// [--convention C] [--size WxH]`: the scene through core's own pipeline (the fast path).
#include <filesystem>
#include <iostream>

#include "app/cli/scene_options.h"
#include "app/cli/verbs.h"
#include "core/io/image_io.h"
#include "core/measure/needs.h"
#include "core/pipeline/pipeline.h"

namespace rs::cli {

namespace {
struct RenderOptions {
    SceneOptions scene;
    std::string output;  // the PNG to write (with --shading all: OUT-flat.png, ...)
};

// OUT.png -> OUT-gouraud.png
std::string withSuffix(const std::string& path, const std::string& suffix) {
    std::filesystem::path p(path);
    return (p.parent_path() / (p.stem().string() + "-" + suffix + p.extension().string())).string();
}
}  // namespace

Action addRenderVerb(CLI::App& app) {
    auto options = std::make_shared<RenderOptions>();
    CLI::App* verb = app.add_subcommand("render", "Render a scene through core's pipeline (vertex stage, tiler)");
    addSceneOptions(verb, options->scene, true);
    verb->add_option("-o,--output", options->output, "PNG to write, top row the image's top")->required();
    return [options]() {
        Scene scene = loadWithOptions(options->scene);
        std::vector<ShadingMode> modes = {scene.shading};
        if (options->scene.shading == "all") modes = {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong};
        // "Model no more than a scene needs": one line, when it models far more than its image shows.
        std::vector<ModellingNote> notes = modellingNotes(scene);
        if (!notes.empty()) {
            std::string line = "rasterstep-cli: note: more than this image can show: ";
            for (std::size_t i = 0; i < notes.size(); ++i) line += (i ? "; " : "") + notes[i].text;
            std::cerr << line << "\n";
        }
        prepareOutput(options->output);
        for (ShadingMode mode : modes) {
            scene.shading = mode;
            std::string path = modes.size() > 1 ? withSuffix(options->output, shadingName(mode)) : options->output;
            Image image = render(scene);
            writePng(path, image);
            std::cout << "wrote " << path << " (" << image.width << " x " << image.height << ", "
                      << shadingName(mode) << " shading, "
                      << (scene.convention == Convention::opengl ? "opengl" : "textbook")
                      << " convention, core's tiler)\n";
        }
        return 0;
    };
}

}  // namespace rs::cli
