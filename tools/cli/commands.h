#pragma once
// Subcommand registration for the `foresight` executable. Each register function adds its
// subcommand to `app` and sets `*run` to the action when that subcommand is chosen.
#include <CLI/CLI.hpp>
#include <functional>

namespace foresight::cli {

using Action = std::function<void()>;

void registerSceneCommands(CLI::App& app, Action* run);
void registerRenderCommand(CLI::App& app, Action* run);
void registerBenchCommands(CLI::App& app, Action* run);
void registerMapCommands(CLI::App& app, Action* run);
/// eval-ssc, and `bench ssc` (after registerBenchCommands).
void registerSscCommands(CLI::App& app, Action* run);
/// explore, and `bench episode` (after registerBenchCommands).
void registerExploreCommands(CLI::App& app, Action* run);
/// dataset and train.
void registerLearnCommands(CLI::App& app, Action* run);
/// sweep and report.
void registerSweepCommands(CLI::App& app, Action* run);

}  // namespace foresight::cli
