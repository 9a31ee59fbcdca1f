find_package(Threads REQUIRED)
foresight_library(mapping
  SOURCES src/tsdf_map.cc src/tsdf_integrator.cc src/mesh_extraction.cc src/map_serialization.cc
          src/map_metrics.cc src/predicted_map.cc src/map_views.cc
  PUBLIC_DEPS foresight::common foresight::scenes
  PRIVATE_DEPS Threads::Threads)
