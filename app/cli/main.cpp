// app/cli/main.cpp: rasterstep-cli, the headless tool. Thin: parse, call core, write.
#include <cstdio>
#include <iostream>
#include <map>

#include "app/cli/verbs.h"
#include "app/version/version.h"
#include "core/io/load_error.h"

int main(int argc, char** argv) {
    CLI::App app{"rasterstep-cli: render, compare and inspect rasterstep scenes headlessly"};
    app.set_version_flag("--version", rs::versionLine("rasterstep-cli"), "Print the version and the commit it was built from");
    app.require_subcommand(1);
    std::map<CLI::App*, rs::cli::Action> actions;
    for (auto add : {rs::cli::addRenderVerb, rs::cli::addTraceVerb, rs::cli::addExplainVerb,
                     rs::cli::addBenchVerb, rs::cli::addMeasureVerb, rs::cli::addLessonVerb, rs::cli::addGlrefVerb, rs::cli::addCompareVerb}) {
        rs::cli::Action action = add(app);
        actions[app.get_subcommands({}).back()] = action;
    }

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForVersion& e) {
        std::cout << e.what() << "\n";
        return 0;
    } catch (const CLI::CallForHelp&) {
        std::cout << app.help();
        return 0;
    } catch (const CLI::CallForAllHelp&) {
        std::cout << app.help("", CLI::AppFormatMode::All);
        return 0;
    } catch (const CLI::ParseError& e) {
        // A verb's own --help arrives here too (CLI11 raises it from the subcommand).
        if (e.get_exit_code() == 0) {
            for (auto* sub : app.get_subcommands()) std::cout << sub->help();
            return 0;
        }
        std::cerr << "rasterstep-cli: " << e.what() << " (see rasterstep-cli --help)\n";
        return 2;
    }

    try {
        return actions.at(app.get_subcommands().front())();
    } catch (const rs::LoadError& e) {
        std::cerr << "rasterstep-cli: " << e.what() << "\n";
        return 2;
    } catch (const rs::cli::UsageError& e) {
        std::cerr << "rasterstep-cli: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "rasterstep-cli: " << e.what() << "\n";
        return 1;
    }
}
