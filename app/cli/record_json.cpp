// app/cli/record_json.cpp: one JSON object per record.
#include "app/cli/record_json.h"

namespace rs::cli {

Json toJson(glm::vec2 v) { return Json::array({v.x, v.y}); }
Json toJson(glm::vec3 v) { return Json::array({v.x, v.y, v.z}); }
Json toJson(glm::vec4 v) { return Json::array({v.x, v.y, v.z, v.w}); }

Json toJson(const VertexRecord& r) {
    Json j{{"object", r.object}, {"vertex", r.vertex},     {"model", toJson(r.model)},
           {"world", toJson(r.world)}, {"eye", toJson(r.eye)}, {"clip", toJson(r.clip)},
           {"screen", toJson(r.screen)}, {"normal", toJson(r.normal)}, {"color", toJson(r.color)},
           {"texcoord", toJson(r.texcoord)}};
    if (r.splitSpecular) j["specular"] = toJson(r.specular);  // kept apart: color is the rest
    if (r.shadowOf >= 0) j["shadowOf"] = r.shadowOf;          // a corner of F': ambient light only
    return j;
}

Json toJson(const ProjectionRecord& r) {
    Json j{{"object", r.object}, {"face", r.faceIndex}, {"S", toJson(r.S)}, {"A", toJson(r.A)}, {"n", toJson(r.n)},
           {"numerator", r.numerator}};
    if (r.face) {
        j["faceDone"] = true;
        j["corners"] = r.corners;
        j["shadowObject"] = r.shadowObject;
        j["shadowFace"] = r.shadowFace;
        j["degenerate"] = r.degenerate;
        j["lightBelow"] = r.lightBelow;
        j["clippedToReceiver"] = r.clippedToReceiver;
        j["beforeClip"] = r.beforeClip;
        return j;
    }
    j["corner"] = r.corner;
    j["V"] = toJson(r.V);
    j["denominator"] = r.denominator;
    j["t"] = r.t;
    j["Vp"] = toJson(r.Vp);
    j["outcome"] = outcomeName(r.outcome);
    return j;
}

Json toJson(const PolygonRecord& r) {
    Json corners = Json::array();
    for (int i = 0; i < std::min(r.cornerCount, kMaxRecordedCorners); ++i) {
        corners.push_back(Json{{"screen", toJson(r.corners[i].screen)}, {"depth", r.corners[i].depth},
                               {"color", toJson(r.corners[i].color)}, {"normal", toJson(r.corners[i].normal)},
                               {"invW", r.corners[i].invW}, {"faceCorner", r.corners[i].faceCorner},
                               {"texcoord", toJson(r.corners[i].texcoord)}});
        if (r.splitSpecular) corners.back()["specular"] = toJson(r.corners[i].specular);
    }
    Json j{{"object", r.object},   {"face", r.face},     {"part", r.part},
                {"ybott", r.ybott},     {"ytop", r.ytop},     {"corners", corners},
                {"flatColor", toJson(r.flatColor)}, {"flatCorner", r.flatCorner},
                {"clipped", r.clipped}, {"perspective", r.perspective}, {"depthTest", r.depthTest},
                {"lit", r.lit}, {"noArea", r.noArea}, {"betweenRows", r.betweenRows}, {"textured", r.textured},
                {"stepping", steppingName(r.stepping)}, {"correctEvery", r.correctEvery}};
    if (r.splitSpecular) j["splitSpecular"] = true, j["flatSpecular"] = toJson(r.flatSpecular);
    if (r.shadowOf >= 0) j["shadowOf"] = r.shadowOf;
    return j;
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
    // The specular kept apart (Gouraud): on the edges, and how (specular/w, 1/w) steps.
    if (r.spq0 != glm::dvec4(0, 0, 0, 1) || r.spqinc != glm::dvec4(0)) {
        j["specleft"] = toJson(r.specleft);
        j["specright"] = toJson(r.specright);
        j["spq0"] = Json::array({r.spq0.x, r.spq0.y, r.spq0.z, r.spq0.w});
        j["spqinc"] = Json::array({r.spqinc.x, r.spqinc.y, r.spqinc.z, r.spqinc.w});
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
                {"lights", lights}, {"sum", toJson(s.sum)}, {"color", toJson(s.color)},
                {"primary", toJson(s.primary)}, {"secondary", toJson(s.secondary)}};
}

}  // namespace rs::cli
