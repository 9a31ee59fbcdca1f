cmake_minimum_required(VERSION 3.22)
project(foresight VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # Default only; a user's -DCMAKE_BUILD_TYPE always wins.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FORESIGHT_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(FORESIGHT_BUILD_TESTS "Build the GoogleTest suites" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ForesightTarget)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)

enable_testing()

add_subdirectory(common)
add_subdirectory(scenes)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(mapping)
add_subdirectory(inference)
add_subdirectory(planning)
add_subdirectory(tools)
if(FORESIGHT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
