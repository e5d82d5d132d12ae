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

// Each slot a layout carries, by its name (math/values.h): one entry per slot, from get.
template <class Get>
Json slotsJson(const ValueLayout& layout, const Get& get) {
    Json j = Json::object();
    for (int slot = 0; slot < kSlotCount; ++slot)
        if (layout.has(Slot(slot))) j[kSlots[slot].name] = get(Slot(slot), layout.offset[std::size_t(slot)], kSlots[slot].size);
    return j;
}

template <class Array>
Json numbers(const Array& a, int offset, int size) {
    Json j = Json::array();
    for (int i = 0; i < size; ++i) j.push_back(a[std::size_t(offset + i)]);
    return j;
}

Json toJson(const ScanlineRecord& r) {
    Json j = scanlineJson(r);
    // Every slot the span carries: where the line crosses the edges, and how it steps from
    // xleft (times 1/w, in double, as the tiler steps it; 1/w itself in "q").
    if (r.layout.count > 0) {
        j["slots"] = slotsJson(r.layout, [&](Slot, int o, int n) {
            return Json{{"left", numbers(r.left.a, o, n)}, {"right", numbers(r.right.a, o, n)},
                        {"start", numbers(r.start.a, o, n)}, {"inc", numbers(r.inc.a, o, n)}};
        });
        j["q"] = Json{{"start", r.start.q}, {"inc", r.inc.q}};
    }
    return j;
}

Json toJson(const FragmentRecord& f) {
    Json j{{"values", slotsJson(f.layout, [&](Slot, int o, int n) { return numbers(f.values.a, o, n); })},
           {"m", toJson(f.m)},
           {"shaded", toJson(f.shaded)},
           {"specular", toJson(f.specular)},
           {"texture", toJson(f.texture)},
           {"texel", Json::array({f.texel.x, f.texel.y})}};
    if (f.shadow & kShadowTested)
        j["shadow"] = Json{{"inside", (f.shadow & kShadowInside) != 0}, {"shadowed", (f.shadow & kShadowed) != 0},
                           {"element", Json::array({f.i, f.j})}, {"D", f.D}, {"d", f.d},
                           {"world", (f.shadow & kShadowLocated) ? toJson(f.lightWorld) : Json()}};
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
