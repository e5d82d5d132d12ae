// core/lesson/lesson.h: a lesson of the unit as data (lessons/*.json, docs/lesson-format.md).
//
// A lesson follows one topic of the notes on one scene: ordered steps (each a place in the
// scene's timeline and a short explanation), the parameters a student may change, the
// "break it" switches that show a classic bug, and questions whose answers core computes.
// Nothing here draws or reads files: core/io/lesson_json.h loads lessons, the app and
// rasterstep-cli show them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/scene/scene.h"
#include "core/trace/timeline.h"

namespace rs {

// Where a step puts the timeline, as written in the lesson:
//   "start" (before the first step), "end" (after the last), "stage K" (stage K's first
//   record: its first vertex, projection or polygon), "polygon P" (polygon record P begins), "scanline P YS" (polygon P's scan
//   line ys begins), "pixel X Y" (the first pixel record at window (x, y)), or "step K".
struct LessonStep {
    std::string at = "start";
    std::string sceneFile;               // this step's own scene ("": the lesson's)
    std::optional<Scene> scene;          // loaded from it
    std::string text;                    // what to look at, in our own words
    std::vector<std::string> highlight;  // what the app marks ("ybott", "xleft", "colorinc", a panel name, ...)
    std::vector<std::string> focus;      // the panels the step is about, the first in front ("": from highlight)
};

// A scene setting a student may change, within a range: "shininess" (every material's f),
// "lightX", "lightY", "lightZ" (light 0's position), "xAngle", "yAngle", "bias",
// "resolution", "correctEvery".
struct LessonParameter {
    std::string field;
    double lo = 0, hi = 1;
};

// The "break it" switches: each sets the scene so that a classic bug shows.
//   textbook-fill        the notes' <= loops (textbook convention): shared edges filled twice
//   no-renormalize       Phong without normalizing the lerped normal
//   affine               affine texture stepping
//   zero-bias            the shadow buffer with no bias (acne)
//   no-reorthonormalize  the camera's u, v, n never re-orthonormalized (drift as it turns)
//   notes-index          every texture read as the notes print it, (int)(s * C) with no wrap:
//                        s = 1, or past 1 on a repeated face, reads past the array (magenta)
struct LessonSwitch {
    std::string name;
    std::string says;  // what to look for once it is on
};
const std::vector<std::string>& switchNames();
Scene broken(const Scene& scene, const std::string& switchName);  // the scene with the switch on

// A "predict the value" question; core computes the answer.
//   colorinc P YS      polygon record P's colorinc on scan line ys (3 numbers)
//   xleft / xright     polygon P's xleft or xright on scan line ys (1 number)
//   ybott / ytop       polygon P's (1 number)
//   pixel X Y          the final image's color at window (x, y), 0..255 (3 numbers)
//   texel S T C R      the texel (c, r) the notes' texture(s, t) reads, C x R, repeat (2 numbers)
//   shadowed X Y       whether the pixel at window (x, y) is in shadow: 1 or 0
//   lambert S M        max(0, s.m / (|s| |m|)) (1 number)
//   phong S M V F      the textbook specular term max(0, r.v)^f, r the mirror of s about m
//   axis A             the scene camera's axis u, v or n as set(eye, look, up) makes it (3 numbers)
//   t K / vprime K     projection record K's t = n.(A - S) / n.(V - S) (1 number) or its V'
//                      (3 numbers): Topic 4's projected shadows
//   element C N        Topic 4's shadow-buffer lookup: the element [i][j] and pseudodepth D of
//                      light clip coordinates C = (x, y, z, w) in an N x N buffer:
//                      i = floor((x/w + 1)/2 N), j = floor((y/w + 1)/2 N), D = (z/w + 1)/2
//   g F WA WB          Topic 3's fraction g along AB in 3D for a fraction f along ab on the
//                      screen, A and B at clip w = wa and wb: g = f wa / ((1 - f) wb + f wa)
struct LessonQuestion {
    std::string id, ask, kind;
    int polygon = 0, ys = 0, x = 0, y = 0, columns = 0, rows = 0;
    glm::vec2 st{0};
    glm::vec3 s{0}, m{0}, v{0};
    float f = 1;
    std::string axis;  // "u", "v" or "n"
    int record = 0;    // t, vprime: the projection record, counted from 0 as the timeline does
    double fraction = 0.5, wa = 1, wb = 1;  // g: f along ab on the screen, and the ends' w
    glm::dvec4 clip{0, 0, 0, 1};             // element: light clip coordinates (columns: the resolution N)
    double tolerance = 0.01;  // each number of an answer within this of core's
    std::string hint;         // after a wrong answer: which formula, which value to read ("": the kind's)
};
// What a wrong answer is told before a second try: the question's own hint, else its kind's
// (the formula to use and where in the app to read its numbers).
std::string questionHint(const LessonQuestion& question);
const std::vector<std::string>& questionKinds();

struct Lesson {
    std::string id, title, topic;
    std::string file;                  // where it was read from
    std::string sceneFile;             // the scene's file (empty: written inline)
    Scene scene;
    std::vector<std::string> panels;   // the panels it shows, by name ("stage", "values", ...)
    std::vector<LessonStep> steps;
    std::vector<LessonParameter> parameters;
    std::vector<LessonSwitch> switches;
    std::vector<LessonQuestion> questions;
};
// The scene a step shows: its own, or the lesson's.
inline const Scene& stepScene(const Lesson& lesson, const LessonStep& step) { return step.scene ? *step.scene : lesson.scene; }
const std::vector<std::string>& lessonPanels();     // the panel names a lesson may give
// The panels a step is about, the first the one the app puts in front: the step's focus if
// it gives one; else the panels its highlight names, and the panels that draw the marks it
// names (ybott, xleft, V' ... the stage; u, v, n the camera; s, m, lambert ... the shading
// model in a lesson that shows it, else the values); then the lesson's panels.
std::vector<std::string> stepFocus(const Lesson& lesson, const LessonStep& step);
const std::vector<std::string>& lessonParameters(); // the parameter fields it may give
// The range a parameter's slider may span: its field's own limits, as a scene file takes
// them (shininess 0 < f <= 200, resolution 64..4096, correctEvery 2..1024, bias 0..1,
// angles -360..360, the light within +-1e7).
struct ParameterLimits { double lo, hi; };
ParameterLimits parameterLimits(const std::string& field);
// The names a step may highlight: a panel (lessonPanels), or what a panel draws: in the
// stage view ybott, ytop, xl, xr, xleft, xright, colorleft, colorright, colorinc, c, pixel,
// corners, texcoords, V, V', F', profile (the intensity along the inspected row); in the values panel and the inspector any of these that
// names a formula line (its first word, or a word just before its " ="), and f, fleft,
// fright, g, st, m,
// s, v, r, h, lambert, phong, d, D, P, I; in the model view s, m, v, r, h, f, lambert,
// phong; in the camera view u, v, n.
const std::vector<std::string>& lessonHighlights();

// The timeline step a place names (-1: before the first); -2 if the timeline has no such
// place (a polygon or scan line the scene does not make).
std::int64_t resolveStep(const Timeline& timeline, const std::string& at);
// Whether `at` is written as a place at all ("" if so, else what is wrong with it).
std::string checkPlace(const std::string& at);

// Core's answer to a question about the lesson's scene, and how it is worked out.
struct LessonAnswer {
    std::vector<double> values;
    std::string worked;  // the numbers that give it, in the notes' terms
    bool found = true;   // false: the scene has no such polygon, scan line or pixel
};
// A tiler question streams the staged scene (stagedScene) and stops at its record, keeping
// two records; a pixel question renders the final image once, at the scene's size.
LessonAnswer answer(const Lesson& lesson, const LessonQuestion& question);
// Whether a student's numbers are within the question's tolerance of core's.
bool accepts(const LessonQuestion& question, const LessonAnswer& answer, const std::vector<double>& given);

// A parameter's value in a scene, and the scene with it set (clamped to its range).
double parameterValue(const Scene& scene, const std::string& field);
void setParameter(Scene& scene, const LessonParameter& parameter, double value);

}  // namespace rs
