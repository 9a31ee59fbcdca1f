# libFuzzer harnesses for every file format Foresight reads from users (issue 21): mesh PLY,
# labels JSON, YAML (the strict reader every config, experiment and scene.yaml goes through),
# map files, weight-file archives and replay voxel files. A project of its own, built with clang, so that the main
# build stays on gcc: each harness compiles the few sources its parser needs, under
# -fsanitize=fuzzer,address,undefined. scripts/fuzz.sh builds and runs them; CI calls it.
cmake_minimum_required(VERSION 3.22)
project(foresight_fuzz CXX)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz harnesses need clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
set(FLAGS -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
          -fno-omit-frame-pointer)
set(INCLUDES ${ROOT}/common/include ${ROOT}/scenes/include ${ROOT}/mapping/include
             ${ROOT}/tools/io/include ${ROOT}/tools/io/src ${ROOT}/inference/src
             ${ROOT}/tools/pipeline/include)

function(fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${name}.cc ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${INCLUDES})
  target_compile_options(${name} PRIVATE ${FLAGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE Eigen3::Eigen ${ARG_LIBS})
endfunction()

fuzz_target(fuzz_ply SOURCES ${ROOT}/tools/io/src/ply_reader.cc ${ROOT}/common/src/atomic_file.cc)
fuzz_target(fuzz_labels SOURCES ${ROOT}/tools/io/src/label_file.cc ${ROOT}/common/src/semantic_class.cc
            LIBS nlohmann_json::nlohmann_json)
fuzz_target(fuzz_yaml SOURCES ${ROOT}/tools/io/src/yaml_reader.cc ${ROOT}/common/src/atomic_file.cc
            LIBS yaml-cpp)
fuzz_target(fuzz_map_file SOURCES ${ROOT}/mapping/src/map_serialization.cc
            ${ROOT}/mapping/src/tsdf_map.cc ${ROOT}/common/src/check.cc)
fuzz_target(fuzz_weight_archive SOURCES ${ROOT}/inference/src/weight_archive.cc LIBS ZLIB::ZLIB)
fuzz_target(fuzz_replay_voxels SOURCES ${ROOT}/tools/pipeline/src/replay_voxels.cc)
