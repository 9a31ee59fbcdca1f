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
foresight_library(pipeline
  SOURCES src/config.cc src/yaml_reader.cc src/scene_io.cc src/image_io.cc
          src/scene_report.cc src/map_io.cc
          src/camera_paths.cc src/ssc_eval.cc src/ssc_setup.cc src/plot.cc
          src/map_snapshot.cc src/scripted_tour.cc src/fusion_study.cc
          src/episode.cc src/ssc_dataset_gen.cc src/train_config.cc src/sweep.cc src/report.cc
  PUBLIC_DEPS foresight::common foresight::scenes foresight::sim foresight::render foresight::mapping
              foresight::inference foresight::planning
  PRIVATE_DEPS yaml-cpp nlohmann_json::nlohmann_json assimp::assimp ${FORESIGHT_OPENCV_LIBRARIES})
target_include_directories(foresight_pipeline SYSTEM PRIVATE ${OPENCV_INCLUDE_DIR})
# The revision a record names (configure time; "unknown" outside a git checkout).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE FORESIGHT_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE git_result)
if(NOT git_result EQUAL 0 OR FORESIGHT_GIT_REVISION STREQUAL "")
  set(FORESIGHT_GIT_REVISION "unknown")
endif()
set_source_files_properties(src/episode.cc PROPERTIES
  COMPILE_DEFINITIONS FORESIGHT_GIT_REVISION="${FORESIGHT_GIT_REVISION}")
