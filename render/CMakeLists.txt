pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
foresight_library(render
  SOURCES src/offscreen_renderer.cc src/scene_snapshot.cc
  PUBLIC_DEPS foresight::common foresight::scenes
  PRIVATE_DEPS PkgConfig::OSMESA)
