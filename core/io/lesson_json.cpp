// core/io/lesson_json.cpp: reading and checking a lesson, field by field.
#include "core/io/lesson_json.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "core/io/files.h"
#include "core/io/json_reader.h"
#include "core/io/scene_json.h"

namespace rs {

namespace {

// A list of names (panels, highlights): at most 64, each at most 64 characters.
std::vector<std::string> readStrings(const Json& value, const JsonPlace& place) {
    std::vector<std::string> out;
    const Json& list = readArray(value, place);
    if (list.size() > 64) place.fail("has " + std::to_string(list.size()) + " entries; at most 64 here");
    for (std::size_t i = 0; i < list.size(); ++i) out.push_back(readText(list[i], place.index(i), 64));
    return out;
}

// A number as a message shows it: enough digits that 170.0001 is not "170".
std::string numberText(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.10g", v);
    return text;
}

glm::vec3 vec3At(FieldReader& r, const std::string& name) {
    std::vector<double> n = readNumbers(r.get(name), r.place(name), 3);
    return glm::vec3(n[0], n[1], n[2]);
}

LessonQuestion readQuestion(const Json& value, const JsonPlace& place) {
    FieldReader r(value, place);
    LessonQuestion q;
    q.id = readText(r.get("id"), r.place("id"), 64);
    q.ask = readText(r.get("ask"), r.place("ask"), 600);
    (void)r.get("kind");  // required
    q.kind = r.choice("kind", "", questionKinds());
    q.tolerance = r.number("tolerance", 0.01, 0, 1000);
    if (r.has("hint")) q.hint = readText(r.get("hint"), r.place("hint"), 600);
    const std::string& k = q.kind;
    auto need = [&](const char* name) {
        if (!r.has(name)) place.field(name).fail("is needed by a \"" + k + "\" question");
    };
    if (k == "colorinc" || k == "xleft" || k == "xright" || k == "ybott" || k == "ytop") {
        need("polygon");
        q.polygon = r.integer("polygon", 0, 0, 1 << 24);
        if (k != "ybott" && k != "ytop") {
            need("ys");
            q.ys = r.integer("ys", 0, -kMaxImageSide, kMaxImageSide);
        }
    } else if (k == "pixel" || k == "shadowed") {
        need("x"), need("y");
        q.x = r.integer("x", 0, 0, kMaxImageSide - 1);
        q.y = r.integer("y", 0, 0, kMaxImageSide - 1);
    } else if (k == "texel") {
        need("s"), need("t"), need("columns"), need("rows");
        q.st = glm::vec2(float(r.number("s", 0, -1e6, 1e6)), float(r.number("t", 0, -1e6, 1e6)));
        q.columns = r.integer("columns", 1, 1, 4096);
        q.rows = r.integer("rows", 1, 1, 4096);
    } else if (k == "t" || k == "vprime") {
        need("record");
        q.record = r.integer("record", 0, 0, 1 << 24);
    } else if (k == "element") {
        need("clip"), need("resolution");
        std::vector<double> c = readNumbers(r.get("clip"), r.place("clip"), 4);
        for (double v : c)
            if (!(std::abs(v) <= 1e7)) place.field("clip").fail("each number must be within 1e7");
        if (!(c[3] > 1e-9)) place.field("clip").fail("w (the fourth number) must be positive: the point is in front of the light");
        q.clip = glm::dvec4(c[0], c[1], c[2], c[3]);
        q.columns = r.integer("resolution", 64, 1, 8192);
    } else if (k == "g") {
        need("fraction"), need("wa"), need("wb");
        q.fraction = r.number("fraction", 0.5, 0, 1);
        q.wa = r.number("wa", 1, 1e-6, 1e6);
        q.wb = r.number("wb", 1, 1e-6, 1e6);
    } else if (k == "axis") {
        need("axis");
        q.axis = r.choice("axis", "n", {"u", "v", "n"});
    } else {  // lambert, phong: vectors
        need("s"), need("m");
        q.s = vec3At(r, "s"), q.m = vec3At(r, "m");
        if (glm::length(q.s) == 0) place.field("s").fail("must not be the zero vector");
        if (glm::length(q.m) == 0) place.field("m").fail("must not be the zero vector");
        if (k == "phong") {
            need("v"), need("f");
            q.v = vec3At(r, "v");
            if (glm::length(q.v) == 0) place.field("v").fail("must not be the zero vector");
            q.f = float(r.number("f", 1, 1, 200));
        }
    }
    r.finish();
    return q;
}

constexpr int kMaxSceneNesting = 32;  // a scene nests five or six levels; 32 leaves room

// A scene: a file's name (beside the lesson, or in assets/scenes), or the scene itself.
Scene readLessonScene(const Json& scene, const JsonPlace& place, const std::string& file, std::string& sceneFile) {
    if (scene.is_string()) {
        std::string name = scene.get<std::string>();
        std::filesystem::path beside = std::filesystem::path(file).parent_path() / name;
        std::filesystem::path shipped = std::filesystem::path(assetsDirectory()) / "scenes" / name;
        std::error_code ec;  // (a name too long for the file system is simply not there)
        sceneFile = std::filesystem::exists(beside, ec) ? beside.string() : shipped.string();
        if (!std::filesystem::is_regular_file(sceneFile, ec))
            place.fail("no scene file \"" + name + "\" beside the lesson or in " + (std::filesystem::path(assetsDirectory()) / "scenes").string());
        return loadScene(sceneFile);
    }
    // (Too deep a scene is refused before it is written out again: dump() recurses.)
    if (scene.is_object() && nestingDepth(scene, kMaxSceneNesting) > kMaxSceneNesting)
        place.fail("nests more than " + std::to_string(kMaxSceneNesting) + " levels deep: not a scene");
    if (scene.is_object()) return parseScene(scene.dump(), file + " (" + place.path + ")");
    place.fail("must be a scene file's name or a scene, not " + describe(scene));
}

}  // namespace

Lesson parseLesson(const std::string& text, const std::string& file) {
    Json document = parseJson(text, file);
    FieldReader r(document, JsonPlace{file, ""});
    Lesson lesson;
    lesson.file = file;
    lesson.id = readText(r.get("id"), r.place("id"), 64);
    lesson.title = readText(r.get("title"), r.place("title"), 200);
    lesson.topic = readText(r.get("topic"), r.place("topic"), 200);
    // The scene: a file's name, or the scene itself.
    lesson.scene = readLessonScene(r.get("scene"), r.place("scene"), file, lesson.sceneFile);
    if (r.has("panels")) {
        lesson.panels = readStrings(r.get("panels"), r.place("panels"));
        for (std::size_t i = 0; i < lesson.panels.size(); ++i)
            if (std::find(lessonPanels().begin(), lessonPanels().end(), lesson.panels[i]) == lessonPanels().end())
                r.place("panels").index(i).fail("is not a panel: \"" + lesson.panels[i] + "\"");
    }
    const Json& steps = readArray(r.get("steps"), r.place("steps"), 1);
    for (std::size_t i = 0; i < steps.size(); ++i) {
        JsonPlace place = r.place("steps").index(i);
        FieldReader s(steps[i], place);
        LessonStep step;
        step.at = s.has("at") ? readString(s.get("at"), s.place("at")) : "start";
        std::string wrong = checkPlace(step.at);
        if (!wrong.empty()) s.place("at").fail(wrong);
        step.text = readText(s.get("text"), s.place("text"), 1200);
        if (s.has("scene")) step.scene = readLessonScene(s.get("scene"), s.place("scene"), file, step.sceneFile);
        if (s.has("highlight")) {
            step.highlight = readStrings(s.get("highlight"), s.place("highlight"));
            const std::vector<std::string>& known = lessonHighlights();
            for (std::size_t h = 0; h < step.highlight.size(); ++h)
                if (std::find(known.begin(), known.end(), step.highlight[h]) == known.end())
                    s.place("highlight").index(h).fail("is not a name the app highlights: \"" + step.highlight[h] +
                                                      "\" (docs/lesson-format.md lists them)");
        }
        if (s.has("focus")) {
            step.focus = readStrings(s.get("focus"), s.place("focus"));
            for (std::size_t f = 0; f < step.focus.size(); ++f)
                if (std::find(lessonPanels().begin(), lessonPanels().end(), step.focus[f]) == lessonPanels().end())
                    s.place("focus").index(f).fail("is not a panel: \"" + step.focus[f] + "\"");
        }
        s.finish();
        lesson.steps.push_back(step);
    }
    if (r.has("parameters")) {
        const Json& list = readArray(r.get("parameters"), r.place("parameters"));
        for (std::size_t i = 0; i < list.size(); ++i) {
            FieldReader p(list[i], r.place("parameters").index(i));
            LessonParameter parameter;
            (void)p.get("field");
            parameter.field = p.choice("field", "", lessonParameters());
            parameter.lo = p.number("min", 0, -kMaxCoordinate, kMaxCoordinate);
            parameter.hi = p.number("max", 1, -kMaxCoordinate, kMaxCoordinate);
            if (!(parameter.lo < parameter.hi)) p.place("max").fail("must be greater than min");
            // (Within the field's own limits: a resolution slider to 1e7 would ask for 1e14 elements.)
            ParameterLimits limits = parameterLimits(parameter.field);
            auto limit = [&](const char* end, double v) {
                if (v < limits.lo || v > limits.hi)
                    p.place(end).fail("must lie within " + parameter.field + "'s own limits, " + numberText(limits.lo) + " to " +
                                      numberText(limits.hi) + ", got " + numberText(v));
            };
            limit("min", parameter.lo), limit("max", parameter.hi);
            p.finish();
            lesson.parameters.push_back(parameter);
        }
    }
    if (r.has("switches")) {
        const Json& list = readArray(r.get("switches"), r.place("switches"));
        for (std::size_t i = 0; i < list.size(); ++i) {
            FieldReader p(list[i], r.place("switches").index(i));
            LessonSwitch sw;
            (void)p.get("name");
            sw.name = p.choice("name", "", switchNames());
            sw.says = readText(p.get("says"), p.place("says"), 400);
            p.finish();
            lesson.switches.push_back(sw);
        }
    }
    if (r.has("questions")) {
        const Json& list = readArray(r.get("questions"), r.place("questions"));
        for (std::size_t i = 0; i < list.size(); ++i) lesson.questions.push_back(readQuestion(list[i], r.place("questions").index(i)));
    }
    r.finish();
    return lesson;
}

Lesson loadLesson(const std::string& path) { return parseLesson(readTextFile(path, "lesson"), path); }

std::string lessonsDirectory() {
    const char* fromEnvironment = std::getenv("RASTERSTEP_LESSONS");
    return fromEnvironment && *fromEnvironment ? fromEnvironment : dataDirectory() + "/lessons";
}

std::vector<std::string> lessonFiles() {
    std::vector<std::string> files;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(lessonsDirectory(), ec))
        if (entry.path().extension() == ".json") files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

std::string findLesson(const std::string& id) {
    // A file named as a path (a lesson being written) is that file.
    if (id.find('/') != std::string::npos || (id.size() > 5 && id.compare(id.size() - 5, 5, ".json") == 0)) {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(id, ec)) throw LoadError(id + ": no such lesson file");
        return id;
    }
    std::string ids;
    for (const std::string& file : lessonFiles()) {
        std::string stem = std::filesystem::path(file).stem().string();
        std::string lessonId;
        try {
            Json j = Json::parse(readTextFile(file, "lesson"));
            if (j.is_object() && j.contains("id") && j["id"].is_string()) lessonId = j["id"].get<std::string>();
        } catch (const std::exception&) {
        }
        if (id == lessonId || id == stem) return file;
        ids += (ids.empty() ? "" : ", ") + (lessonId.empty() ? stem : lessonId);
    }
    throw LoadError("no lesson \"" + id + "\" in " + lessonsDirectory() + " (there are: " + ids + ")");
}

}  // namespace rs
