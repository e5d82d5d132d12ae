// app/cli/verb_compare.cpp: `rasterstep-cli compare A.png B.png [-o DIFF.png] [--tolerance T]`.
// Prints {"pixels":…, "differing":…, "max":…, "mean":…} with differences in 0..255
// (a pixel's difference is its largest channel difference); exits 1 only when
// --tolerance is given and max exceeds it.
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli/verbs.h"
#include "core/image/compare.h"
#include "core/io/image_io.h"

namespace rs::cli {

namespace {
struct CompareOptions {
    std::string a, b;      // the two images
    std::string heatMap;   // where to write the difference heat map, or empty
    int tolerance = -1;    // the largest difference allowed, or -1 for none
};
}  // namespace

Action addCompareVerb(CLI::App& app) {
    auto options = std::make_shared<CompareOptions>();
    CLI::App* verb = app.add_subcommand("compare", "Compare two images pixel by pixel; print one JSON line");
    verb->add_option("a", options->a, "First image (PNG or BMP)")->required();
    verb->add_option("b", options->b, "Second image, the same size")->required();
    verb->add_option("-o,--output", options->heatMap, "Write a heat map of the differences (PNG)");
    verb->add_option("--tolerance", options->tolerance, "Exit 1 if the largest difference exceeds T (0..255)")
        ->check(CLI::Range(0, 255));
    return [options]() {
        Image a = readImage(options->a), b = readImage(options->b);
        if (a.width != b.width || a.height != b.height)
            throw UsageError(options->a + " is " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                             " but " + options->b + " is " + std::to_string(b.width) + "x" + std::to_string(b.height));
        Comparison c = compare(a, b);
        if (!options->heatMap.empty()) {
            prepareOutput(options->heatMap);
            writePng(options->heatMap, heatMap(a, b));
        }
        nlohmann::ordered_json line = {{"pixels", c.pixels}, {"differing", c.differing}, {"max", c.max}, {"mean", c.mean}};
        std::cout << line.dump() << "\n";
        return options->tolerance >= 0 && c.max > options->tolerance ? 1 : 0;
    };
}

}  // namespace rs::cli
