// Every line of every record kind's formulas, for every example scene and lesson, walked and
// held to core's own numbers (the records, and the sums the lines show done again here).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <regex>
#include <set>
#include <unistd.h>

#include <glm/gtc/matrix_transform.hpp>

#include "app/gui/formulas.h"
#include "app/gui/layout.h"
#include "core/shadow/projected.h"
#include "app/gui/playback.h"
#include "app/gui/progress.h"
#include "app/gui/session.h"
#include "core/image/image.h"
#include "core/io/scene_json.h"
#include "core/measure/measure.h"
#include "core/pipeline/pipeline.h"
#include "core/trace/span_values.h"

#include "tests/gui_test_helpers.h"

namespace rs::gui {
namespace {

// A scan line's slot at pixel x, as the tiler divided it; and how (s, t) and the specular
// part step from xleft, with 1/w beside them, as the formulas print them.
glm::dvec4 slotAt(const ScanlineRecord& s, Slot slot, int x) { return spanValuesAt(s, x).vec4(s.layout, slot); }
glm::vec3 slot3At(const ScanlineRecord& s, Slot slot, int x) { return glm::vec3(spanValuesAt(s, x).vec3(s.layout, slot)); }
glm::dvec3 stq(const ScanlineRecord& s, const Values& v) { return glm::dvec3(v.vec2(s.layout, Slot::texcoord), v.q); }
glm::dvec4 spq(const ScanlineRecord& s, const Values& v) { return glm::dvec4(v.vec3(s.layout, Slot::specular), v.q); }

std::vector<double> numbersIn(const std::string& text) {
    static const std::regex number(R"(-?\d+(\.\d+)?(e[-+]?\d+)?)");
    std::vector<double> out;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), number); it != std::sregex_iterator(); ++it)
        out.push_back(std::stod(it->str()));
    return out;
}

// The text after the last "= ", and the numbers in a "(a, b, c)" at the start of it.
glm::vec3 vec3After(const std::string& text, std::size_t from = 0) {
    std::vector<double> n = numbersIn(text.substr(from));
    return n.size() >= 3 ? glm::vec3(float(n[0]), float(n[1]), float(n[2])) : glm::vec3(NAN);
}

bool near3(glm::vec3 a, glm::vec3 b, float tolerance) { return glm::all(glm::lessThanEqual(glm::abs(a - b), glm::vec3(tolerance))); }

struct Walk {
    const Scene& scene;
    const Timeline& t;
    std::string where;
    int checked = 0;

    void fail(const std::string& line, const std::string& why) {
        ADD_FAILURE() << why << "\n  line: " << line << "\n  at: " << where;
    }
    void expect3(const std::string& line, glm::vec3 printed, glm::vec3 actual, float tolerance, const char* what) {
        ++checked;
        if (!near3(printed, actual, tolerance))
            fail(line, std::string(what) + ": printed " + format(printed, 4) + ", core " + format(actual, 4));
    }
    void expect1(const std::string& line, double printed, double actual, double tolerance, const char* what) {
        ++checked;
        if (!(std::abs(printed - actual) <= tolerance))
            fail(line, std::string(what) + ": printed " + std::to_string(printed) + ", core " + std::to_string(actual));
    }
    void unknown(const std::string& line) { fail(line, "a line this walk does not know how to check"); }

    void shading(const std::string& line, glm::vec3& sum, glm::vec3& clamped) {
        if (line.rfind("clamped to [0, 1]: ", 0) == 0) clamped = vec3After(line, 18);
        else if (line.rfind("I = ", 0) == 0) sum = vec3After(line, line.rfind("= "));
    }
    static bool shadingLine(const std::string& l) {
        return l.rfind("light ", 0) == 0 || l.rfind("  r = ", 0) == 0 || l.rfind("  h = ", 0) == 0 ||
               l.rfind("  att = ", 0) == 0 || l.rfind("emission ", 0) == 0 || l.rfind("I = ", 0) == 0 ||
               l.rfind("clamped to", 0) == 0;
    }

    void vertex(const VertexRecord& v) {
        where = "vertex " + std::to_string(v.vertex) + " of object " + std::to_string(v.object);
        glm::vec3 sum(NAN), clamped(NAN);
        for (const std::string& l : vertexFormulas(scene, v)) {
            std::size_t eq = l.rfind("= ");
            if (l.rfind("vertex ", 0) == 0) {
                std::vector<double> n = numbersIn(l);
                expect1(l, n[0], v.vertex + 1, 0, "vertex number");
            } else if (l.rfind("model ", 0) == 0) expect3(l, vec3After(l), v.model, 0.00051f, "model");
            else if (l.rfind("world ", 0) == 0) expect3(l, vec3After(l, eq), v.world, 0.00051f, "world");
            else if (l.rfind("eye ", 0) == 0) expect3(l, vec3After(l, eq), v.eye, 0.00051f, "eye");
            else if (l.rfind("clip ", 0) == 0) {
                std::vector<double> n = numbersIn(l.substr(eq));
                expect3(l, glm::vec3(n[0], n[1], n[2]), glm::vec3(v.clip), 0.00051f, "clip");
                expect1(l, n[3], v.clip.w, 0.00051, "clip w");
            } else if (l.rfind("screen ", 0) == 0) {
                std::vector<double> n = numbersIn(l.substr(eq));
                expect3(l, glm::vec3(n[0], n[1], n[2]), v.screen, 0.0051f, "screen");
                // The light pass's viewport is the buffer's, the eye pass's the image's.
                double w = v.fromLight ? scene.shadows.resolution : scene.width, h = v.fromLight ? w : scene.height;
                if (v.fromLight) expect1(l, numbersIn(l)[0], scene.shadows.resolution, 0, "the buffer's size");
                if (v.clip.w > 0) {  // the viewport's arithmetic, on the record's clip
                    expect1(l, n[0], (v.clip.x / v.clip.w * 0.5 + 0.5) * w, 0.01, "viewport x");
                    expect1(l, n[1], (v.clip.y / v.clip.w * 0.5 + 0.5) * h, 0.01, "viewport y");
                }
            } else if (l.rfind("m (eye-space normal)", 0) == 0) expect3(l, vec3After(l, eq), v.normal, 0.00051f, "m");
            else if (l.rfind("no lights: the vertex shows its own color", 0) == 0)
                expect3(l, vec3After(l), v.color, 0.0051f, "own color");
            else if (shadingLine(l)) shading(l, sum, clamped);
            else if (l.rfind("a corner of F', the shadow of object ", 0) == 0) {
                if (v.shadowOf < 0) fail(l, "a shadow corner, but the record is not one");
                expect1(l, numbersIn(l)[0], v.shadowOf, 0, "the caster");
                expect3(l, vec3After(l, l.rfind("= (")), v.color, 0.00051f, "the recorded color");
                expect3(l, vec3After(l, l.rfind("= (")), vertexShading(scene, v).ambientOnly, 0.00051f, "ambient only");
            } else if (l.rfind("kept apart, each clamped: color = ", 0) == 0) {
                if (!v.splitSpecular) fail(l, "kept apart, but the record keeps one color");
                expect3(l, vec3After(l, l.find("= (")), v.color, 0.00051f, "the vertex's color, without specular");
                expect3(l, vec3After(l, l.rfind("= (")), v.specular, 0.00051f, "the vertex's specular");
            } else unknown(l);
        }
        if (!std::isnan(clamped.x)) {
            expect3("clamped", clamped, glm::clamp(sum, glm::vec3(0), glm::vec3(1)), 0.0006f, "clamp of I");
            // Kept apart, the two parts add up to the whole (each term is >= 0).
            glm::vec3 whole = v.splitSpecular ? glm::min(v.color + v.specular, glm::vec3(1)) : v.color;
            if (v.shadowOf < 0) expect3("clamped", clamped, whole, 0.0006f, "the vertex's recorded color");
        }
    }

    void projection(const ProjectionRecord& r) {
        where = "projection of object " + std::to_string(r.object) + " face " + std::to_string(r.faceIndex);
        for (const std::string& l : projectionFormulas(r)) {
            std::vector<double> n = numbersIn(l);
            if (l.rfind("face ", 0) == 0 && l.find(": F' is done") != std::string::npos) {
                if (!r.face) fail(l, "a face line on a vertex step");
                expect1(l, n[0], r.faceIndex, 0, "face");
                expect1(l, n[1], r.object, 0, "object");
            } else if (l.rfind("face ", 0) == 0) {
                expect1(l, n[0], r.faceIndex, 0, "face");
                expect1(l, n[1], r.object, 0, "object");
                if (r.corner >= 0) expect1(l, n[2], r.corner + 1, 0, "corner");
                expect3(l, vec3After(l, l.rfind("V = ")), r.V, 0.00051f, "V");
            } else if (l.rfind("light S = ", 0) == 0) {
                expect3(l, vec3After(l, 10), r.S, 0.00051f, "S");
                expect3(l, vec3After(l, l.find("A = ")), r.A, 0.000051f, "A");
                expect3(l, vec3After(l, l.find("n = ")), r.n, 0.00051f, "n");
            } else if (l.rfind("n.(A - S) = ", 0) == 0) {
                expect1(l, n[0], glm::dot(r.n, r.A - r.S), 0.00051, "n.(A - S), worked from A, S and n");
                expect1(l, n[0], r.numerator, 0.000051, "the record's n.(A - S)");
                expect1(l, n[1], r.denominator, 0.000051, "the record's n.(V - S)");
                expect1(l, n[1], glm::dot(r.n, r.V - r.S), 0.00051, "n.(V - S), worked from V, S and n");
            } else if (l.rfind("t = n.(A - S) / n.(V - S) = ", 0) == 0 && l.find("<") == std::string::npos) {
                expect1(l, n[0] / n[1], n[2], 0.0002 + std::abs(n[2]) * 1e-4, "t, the division");
                expect1(l, n[2], r.t, 0.000051, "the record's t");
            } else if (l.rfind("V' = S + (V - S) t = ", 0) == 0) {
                std::vector<double> m = numbersIn(l.substr(21));  // S (3), V - S (3), t, V' (3)
                glm::vec3 S(m[0], m[1], m[2]), d(m[3], m[4], m[5]), Vp(m[7], m[8], m[9]);
                expect3(l, S + d * float(m[6]), Vp, 0.0012f + 0.0006f * glm::length(d), "S + (V - S) t");
                expect3(l, Vp, r.Vp, 0.000051f, "the record's V'");
                expect3(l, d, r.V - r.S, 0.00051f, "V - S");
                if (r.outcome != ProjectionOutcome::hit && r.outcome != ProjectionOutcome::made) fail(l, "V' for a vertex with no hit");
            } else if (l.rfind("n.(V - S) = 0: V is level", 0) == 0) {
                if (r.outcome != ProjectionOutcome::level) fail(l, "level, against the record");
            } else if (l.find("V is above the light") != std::string::npos) {
                if (r.outcome != ProjectionOutcome::beyond) fail(l, "above the light, against the record");
                if (!(n[0] < 0)) fail(l, "t is not negative");
            } else if (l.find("V is under the plane") != std::string::npos) {
                if (r.outcome != ProjectionOutcome::below) fail(l, "under the plane, against the record");
            } else if (l.rfind("F' has ", 0) == 0 && l.find("drawn as face") != std::string::npos) {
                expect1(l, n[0], r.corners, 0, "corners");
                expect1(l, n[1], r.shadowFace, 0, "the shadow face");
                expect1(l, n[2], r.shadowObject, 0, "the shadow object");
            } else if (l.rfind("F' has ", 0) == 0) {
                if (!r.degenerate) fail(l, "no area, but the record says it has");
            } else if (l.rfind("F' ran off the receiving face", 0) == 0) {
                if (!r.clippedToReceiver) fail(l, "cut to the receiving face, but the record says not");
                expect1(l, n[0], r.beforeClip, 0, "corners before the cut");
                expect1(l, n[1], r.corners, 0, "corners after the cut");
            } else if (l.rfind("the light is not above the plane", 0) == 0) {
                if (!r.lightBelow) fail(l, "the light below, against the record");
            } else if (l.rfind("no part of the face lies between", 0) == 0) {
                if (r.corners >= 3) fail(l, "nothing cast, but the record has corners");
            } else unknown(l);
        }
    }

    void polygon(const PolygonRecord& p) {
        where = "polygon of face " + std::to_string(p.face) + " part " + std::to_string(p.part);
        std::regex corner(R"(^corner (\w+)( \(cut by clipping\))?: \((\S+), (\S+)\) depth (\S+)  (color|m) (.*)$)");
        int corners = 0;
        for (const std::string& l : polygonFormulas(scene, p)) {
            std::smatch m;
            if (l.rfind("screen polygon ", 0) == 0 || l.rfind("object ", 0) == 0) {
                std::vector<double> n = numbersIn(l);
                expect1(l, n[l[0] == 's' ? 0 : 1], p.face, 0, "face");
            } else if (l.rfind("for ys = ybott = ", 0) == 0) {
                std::vector<double> n = numbersIn(l);
                expect1(l, n[0], p.ybott, 0, "ybott");
                expect1(l, n[1], p.ytop, 0, "ytop");
                expect1(l, n[2], p.ytop - p.ybott + 1, 0, "scan line count");
                if (n[2] <= 0) fail(l, "a count of scan lines that is not positive");
            } else if (l.rfind("no scan line to fill", 0) == 0) {
                if (p.ytop >= p.ybott) fail(l, "says no scan line, but the record has rows");
                if ((l.find("no area") != std::string::npos) != p.noArea) fail(l, "no area, or not, against the record");
                if ((l.find("between two rows' centers") != std::string::npos) != p.betweenRows)
                    fail(l, "between two rows' centers, or not, against the record");
                if (p.betweenRows) {
                    std::vector<double> n = numbersIn(l);
                    expect1(l, n[0], p.ybott, 0, "ybott");
                    expect1(l, n[1], p.ytop, 0, "ytop");
                }
            } else if (std::regex_match(l, m, corner)) {
                int i = corners++;
                const CornerRecord& c = p.corners[i];
                if (m[1].str() != cornerLabel(p, i)) fail(l, "corner named " + m[1].str() + ", not " + cornerLabel(p, i));
                if (c.faceCorner >= 0 && m[1].str() != std::to_string(c.faceCorner + 1)) fail(l, "not the face's number");
                expect1(l, std::stod(m[3].str()), c.screen.x, 0.0051, "corner x");
                expect1(l, std::stod(m[4].str()), c.screen.y, 0.0051, "corner y");
                expect1(l, std::stod(m[5].str()), c.depth, 0.000051, "corner depth");
                expect3(l, vec3After(m[7].str()), m[6].str() == "m" ? c.normal : c.color, 0.0051f, "corner value");
                if (std::size_t at = l.find("  specular ("); at != std::string::npos) {
                    if (!p.splitSpecular) fail(l, "a specular part on a polygon that keeps none");
                    expect3(l, vec3After(l, at), c.specular, 0.0051f, "corner's specular");
                }
            } else if (l.rfind("loaded into the shadow buffer from the light", 0) == 0) {
                if (!p.depthOnly) fail(l, "loaded, but the polygon is not the light pass's");
            } else if (l.rfind("and one specular part, kept apart", 0) == 0) {
                if (!p.splitSpecular) fail(l, "a specular part on a polygon that keeps none");
                expect3(l, vec3After(l, l.find(": (")), p.flatSpecular, 0.0051f, "flat specular");
            } else if (l.rfind("(and ", 0) == 0) {
            } else if (l.rfind("flat shading: every pixel gets one color ", 0) == 0) {
                expect3(l, vec3After(l, 40), p.flatColor, 0.0051f, "flat color");
                std::vector<double> n = numbersIn(l.substr(l.find("corner")));
                expect1(l, n[0], p.flatCorner + 1, 0, "the corner it comes from");
            } else unknown(l);
        }
    }

    void scanline(const PolygonRecord& p, const ScanlineRecord& s) {
        where = "scan line ys = " + std::to_string(s.ys);
        std::regex edge(R"(^(left|right) edge: corner (\w+) -> corner (\w+)$)");
        std::regex screenLerp(R"(^  (color|m|specular)(left|right) = lerp\(\w+, \w+, f\) = lerp\((.*)\) = (\(.*\))$)");
        std::regex perspectiveLerp(R"(^  (color|m|specular)(left|right) = lerp\(\S+, \S+, f\) / \(1/w\) = lerp\((.*)\) / (\S+) = (\(.*\))$)");
        // The corner's and the record's value for a lerp line: color, m or specular.
        auto valueOf = [](const std::string& name, const CornerRecord& c) {
            return name == "color" ? c.color : name == "m" ? c.normal : c.specular;
        };
        auto recorded = [&](const std::string& name, bool isLeft) {
            if (name == "color") return isLeft ? s.colorleft : s.colorright;
            const SlotValues& side = isLeft ? s.left : s.right;
            return side.vec3(s.layout, name == "m" ? Slot::normal : Slot::specular);
        };
        for (const std::string& l : scanlineFormulas(scene, p, s)) {
            std::smatch m;
            bool left = l.find("left") != std::string::npos && l.find("right") == std::string::npos;
            if (l.rfind("scan line ys = ", 0) == 0) {
                std::vector<double> n = numbersIn(l);
                expect1(l, n[0], s.ys, 0, "ys");
                expect1(l, n[1], s.ys + 0.5, 0.05, "its center");
            } else if (std::regex_match(l, m, edge)) {
                bool l2 = m[1] == "left";
                if (m[2].str() != cornerLabel(p, l2 ? s.leftLower : s.rightLower) ||
                    m[3].str() != cornerLabel(p, l2 ? s.leftUpper : s.rightUpper))
                    fail(l, "not the corners the tiler's record names");
                ++checked;
            } else if (l.rfind("  fleft", 0) == 0 || l.rfind("  fright", 0) == 0 || l.rfind("  xl ", 0) == 0 ||
                       l.rfind("  xr ", 0) == 0) {
                // (checked by expectEdgeFormulasAgree, against the record and its arithmetic)
            } else if (l.rfind("  1/w = lerp(", 0) == 0) {
                std::vector<double> n = numbersIn(l.substr(l.find("= lerp(", 10)));
                // The side is the last edge line's (left, then right).
                bool leftSide = false;
                for (const std::string& prior : scanlineFormulas(scene, p, s)) {
                    if (prior.rfind("left edge:", 0) == 0) leftSide = true;
                    if (prior.rfind("right edge:", 0) == 0) leftSide = false;
                    if (prior == l) break;
                }
                expect1(l, n[3], leftSide ? s.qleft : s.qright, 0.0000051 + 1e-5 * std::abs(n[3]), "the record's 1/w on the edge");
                expect1(l, n[0] + (n[1] - n[0]) * n[2], n[3], 0.00002 + 0.00051 * std::abs(n[1] - n[0]), "1/w = lerp");
            } else if (std::regex_match(l, m, screenLerp)) {
                std::vector<double> n = numbersIn(m[3].str());
                glm::vec3 a(n[0], n[1], n[2]), b(n[3], n[4], n[5]);
                glm::vec3 printed = vec3After(m[4].str());
                bool isLeft = m[2] == "left";
                float f = isLeft ? s.fleft : s.fright;
                expect1(l, n[6], f, 0.00051, "f");
                const CornerRecord& lo = p.corners[isLeft ? s.leftLower : s.rightLower];
                const CornerRecord& hi = p.corners[isLeft ? s.leftUpper : s.rightUpper];
                expect3(l, a, valueOf(m[1], lo), 0.0051f, "lower corner's value");
                expect3(l, b, valueOf(m[1], hi), 0.0051f, "upper corner's value");
                expect3(l, printed, recorded(m[1], isLeft), 0.0051f, "the record's value at the edge");
                expect3(l, a + (b - a) * float(n[6]), printed, 0.012f, "the lerp's arithmetic");
            } else if (std::regex_match(l, m, perspectiveLerp)) {
                std::vector<double> n = numbersIn(m[3].str());  // (a) * qa, (b) * qb, f
                glm::vec3 a(n[0], n[1], n[2]), b(n[4], n[5], n[6]);
                double qa = n[3], qb = n[7], f = n[8], q = std::stod(m[4].str());
                bool isLeft = m[2] == "left";
                const CornerRecord& lo = p.corners[isLeft ? s.leftLower : s.rightLower];
                const CornerRecord& hi = p.corners[isLeft ? s.leftUpper : s.rightUpper];
                expect1(l, qa, lo.invW, 0.00001 + lo.invW * 1e-5, "1/w at the lower corner");
                expect1(l, qb, hi.invW, 0.00001 + hi.invW * 1e-5, "1/w at the upper corner");
                expect1(l, q, qa + (qb - qa) * f, 0.00002 + 0.00051 * std::abs(qb - qa), "1/w on the edge");
                glm::vec3 printed = vec3After(m[5].str());
                expect3(l, a, valueOf(m[1], lo), 0.0051f, "lower corner's value");
                expect3(l, b, valueOf(m[1], hi), 0.0051f, "upper corner's value");
                expect3(l, printed, recorded(m[1], isLeft), 0.0051f, "the record's value at the edge");
                if (q > 1e-3) expect3(l, (a * float(qa) + (b * float(qb) - a * float(qa)) * float(f)) / float(q), printed,
                                      0.015f, "the perspective lerp's arithmetic");
            } else if (l.rfind("  stleft = ", 0) == 0 || l.rfind("  stright = ", 0) == 0) {
                bool isLeft = l[4] == 'l';
                const CornerRecord& lo = p.corners[isLeft ? s.leftLower : s.rightLower];
                const CornerRecord& hi = p.corners[isLeft ? s.leftUpper : s.rightUpper];
                std::vector<double> n = numbersIn(l.substr(l.find("= lerp(", 12)));
                glm::vec2 st = (isLeft ? s.left : s.right).vec2(s.layout, Slot::texcoord);
                glm::vec2 printed{float(n[n.size() - 2]), float(n.back())};
                expect3(l, glm::vec3(printed, 0), glm::vec3(st, 0), 0.000051f, "(s, t) on the edge");
                if (p.perspective) {  // (a) * qa, (b) * qb, f, q
                    glm::dvec2 a(n[0], n[1]), b(n[3], n[4]);
                    expect3(l, glm::vec3(glm::vec2(a), 0), glm::vec3(lo.texcoord, 0), 0.000051f, "lower corner's (s, t)");
                    expect3(l, glm::vec3(glm::vec2(b), 0), glm::vec3(hi.texcoord, 0), 0.000051f, "upper corner's (s, t)");
                    // (f and 1/w at the crossing at the record's precision: the printed ones are
                    // rounded, and a steep 1/w magnifies that)
                    double f = isLeft ? s.fleft : s.fright, q = n[2] + (n[5] - n[2]) * f;
                    glm::dvec2 lerped = (a * n[2] + (b * n[5] - a * n[2]) * f) / q;
                    expect3(l, glm::vec3(glm::vec2(lerped), 0), glm::vec3(printed, 0),
                            0.002f + 0.0006f * float(glm::length(b - a)), "the perspective lerp's arithmetic");
                } else {
                    glm::dvec2 a(n[0], n[1]), b(n[2], n[3]);
                    expect3(l, glm::vec3(glm::vec2(a), 0), glm::vec3(lo.texcoord, 0), 0.000051f, "lower corner's (s, t)");
                    expect3(l, glm::vec3(glm::vec2(a + (b - a) * n[4]), 0), glm::vec3(printed, 0),
                            0.0002f + 0.00051f * float(glm::length(b - a)), "the lerp's arithmetic");
                }
            } else if (l.rfind("(s/w, t/w, 1/w) from xleft: ", 0) == 0) {
                std::vector<double> n = numbersIn(l.substr(28));
                for (int i = 0; i < 3; ++i) {
                    expect1(l, n[std::size_t(i)], stq(s, s.start)[i], 0.0000051 + std::abs(stq(s, s.start)[i]) * 1e-5, "(s/w, t/w, 1/w) at xleft");
                    expect1(l, n[std::size_t(3 + i)], stq(s, s.inc)[i], 0.00000051 + std::abs(stq(s, s.inc)[i]) * 1e-5, "its step");
                }
                bool says = l.find(p.stepping == TextureStepping::affine ? "affine" : p.stepping == TextureStepping::corrected
                                                                                        ? "corrected" : "hyperbolic") != std::string::npos;
                if (!says) fail(l, "names another stepping than the record's");
            } else if (l.rfind("xleft = ceil(xl - 0.5) = ", 0) == 0) {
                std::vector<double> n = numbersIn(l);  // 0.5, xleft, 0.5, xright
                expect1(l, n[1], s.xleft, 0, "xleft");
                expect1(l, n[3], s.xright, 0, "xright");
                expect1(l, n[1], std::max(0.0, std::ceil(double(s.xl) - 0.5)), 0, "ceil(xl - 0.5)");
                double width = p.depthOnly ? scene.shadows.resolution : scene.width;  // the light pass: the buffer's
                expect1(l, n[3], std::min(width - 1.0, std::floor(double(s.xr) - 0.5)), 0, "floor(xr - 0.5)");
            } else if (l.rfind("xleft = ", 0) == 0) {
                std::vector<double> n = numbersIn(l);
                expect1(l, n[0], s.xleft, 0, "xleft");
                expect1(l, n[1], s.xright, 0, "xright");
            } else if (l.rfind("xleft is held at column 0", 0) == 0) {
                if (s.xleft != 0 || s.xl >= 0.5f) fail(l, "says xleft is held, but it is not");
            } else if (l.rfind("xright is held at the image's last column", 0) == 0) {
                int width = p.depthOnly ? scene.shadows.resolution : scene.width;
                expect1(l, numbersIn(l)[0], width - 1, 0, "the last column");
                if (s.xright != width - 1 || s.xr - 0.5f <= float(width - 1)) fail(l, "says xright is held");
            } else if (l.rfind("no pixel center lies between the edges", 0) == 0) {
                if (s.xright >= s.xleft) fail(l, "says no pixel, but the span has some");
            } else if (l.rfind("colorinc = ", 0) == 0) {
                std::size_t eq = l.find("= (", l.find("(xright - xleft)"));
                std::vector<double> n = numbersIn(l.substr(eq));  // d (3), k, inc (3)
                glm::vec3 d(n[0], n[1], n[2]), inc(n[4], n[5], n[6]);
                expect1(l, n[3], s.xright - s.xleft, 0, "xright - xleft");
                expect3(l, d, s.colorright - s.colorleft, 0.006f, "colorright - colorleft");
                expect3(l, inc, s.colorinc, 0.00006f, "colorinc");
                expect3(l, d / float(n[3]), inc, 0.006f / float(n[3]) + 0.0001f, "the division");
            } else if (l.rfind("one pixel: c = colorleft", 0) == 0) {
                if (s.xright != s.xleft) fail(l, "says one pixel");
            } else if (l.rfind("across the span, from xleft: ", 0) == 0) {
                std::vector<double> n = numbersIn(l.substr(l.find("1/w = ") + 6));
                expect1(l, n[0], s.q0, 0.000006, "q0");
                expect1(l, n[1], s.qinc, 0.0000006, "qinc");
                expect3(l, glm::vec3(n[2], n[3], n[4]), s.cq0, 0.00006f, "color/w at xleft");
                expect3(l, glm::vec3(n[5], n[6], n[7]), s.cqinc, 0.000006f, "its step");
            } else if (l.rfind("specular beside it, from xleft: ", 0) == 0) {
                if (!p.splitSpecular) fail(l, "a specular part on a polygon that keeps none");
                std::vector<double> n = numbersIn(l.substr(l.find(") = (") + 4));
                for (int i = 0; i < 4; ++i) {
                    expect1(l, n[std::size_t(i)], spq(s, s.start)[i], 0.0000051 + std::abs(spq(s, s.start)[i]) * 1e-5, "(specular/w, 1/w) at xleft");
                    expect1(l, n[std::size_t(4 + i)], spq(s, s.inc)[i], 0.00000051 + std::abs(spq(s, s.inc)[i]) * 1e-5, "its step");
                }
            } else {
                (void)left;
                unknown(l);
            }
        }
    }

    void pixel(const PolygonRecord& p, const ScanlineRecord& s, std::int64_t index) {
        pixel(p, s, t.pixels()[index], orNull(t.side(index)));
    }
    // The shadow buffer's test at a pixel, worked out here against the buffer the recording
    // loaded (the light clip coordinates from the scan line's record, the lookup, P carried
    // back through the light camera), to hold the pixel's fragment record to.
    std::optional<ShadowLookup> shadowAt(const PolygonRecord& p, const ScanlineRecord& s, const PixelRecord& px) {
        int target = t.target(Role::shadowBuffer);
        if (!p.shadowTested || target < 0) return std::nullopt;
        if (!buffer) buffer = t.frameAt(t.stepCount() - 1, target);
        glm::dvec4 clip = slotAt(s, Slot::lightClip, px.x);
        ShadowLookup r = lookUpShadow(clip, *buffer, scene.shadows.bias);
        r.lightClip = clip;
        Camera light = lightCamera(scene);
        glm::dvec4 world = glm::inverse(glm::dmat4(light.projectionMatrix()) * glm::dmat4(light.viewMatrix())) * clip;
        if (world.w != 0 && std::isfinite(world.w)) r.P = glm::dvec3(world) / world.w, r.located = true;
        return r;
    }
    std::optional<Framebuffer> buffer;
    void pixel(const PolygonRecord& p, const ScanlineRecord& s, const PixelRecord& px, const FragmentRecord* side,
               std::optional<ShadowLookup> given = std::nullopt) {
        where = "pixel (" + std::to_string(px.x) + ", " + std::to_string(px.y) + ")";
        bool written = px.flags & kPixelWritten;
        std::optional<glm::vec3> c;  // the full-precision color the lines print
        std::optional<glm::vec3> specular;  // the specular part kept apart, as printed
        std::optional<ShadowLookup> shadow = given ? given : shadowAt(p, s, px);
        bool inShadow = p.shadowTested && (px.flags & kPixelShadowed);
        if (shadow && shadow->shadowed != inShadow) fail("(record)", "the recorded verdict is not core's lookup");
        Lines lines = pixelFormulas(scene, p, s, px, side, shadow ? &*shadow : nullptr);
        for (std::size_t i = 0; i < lines.size(); ++i) {
            const std::string& l = lines[i];
            if (l.rfind("pixel (x, ys) = ", 0) == 0) {
                std::vector<double> n = numbersIn(l);
                expect1(l, n[0], px.x, 0, "x");
                expect1(l, n[1], px.y, 0, "ys");
            } else if (l.rfind("flat: c = the polygon's one color ", 0) == 0) {
                c = vec3After(l, 33);
                expect3(l, *c, p.flatColor, 0.00051f, "flat color");
            } else if (l.rfind("no lights: nothing to shade", 0) == 0) {
                if (p.lit) fail(l, "says no lights on a lit polygon");
            } else if (l.rfind("c = colorleft + (x - xleft) * colorinc = ", 0) == 0) {
                std::vector<double> n = numbersIn(l.substr(40));  // (A), k, (B)
                glm::vec3 a(n[0], n[1], n[2]), b(n[4], n[5], n[6]);
                expect3(l, a, s.colorleft, 0.0051f, "colorleft");
                expect1(l, n[3], px.x - s.xleft, 0, "x - xleft");
                expect3(l, b, s.colorinc, 0.000051f, "colorinc");
                if (i + 1 < lines.size() && lines[i + 1].rfind("  = ", 0) == 0) {
                    c = vec3After(lines[i + 1]);
                    expect3(lines[i + 1], *c, a + b * float(n[3]), 0.006f + 0.000051f * float(n[3]), "the sum");
                    ++i;
                }
            } else if (l.rfind("specular = ", 0) == 0) {
                if (!p.splitSpecular) fail(l, "a specular part on a polygon that keeps none");
                glm::vec3 expected = scene.shading == ShadingMode::flat ? p.flatSpecular
                                     : scene.shading == ShadingMode::gouraud
                                         ? slot3At(s, Slot::specular, px.x)
                                         : (side ? pixelShading(scene, p, *side).secondary : glm::vec3(NAN));
                specular = vec3After(l, 11);
                expect3(l, *specular, expected, 0.00051f, "the specular part");
            } else if (l.rfind("loading the shadow buffer: element [i][j] = [", 0) == 0) {
                if (!p.depthOnly) fail(l, "loading, but the polygon is not the light pass's");
                std::vector<double> n = numbersIn(l.substr(l.find("= [")));  // i, j, D, D24, 2, 24, 1, d, d24
                expect1(l, n[0], px.x, 0, "i");
                expect1(l, n[1], px.y, 0, "j");
                expect1(l, n[2], px.depth() / double(kDepthFar), 0.0000006, "D");
                expect1(l, n[3], px.depth(), 0, "D, 24 bits");
                expect1(l, n[7], px.oldDepth() / double(kDepthFar), 0.0000006, "d[i][j] before");
                expect1(l, n[8], px.oldDepth(), 0, "d[i][j] before, 24 bits");
            } else if (l.rfind("D < d[i][j]? ", 0) == 0) {
                bool yes = l.find("? yes") != std::string::npos;
                if (yes != written) fail(l, "the answer is not the record's");
                if (yes != (px.depth() < px.oldDepth())) fail(l, "the answer is not what D < d says");
            } else if (l.rfind("P = (", 0) == 0 && l.find("in world coordinates") != std::string::npos) {
                // P, carried back from the light camera's clip coordinates, must be the point
                // the eye sees at this pixel: through the eye camera it lands on the pixel's center.
                if (!shadow || !shadow->located) fail(l, "P printed where core located none");
                else {
                    std::vector<double> n = numbersIn(l);  // P.xyz, lightClip.xyzw
                    glm::dvec4 clip = slotAt(s, Slot::lightClip, px.x);
                    for (int k = 0; k < 3; ++k) expect1(l, n[std::size_t(k)], shadow->P[k], 0.00006, "P");
                    for (int k = 0; k < 4; ++k)
                        expect1(l, n[std::size_t(3 + k)], clip[k], 0.00006 + 1e-5 * std::abs(clip[k]), "the light clip coordinates");
                    glm::dvec4 eye = glm::dmat4(scene.camera.projectionMatrix()) * glm::dmat4(scene.camera.viewMatrix()) *
                                     glm::dvec4(shadow->P, 1.0);
                    double wx = (eye.x / eye.w * 0.5 + 0.5) * scene.width, wy = (eye.y / eye.w * 0.5 + 0.5) * scene.height;
                    // Lerped perspective-correctly, P is the point the eye sees: in the opengl
                    // convention the pixel center's own (it lerps at centers); in the notes' lerp,
                    // which runs from the edge crossing xl at pixel xleft to xr at xright, a point
                    // on the scan line's center between the two crossings. (Lerped screen-linearly,
                    // as the textbook convention does by default, P drifts off the surface's point:
                    // the approximation the notes accept.)
                    bool along = scene.convention == Convention::opengl
                                     ? std::abs(wx - (px.x + 0.5)) <= 0.02
                                     : wx >= std::min(s.xl, s.xr) - 0.02 && wx <= std::max(s.xl, s.xr) + 0.02;
                    if (p.perspective && (!along || std::abs(wy - (px.y + 0.5)) > 0.02))
                        fail(l, "P seen by the eye lands at (" + std::to_string(wx) + ", " + std::to_string(wy) +
                                    "), not on the pixel's center");
                }
            } else if (l.rfind("shadow test: P falls in element [i][j] = [", 0) == 0) {
                if (!shadow || !shadow->inside) fail(l, "a shadow test core did not find inside the buffer");
                else {
                    std::vector<double> n = numbersIn(l.substr(l.find("= [")));  // i, j, D, d, bias
                    expect1(l, n[0], shadow->i, 0, "i");
                    expect1(l, n[1], shadow->j, 0, "j");
                    expect1(l, n[2], shadow->D, 0.0000006, "D");
                    expect1(l, n[3], shadow->d, 0.0000006, "d[i][j]");
                    expect1(l, n[3], buffer->depthAt(shadow->i, shadow->j) / double(kDepthFar), 0.0000006, "the loaded element");
                    expect1(l, n[4], scene.shadows.bias, 0.00006, "bias");
                    bool yes = l.find("? yes") != std::string::npos;
                    if (yes != inShadow) fail(l, "the verdict is not the record's");
                    if (yes != (n[3] < n[2] - n[4] - 1e-6) && std::abs(n[3] - (n[2] - n[4])) > 2e-6)
                        fail(l, "the verdict is not what the printed comparison says");
                }
            } else if (l.rfind("shadow test: P lies outside the light camera's view", 0) == 0) {
                if (!shadow || shadow->inside || inShadow) fail(l, "outside, against core's lookup or the record");
            } else if (l.rfind("in shadow: c = ", 0) == 0) {
                if (!inShadow) fail(l, "in shadow, but the record says lit");
                glm::vec3 expected = scene.shading == ShadingMode::flat     ? p.flatAmbient
                                     : scene.shading == ShadingMode::gouraud ? slot3At(s, Slot::ambient, px.x)
                                     : side ? pixelShading(scene, p, *side).ambientOnly : glm::vec3(NAN);
                c = vec3After(l, l.find("= ("));
                expect3(l, *c, expected, 0.00051f, "the ambient-only color");
            } else if (l.rfind("F' takes ambient light only: c = ", 0) == 0) {
                if (p.shadowOf < 0 || !side) fail(l, "ambient only, but the polygon is no shadow");
                else {
                    c = vec3After(l, l.rfind("= ("));
                    expect3(l, *c, pixelShading(scene, p, *side).ambientOnly, 0.00051f, "the ambient terms");
                }
            } else if (l.rfind("c = min(1, c + specular) = ", 0) == 0) {
                glm::vec3 printed = vec3After(l, 26);
                if (!specular) fail(l, "adds a specular part it did not print");
                else if (c) expect3(l, printed, glm::min(*c + *specular, glm::vec3(1)), 0.0011f, "the sum, clamped");
                c = printed;
            } else if (l.rfind("c = ", 0) == 0) {
                c = vec3After(l, l.rfind("= "));
            } else if (l.rfind("g = (x + 0.5 - xl) / (xr - xl) = ", 0) == 0) {
                expect1(l, numbersIn(l.substr(l.rfind("= ")))[0], spanFractionAt(s, px.x), 0.00051, "g");
            } else if (l.rfind("1/w = q0 + (x - xleft) * qinc = ", 0) == 0) {
                std::vector<double> n = numbersIn(l.substr(l.find("qinc = ") + 7));  // q0, k, qinc, value
                expect1(l, n[0], s.q0, 0.000006, "q0");
                expect1(l, n[1], px.x - s.xleft, 0, "x - xleft");
                expect1(l, n[2], s.qinc, 0.0000006, "qinc");
                expect1(l, n[3], spanInverseWAt(s, px.x), 0.000006, "1/w");
                expect1(l, n[0] + n[1] * n[2], n[3], 0.00002 + std::abs(n[1]) * 0.0000006, "the sum");
            } else if (l.rfind("m = lerp(mleft, mright, g) = ", 0) == 0) {
                if (!side) fail(l, "prints m without the pixel's side data");
                else {
                    expect3(l, vec3After(l, 29), side->m, 0.00051f, "m");
                    expect3(l, vec3After(l, l.find("P = ")), side->vec3(Slot::eye), 0.00051f, "P");
                }
            } else if (l.rfind("s lerped from the corners' unit s = ", 0) == 0) {
                // The record's s, and the scan line's stepping of it to this pixel: the same number.
                if (!side) fail(l, "prints s without the pixel's fragment record");
                else {
                    glm::vec3 lerped = side->vec3(Slot::toLight);
                    expect3(l, vec3After(l, l.find("= (")), lerped, 0.00051f, "s");
                    expect3(l, vec3After(l, l.find("= (")), glm::vec3(spanValuesAt(s, px.x).vec3(s.layout, Slot::toLight)),
                            0.00051f, "s stepped along the scan line");
                    expect1(l, numbersIn(l.substr(l.find("|s| = ")))[0], glm::length(lerped), 0.00006, "|s|");
                }
            } else if (l.rfind("(s, t) = ", 0) == 0) {
                glm::vec2 st = spanTexcoordAt(p, s, px.x);
                std::size_t open = l.rfind("= (");
                std::vector<double> n = numbersIn(l.substr(open));
                expect3(l, glm::vec3(float(n[0]), float(n[1]), 0), glm::vec3(st, 0), 0.000051f, "(s, t)");
            } else if (l.rfind("texel = [(int)(s * C)][(int)(t * R)]", 0) == 0) {
                const TextureUse& use = scene.objects[std::size_t(p.object)].texture;
                const Texture& tex = scene.textures[std::size_t(use.texture)];
                std::vector<double> n = numbersIn(l.substr(l.rfind("= [")));
                glm::ivec2 texel = nearestTexel(tex, spanTexcoordAt(p, s, px.x), use.wrap);
                expect1(l, n[0], texel.x, 0, "texel c");
                expect1(l, n[1], texel.y, 0, "texel r");
                // Decal and nearest: the pixel shows that very texel.
                if (use.mode == TextureMode::decal && written)
                    for (int k = 0; k < 3; ++k) expect1(l, px.newColor[k], tex.texel(texel.x, texel.y)[k], 0, "the texel's byte");
            } else if (l.rfind("bilinear: the 4 texels around", 0) == 0) {
            } else if (l.rfind("texture(s, t) = ", 0) == 0) {
                const TextureUse& use = scene.objects[std::size_t(p.object)].texture;
                glm::vec3 read = sampleTexture(scene.textures[std::size_t(use.texture)], spanTexcoordAt(p, s, px.x), use.filter, use.wrap);
                expect3(l, vec3After(l, 16), read, 0.00051f, "texture(s, t)");
            } else if (l.rfind("decal: c = texture(s, t) = ", 0) == 0 || l.rfind("modulate: c = texture(s, t) * c = ", 0) == 0) {
                c = vec3After(l, l.rfind("= "));
            } else if (l.rfind("depth test: ", 0) == 0) {
                if (!p.depthTest) fail(l, "a depth test on a polygon that has none");
                std::vector<double> n = numbersIn(l);
                expect1(l, n[0], px.depth(), 0, "depth");
                expect1(l, n[1], px.oldDepth(), 0, "stored depth");
                bool yes = l.find("? yes") != std::string::npos;
                if (yes != written) fail(l, "the answer is not the record's");
                if (yes != (n[0] < n[1])) fail(l, "the answer is not what the comparison printed says");
            } else if (l.rfind("pixel bytes (c * 255, rounded): ", 0) == 0) {
                std::vector<double> n = numbersIn(l.substr(31));
                for (int k = 0; k < 3; ++k) {
                    expect1(l, n[k], px.oldColor[k], 0, "old color");
                    expect1(l, n[3 + k], px.newColor[k], 0, "new color");
                }
                // The record's byte is the full-precision number printed, rounded.
                if (c && written)
                    for (int k = 0; k < 3; ++k) expect1(l, px.newColor[k], byteValue((*c)[k]), 1, "the byte of c");
                if (!written && px.newColor != px.oldColor) fail(l, "a pixel that failed its test changed color");
            } else unknown(l);
        }
        if (!p.depthTest && written != true) ADD_FAILURE() << "no depth test, yet not written: " << where;
        // Phong's terms at the pixel end in the color it took.
        if (side && p.lit && p.object >= 0 && scene.shading == ShadingMode::phong && !p.textured && p.shadowOf < 0 &&
            !inShadow) {
            Shading shaded = pixelShading(scene, p, *side);
            glm::vec3 sum(NAN), clamped(NAN);
            for (const std::string& l : shadingFormulas(scene.convention, shaded)) shading(l, sum, clamped);
            expect3("clamped", clamped, glm::clamp(sum, glm::vec3(0), glm::vec3(1)), 0.0006f, "clamp of I");
            if (written)
                for (int k = 0; k < 3; ++k) expect1("I", px.newColor[k], byteValue(clamped[k]), 1, "Phong's byte");
        }
    }
};

// The pixel inspector: its own lines (the pixel, in window coordinates and as a PNG row;
// each corner's or the pixel's shading) against explain's numbers, and each fragment's
// lines the formulas checked above, printed on the fragment's own records.
void walkExplanation(Walk& walk, const Scene& scene, const Explanation& e, const Image& image) {
    walk.where = "inspector at (" + std::to_string(e.x) + ", " + std::to_string(e.y) + ")";
    Lines lines = explanationFormulas(scene, e);
    std::vector<double> n = numbersIn(lines.at(0));
    walk.expect1(lines[0], n[0], e.x, 0, "x");
    walk.expect1(lines[0], n[1], e.windowY, 0, "ys");
    walk.expect1(lines[0], n[1], scene.height - 1 - e.y, 0, "ys from the PNG row");
    for (int k = 0; k < 3; ++k) {
        walk.expect1(lines[0], n[2 + k], e.color[k], 0, "color");
        walk.expect1(lines[0], n[2 + k], image.rgb[(std::size_t(e.y) * image.width + e.x) * 3 + k], 0,
                     "the final image's pixel");
    }
    walk.expect1(lines.at(1), numbersIn(lines[1])[0], e.y, 0, "the PNG row");
    std::size_t corner = 0;
    glm::vec3 sum(NAN), clamped(NAN);
    bool inShading = false;
    for (std::size_t i = 2; i < lines.size(); ++i) {
        const std::string& l = lines[i];
        if (l.rfind("-- vertex ", 0) == 0) {
            if (inShading && !std::isnan(clamped.x)) walk.expect3("clamped", clamped, e.corners[corner - 1].shading.color, 0.00051f, "the corner's color");
            ASSERT_LT(corner, e.corners.size());
            const CornerShading& c = e.corners[corner++];
            std::vector<double> v = numbersIn(l);
            walk.expect1(l, v[0], c.vertex, 0, "vertex");
            walk.expect3(l, glm::vec3(v[1], v[2], v[3]), c.eye, 0.00051f, "eye");
            walk.expect3(l, glm::vec3(v[4], v[5], v[6]), c.normal, 0.00051f, "m");
            inShading = true;
            sum = clamped = glm::vec3(NAN);
        } else if (l.rfind("-- Phong shading at this pixel, P = ", 0) == 0) {
            walk.expect3(l, vec3After(l, 34), e.fragments[e.winner].detail.eye, 0.00051f, "P");
            inShading = true;
        } else if (inShading && l.rfind("  ", 0) == 0) {
            walk.shading(l.substr(2), sum, clamped);
        }
    }
    if (inShading && corner > 0 && !std::isnan(clamped.x))
        walk.expect3("clamped", clamped, e.corners[corner - 1].shading.color, 0.00051f, "the corner's color");
    if (e.pixelShaded && !std::isnan(clamped.x)) walk.expect3("clamped", clamped, e.shading.color, 0.00051f, "the pixel's color");
    EXPECT_EQ(corner, e.corners.size());
    // Each fragment: the same lines the values panel prints, so the walk above covers them.
    for (const Fragment& f : e.fragments) {
        walk.polygon(f.polygon);
        walk.scanline(f.polygon, f.scanline);
        walk.pixel(f.polygon, f.scanline, f.pixel, &f.side,
                   f.polygon.shadowTested ? std::optional<ShadowLookup>(f.shadow) : std::nullopt);
        for (const std::string& l : scanlineFormulas(scene, f.polygon, f.scanline))
            EXPECT_TRUE(contains(lines, "  " + l)) << "the inspector leaves out: " << l;
    }
}

// The scenes of the walk: every kind the app can open.
std::vector<std::pair<std::string, Scene>> walkScenes() {
    std::vector<std::pair<std::string, Scene>> out;
    for (const char* name : {"tiler-quad", "shared-edge", "topic6-triangle", "lit-sphere", "cube-directional"}) {
        Scene s = loadScene(scenePath(std::string(name) + ".json"));
        resize(s, std::min(s.width, 48), std::min(s.height, 36));
        out.emplace_back(name, s);
    }
    Scene offImage;  // clockwise, and half off the image (the viewport cuts it)
    offImage.width = 40;
    offImage.height = 30;
    offImage.screenPolygons.push_back({{{-10, 25}, {30, 28}, {35, -8}, {5, 2}}, {{1, 1, 0}, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}}});
    out.emplace_back("clockwise, half off the image", offImage);
    for (const char* name : {"textured-cube", "topic3-textures", "textured-cube-modulate"}) {  // textured: steppings; lit modulate, specular apart
        Scene s = loadScene(scenePath(std::string(name) + ".json"));
        resize(s, 64, 48);
        out.emplace_back(name, s);
    }
    Scene corrected = loadScene(scenePath("topic3-textures.json"));
    resize(corrected, 64, 48);
    corrected.stepping = TextureStepping::corrected;
    corrected.steppingGiven = true;
    corrected.correctEvery = 4;
    for (Object& o : corrected.objects) o.texture.filter = TextureFilter::linear, o.texture.mode = TextureMode::modulate;
    out.emplace_back("corrected, bilinear, modulate", corrected);
    Scene shadows = loadScene(scenePath("shadow-box.json"));  // projected shadows: V -> V', F' ambient only
    resize(shadows, 48, 36);
    out.emplace_back("shadow-box", shadows);
    Scene pole = shadows;  // a caster through the light's height and one under the floor: cut faces, made corners
    pole.objects[1].transform = glm::scale(glm::translate(glm::mat4(1), glm::vec3(0, 2.5f, 0)), glm::vec3(0.2f, 3, 0.2f));
    out.emplace_back("shadow of a pole through the light's height", pole);
    Scene buffered = loadScene(scenePath("shadow-buffer.json"));  // the shadow buffer: loading, then the test
    resize(buffered, 48, 36);
    buffered.shadows.resolution = 64;
    out.emplace_back("shadow-buffer", buffered);
    Scene nearCut = loadScene(scenePath("cube-directional.json"));  // the eye inside the cube: faces cut by the near plane
    resize(nearCut, 40, 30);
    nearCut.camera.set({0.2f, 0.1f, 0.3f}, {0, 0, -1}, {0, 1, 0});
    out.emplace_back("faces cut by the near plane", nearCut);
    return out;
}

TEST(Formulas, EveryLineOfEveryRecordKindPrintsCoresNumbers) {
    int scenes = 0, clippedSeen = 0, perspectiveSeen = 0, noDepthSeen = 0, failedDepthSeen = 0, projectionsSeen = 0;
    for (auto& [name, given] : walkScenes())
        for (ShadingMode shading : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong})
            for (Convention convention : {Convention::textbook, Convention::opengl}) {
                Scene scene = given;
                scene.shading = shading;
                scene.convention = convention;
                Timeline t = record(scene);
                scene = drawnScene(scene);  // the objects the records name, as the app keeps them
                SCOPED_TRACE(name + std::string(", ") + (convention == Convention::textbook ? "textbook" : "opengl") +
                             ", shading " + std::to_string(int(shading)));
                Walk walk{scene, t, "", 0, std::nullopt};
                for (const VertexRecord& v : t.vertices()) walk.vertex(v);
                for (const ProjectionRecord& r : t.projections()) walk.projection(r);
                projectionsSeen += int(t.projections().size());
                int edgeLines = 0;
                expectEdgeFormulasAgree(scene, t, edgeLines);
                for (std::int64_t step = 0; step < t.stepCount(); ++step) {
                    StepInfo info = t.at(step);
                    if (info.kind == StepKind::polygon) {
                        const PolygonRecord& p = t.polygons()[info.polygon];
                        walk.polygon(p);
                        clippedSeen += p.clipped;
                        perspectiveSeen += p.perspective;
                        noDepthSeen += !p.depthTest;
                    } else if (info.kind == StepKind::scanline) {
                        walk.scanline(t.polygons()[info.polygon], t.scanlines()[info.scanline]);
                    } else if (info.kind == StepKind::pixel && (info.pixel % 7 == 0 || info.pixel < 50)) {
                        walk.pixel(t.polygons()[info.polygon], t.scanlines()[info.scanline], info.pixel);
                        failedDepthSeen += !(t.pixels()[info.pixel].flags & kPixelWritten);
                    }
                    if (::testing::Test::HasFailure()) return;  // the first disagreement says enough
                }
                // The inspector on a grid of pixels (and its middle, where it starts).
                Image image = render(scene);
                for (int y = 0; y < scene.height; y += 5)
                    for (int x = 0; x < scene.width; x += 7) {
                        walkExplanation(walk, scene, explain(scene, x, y), image);
                        if (::testing::Test::HasFailure()) return;
                    }
                EXPECT_GT(walk.checked, 100);
                ++scenes;
            }
    EXPECT_EQ(scenes, 14 * 3 * 2);
    EXPECT_GT(projectionsSeen, 0);
    // The walk saw the hard cases, not only the easy ones.
    EXPECT_GT(clippedSeen, 0);
    EXPECT_GT(perspectiveSeen, 0);
    EXPECT_GT(noDepthSeen, 0);
    EXPECT_GT(failedDepthSeen, 0);
}

}  // namespace
}  // namespace rs::gui
