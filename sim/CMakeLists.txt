find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
foresight_library(sim
  SOURCES src/rgbd_camera.cc src/depth_noise.cc
  PUBLIC_DEPS foresight::common foresight::scenes
  PRIVATE_DEPS embree TBB::tbb)
