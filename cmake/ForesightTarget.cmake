# One place for compiler settings of every Foresight target.
#
#   foresight_configure_target(<target>)
#
# C++17, warnings, no -march=native (results must reproduce across machines, PLATFORM.md
# pitfall 6), and the opt-in sanitizers that CI runs on the unit tests.
function(foresight_configure_target target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(FORESIGHT_SANITIZE)
    target_compile_options(${target} PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer
                                            -fno-sanitize-recover=undefined)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
    target_compile_definitions(${target} PRIVATE FORESIGHT_SANITIZED=1)
  endif()
endfunction()

# foresight_library(<folder> SOURCES ... DEPS ...)
# Defines foresight_<folder> with the alias foresight::<folder>; headers live in
# <folder>/include/foresight/<folder>/ so a target only sees the headers of what it links.
function(foresight_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(foresight_${name} STATIC ${ARG_SOURCES})
  add_library(foresight::${name} ALIAS foresight_${name})
  target_include_directories(foresight_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(foresight_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  foresight_configure_target(foresight_${name})
endfunction()
