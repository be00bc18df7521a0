# fracaleido-bench (tools/bench): the slim benchmark binary, and its library for the tests.
# Only the engine modules a frame needs (core, fractal, scene, timeline, shader, gpu, render):
# no OIIO, OCIO or libav, so the binary can be carried to a GPU machine that has none of the
# Debian libraries (tools/bench/gpu-device-run). glslang is static in Debian already;
# libstdc++/libgcc are linked statically and yaml-cpp from its static archive (whole, so that
# --as-needed drops the shared one the timeline module names): what is left is glibc and the
# Vulkan loader.
add_library(fracaleido_bench STATIC de_ceiling.cpp de_count.cpp flop_table.cpp fma_peak.cpp scene_bench.cpp timed_dispatch.cpp)
target_include_directories(fracaleido_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fracaleido_bench
  PUBLIC fracaleido_core fracaleido_fractal fracaleido_scene fracaleido_timeline fracaleido_shader fracaleido_gpu
         fracaleido_render
  PRIVATE fracaleido_warnings)

find_library(FRACALEIDO_YAML_CPP_STATIC NAMES libyaml-cpp.a)
add_executable(fracaleido-bench main.cpp)
target_link_libraries(fracaleido-bench PRIVATE fracaleido_bench CLI11::CLI11 fracaleido_warnings)
target_link_options(fracaleido-bench PRIVATE -static-libstdc++ -static-libgcc -Wl,--as-needed)
if(FRACALEIDO_YAML_CPP_STATIC)
  target_link_libraries(fracaleido-bench PRIVATE "-Wl,--whole-archive" ${FRACALEIDO_YAML_CPP_STATIC} "-Wl,--no-whole-archive")
endif()
