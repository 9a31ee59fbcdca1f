find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(assimp REQUIRED)
# Debian's light OpenCV packages (core, imgproc, imgcodecs) ship no CMake config; the full
# libopencv-dev would pull ~50 more packages. Find the three libraries directly.
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(component core imgproc imgcodecs)
  find_library(OPENCV_${component}_LIBRARY opencv_${component} REQUIRED)
  list(APPEND FORESIGHT_OPENCV_LIBRARIES ${OPENCV_${component}_LIBRARY})
endforeach()
# File formats: scenes, maps, images, plots, snapshots, record text, strict YAML, the revision.
foresight_library(io
  SOURCES src/yaml_reader.cc src/scene_io.cc src/label_file.cc src/ply_reader.cc src/image_io.cc src/scene_report.cc src/map_io.cc
          src/plot.cc src/map_snapshot.cc src/ssc_dataset_io.cc src/training_run_folder.cc src/record_csv.cc
          src/git_revision.cc
  PUBLIC_DEPS foresight::common foresight::scenes foresight::render foresight::mapping
              foresight::inference yaml-cpp
  PRIVATE_DEPS nlohmann_json::nlohmann_json assimp::assimp ${FORESIGHT_OPENCV_LIBRARIES})
target_include_directories(foresight_io SYSTEM PRIVATE ${OPENCV_INCLUDE_DIR})
# The revision records and model manifests name, refreshed at every build.
set(FORESIGHT_REVISION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/foresight_git_revision.h)
add_custom_target(foresight_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${FORESIGHT_REVISION_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${FORESIGHT_REVISION_HEADER}
  COMMENT "git revision")
add_dependencies(foresight_io foresight_git_revision)
target_include_directories(foresight_io PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
