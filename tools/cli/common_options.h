#pragma once
// Helpers shared by the subcommands: loading the config a command names and applying the
// command-line overrides to it.
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <vector>

#include "foresight/pipeline/config.h"
#include "foresight/studies/ssc_eval.h"

namespace foresight::cli {

/// Seeds are unsigned 64-bit: "-1" would otherwise wrap to 2^64 - 1 without a word.
inline const CLI::Validator kNonNegativeInteger(
    [](std::string& s) {
      const bool digits = !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
      return digits ? std::string() : "expected a non-negative integer, got '" + s + "'";
    },
    "UINT");

struct ConfigOptions {
  std::string config_file;  ///< empty: built-in defaults
  std::optional<std::string> preset;
  std::optional<uint64_t> scene_seed;
  std::optional<double> size_scale;
  std::optional<std::string> scene_file;
};

/// --model (repeatable), --weights (one per model), --threads.
struct ModelOptions {
  std::vector<std::string> models;
  std::vector<std::string> weights;
  std::optional<int> threads;
};
void addModelOptions(CLI::App* cmd, ModelOptions* o);
/// The models named on the command line (labels made unique), or the config's ssc model.
/// Throws std::invalid_argument naming the option when none is given or counts differ.
/// With `network_required` (commands that time or score a network), `--model none` is refused.
std::vector<SscEvalModel> resolveModels(const ModelOptions& o, const ForesightConfig& c,
                                        bool network_required);

/// Prints one progress line and flushes (the progress callback of the long-running commands).
void printLine(const std::string& line);

/// Adds --config, --preset, --scene-seed, --size-scale and --scene to `cmd`.
void addConfigOptions(CLI::App* cmd, ConfigOptions* o);

/// --min-height, --max-height, --clearance, --tilt-sigma, --doorway-fraction, --doorway-reach:
/// where sampled viewpoints may be (`foresight dataset`, `eval-ssc`); defaults as the struct's.
void addViewpointOptions(CLI::App* cmd, ViewpointSamplerConfig* v);

/// The config file (or defaults) with the overrides applied, validated.
ForesightConfig resolveConfig(const ConfigOptions& o);

}  // namespace foresight::cli
