#pragma once
// Helpers shared by the subcommands: loading the config a command names and applying the
// command-line overrides to it.
#include <optional>
#include <string>

#include "foresight/pipeline/config.h"

namespace foresight::cli {

struct ConfigOptions {
  std::string config_file;  ///< empty: built-in defaults
  std::optional<std::string> preset;
  std::optional<uint64_t> scene_seed;
  std::optional<double> size_scale;
  std::optional<std::string> scene_file;
};

/// Adds --config, --preset, --scene-seed, --size-scale and --scene to `cmd`.
void addConfigOptions(CLI::App* cmd, ConfigOptions* o);

/// The config file (or defaults) with the overrides applied, validated.
ForesightConfig resolveConfig(const ConfigOptions& o);

}  // namespace foresight::cli
