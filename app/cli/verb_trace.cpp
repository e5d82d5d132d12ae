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
        case StepKind::projection: return "projection";
        default: return "pixel";
    }
}

// One step as a JSON line: its number, kind and stage, then its record's fields.
Json stepJson(const StreamStep& step, bool flat) {
    Json j{{"step", step.step}, {"kind", kindName(step.kind)}, {"stage", stageName(step.stage->kind)}};
    Json record;
    switch (step.kind) {
        case StepKind::stage:
            j["pass"] = step.stage->pass;
            j["target"] = step.stage->target;
            return j;
        case StepKind::vertex: record = toJson(*step.vertex); break;
        case StepKind::projection: record = toJson(*step.projection); break;
        case StepKind::polygon: record = toJson(*step.polygonRecord); j["polygon"] = step.polygon; break;
        case StepKind::scanline:
            record = toJson(*step.scanlineRecord);
            j["polygon"] = step.polygon;
            break;
        case StepKind::pixel:
            record = toJson(*step.pixel);
            record["value"] = toJson(pixelValue(flat, *step.polygonRecord, *step.scanlineRecord, *step.pixel, step.side));
            if (step.side) record["fragment"] = toJson(*step.side);
            j["polygon"] = step.polygon;
            j["scanline"] = step.scanline;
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
    verb->add_option("--stage", options->stage, "Only this stage's records")->check(CLI::IsMember({"projection", "vertex", "raster"}));
    verb->add_option("--from", options->from, "Skip the first K records (of the chosen stage)")
        ->check(CLI::Range(std::int64_t(0), std::int64_t(1) << 50));
    verb->add_option("--count", options->count, "Print at most N records")
        ->check(CLI::Range(std::int64_t(0), std::int64_t(1) << 50));
    verb->add_flag("--summary", options->summary, "Print one JSON object of counts (steps, records, double fills)");
    return [options]() {
        Scene scene = loadWithOptions(options->scene);
        if (options->summary) {
            // Counted as the run goes: nothing kept but one byte per image pixel.
            RunCounts c = countRun(scene);
            Json j{{"steps", c.steps},
                   {"vertices", c.vertices},
                   {"projections", c.projections},
                   {"polygons", c.polygons},
                   {"scanlines", c.scanlines},
                   {"pixelRecords", c.fills.pixelRecords},
                   {"depthFailures", c.fills.depthFailures},
                   {"pixelsWritten", c.fills.pixelsWritten},
                   {"pixelsWrittenTwiceOrMore", c.fills.pixelsWrittenTwiceOrMore},
                   {"recordingBytes", c.bytes}};
            std::cout << j.dump() << "\n";
            return 0;
        }
        // Streamed: each step printed as it happens, and the run stopped once --count are out.
        bool flat = scene.shading == ShadingMode::flat;
        std::int64_t skipped = 0, printed = 0;
        stream(scene, [&](const StreamStep& step) {
            if (options->count >= 0 && printed >= options->count) return false;
            if (!options->stage.empty() && stageName(step.stage->kind) != options->stage) return true;
            if (skipped < options->from) {
                ++skipped;
                return true;
            }
            std::cout << stepJson(step, flat).dump() << "\n";
            ++printed;
            return options->count < 0 || printed < options->count;
        });
        return 0;
    };
}

}  // namespace rs::cli
