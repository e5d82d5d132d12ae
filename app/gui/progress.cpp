// app/gui/progress.cpp: reading progress leniently, writing it atomically.
#include "app/gui/progress.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <nlohmann/json.hpp>

#include "core/io/files.h"

namespace rs::gui {

std::string progressPath() {
    const char* config = std::getenv("XDG_CONFIG_HOME");
    const char* home = std::getenv("HOME");
    std::filesystem::path base = config && *config ? config : std::filesystem::path(home && *home ? home : ".") / ".config";
    return (base / "rasterstep" / "progress.json").string();
}

Progress loadProgress(const std::string& path) {
    Progress p;
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return p;
    try {
        nlohmann::json j = nlohmann::json::parse(readTextFile(path, "progress"));
        for (const auto& [id, l] : j.at("lessons").items()) {
            LessonProgress lp;
            if (l.contains("step") && !l.at("step").is_number()) throw std::runtime_error(id + ": step is not a number");
            double step = l.contains("step") ? l.at("step").get<double>() : 0;
            lp.step = step >= 0 && step <= 10000 ? int(step) : (step > 10000 ? 10000 : 0);  // (1e300 or NaN: no cast past int)
            lp.done = l.value("done", false);
            if (l.contains("answered"))
                for (const auto& a : l.at("answered")) lp.answered.insert(a.get<std::string>());
            p.lessons[id] = lp;
        }
    } catch (const std::exception& e) {  // a broken file: start afresh, say so once
        p.lessons.clear();
        p.note = path + ": not read (" + std::string(e.what()).substr(0, 120) + "); starting with no progress";
    }
    return p;
}

bool lessonDone(const Progress& progress, const std::string& id) {
    auto it = progress.lessons.find(id);
    return !id.empty() && it != progress.lessons.end() && it->second.done;
}

bool saveProgress(const std::string& path, const Progress& progress) {
    nlohmann::json j;
    j["lessons"] = nlohmann::json::object();
    for (const auto& [id, l] : progress.lessons)
        j["lessons"][id] = {{"step", l.step}, {"done", l.done}, {"answered", std::vector<std::string>(l.answered.begin(), l.answered.end())}};
    try {
        std::error_code ec;
        std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
        writeTextFile(path, j.dump(2) + "\n");
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

}  // namespace rs::gui
