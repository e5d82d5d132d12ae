// app/cli/verb_glref.cpp: `rasterstep-cli glref SCENE.json -o OUT.png [--size WxH]`:
// the scene as real OpenGL (OSMesa, llvmpipe) draws it.
#include <iostream>

#include "app/cli/verbs.h"
#include "app/glref/osmesa_context.h"
#include "core/io/image_io.h"
#include "core/io/scene_json.h"

namespace rs::cli {

namespace {
struct GlrefOptions {
    std::string scene;   // the scene file
    std::string output;  // the PNG to write
    std::string size;    // "WxH", or empty for the scene's own size
};
}  // namespace

Action addGlrefVerb(CLI::App& app) {
    auto options = std::make_shared<GlrefOptions>();
    CLI::App* verb = app.add_subcommand("glref", "Render a scene through OpenGL fixed function under OSMesa (llvmpipe)");
    verb->add_option("scene", options->scene, "Scene file (JSON, see docs/scene-format.md)")->required();
    verb->add_option("-o,--output", options->output, "PNG to write, top row the image's top")->required();
    verb->add_option("--size", options->size, "Render at WxH instead of the scene's size");
    return [options]() {
        Scene scene = loadScene(options->scene);
        if (!options->size.empty()) {
            int width = 0, height = 0;
            parseSize(options->size, width, height);
            resize(scene, width, height);
        }
        Image image = glref::renderOsmesa(scene);
        prepareOutput(options->output);
        writePng(options->output, image);
        std::cout << "wrote " << options->output << " (" << image.width << " x " << image.height
                  << ", OpenGL fixed function through OSMesa)\n";
        return 0;
    };
}

}  // namespace rs::cli
