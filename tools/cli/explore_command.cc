// foresight explore: one closed-loop exploration episode and its record; and
// foresight bench episode: its real-time factor with a per-component breakdown.
#include <cstdio>
#include <functional>

#include "commands.h"
#include "foresight/pipeline/replay.h"
#include "common_options.h"
#include "foresight/pipeline/episode.h"

namespace foresight::cli {
namespace {

struct ExploreOptions {
  ConfigOptions config;
  ModelOptions models;
  std::optional<std::string> approach, gain;
  std::optional<uint64_t> seed;
  std::optional<double> duration;
  std::optional<int> stage_threads;
};

void addExploreOptions(CLI::App* cmd, ExploreOptions* o) {
  addConfigOptions(cmd, &o->config);
  addModelOptions(cmd, &o->models);
  std::string names;
  for (const Approach& a : allApproaches()) names += (names.empty() ? "" : ", ") + a.name;
  cmd->add_option("--approach", o->approach, "planning approach: " + names);
  cmd->add_option("--gain", o->gain, "gain set: conventional, ssc, scx");
  cmd->add_option("--seed", o->seed, "episode seed (noise, planner sampling)")
      ->check(kNonNegativeInteger);
  cmd->add_option("--duration", o->duration, "simulated seconds")->check(CLI::Range(0.1, 1e6));
  cmd->add_option("--stage-threads", o->stage_threads,
                  "threads of the camera, the TSDF integrator and the SSC encoders (the network's "
                  "are --threads); they do not change the record, only its wall time")
      ->check(CLI::Range(1, 256));
}

ForesightConfig resolveExplore(const ExploreOptions& o) {
  ForesightConfig c = resolveConfig(o.config);
  if (o.approach) c.approach = *o.approach;
  if (o.gain) c.planner.gain.set = parseGainSet(*o.gain, "--gain");
  if (o.seed) c.seed = *o.seed;
  if (o.duration) c.episode.duration_s = *o.duration;
  if (o.stage_threads) {
    c.camera.num_threads = *o.stage_threads;
    c.mapping.integrator.num_threads = *o.stage_threads;
    c.ssc.predictor.encoder.num_threads = *o.stage_threads;
    c.ssc.predictor.grid_encoder.num_threads = *o.stage_threads;
  }
  if (!o.models.models.empty() || o.models.threads) {
    const std::vector<SscEvalModel> m = resolveModels(o.models, c, false);
    if (m.size() != 1) throw std::invalid_argument("--model: an episode runs one model");
    c.ssc.network = m.front().config;
  }
  approachByName(c.approach, "--approach");
  c.validate();
  return c;
}

// One `bench episode` run: the result's timing and the scene's explorable volume.
struct EpisodeBench {
  std::string scene;
  double explorable_m3 = 0;
  EpisodeResult result;
};

EpisodeBench benchOneEpisode(const ForesightConfig& c) {
  Episode episode(c);
  EpisodeBench b;
  b.scene = c.scene.file.empty() ? std::string(housePresetName(c.scene.generator.preset)) + " " +
                                        std::to_string(c.scene.seed)
                                  : c.scene.file;
  b.explorable_m3 = episode.explorableVolumeM3();
  b.result = episode.run();
  return b;
}

std::vector<std::pair<const char*, double>> componentRows(const EpisodeTiming& t) {
  return {{"render", t.render},     {"tsdf", t.tsdf},         {"ssc", t.ssc},
          {"fusion", t.fusion},     {"planning", t.planning}, {"evaluation", t.evaluation},
          {"physics", t.physics}};
}

void printEpisodeBench(const ForesightConfig& c, const EpisodeBench& b) {
  const EpisodeResult& r = b.result;
  const EpisodeTiming& t = r.timing;
  std::printf("%s (%.0f m^3 explorable), approach %s, gain %s, model %s: %.1f s simulated in "
              "%.1f s wall = %.1fx real time\n\n| component | wall s | share | ms per simulated s "
              "|\n|---|---|---|---|\n",
              b.scene.c_str(), b.explorable_m3, c.approach.c_str(),
              gainSetName(c.planner.gain.set).c_str(), c.ssc.network.model.c_str(), r.sim_time_s,
              t.total, r.sim_time_s / std::max(1e-9, t.total));
  double accounted = 0;
  for (const auto& [name, v] : componentRows(t)) {
    accounted += v;
    std::printf("| %s | %.2f | %.1f %% | %.1f |\n", name, v, 100 * v / t.total,
                1000 * v / r.sim_time_s);
  }
  std::printf("| other | %.2f | %.1f %% | |\n", t.total - accounted,
              100 * (t.total - accounted) / t.total);
  std::printf("\n%d decisions, %d scene completions, %zu collisions, coverage %.3f\n\n",
              r.decisions, r.ssc_runs, r.collisions.size(), r.coverage.back().second);
}

// Per component: ms per simulated second in each house, then the same per 100 m^3 explorable
// (flat across houses: the cost follows the volume; falling: it follows what the camera sees).
void printGrowth(const std::vector<EpisodeBench>& runs) {
  std::printf("growth with the house (ms per simulated s | the same per 100 m^3 explorable)\n\n"
              "| component |");
  for (const EpisodeBench& b : runs) std::printf(" %s (%.0f m^3) |", b.scene.c_str(), b.explorable_m3);
  std::printf(" per 100 m^3: |");
  for (const EpisodeBench& b : runs) std::printf(" %s |", b.scene.c_str());
  std::printf("\n|---|");
  for (size_t i = 0; i < 2 * runs.size() + 1; ++i) std::printf("---|");
  std::printf("\n");
  const size_t rows = componentRows(EpisodeTiming{}).size();
  auto line = [&](const char* name, const std::function<double(const EpisodeBench&)>& seconds) {
    std::printf("| %s |", name);
    for (const EpisodeBench& b : runs) std::printf(" %.1f |", 1000 * seconds(b) / b.result.sim_time_s);
    std::printf(" |");
    for (const EpisodeBench& b : runs) {
      std::printf(" %.2f |", 1000 * seconds(b) / b.result.sim_time_s / (b.explorable_m3 / 100));
    }
    std::printf("\n");
  };
  for (size_t k = 0; k < rows; ++k) {
    line(componentRows(EpisodeTiming{})[k].first,
         [k](const EpisodeBench& b) { return componentRows(b.result.timing)[k].second; });
  }
  line("total", [](const EpisodeBench& b) { return b.result.timing.total; });
  std::printf("| real-time factor |");
  for (const EpisodeBench& b : runs) {
    std::printf(" %.1fx |", b.result.sim_time_s / std::max(1e-9, b.result.timing.total));
  }
  std::printf(" |");
  for (size_t i = 0; i < runs.size(); ++i) std::printf(" |");
  std::printf("\n");
}

}  // namespace

void registerExploreCommands(CLI::App& app, Action* run) {
  {
    auto* cmd = app.add_subcommand("explore", "run one exploration episode and write its record");
    auto o = std::make_shared<ExploreOptions>();
    auto out = std::make_shared<std::string>();
    addExploreOptions(cmd, o.get());
    auto force = std::make_shared<bool>(false);
    cmd->add_option("--out", *out, "record folder")->required();
    cmd->add_flag("--force", *force, "replace a record already in --out (its files only)");
    auto view = std::make_shared<bool>(false);
    cmd->add_flag("--view", *view, "also write the record's 3D replay (OUT/view/index.html)");
    auto no_maps = std::make_shared<bool>(false);
    cmd->add_flag("--no-maps", *no_maps,
                  "leave the final maps and the replay's voxels out of the record (~250 MB an "
                  "episode on large_flat; the metrics, summary and snapshots stay)")
        ->excludes("--view");
    cmd->callback([=] {
      *run = [=] {
        const ForesightConfig c = resolveExplore(*o);
        Episode episode(c);
        prepareRecordFolder(*out, *force, "--out");
        if (*view) threeJsOrThrow();  // before an hour of simulation, not after
        const EpisodeResult r = episode.run(printLine);
        episode.writeRecord(*out, r, !*no_maps);
        if (*view) {
          const ReplayViewSummary v = writeReplayView(*out, std::filesystem::path(*out) / "view");
          std::printf("replay: %s\n", v.index_html.string().c_str());
        }
        std::printf("%s after %.1f s simulated (%.1f s wall, %.1fx real time): coverage %.3f, "
                    "%zu collisions, path %.1f m, %d decisions; record in %s\n",
                    r.outcome.c_str(), r.sim_time_s, r.timing.total,
                    r.sim_time_s / std::max(1e-9, r.timing.total), r.coverage.back().second,
                    r.collisions.size(), r.path_length_m, r.decisions, out->c_str());
      };
    });
  }
  {
    auto* cmd = app.add_subcommand(
        "view", "write a record's 3D replay: one page that opens offline (file://), no server");
    auto record = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    cmd->add_option("record", *record, "record folder (from explore or a sweep)")->required();
    cmd->add_option("--out", *out, "folder of the page (default: RECORD/view)");
    cmd->callback([=] {
      *run = [=] {
        const std::filesystem::path o =
            out->empty() ? std::filesystem::path(*record) / "view" : std::filesystem::path(*out);
        const ReplayViewSummary v = writeReplayView(*record, o);
        std::printf("%zu path points, %zu measured and %zu predicted voxels, %zu scene triangles; "
                    "%.1f MB of data\nreplay: %s\n",
                    v.path_points, v.measured_voxels, v.predicted_voxels, v.scene_triangles,
                    v.data_bytes / 1e6, v.index_html.string().c_str());
      };
    });
  }
  CLI::App* bench = app.get_subcommand("bench");
  auto* cmd = bench->add_subcommand(
      "episode", "real-time factor of an episode, per component, and its growth with the house");
  auto o = std::make_shared<ExploreOptions>();
  auto houses = std::make_shared<std::vector<std::string>>();
  addExploreOptions(cmd, o.get());
  cmd->add_option("--houses", *houses,
                  "house presets to run one after another, with a table of how each component's "
                  "cost grows with the explorable volume (default: apartment house large_flat, "
                  "unless --preset or --scene names one scene)")
      ->delimiter(',');
  cmd->callback([=] {
    *run = [=] {
      std::vector<std::string> names = *houses;
      if (names.empty() && !o->config.preset && !o->config.scene_file) {
        names = {"apartment", "house", "large_flat"};
      }
      if (!names.empty() && o->config.scene_file) {
        throw std::invalid_argument("--houses: cannot be combined with --scene (one scene file)");
      }
      std::vector<ExploreOptions> runs;
      if (names.empty()) runs.push_back(*o);
      for (const std::string& name : names) {
        ExploreOptions one = *o;
        one.config.preset = name;  // resolveConfig rejects an unknown name, naming --preset
        runs.push_back(one);
      }
      std::vector<EpisodeBench> results;
      for (const ExploreOptions& one : runs) {
        const ForesightConfig c = resolveExplore(one);
        results.push_back(benchOneEpisode(c));
        printEpisodeBench(c, results.back());
      }
      if (results.size() > 1) printGrowth(results);
    };
  });
}

}  // namespace foresight::cli
