cmake_minimum_required(VERSION 3.25)
project(fracaleido VERSION 0.1.0 DESCRIPTION "Keyframe animation of kaleidoscopic IFS fractals" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(FRACALEIDO_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(FRACALEIDO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FRACALEIDO_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FRACALEIDO_FUZZ "Build only the libFuzzer targets (needs clang)" OFF)
option(FRACALEIDO_JEMALLOC "Link the fracaleido executable with jemalloc and huge pages (app/allocator.cpp)" ON)
if(FRACALEIDO_SANITIZE OR FRACALEIDO_FUZZ)
  # AddressSanitizer brings its own allocator.
  set(FRACALEIDO_JEMALLOC OFF)
endif()

# Warnings as an INTERFACE target every project target links (vk-bootstrap's habit).
add_library(fracaleido_warnings INTERFACE)
target_compile_options(fracaleido_warnings INTERFACE
  -Wall -Wextra -Wconversion -Wsign-conversion -Wshadow -Wnon-virtual-dtor
  $<$<BOOL:${FRACALEIDO_WERROR}>:-Werror>)

if(FRACALEIDO_SANITIZE OR FRACALEIDO_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FRACALEIDO_FUZZ)
  # Coverage instrumentation for every library the fuzz targets link.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(tools/cmake/Dependencies.cmake)

add_subdirectory(shaders)
add_subdirectory(engine)
if(FRACALEIDO_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(app)
add_subdirectory(tools/bench/harness)  # fracaleido-bench
add_subdirectory(tools/bench/probes)   # fracaleido-mm-probe

if(FRACALEIDO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
