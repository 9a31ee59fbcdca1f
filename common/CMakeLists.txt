foresight_library(common
  SOURCES src/semantic_class.cc src/camera_intrinsics.cc src/check.cc src/atomic_file.cc
  PUBLIC_DEPS Eigen3::Eigen)
