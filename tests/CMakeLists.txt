find_package(GTest REQUIRED)
include(GoogleTest)

# foresight_test(<name> SOURCES ... DEPS ...): one GoogleTest executable per module, labelled
# `unit`; tests run in a temporary directory, never in the source tree.
function(foresight_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE FORESIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  foresight_configure_target(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

foresight_test(test_common SOURCES common/test_common.cc DEPS foresight::common)
foresight_test(test_scenes SOURCES scenes/test_triangle_box.cc scenes/test_ground_truth.cc
               scenes/test_house_generator.cc DEPS foresight::scenes)
foresight_test(test_sim SOURCES sim/test_rgbd_camera.cc sim/test_quadrotor.cc DEPS foresight::sim)
foresight_test(test_render SOURCES render/test_offscreen_renderer.cc
               DEPS foresight::render foresight::sim)
# The tools layer, one executable per target (tests/io, pipeline, experiments, studies, cli).
foresight_test(test_io SOURCES io/test_scene_io.cc io/test_map_io.cc io/test_yaml_reader.cc
               io/test_ply_reader.cc io/test_plot.cc
               DEPS foresight::io)
foresight_test(test_pipeline SOURCES pipeline/test_config.cc pipeline/test_perception.cc
               pipeline/test_coverage_curve.cc pipeline/test_replay.cc
               pipeline/test_flight_tracking.cc
               DEPS foresight::pipeline)
foresight_test(test_experiments SOURCES experiments/test_experiment.cc
               experiments/test_process_pool.cc experiments/test_report.cc
               experiments/test_slurm.cc
               DEPS foresight::experiments)
foresight_test(test_studies SOURCES studies/test_fusion_study.cc studies/test_train_config.cc
               studies/test_ssc_eval.cc studies/test_camera_paths.cc
               DEPS foresight::studies)
# Runs the `foresight` executable as a user does (and the map format's checksum for fixtures).
foresight_test(test_cli SOURCES cli/test_cli.cc cli/test_yaml_errors.cc cli/test_bad_inputs.cc
               DEPS foresight::common foresight::mapping)
target_compile_definitions(test_cli PRIVATE FORESIGHT_CLI_PATH="$<TARGET_FILE:foresight>")
add_dependencies(test_cli foresight)
foresight_test(test_mapping SOURCES mapping/test_tsdf.cc mapping/test_map_metrics.cc
               mapping/test_predicted_map.cc
               DEPS foresight::mapping foresight::sim)
foresight_test(test_inference SOURCES inference/test_ssc_encoder.cc inference/test_ssc_evaluation.cc
               inference/test_ssc_dataset.cc
               DEPS foresight::inference foresight::io foresight::sim)
# PALNet against the reference outputs: seconds per forward pass, so labelled `torch` (Release
# only) instead of `unit`; allocator_main.cc sets the allocator up as the CLI does.
find_package(Torch REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(test_palnet inference/test_palnet.cc inference/test_unet2d.cc allocator_main.cc)
target_link_libraries(test_palnet PRIVATE foresight::inference foresight::studies
                      ${TORCH_LIBRARIES} GTest::gtest nlohmann_json::nlohmann_json)
target_include_directories(test_palnet PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/inference/src)
target_compile_definitions(test_palnet PRIVATE FORESIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           FORESIGHT_CLI_PATH="$<TARGET_FILE:foresight>")
add_dependencies(test_palnet foresight)
foresight_configure_target(test_palnet)
gtest_discover_tests(test_palnet PROPERTIES LABELS torch DISCOVERY_TIMEOUT 60
                     WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
foresight_test(test_planning SOURCES planning/test_planner.cc DEPS foresight::planning)
# Closed-loop regression episodes: a minute of simulated flight each, labelled `episode`.
add_executable(test_episodes episode/test_episodes.cc experiments/test_sweep.cc
               studies/test_tour_coverage.cc cli/test_view.cc allocator_main.cc)
target_link_libraries(test_episodes PRIVATE foresight::experiments foresight::studies GTest::gtest
                      nlohmann_json::nlohmann_json)
target_include_directories(test_episodes PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_episodes PRIVATE FORESIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           FORESIGHT_CLI_PATH="$<TARGET_FILE:foresight>")
add_dependencies(test_episodes foresight)
foresight_configure_target(test_episodes)
gtest_discover_tests(test_episodes PROPERTIES LABELS episode DISCOVERY_TIMEOUT 60
                     WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# The sweep's Slurm back end against a real single-node Slurm that each test starts and stops
# (scripts/slurm_local.sh), labelled `slurm`; one at a time (the cluster's ports).
add_executable(test_slurm_sweep experiments/test_slurm_sweep.cc)
target_link_libraries(test_slurm_sweep PRIVATE foresight::common GTest::gtest_main
                      nlohmann_json::nlohmann_json)
target_include_directories(test_slurm_sweep PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_slurm_sweep PRIVATE FORESIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           FORESIGHT_CLI_PATH="$<TARGET_FILE:foresight>")
add_dependencies(test_slurm_sweep foresight)
foresight_configure_target(test_slurm_sweep)
gtest_discover_tests(test_slurm_sweep PROPERTIES LABELS slurm RESOURCE_LOCK slurm
                     DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
