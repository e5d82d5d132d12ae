// app/cli/verbs.h: the verbs of rasterstep-cli, each a CLI11 subcommand.
//
// Conventions for every verb: --help; errors to stderr as one line; exit 0 on success,
// 1 on failure, 2 on bad usage or input; outputs written to a temporary name and renamed.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>

namespace rs::cli {

// Bad usage or input: exit code 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// What a verb runs once its options are parsed; returns the exit code.
using Action = std::function<int()>;

Action addGlrefVerb(CLI::App& app);
Action addCompareVerb(CLI::App& app);
Action addRenderVerb(CLI::App& app);
Action addTraceVerb(CLI::App& app);
Action addExplainVerb(CLI::App& app);
Action addBenchVerb(CLI::App& app);
Action addMeasureVerb(CLI::App& app);
Action addLessonVerb(CLI::App& app);

// "WxH" -> width, height (each 1..8192); throws UsageError otherwise.
void parseSize(const std::string& text, int& width, int& height);

// Creates the output's folder if needed (the write itself is atomic).
void prepareOutput(const std::string& path);

}  // namespace rs::cli
