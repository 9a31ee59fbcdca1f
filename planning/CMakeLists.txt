foresight_library(planning
  SOURCES src/trajectory_segment.cc src/traversability.cc src/gain.cc src/frontier_route.cc
          src/informative_planner.cc
  PUBLIC_DEPS foresight::common foresight::mapping)
