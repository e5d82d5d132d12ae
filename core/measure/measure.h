// core/measure/measure.h: speed against accuracy, one table for every method.
//
// For each family of methods and each setting: the fast path's time per frame on one
// thread (the median of repeated renders in this process) and its error against the family's exact
// reference (exact.h), RMSE and max in 0..255 units, plus the method's own named failure
// where it has one. Families:
//   shading    flat, Gouraud, Phong (and Phong without renormalizing) on the lit sphere
//              at 4 ... 256 segments, in both conventions; failure: the highlight's peak
//              lost (0..255)
//   stepping   affine, affine corrected every 8/16/32 pixels, hyperbolic, on a face tilted
//              0 ... 85 degrees; failure: RMSE of (s, t) in texels
//   filtering  nearest, bilinear, and nearest on a mipmap level (texture/texture.h, halved),
//              magnified and minified, against 4 x 4 samples a pixel of the whole texture;
//              failure: pixels off by more than 2
//   shadows    projected and the shadow buffer at 64 ... 4096 and three biases, against
//              rays to the light; error: the share of visible pixels wrong (percent)
// The Pareto front of a family is the points no other point beats in both time and error.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <memory>

#include "core/image/image.h"
#include "core/scene/scene.h"

namespace rs {

struct MeasurePoint {
    std::string family;      // shading, stepping, filtering, shadows
    std::string method;      // the series: "gouraud", "phong (textbook)", "affine every 16", ...
    std::string setting;     // the point's label: "32 segments", "60 deg", "1024, bias 0.0005"
    std::string group;       // the scene it is measured on: fronts compare points of one group
                             // (shading: the convention; stepping, filtering: the setting)
    double ms = 0;           // time per frame, median
    double rmse = 0;         // error against the reference (the family's unit)
    double max = 0;
    std::string failure;     // the method's own failure count's name ("" none)
    double failureCount = 0;
    bool pareto = false;     // on its family's front
    Scene scene;             // what was rendered (the app shows it when the point is picked)
};

struct MeasureOptions {
    std::vector<std::string> families;   // empty: all
    bool quick = false;                  // fewer settings, smaller images, fewer repeats
    int repeats = 0;                     // renders timed per point (0: 3 quick, 7 full)
    std::optional<Scene> shadowScene;    // the shadows family's scene (none: that family is left out)
    std::function<void(int done, int total, const std::string& what)> progress;  // optional
    std::function<bool()> cancelled;     // optional: checked before each point; true stops (the points so far are returned)
};

// Why a scene cannot be the shadows family's ("" if it can): it needs a point light (its
// shadows.light), an object that receives shadows and one that casts them. measure()
// throws std::invalid_argument with this reason otherwise.
std::string shadowSceneProblem(const Scene& scene);

// The families measure() knows, in order, and each one's error unit.
const std::vector<std::string>& measureFamilies();
std::string errorUnit(const std::string& family);  // "0..255" or "% of visible pixels"

// Every point of every family asked for, the Pareto fronts marked. Throws
// std::invalid_argument naming an unknown family.
std::vector<MeasurePoint> measure(const MeasureOptions& options);

// The same measurement a point at a time, for a program with one thread (the browser's
// page measures a point between frames): the points are planned at construction, step()
// measures the next one, and points() holds those measured so far, the fronts marked once
// the last is done. measure() is this run to its end.
struct MeasurePlan;
class Measurement {
public:
    explicit Measurement(const MeasureOptions& options);  // throws as measure() does
    ~Measurement();
    Measurement(const Measurement&) = delete;
    Measurement& operator=(const Measurement&) = delete;

    int total() const;                    // points planned
    int done() const { return int(points_.size()); }
    bool finished() const { return done() == total(); }
    std::string next() const;             // what step() measures next ("" once finished)
    void step();                          // measures the next point (nothing once finished)
    std::vector<MeasurePoint>& points() { return points_; }

private:
    std::unique_ptr<MeasurePlan> plan_;
    int repeats_;
    std::vector<MeasurePoint> points_;
};

// The points of a table measureCsv wrote (core/measure/chart.h), made whole again: each
// row's group and scene are the full measurement's plan's for its family, method and
// setting, so the chart can draw its fronts and open a point as after measuring. Throws
// std::invalid_argument naming the line of a row that is malformed or names a point the
// plan does not have. (The browser's page shows the committed chart at once this way.)
std::vector<MeasurePoint> measuredPoints(const std::string& csv, const MeasureOptions& options);

// Marks each group's front: a point is on it when no point of its family and group is at
// least as fast and as accurate and strictly better in one.
void markPareto(std::vector<MeasurePoint>& points);

// "Model no more than a scene needs": the cheapest point of each family and group, and of
// each method in it, whose RMSE is at most budget (none where no point is). Family order.
struct Cheapest {
    std::string family, group, method;  // method "": the cheapest of the whole group
    const MeasurePoint* point = nullptr;  // null: nothing stays within the budget
};
std::vector<Cheapest> cheapestWithin(const std::vector<MeasurePoint>& points, double budget);

// Where a point's picture is wrong, for showing (the app's OpenGL view): `rendered` (the
// scene by core) against the family's exact reference as a heat map (compare.h: dim where
// equal, red where not); for shadows each visible pixel's verdict against the rays' (gray:
// agree, red: acne, shadowed but lit; blue: missed, lit but in shadow). Unknown family: empty.
Image errorMap(const std::string& family, const Scene& scene, const Image& rendered);

// The scenes measured (also for tests): the lit sphere at segments, width x height.
Scene litSphere(int segments, ShadingMode shading, Convention convention, int width, int height);

}  // namespace rs
