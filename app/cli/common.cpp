// app/cli/common.cpp: small helpers every verb shares.
#include <filesystem>
#include <regex>

#include "app/cli/verbs.h"

namespace rs::cli {

void parseSize(const std::string& text, int& width, int& height) {
    std::smatch match;
    if (!std::regex_match(text, match, std::regex(R"((\d{1,5})x(\d{1,5}))")))
        throw UsageError("--size: expected WxH such as 640x480, got \"" + text + "\"");
    width = std::stoi(match[1]);
    height = std::stoi(match[2]);
    if (width < 1 || height < 1 || width > 8192 || height > 8192)
        throw UsageError("--size: expected each side from 1 to 8192, got \"" + text + "\"");
}

void prepareOutput(const std::string& path) {
    std::filesystem::path folder = std::filesystem::path(path).parent_path();
    if (!folder.empty()) std::filesystem::create_directories(folder);
}

}  // namespace rs::cli
