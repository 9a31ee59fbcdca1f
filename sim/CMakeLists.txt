find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
# CMake's FindBullet (Debian's BulletConfig.cmake has broken relative paths, PLATFORM.md).
find_package(Bullet REQUIRED)
foresight_library(sim
  SOURCES src/rgbd_camera.cc src/depth_noise.cc src/quadrotor.cc src/se3_controller.cc
          src/simulator.cc
  PUBLIC_DEPS foresight::common foresight::scenes
  PRIVATE_DEPS embree TBB::tbb ${BULLET_LIBRARIES})
target_include_directories(foresight_sim SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
