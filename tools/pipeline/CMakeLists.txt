find_package(nlohmann_json 3 REQUIRED)
# The composition root: config, scene-completion set-up, the perception step, the episode and
# its record.
foresight_library(pipeline
  SOURCES src/config.cc src/ssc_setup.cc src/perception.cc src/coverage_curve.cc src/episode.cc
          src/replay.cc src/replay_voxels.cc
  PUBLIC_DEPS foresight::io foresight::common foresight::scenes foresight::sim foresight::render
              foresight::mapping foresight::inference foresight::planning
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
# The replay page, embedded in the library (tools/pipeline/replay/index.html → replay_page.h).
set(FORESIGHT_REPLAY_HTML ${CMAKE_CURRENT_SOURCE_DIR}/replay/index.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FORESIGHT_REPLAY_HTML})
file(READ ${FORESIGHT_REPLAY_HTML} FORESIGHT_REPLAY_PAGE)
configure_file(replay/replay_page.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/replay_page.h @ONLY)
target_include_directories(foresight_pipeline PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
