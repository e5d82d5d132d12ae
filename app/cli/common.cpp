// app/cli/common.cpp: small helpers every verb shares.
#include <filesystem>

#include "app/cli/verbs.h"
#include "core/scene/scene.h"

namespace rs::cli {

void parseSize(const std::string& text, int& width, int& height) {
    glm::ivec2 size;
    if (!rs::parseSize(text, size))
        throw UsageError("--size: expected WxH such as 640x480, each side from 1 to " + std::to_string(kMaxImageSide) +
                         ", got \"" + text + "\"");
    width = size.x;
    height = size.y;
}

void prepareOutput(const std::string& path) {
    std::filesystem::path folder = std::filesystem::path(path).parent_path();
    if (!folder.empty()) std::filesystem::create_directories(folder);
}

}  // namespace rs::cli
