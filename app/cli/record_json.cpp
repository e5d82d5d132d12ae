// app/cli/record_json.cpp: one JSON object per record.
#include "app/cli/record_json.h"

namespace rs::cli {

Json toJson(glm::vec2 v) { return Json::array({v.x, v.y}); }
Json toJson(glm::vec3 v) { return Json::array({v.x, v.y, v.z}); }
Json toJson(glm::vec4 v) { return Json::array({v.x, v.y, v.z, v.w}); }

Json toJson(const VertexRecord& r) {
    return Json{{"object", r.object}, {"vertex", r.vertex},     {"model", toJson(r.model)},
                {"world", toJson(r.world)}, {"eye", toJson(r.eye)}, {"clip", toJson(r.clip)},
                {"screen", toJson(r.screen)}, {"normal", toJson(r.normal)}, {"color", toJson(r.color)},
                {"texcoord", toJson(r.texcoord)}};
}

Json toJson(const PolygonRecord& r) {
    Json corners = Json::array();
    for (int i = 0; i < std::min(r.cornerCount, kMaxRecordedCorners); ++i)
        corners.push_back(Json{{"screen", toJson(r.corners[i].screen)}, {"depth", r.corners[i].depth},
                               {"color", toJson(r.corners[i].color)}, {"normal", toJson(r.corners[i].normal)},
                               {"invW", r.corners[i].invW}, {"faceCorner", r.corners[i].faceCorner},
                               {"texcoord", toJson(r.corners[i].texcoord)}});
    return Json{{"object", r.object},   {"face", r.face},     {"part", r.part},
                {"ybott", r.ybott},     {"ytop", r.ytop},     {"corners", corners},
                {"flatColor", toJson(r.flatColor)}, {"flatCorner", r.flatCorner},
                {"clipped", r.clipped}, {"perspective", r.perspective}, {"depthTest", r.depthTest},
                {"lit", r.lit}, {"noArea", r.noArea}, {"textured", r.textured},
                {"stepping", steppingName(r.stepping)}, {"correctEvery", r.correctEvery}};
}

const char* steppingName(TextureStepping s) {
    return s == TextureStepping::affine ? "affine" : s == TextureStepping::corrected ? "corrected" : "hyperbolic";
}

Json toJson(glm::dvec3 v) { return Json::array({v.x, v.y, v.z}); }

Json toJson(const ScanlineRecord& r) {
    Json j = scanlineJson(r);
    // Textured spans: (s, t) on the edges and how (s/w, t/w, 1/w) steps from xleft.
    if (r.stq0 != glm::dvec3(0, 0, 1) || r.stqinc != glm::dvec3(0)) {
        j["stleft"] = toJson(r.stleft);
        j["stright"] = toJson(r.stright);
        j["stq0"] = toJson(r.stq0);
        j["stqinc"] = toJson(r.stqinc);
    }
    return j;
}

Json scanlineJson(const ScanlineRecord& r) {
    return Json{{"ys", r.ys},
                {"xleft", r.xleft},
                {"xright", r.xright},
                {"xl", r.xl},
                {"xr", r.xr},
                {"leftEdge", r.leftEdge},
                {"rightEdge", r.rightEdge},
                {"leftCorners", Json::array({r.leftLower, r.leftUpper})},
                {"rightCorners", Json::array({r.rightLower, r.rightUpper})},
                {"fleft", r.fleft},
                {"fright", r.fright},
                {"colorleft", toJson(r.colorleft)},
                {"colorright", toJson(r.colorright)},
                {"colorinc", toJson(r.colorinc)},
                {"mleft", toJson(r.mleft)},
                {"mright", toJson(r.mright)},
                {"qleft", r.qleft},
                {"qright", r.qright},
                {"q0", r.q0},
                {"qinc", r.qinc},
                {"cq0", toJson(r.cq0)},
                {"cqinc", toJson(r.cqinc)},
                {"g0", r.g0},
                {"ginc", r.ginc}};
}

Json toJson(const PixelRecord& r) {
    auto rgb = [](const std::array<std::uint8_t, 3>& c) { return Json::array({c[0], c[1], c[2]}); };
    return Json{{"x", r.x},
                {"y", r.y},
                {"depth", r.depth()},
                {"passed", (r.flags & kPixelWritten) != 0},
                {"oldColor", rgb(r.oldColor)},
                {"newColor", rgb(r.newColor)}};
}

Json toJson(const Shading& s) {
    Json lights = Json::array();
    for (int i = 0; i < s.lightCount; ++i) {
        const LightTerms& t = s.lights[i];
        lights.push_back(Json{{"light", i},
                              {"s", toJson(t.s)},
                              {"m", toJson(t.m)},
                              {"v", toJson(t.v)},
                              {"r", toJson(t.r)},
                              {"lambert", t.lambert},
                              {"phong", t.phong},
                              {"phongf", t.phongf},
                              {"attenuation", t.attenuation},
                              {"ambient", toJson(t.ambient)},
                              {"diffuse", toJson(t.diffuse)},
                              {"specular", toJson(t.specular)}});
    }
    return Json{{"emission", toJson(s.emission)}, {"globalAmbient", toJson(s.globalAmbient)},
                {"lights", lights}, {"sum", toJson(s.sum)}, {"color", toJson(s.color)}};
}

}  // namespace rs::cli
