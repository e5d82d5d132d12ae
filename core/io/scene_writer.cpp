// core/io/scene_writer.cpp: a scene of screen polygons as the text of a scene file.
#include "core/io/scene_writer.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace rs {

namespace {

// A JSON string: quotes, backslashes and control characters escaped.
std::string jsonString(const std::string& text) {
    std::string out = "\"";
    for (unsigned char c : text) {
        if (c == '"' || c == '\\') out += '\\', out += char(c);
        else if (c < 0x20) {
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
            out += buffer;
        } else out += char(c);
    }
    return out + "\"";
}

// A float that reads back as the same float (9 significant digits).
std::string number(float v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", double(v));
    return buffer;
}

template <class V>
std::string list(const V& v, int n) {
    std::string out = "[";
    for (int i = 0; i < n; ++i) out += (i ? ", " : "") + number(v[i]);
    return out + "]";
}

}  // namespace

std::string screenSceneJson(const Scene& scene) {
    if (!scene.objects.empty() || !scene.lights.empty())
        throw std::invalid_argument("only a scene of screen polygons can be saved (this one has objects or lights)");
    std::ostringstream o;
    const char* shading[] = {"flat", "gouraud", "phong"};
    const char* interpolation[] = {"convention", "screen", "perspective"};
    o << "{\n";
    if (!scene.description.empty()) o << "  \"description\": " << jsonString(scene.description) << ",\n";
    o << "  \"width\": " << scene.width << ",\n  \"height\": " << scene.height << ",\n";
    o << "  \"background\": " << list(scene.background, 3) << ",\n";
    o << "  \"shading\": \"" << shading[int(scene.shading)] << "\",\n";
    o << "  \"convention\": \"" << (scene.convention == Convention::textbook ? "textbook" : "opengl") << "\",\n";
    o << "  \"interpolation\": \"" << interpolation[int(scene.interpolation)] << "\",\n";
    o << "  \"renormalize\": " << (scene.renormalize ? "true" : "false") << ",\n";
    o << "  \"objects\": [";
    for (std::size_t i = 0; i < scene.screenPolygons.size(); ++i) {
        const ScreenPolygon& p = scene.screenPolygons[i];
        o << (i ? ",\n" : "\n") << "    { \"shape\": \"screen\",\n      \"vertices\": [";
        for (std::size_t k = 0; k < p.vertices.size(); ++k) o << (k ? ", " : "") << list(p.vertices[k], 2);
        o << "],\n      \"colors\": [";
        for (std::size_t k = 0; k < p.colors.size(); ++k) o << (k ? ", " : "") << list(p.colors[k], 3);
        o << "] }";
    }
    o << "\n  ]\n}\n";
    return o.str();
}

}  // namespace rs
