// app/cli/verb_trace.cpp: `rasterstep-cli trace SCENE.json [--stage vertex|raster]
// [--from K] [--count N] [--summary]`: the timeline as JSON lines, one record a line
// (docs/trace-format.md). Coordinates are window coordinates, y up.
#include <iostream>

#include "app/cli/record_json.h"
#include "app/cli/scene_options.h"
#include "app/cli/verbs.h"
#include "core/pipeline/pipeline.h"
#include "core/trace/fill_counts.h"
#include "core/trace/span_values.h"

namespace rs::cli {

namespace {
struct TraceOptions {
    SceneOptions scene;
    std::string stage;         // "vertex", "raster", or empty for both
    std::int64_t from = 0;     // the first step printed (counting the chosen stage's steps)
    std::int64_t count = -1;   // how many, or -1 for all
    bool summary = false;      // one JSON object of counts instead of the records
};

const char* kindName(StepKind k) {
    switch (k) {
        case StepKind::stage: return "stage";
        case StepKind::vertex: return "vertex";
        case StepKind::polygon: return "polygon";
        case StepKind::scanline: return "scanline";
        default: return "pixel";
    }
}

Json stepJson(const Timeline& t, const StepInfo& info, bool flat) {
    const StageRecord& stage = t.stages()[info.stage];
    Json j{{"step", info.step}, {"kind", kindName(info.kind)}, {"stage", stageName(stage.kind)}};
    Json record;
    switch (info.kind) {
        case StepKind::stage:
            j["pass"] = stage.pass;
            j["target"] = stage.target;
            return j;
        case StepKind::vertex: record = toJson(t.vertices()[info.vertex]); break;
        case StepKind::polygon: record = toJson(t.polygons()[info.polygon]); j["polygon"] = info.polygon; break;
        case StepKind::scanline:
            record = toJson(t.scanlines()[info.scanline]);
            j["polygon"] = info.polygon;
            break;
        case StepKind::pixel:
            record = toJson(t.pixels()[info.pixel]);
            record["value"] = toJson(pixelValue(flat, t.polygons()[info.polygon], t.scanlines()[info.scanline],
                                                t.pixels()[info.pixel], t.side(info.pixel)));
            if (const PixelSide* side = t.side(info.pixel)) {
                record["m"] = toJson(side->m);
                record["P"] = toJson(side->P);
            }
            j["polygon"] = info.polygon;
            j["scanline"] = info.scanline;
            break;
    }
    for (auto& item : record.items()) j[item.key()] = item.value();
    return j;
}
}  // namespace

Action addTraceVerb(CLI::App& app) {
    auto options = std::make_shared<TraceOptions>();
    CLI::App* verb = app.add_subcommand("trace", "Print the recorded timeline as JSON lines, one record a line");
    addSceneOptions(verb, options->scene);
    verb->add_option("--stage", options->stage, "Only this stage's records")->check(CLI::IsMember({"vertex", "raster"}));
    verb->add_option("--from", options->from, "Skip the first K records (of the chosen stage)")->check(CLI::NonNegativeNumber);
    verb->add_option("--count", options->count, "Print at most N records")->check(CLI::NonNegativeNumber);
    verb->add_flag("--summary", options->summary, "Print one JSON object of counts (steps, records, double fills)");
    return [options]() {
        Scene scene = loadWithOptions(options->scene);
        Timeline timeline = record(scene);
        if (options->summary) {
            FillCounts f = fillCounts(timeline, scene.width, scene.height);
            Json j{{"steps", timeline.stepCount()},
                   {"vertices", timeline.vertices().size()},
                   {"polygons", timeline.polygons().size()},
                   {"scanlines", timeline.scanlines().size()},
                   {"pixelRecords", f.pixelRecords},
                   {"depthFailures", f.depthFailures},
                   {"pixelsWritten", f.pixelsWritten},
                   {"pixelsWrittenTwiceOrMore", f.pixelsWrittenTwiceOrMore}};
            std::cout << j.dump() << "\n";
            return 0;
        }
        std::int64_t skipped = 0, printed = 0;
        for (std::int64_t step = 0; step < timeline.stepCount(); ++step) {
            if (options->count >= 0 && printed >= options->count) break;
            StepInfo info = timeline.at(step);
            if (!options->stage.empty() && stageName(timeline.stages()[info.stage].kind) != options->stage) continue;
            if (skipped++ < options->from) continue;
            std::cout << stepJson(timeline, info, scene.shading == ShadingMode::flat).dump() << "\n";
            ++printed;
        }
        return 0;
    };
}

}  // namespace rs::cli
