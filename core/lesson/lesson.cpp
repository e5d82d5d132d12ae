// core/lesson/lesson.cpp: places in a timeline, the switches, and core's answers.
#include "core/lesson/lesson.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>

#include "core/pipeline/explain.h"
#include "core/pipeline/pipeline.h"
#include "core/scene/stage_size.h"
#include "core/texture/texture.h"
#include "core/trace/stream.h"

namespace rs {

namespace {

std::string format(const char* f, double a, double b = 0, double c = 0, double d = 0) {
    char text[200];
    std::snprintf(text, sizeof text, f, a, b, c, d);
    return text;
}

// The words of a place: its keyword and up to two whole numbers.
struct Place {
    std::string word;
    std::vector<long long> numbers;
};

bool parsePlace(const std::string& at, Place& p) {
    std::istringstream in(at);
    if (!(in >> p.word)) return false;
    long long n;
    while (in >> n) p.numbers.push_back(n);
    if (!in.eof()) return false;  // something after the numbers that is not one
    std::size_t wanted = p.word == "start" || p.word == "end" ? 0
                         : p.word == "stage" || p.word == "polygon" || p.word == "step" ? 1
                         : p.word == "scanline" || p.word == "pixel" ? 2
                                                                    : 99;
    return p.numbers.size() == wanted;
}

}  // namespace

const std::vector<std::string>& switchNames() {
    static const std::vector<std::string> names{"textbook-fill", "no-renormalize", "affine", "zero-bias", "no-reorthonormalize",
                                                "notes-index"};
    return names;
}

Scene broken(const Scene& scene, const std::string& name) {
    Scene s = scene;
    if (name == "textbook-fill") s.convention = Convention::textbook;
    else if (name == "no-renormalize") s.renormalize = false;
    else if (name == "affine") s.stepping = TextureStepping::affine, s.steppingGiven = true;
    else if (name == "zero-bias") s.shadows.bias = 0, s.shadows.slopeBias = 0;
    else if (name == "no-reorthonormalize") s.camera.keepOrthonormal = false;
    else if (name == "notes-index")
        for (Object& o : s.objects) o.texture.wrap = TextureWrap::notes;
    return s;
}

const std::vector<std::string>& questionKinds() {
    static const std::vector<std::string> kinds{"colorinc", "xleft", "xright", "ybott", "ytop", "pixel",
                                                "texel", "shadowed", "lambert", "phong", "axis", "t", "vprime", "g", "element"};
    return kinds;
}

const std::vector<std::string>& lessonPanels() {
    static const std::vector<std::string> names{"scene", "timeline", "stage", "values", "final", "opengl",
                                                "camera", "inspector", "texture", "light", "chart", "shading"};
    return names;
}

std::vector<std::string> stepFocus(const Lesson& lesson, const LessonStep& step) {
    std::vector<std::string> out;
    auto add = [&](const std::string& name) {
        if (name != "lesson" && std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
    };
    auto isPanel = [](const std::string& name) {
        return std::find(lessonPanels().begin(), lessonPanels().end(), name) != lessonPanels().end();
    };
    auto shows = [&](const char* panel) {
        return std::find(lesson.panels.begin(), lesson.panels.end(), panel) != lesson.panels.end();
    };
    for (const std::string& name : step.focus) add(name);
    for (const std::string& name : step.highlight)
        if (isPanel(name)) add(name);
    // The panel that draws each mark.
    static const std::vector<std::string> stageMarks{"ybott", "ytop", "xl", "xr", "xleft", "xright", "colorleft",
                                                     "colorright", "colorinc", "c", "pixel", "corners", "texcoords",
                                                     "V", "V'", "F'", "profile", "fleft", "fright", "st", "g"};
    static const std::vector<std::string> modelMarks{"s", "m", "v", "r", "h", "f", "lambert", "phong"};
    for (const std::string& name : step.highlight) {
        if (std::find(stageMarks.begin(), stageMarks.end(), name) != stageMarks.end()) add("stage");
        else if (name == "u" || name == "n" || name == "drift" || (name == "v" && shows("camera") && !shows("shading")))
            add("camera");
        else if (std::find(modelMarks.begin(), modelMarks.end(), name) != modelMarks.end()) add(shows("shading") ? "shading" : "values");
        else if (name == "d" || name == "D" || name == "P" || name == "I") add("values");
    }
    for (const std::string& name : lesson.panels) add(name);
    if (out.empty()) add("stage");
    return out;
}

const std::vector<std::string>& lessonHighlights() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n = lessonPanels();
        for (const char* name : {"ybott", "ytop", "xl", "xr", "xleft", "xright", "colorleft", "colorright", "colorinc", "c",
                                 "pixel", "corners", "texcoords", "V", "V'", "F'", "f", "fleft", "fright", "g", "st", "m", "s", "v", "r", "h",
                                 "lambert", "phong", "d", "D", "P", "I", "u", "n", "profile", "drift"})
            n.push_back(name);
        return n;
    }();
    return names;
}

const std::vector<std::string>& lessonParameters() {
    static const std::vector<std::string> names{"shininess", "lightX", "lightY", "lightZ", "xAngle",
                                                "yAngle", "bias", "resolution", "correctEvery"};
    return names;
}

ParameterLimits parameterLimits(const std::string& field) {
    if (field == "shininess") return {1e-6, 200};
    if (field == "resolution") return {64, 4096};
    if (field == "correctEvery") return {2, 1024};
    if (field == "bias") return {0, 1};
    if (field == "xAngle" || field == "yAngle") return {-360, 360};
    return {-1e7, 1e7};  // lightX, lightY, lightZ: a coordinate
}

std::string checkPlace(const std::string& at) {
    Place p;
    if (parsePlace(at, p)) return "";
    return "expected start, end, stage K, polygon P, scanline P YS, pixel X Y or step K, got \"" + at + "\"";
}

std::int64_t resolveStep(const Timeline& t, const std::string& at) {
    Place p;
    if (!parsePlace(at, p)) return -2;
    if (p.word == "start") return -1;
    if (p.word == "end") return t.stepCount() - 1;
    if (p.word == "step") return p.numbers[0] >= -1 && p.numbers[0] < t.stepCount() ? p.numbers[0] : -2;
    for (std::int64_t step = 0; step < t.stepCount(); ++step) {
        StepInfo info = t.at(step);
        if (p.word == "stage" && info.kind == StepKind::stage && info.stage == p.numbers[0])  // its first record
            return step + 1 < t.stepCount() && t.at(step + 1).stage == info.stage ? step + 1 : step;
        if (p.word == "polygon" && info.kind == StepKind::polygon && info.polygon == p.numbers[0]) return step;
        if (p.word == "scanline" && info.kind == StepKind::scanline && info.polygon == p.numbers[0] &&
            t.scanlines().head(std::size_t(info.scanline)).ys == p.numbers[1])
            return step;
        if (p.word == "pixel" && info.kind == StepKind::pixel && info.stage >= 0 &&
            t.stages()[std::size_t(info.stage)].role == Role::image) {
            const PixelRecord& px = t.pixels()[std::size_t(info.pixel)];
            if (px.x == p.numbers[0] && px.y == p.numbers[1]) return step;
        }
    }
    return -2;
}

namespace {

// Each kind of question, answered by its own function (the table below says which).

// Topic 1's terms for the question's s, m and v, worked out by core's shade(): a remote
// light along s, the eye along v from the point (so P = -v, one unit from the eye at the
// origin), the notes' model (the textbook convention) with exponent f.
LightTerms modelTerms(const LessonQuestion& q) {
    Light light;
    light.position = glm::vec4(q.s, 0);
    Material material;
    material.shininess = q.f;
    glm::vec3 v = glm::length(q.v) > 0 ? glm::normalize(q.v) : glm::vec3(0, 0, 1);
    Shading shading = shade(Convention::textbook, -v, q.m, material, &light, 1, glm::vec3(0));
    return shading.lights[0];
}

LessonAnswer lambertAnswer(const Lesson&, const LessonQuestion& q) {
    LightTerms t = modelTerms(q);
    float sm = glm::dot(t.s, t.m);
    return LessonAnswer{{double(t.lambert)},
                        format("s.m / (|s| |m|) = %.4f, so lambert = max(0, %.4f) = %.4f", sm, sm, t.lambert)};
}

LessonAnswer phongAnswer(const Lesson&, const LessonQuestion& q) {
    LightTerms t = modelTerms(q);
    return LessonAnswer{{double(t.phongf)}, format("r = 2 (s.m) m - s; r.v = %.4f; phong^f = ", glm::dot(t.r, t.v)) +
                                                format("%.4f^%.0f = %.4f", t.phong, q.f, t.phongf)};
}

LessonAnswer projectionAnswer(const Lesson& lesson, const LessonQuestion& q) {  // streamed, stopped at the record
    std::optional<ProjectionRecord> found;
    int seen = 0;
    stream(stagedScene(lesson.scene), [&](const StreamStep& step) {
        if (!step.projection) return seen == 0;  // the projection stage comes first, all in one run
        if (seen++ == q.record) {
            found = *step.projection;
            return false;
        }
        return true;
    });
    if (!found || found->face) return LessonAnswer{{}, "no projected vertex " + std::to_string(q.record), false};
    const ProjectionRecord& r = *found;
    if (r.outcome != ProjectionOutcome::hit && r.outcome != ProjectionOutcome::made)
        return LessonAnswer{{}, "projection record " + std::to_string(q.record) + " meets no plane", false};
    LessonAnswer a;
    a.values = q.kind == "t" ? std::vector<double>{r.t} : std::vector<double>{r.Vp.x, r.Vp.y, r.Vp.z};
    a.worked = format("V = (%.3f, %.3f, %.3f)", r.V.x, r.V.y, r.V.z) + format(", S = (%.3f, %.3f, %.3f)", r.S.x, r.S.y, r.S.z) +
               format(": t = n.(A - S) / n.(V - S) = %.4f / %.4f = %.4f", r.numerator, r.denominator, r.t) +
               format(", V' = S + (V - S) t = (%.4f, %.4f, %.4f)", r.Vp.x, r.Vp.y, r.Vp.z);
    return a;
}

LessonAnswer elementAnswer(const Lesson&, const LessonQuestion& q) {  // the notes' d[i][j] for a point P, as the light camera sees it
    glm::dvec3 ndc = glm::dvec3(q.clip) / q.clip.w;
    double n = q.columns, i = std::floor((ndc.x + 1) / 2 * n), j = std::floor((ndc.y + 1) / 2 * n), D = (ndc.z + 1) / 2;
    return LessonAnswer{{i, j, D}, format("x/w = %.5f, y/w = %.5f, z/w = %.5f", ndc.x, ndc.y, ndc.z) +
                                       format(": i = floor((x/w + 1)/2 x %.0f) = %.0f", n, i) + format(", j = %.0f", j) +
                                       format(", D = (z/w + 1)/2 = %.5f", D)};
}

LessonAnswer gAnswer(const Lesson&, const LessonQuestion& q) {  // the notes' R(g) on AB against r(f) on ab
    double f = q.fraction, num = f * q.wa, den = (1 - f) * q.wb + f * q.wa;
    return LessonAnswer{{num / den}, format("g = f wa / ((1 - f) wb + f wa) = %.4f x %.4f / ", f, q.wa) +
                                         format("(%.4f x %.4f + %.4f)", 1 - f, q.wb, num) +
                                         format(" = %.4f / %.4f = %.4f", num, den, num / den)};
}

LessonAnswer axisAnswer(const Lesson& lesson, const LessonQuestion& q) {
    const Camera& c = lesson.scene.camera;
    glm::vec3 v = q.axis == "u" ? c.u() : q.axis == "v" ? c.v() : c.n();
    glm::vec3 e = c.eye();
    return LessonAnswer{{v.x, v.y, v.z}, format("eye = (%.2f, %.2f, %.2f): n = (eye - look) / |eye - look|", e.x, e.y, e.z) +
                                             format(" = (%.4f, %.4f, %.4f), u = up x n normalized", c.n().x, c.n().y, c.n().z) +
                                             format(" = (%.4f, %.4f, %.4f), v = n x u", c.u().x, c.u().y, c.u().z) +
                                             format(" = (%.4f, %.4f, %.4f)", c.v().x, c.v().y, c.v().z)};
}

LessonAnswer texelAnswer(const Lesson&, const LessonQuestion& q) {
    Texture t;
    t.columns = q.columns, t.rows = q.rows;
    glm::ivec2 i = nearestTexel(t, q.st, TextureWrap::repeat);
    glm::ivec2 printed = notesTexel(q.st.x, q.st.y, q.columns, q.rows);
    LessonAnswer a{{double(i.x), double(i.y)}, format("s C = %.4f x %.0f = %.2f, t R = ", q.st.x, q.columns, double(q.st.x) * q.columns) +
                                                   format("%.4f x %.0f = %.2f", q.st.y, q.rows, double(q.st.y) * q.rows) +
                                                   format("; the notes' (int) gives [%.0f][%.0f]", printed.x, printed.y)};
    if (printed != i)
        a.worked += format(", past the bitmap: repeat keeps the fraction, floor(s C) mod C, floor(t R) mod R = (%.0f, %.0f)", i.x, i.y);
    else
        a.worked += format(": texel (%.0f, %.0f)", i.x, i.y);
    return a;
}

LessonAnswer pixelAnswer(const Lesson& lesson, const LessonQuestion& q) {  // "pixel" and "shadowed"
    const Scene& scene = lesson.scene;
    if (q.x < 0 || q.y < 0 || q.x >= scene.width || q.y >= scene.height) return LessonAnswer{{}, "outside the image", false};
    Explanation e = explain(scene, q.x, scene.height - 1 - q.y);
    if (q.kind == "pixel")
        return LessonAnswer{{double(e.color[0]), double(e.color[1]), double(e.color[2])},
                            format("pixel (%.0f, %.0f) is (%.0f, %.0f", q.x, q.y, e.color[0], e.color[1]) + format(", %.0f)", e.color[2]) +
                                (e.winner >= 0 ? format(", written by polygon %.0f", e.fragments[std::size_t(e.winner)].polygon.face)
                                               : ", the background")};
    bool shadowed = e.winner >= 0 && (e.fragments[std::size_t(e.winner)].pixel.flags & kPixelShadowed);
    LessonAnswer a{{shadowed ? 1.0 : 0.0}, shadowed ? "in shadow" : "no shadow test here: lit"};
    if (e.winner >= 0 && e.fragments[std::size_t(e.winner)].polygon.shadowTested) {
        const ShadowLookup& l = e.fragments[std::size_t(e.winner)].shadow;
        a.worked = format("P falls in element [%.0f][%.0f]: D = %.5f, d = %.5f", l.i, l.j, l.D, l.d) +
                   format(", bias %.4f: ", l.bias) + (shadowed ? "in shadow" : "lit");
    }
    return a;
}

// The tiler's records, as the stage view shows them: polygon P, and its scan line ys,
// streamed and kept nowhere (the run stops once they are seen), so an answer takes the
// memory of two records, not of the scene's recording. ("ybott", "ytop", "xleft",
// "xright", "colorinc".)
LessonAnswer tilerAnswer(const Lesson& lesson, const LessonQuestion& q) {
    const std::string& k = q.kind;
    std::optional<PolygonRecord> polygon;
    std::optional<ScanlineRecord> line;
    bool wantsLine = !(k == "ybott" || k == "ytop");
    stream(stagedScene(lesson.scene), [&](const StreamStep& step) {
        if (step.polygon > q.polygon) return false;  // polygon records only come later
        if (step.kind == StepKind::polygon && step.polygon == q.polygon) {
            polygon = *step.polygonRecord;
            return wantsLine;
        }
        if (polygon && step.kind == StepKind::scanline && step.polygon == q.polygon && step.scanlineRecord->ys == q.ys) {
            line = *step.scanlineRecord;
            return false;
        }
        return true;
    });
    if (!polygon) return LessonAnswer{{}, "no such polygon", false};
    const PolygonRecord& p = *polygon;
    if (!wantsLine)
        return LessonAnswer{{double(k == "ybott" ? p.ybott : p.ytop)},
                            format("ybott = %.0f, ytop = %.0f: the first and last rows whose centers lie in the polygon", p.ybott, p.ytop)};
    if (!line) return LessonAnswer{{}, "the polygon has no scan line " + std::to_string(q.ys), false};
    const ScanlineRecord& s = *line;
    if (k == "xleft" || k == "xright")
        return LessonAnswer{{double(k == "xleft" ? s.xleft : s.xright)},
                            format("the edges cross ys + 0.5 at xl = %.3f and xr = %.3f: xleft = %.0f, xright = %.0f", s.xl, s.xr,
                                   s.xleft, s.xright)};
    return LessonAnswer{{s.colorinc.r, s.colorinc.g, s.colorinc.b},
                        format("colorinc = (colorright - colorleft) / (xright - xleft) = (%.4f, %.4f, %.4f)", s.colorinc.r,
                               s.colorinc.g, s.colorinc.b) +
                            format(" over %.0f pixels", s.xright - s.xleft)};
}

using Answerer = LessonAnswer (*)(const Lesson&, const LessonQuestion&);

// Every kind of questionKinds() and the function that answers it.
const std::map<std::string, Answerer>& answerers() {
    static const std::map<std::string, Answerer> table{
        {"lambert", lambertAnswer}, {"phong", phongAnswer},     {"t", projectionAnswer},  {"vprime", projectionAnswer},
        {"element", elementAnswer}, {"g", gAnswer},             {"axis", axisAnswer},     {"texel", texelAnswer},
        {"pixel", pixelAnswer},     {"shadowed", pixelAnswer},  {"ybott", tilerAnswer},   {"ytop", tilerAnswer},
        {"xleft", tilerAnswer},     {"xright", tilerAnswer},    {"colorinc", tilerAnswer}};
    return table;
}

}  // namespace

LessonAnswer answer(const Lesson& lesson, const LessonQuestion& q) {
    auto found = answerers().find(q.kind);
    if (found == answerers().end()) return LessonAnswer{{}, "no question of kind " + q.kind, false};
    return found->second(lesson, q);
}

std::string questionHint(const LessonQuestion& q) {
    if (!q.hint.empty()) return q.hint;
    static const std::vector<std::pair<std::string, std::string>> hints{
        {"ybott", "ybott is the lowest row whose pixel center (ys + 0.5) is inside: ceil(ymin - 0.5), ymin the lowest corner's y (the values panel lists the corners)"},
        {"ytop", "ytop is the highest row whose pixel center is inside: floor(ymax - 0.5), ymax the highest corner's y"},
        {"xleft", "find where the left edge crosses the row's center line (xl in the values panel), then the first pixel center right of it: ceil(xl - 0.5)"},
        {"xright", "find where the right edge crosses the row's center line (xr), then the last pixel center left of it: floor(xr - 0.5)"},
        {"colorinc", "colorinc = (colorright - colorleft) / (xright - xleft), per channel: read colorleft, colorright, xleft and xright off the values panel"},
        {"pixel", "work the pixel's color out from the formula the step shows (the values panel and the pixel inspector give its terms), then times 255, rounded"},
        {"texel", "the notes' texture(s, t) reads txtr[(int)(s C)][(int)(t R)]: multiply s by the columns C and t by the rows R; past 1, repeat keeps the fractional part"},
        {"shadowed", "the pixel is in shadow when d[i][j] (the buffer's depth, nearest the light) is less than its own D from the light, less the bias"},
        {"lambert", "lambert = max(0, s.m / (|s| |m|)): normalize s and m first, then take the dot product"},
        {"phong", "r = 2 (s.m) m - s with s and m unit length; phong = max(0, r.v)^f, v unit length too"},
        {"axis", "n = eye - look, u = up x n, v = n x u, each then divided by its length (the scene panel gives eye, look and up)"},
        {"t", "t = n.(A - S) / n.(V - S): A a point of the floor, n its normal, S the light, V the vertex"},
        {"vprime", "first t = n.(A - S) / n.(V - S), then V' = S + (V - S) t, per coordinate"},
        {"element", "divide by w first; x/w, y/w and z/w run from -1 to 1, so i = (x/w + 1)/2 times N, rounded down, and the same for j; D = (z/w + 1)/2"},
        {"g", "the screen point a fraction f along ab is a fraction g along AB with g = f wa / ((1 - f) wb + f wa): the far end (the larger w) gets less of the screen"}};
    for (const auto& [kind, hint] : hints)
        if (kind == q.kind) return hint;
    return "read the step's formula off the values panel";
}

bool accepts(const LessonQuestion& q, const LessonAnswer& a, const std::vector<double>& given) {
    if (!a.found || given.size() != a.values.size()) return false;
    for (std::size_t i = 0; i < given.size(); ++i)
        if (!(std::abs(given[i] - a.values[i]) <= q.tolerance)) return false;
    return true;
}

double parameterValue(const Scene& scene, const std::string& field) {
    if (field == "shininess") return scene.materials.size() > 1 ? scene.materials[1].shininess : scene.materials[0].shininess;
    if (field == "lightX" || field == "lightY" || field == "lightZ")
        return scene.lights.empty() ? 0 : scene.lights[0].position[field == "lightX" ? 0 : field == "lightY" ? 1 : 2];
    if (field == "xAngle") return scene.xAngle;
    if (field == "yAngle") return scene.yAngle;
    if (field == "bias") return scene.shadows.bias;
    if (field == "resolution") return scene.shadows.resolution;
    if (field == "correctEvery") return scene.correctEvery;
    return 0;
}

void setParameter(Scene& scene, const LessonParameter& p, double value) {
    value = std::clamp(value, p.lo, p.hi);
    if (p.field == "shininess")
        for (Material& m : scene.materials) m.shininess = float(value);
    else if ((p.field == "lightX" || p.field == "lightY" || p.field == "lightZ") && !scene.lights.empty())
        scene.lights[0].position[p.field == "lightX" ? 0 : p.field == "lightY" ? 1 : 2] = float(value);
    else if (p.field == "xAngle") scene.xAngle = float(value);
    else if (p.field == "yAngle") scene.yAngle = float(value);
    else if (p.field == "bias") scene.shadows.bias = float(value);
    else if (p.field == "resolution") scene.shadows.resolution = int(value);
    else if (p.field == "correctEvery") scene.correctEvery = int(value);
}

}  // namespace rs
