find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(Open3D REQUIRED)
find_package(octomap REQUIRED)
add_executable(foresight main.cc scene_commands.cc render_command.cc bench_commands.cc
               bench_mapping.cc map_commands.cc ssc_commands.cc
               model_options.cc explore_command.cc learn_commands.cc
               sweep_commands.cc)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(foresight PRIVATE foresight::experiments foresight::studies CLI11::CLI11 spdlog::spdlog
                                        nlohmann_json::nlohmann_json)
# The reference implementations of `bench mapping` only; no other file sees them.
target_link_libraries(foresight PRIVATE Open3D::Open3D ${OCTOMAP_LIBRARIES})
target_include_directories(foresight SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
foresight_configure_target(foresight)
