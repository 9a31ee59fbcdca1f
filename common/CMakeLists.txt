foresight_library(common
  SOURCES src/semantic_class.cc src/camera_intrinsics.cc src/check.cc
  PUBLIC_DEPS Eigen3::Eigen)
