find_package(nlohmann_json 3 REQUIRED)
# The composition root: config, scene-completion set-up, the perception step, the episode and
# its record.
foresight_library(pipeline
  SOURCES src/config.cc src/ssc_setup.cc src/perception.cc src/coverage_curve.cc src/episode.cc
  PUBLIC_DEPS foresight::io foresight::common foresight::scenes foresight::sim foresight::render
              foresight::mapping foresight::inference foresight::planning
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
