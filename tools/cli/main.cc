// foresight: the single executable of the project (DESIGN.md §2).
#include <malloc.h>

#include <cstdio>
#include <stdexcept>

#include "commands.h"

int main(int argc, char** argv) {
  // Large buffers go back to the OS after every use otherwise (PLATFORM.md pitfall 1).
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);

  CLI::App app{"Foresight: scene-completion-aware drone exploration, headless and deterministic"};
  app.require_subcommand(1);
  foresight::cli::Action run;
  foresight::cli::registerSceneCommands(app, &run);
  foresight::cli::registerRenderCommand(app, &run);
  foresight::cli::registerBenchCommands(app, &run);
  foresight::cli::registerMapCommands(app, &run);
  foresight::cli::registerSscCommands(app, &run);
  foresight::cli::registerExploreCommands(app, &run);
  foresight::cli::registerLearnCommands(app, &run);
  foresight::cli::registerSweepCommands(app, &run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints the message (or the help) and picks its own codes (104-114 for usage
    // errors); a usage error exits 2 like every other user error.
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (run) run();
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "foresight: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "foresight: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
