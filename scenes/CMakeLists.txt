foresight_library(scenes
  SOURCES src/scene.cc src/primitives.cc src/triangle_box.cc src/ground_truth.cc
          src/house_generator.cc src/furniture.cc
  PUBLIC_DEPS foresight::common)
