// --model / --weights / --threads, shared by the commands that run a scene-completion network.
#include "common_options.h"

#include <algorithm>

namespace foresight::cli {

void addModelOptions(CLI::App* cmd, ModelOptions* o) {
  cmd->add_option("--model", o->models,
                  "network to run (repeat for several; default: the config's ssc.model): " +
                      sceneCompletionModelNames());
  cmd->add_option("--weights", o->weights, "weight file of each --model, in the same order");
  cmd->add_option("--threads", o->threads, "libtorch threads (default: ssc.num_threads)")
      ->check(CLI::Range(1, 256));
}

std::vector<SscEvalModel> resolveModels(const ModelOptions& o, const ForesightConfig& c,
                                        bool network_required) {
  std::vector<SscEvalModel> out;
  if (o.models.empty()) {
    if (!c.ssc.network.enabled()) {
      throw std::invalid_argument(
          "no scene-completion model: pass --model palnet --weights FILE, or set ssc.model in "
          "the config");
    }
    out.push_back({c.ssc.network.model, c.ssc.network});
  } else {
    // One weight file per --model, or one per network with 'none' taking none (`explore
    // --model none` alone needs no --weights).
    const size_t networks = size_t(std::count_if(o.models.begin(), o.models.end(),
                                                 [](const std::string& m) { return m != "none"; }));
    const bool per_model = o.weights.size() == o.models.size();
    if (!per_model && o.weights.size() != networks) {
      throw std::invalid_argument("--weights: give one weight file per --model other than 'none' (" +
                                  std::to_string(o.models.size()) + " models, " +
                                  std::to_string(networks) + " of them networks, " +
                                  std::to_string(o.weights.size()) + " weight files)");
    }
    size_t next_weight = 0;
    for (size_t i = 0; i < o.models.size(); ++i) {
      if (network_required && o.models[i] == "none") {
        throw std::invalid_argument("--model: 'none' runs no network; this command times or "
                                    "scores one: palnet or unet2d");
      }
      SceneCompletionModelConfig m = c.ssc.network;
      m.model = o.models[i];
      if (per_model) {
        m.weights = o.weights[i];
      } else if (o.models[i] != "none") {
        m.weights = o.weights[next_weight++];
      } else {
        m.weights.clear();
      }
      std::string label = o.models[i];
      for (const auto& prev : out) {
        if (prev.label == label) label += "#" + std::to_string(i + 1);
      }
      out.push_back({label, m});
    }
  }
  for (auto& m : out) {
    if (o.threads) m.config.num_threads = *o.threads;
    m.config.validate("--model " + m.label);
  }
  return out;
}

}  // namespace foresight::cli
