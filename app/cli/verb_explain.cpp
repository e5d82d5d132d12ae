// app/cli/verb_explain.cpp: `rasterstep-cli explain SCENE.json --pixel X,Y`: one JSON object
// saying why pixel (X, Y) (PNG coordinates, (0, 0) the top-left) has its color.
#include <iostream>
#include <regex>

#include "app/cli/record_json.h"
#include "app/cli/scene_options.h"
#include "app/cli/verbs.h"
#include "core/pipeline/explain.h"
#include "core/trace/span_values.h"

namespace rs::cli {

namespace {
struct ExplainOptions {
    SceneOptions scene;
    std::string pixel;    // "X,Y"
    bool pretty = false;  // indented, one number a line (default: one line)
};

Json fragmentBase(const Fragment& f);

// A textured fragment's (s, t) and the texel it read, as its fragment record keeps them
// ("used"), and what affine and hyperbolic stepping would give there (from its scan
// line's record), with the texel nearest filtering would read at each.
Json texcoordJson(const Scene& scene, const Fragment& f) {
    Json j;
    PolygonRecord p = f.polygon;
    const Object& object = scene.objects[std::size_t(p.object)];
    const Texture& texture = scene.textures[std::size_t(object.texture.texture)];
    for (TextureStepping s : {p.stepping, TextureStepping::affine, TextureStepping::hyperbolic}) {
        p.stepping = s;
        glm::vec2 st = spanTexcoordAt(p, f.scanline, f.pixel.x);
        glm::ivec2 texel = nearestTexel(texture, st, object.texture.wrap);
        Json one{{"st", toJson(st)}, {"texel", Json::array({texel.x, texel.y})}};
        j[steppingName(s)] = one;
    }
    j["used"] = Json{{"st", toJson(f.side.vec2(Slot::texcoord))}, {"texel", Json::array({f.side.texel.x, f.side.texel.y})}};
    j["texture"] = texture.name;
    return j;
}

Json fragmentJson(const Scene& scene, const Fragment& f) {
    Json j = fragmentBase(f);
    if (f.polygon.textured && f.polygon.object >= 0) j["texture"] = texcoordJson(scene, f);
    // The specular kept apart and added after the texture, as the fragment step had it
    // (its record; Phong's is also pixelShading's "secondary").
    // The shadow buffer's test at this pixel (Topic 4): the element P falls in, its
    // pseudodepth D from the light, the element's d[i][j], the bias and the verdict.
    if (f.polygon.shadowTested)
        j["shadow"] = Json{{"inside", f.shadow.inside}, {"element", Json::array({f.shadow.i, f.shadow.j})},
                           {"D", f.shadow.D}, {"d", f.shadow.d}, {"bias", f.shadow.bias},
                           {"shadowed", (f.pixel.flags & kPixelShadowed) != 0},
                           {"P", Json::array({f.shadow.P.x, f.shadow.P.y, f.shadow.P.z})},
                           {"lightClip", Json::array({f.shadow.lightClip.x, f.shadow.lightClip.y, f.shadow.lightClip.z,
                                                      f.shadow.lightClip.w})}};
    if (f.polygon.shadowOf >= 0) j["shadowOf"] = f.polygon.shadowOf;  // a projected shadow F'
    if (f.polygon.splitSpecular && scene.shading != ShadingMode::phong) j["specular"] = toJson(f.side.specular);
    return j;
}

Json fragmentBase(const Fragment& f) {
    return Json{{"polygon", toJson(f.polygon)},
                {"scanline", toJson(f.scanline)},
                {"g", f.detail.g},
                {"value", toJson(f.detail.value)},
                {"unroundedColor", toJson(f.detail.color)},
                {"eye", toJson(f.detail.eye)},
                {"depth", f.detail.depth},
                {"depth24", f.pixel.depth()},
                {"passed", (f.pixel.flags & kPixelWritten) != 0},
                {"oldColor", Json::array({f.pixel.oldColor[0], f.pixel.oldColor[1], f.pixel.oldColor[2]})},
                {"newColor", Json::array({f.pixel.newColor[0], f.pixel.newColor[1], f.pixel.newColor[2]})}};
}

Json explanationJson(const Scene& scene, const Explanation& e) {
    Json j{{"pixel", Json::array({e.x, e.y})},
           {"window", Json::array({e.x, e.windowY})},
           {"shading", shadingName(scene.shading)},
           {"convention", scene.convention == Convention::opengl ? "opengl" : "textbook"},
           {"color", Json::array({e.color[0], e.color[1], e.color[2]})},
           {"covered", e.winner >= 0}};
    if (e.winner < 0) {
        j["note"] = e.fragments.empty() ? "no polygon covers this pixel: it shows the background"
                                        : "polygons reach this pixel but none passed the depth test";
    } else {
        j["winner"] = e.winner;
    }
    Json fragments = Json::array();
    for (const Fragment& f : e.fragments) fragments.push_back(fragmentJson(scene, f));
    j["fragments"] = fragments;
    if (e.pixelShaded) j["pixelShading"] = toJson(e.shading);
    if (!e.corners.empty()) {
        Json corners = Json::array();
        for (const CornerShading& c : e.corners)
            corners.push_back(Json{{"vertex", c.vertex}, {"eye", toJson(c.eye)}, {"normal", toJson(c.normal)},
                                   {"shading", toJson(c.shading)}});
        j["cornerShading"] = corners;
    }
    return j;
}
}  // namespace

Action addExplainVerb(CLI::App& app) {
    auto options = std::make_shared<ExplainOptions>();
    CLI::App* verb = app.add_subcommand("explain", "Explain one pixel: polygon, scan line, lerps, shading terms (JSON)");
    addSceneOptions(verb, options->scene);
    verb->add_option("--pixel", options->pixel, "X,Y in PNG coordinates, (0,0) the top-left")->required();
    verb->add_flag("--pretty", options->pretty, "Indent the JSON (default: one line)");
    return [options]() {
        std::smatch m;
        if (!std::regex_match(options->pixel, m, std::regex(R"((\d{1,5}),(\d{1,5}))")))
            throw UsageError("--pixel: expected X,Y such as 120,80, got \"" + options->pixel + "\"");
        Scene scene = loadWithOptions(options->scene);
        int x = std::stoi(m[1]), y = std::stoi(m[2]);
        if (x >= scene.width || y >= scene.height)
            throw UsageError("--pixel: " + options->pixel + " is outside the " + std::to_string(scene.width) +
                             " x " + std::to_string(scene.height) + " image");
        std::cout << explanationJson(scene, explain(scene, x, y)).dump(options->pretty ? 2 : -1) << "\n";
        return 0;
    };
}

}  // namespace rs::cli
