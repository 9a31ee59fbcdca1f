find_package(nlohmann_json 3 REQUIRED)
# Experiment files, their expansion into episodes, the process pool, sweeps and reports.
foresight_library(experiments
  SOURCES src/experiment.cc src/process_pool.cc src/sweep.cc src/sweep_slurm.cc src/slurm.cc
          src/report.cc
  PUBLIC_DEPS foresight::pipeline
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
