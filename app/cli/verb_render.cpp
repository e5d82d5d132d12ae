// app/cli/verb_render.cpp: `rasterstep-cli render SCENE.json -o OUT.png [--shading M|all]
// [--convention C] [--size WxH]`: the scene through core's own pipeline (the fast path).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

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
        // Every picture under a name of its own first, then all renamed at once: one that
        // cannot be written leaves none of the others behind (nor replaces what was there).
        std::vector<std::pair<std::string, std::string>> written;  // partial name, final name
        std::vector<std::string> said;
        auto discard = [&] {
            for (const auto& [partial, path] : written) std::remove(partial.c_str());
        };
        for (ShadingMode mode : modes) {  // (a name that is not a file's is refused before anything is written)
            std::string path = modes.size() > 1 ? withSuffix(options->output, shadingName(mode)) : options->output;
            std::error_code ec;
            auto there = std::filesystem::symlink_status(path, ec);
            if (std::filesystem::exists(there) && !std::filesystem::is_regular_file(there))
                throw std::runtime_error(path + ": is not a regular file (a device, a pipe, a folder or a link): not replaced");
        }
        for (ShadingMode mode : modes) {
            scene.shading = mode;
            std::string path = modes.size() > 1 ? withSuffix(options->output, shadingName(mode)) : options->output;
            Image image = render(scene);
            std::string partial = modes.size() > 1 ? path + ".partial-" + std::to_string(::getpid()) + ".png" : path;
            try {
                writePng(partial, image);
            } catch (const std::exception&) {
                discard();
                throw;
            }
            written.emplace_back(partial, path);
            said.push_back("wrote " + path + " (" + std::to_string(image.width) + " x " + std::to_string(image.height) + ", " +
                           shadingName(mode) + " shading, " + (scene.convention == Convention::opengl ? "opengl" : "textbook") +
                           " convention, core's tiler)");
        }
        for (const auto& [partial, path] : written)
            if (partial != path && std::rename(partial.c_str(), path.c_str()) != 0) {
                discard();
                throw std::runtime_error(path + ": cannot write");
            }
        for (const std::string& line : said) std::cout << line << "\n";
        return 0;
    };
}

}  // namespace rs::cli
