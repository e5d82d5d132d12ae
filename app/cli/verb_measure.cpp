// app/cli/verb_measure.cpp: `rasterstep-cli measure [--family NAME] [--quick] [--csv OUT]
// [--svg OUT] [--json] [--budget E]`: speed against accuracy (core/measure/measure.h).
// A progress bar on stderr; the table on stdout (or JSON); the chart as SVG; with
// --budget, the cheapest method and setting of each family within that error.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "app/cli/record_json.h"
#include "app/cli/verbs.h"
#include "core/io/files.h"
#include "core/io/scene_json.h"
#include "core/measure/chart.h"

namespace rs::cli {

namespace {

struct MeasureCliOptions {
    std::vector<std::string> families;
    bool quick = false, json = false;
    std::string csv, svg, shadowScene;
    double budget = -1;
    int repeats = 0;
};

void progressBar(int done, int total, const std::string& what) {
    int width = 30, filled = total ? done * width / total : width;
    std::fprintf(stderr, "\r[%s%s] %3d/%d %-48.48s", std::string(std::size_t(filled), '#').c_str(),
                 std::string(std::size_t(width - filled), ' ').c_str(), done, total, what.c_str());
    if (done == total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
}

std::string table(const std::vector<MeasurePoint>& points) {
    std::ostringstream s;
    char line[400];
    std::snprintf(line, sizeof line, "%-10s %-30s %-30s %10s %10s %10s  %s\n", "family", "method", "setting", "ms",
                  "rmse", "max", "failure");
    s << line;
    for (const MeasurePoint& p : points) {
        std::snprintf(line, sizeof line, "%-10s %-30s %-30s %10.3f %10.4g %10.4g  %s %.4g%s\n", p.family.c_str(),
                      p.method.c_str(), p.setting.c_str(), p.ms, p.rmse, p.max, p.failure.c_str(), p.failureCount,
                      p.pareto ? "  [front]" : "");
        s << line;
    }
    s << "error units: shading, stepping, filtering in 0..255 (RMSE and max over the surface's pixels); shadows in "
         "% of visible pixels wrong\n";
    return s.str();
}

Json toJson(const MeasurePoint& p) {
    return Json{{"family", p.family}, {"method", p.method}, {"setting", p.setting}, {"group", p.group}, {"ms", p.ms},
                {"rmse", p.rmse}, {"max", p.max}, {"unit", errorUnit(p.family)}, {"failure", p.failure},
                {"failureCount", p.failureCount}, {"pareto", p.pareto}};
}

}  // namespace

Action addMeasureVerb(CLI::App& app) {
    auto o = std::make_shared<MeasureCliOptions>();
    CLI::App* verb = app.add_subcommand("measure", "Speed against accuracy: every method timed and compared with an exact reference");
    verb->add_option("--family", o->families, "Only these families: shading, stepping, filtering, shadows")->delimiter(',');
    verb->add_flag("--quick", o->quick, "Fewer settings, smaller images, 3 repeats (about a minute)");
    verb->add_option("--csv", o->csv, "Write the table as CSV here");
    verb->add_option("--svg", o->svg, "Write the chart (time against error, log-log, the Pareto fronts) as SVG here");
    verb->add_flag("--json", o->json, "Print the table as JSON instead of text");
    verb->add_option("--budget", o->budget, "Name each family's cheapest method and setting with RMSE at most this")
        ->check(CLI::Range(0.0, 1e6));
    verb->add_option("--repeats", o->repeats, "Renders timed per point (median; default 3 quick, 7 full)")
        ->check(CLI::Range(1, 1000));
    verb->add_option("--shadow-scene", o->shadowScene, "The shadows family's scene (default: the example shadow-box.json)");
    return [o]() {
        for (const std::string& f : o->families)  // before anything is loaded or a folder made
            if (std::find(measureFamilies().begin(), measureFamilies().end(), f) == measureFamilies().end())
                throw UsageError("--family: unknown family \"" + f + "\" (shading, stepping, filtering or shadows)");
        if (o->budget != o->budget) throw UsageError("--budget: expected an RMSE from 0 to 1e6, got nan");  // (NaN passes a range)
        MeasureOptions options;
        options.families = o->families;
        options.quick = o->quick;
        options.repeats = o->repeats;
        options.progress = progressBar;
        bool shadows = o->families.empty() || std::find(o->families.begin(), o->families.end(), "shadows") != o->families.end();
        if (shadows) {
            std::string file = o->shadowScene.empty() ? assetsDirectory() + "/scenes/shadow-box.json" : o->shadowScene;
            options.shadowScene = loadScene(file);
            if (std::string why = shadowSceneProblem(*options.shadowScene); !why.empty())
                throw UsageError("--shadow-scene " + file + ": the shadows family cannot be measured on it: " + why);
        }
        if (!o->csv.empty()) prepareOutput(o->csv);
        if (!o->svg.empty()) prepareOutput(o->svg);
        std::vector<MeasurePoint> points = measure(options);
        if (!o->csv.empty()) writeTextFile(o->csv, measureCsv(points));
        if (!o->svg.empty()) writeTextFile(o->svg, chartSvg(points));
        std::vector<Cheapest> cheapest;
        if (o->budget >= 0) cheapest = cheapestWithin(points, o->budget);
        if (o->json) {
            Json all = Json::array();
            for (const MeasurePoint& p : points) all.push_back(toJson(p));
            Json j{{"points", all}};
            if (o->budget >= 0) {
                Json c = Json::array();
                for (const Cheapest& k : cheapest)
                    c.push_back(Json{{"family", k.family}, {"group", k.group}, {"method", k.method},
                                     {"point", k.point ? toJson(*k.point) : Json()}});
                j["budget"] = o->budget;
                j["cheapest"] = c;
            }
            std::cout << j.dump(2) << "\n";
        } else {
            std::cout << table(points);
            if (o->budget >= 0) {
                std::cout << "\ncheapest within RMSE " << o->budget << " (each family's unit), by scene and by method:\n";
                for (const Cheapest& k : cheapest) {
                    std::string where = k.family + (k.group.empty() ? "" : " (" + k.group + ")") +
                                        (k.method.empty() ? ", any method" : ", " + k.method);
                    if (!k.point) std::cout << "  " << where << ": nothing stays within it\n";
                    else {
                        char line[200];
                        std::snprintf(line, sizeof line, ": %s%s%s (%.3f ms, RMSE %.3g)", k.method.empty() ? k.point->method.c_str() : "",
                                      k.method.empty() ? ", " : "", k.point->setting.c_str(), k.point->ms, k.point->rmse);
                        std::cout << "  " << where << line << "\n";
                    }
                }
            }
        }
        if (!o->svg.empty()) std::cerr << "rasterstep-cli: wrote the chart to " << o->svg << "\n";
        if (!o->csv.empty()) std::cerr << "rasterstep-cli: wrote the table to " << o->csv << "\n";
        return 0;
    };
}

}  // namespace rs::cli
