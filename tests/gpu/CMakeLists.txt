# GPU tests: run on lavapipe with the Vulkan validation layer on; every test fails on a
# validation error. Keep images small: lavapipe does ~40M DE evaluations per second.
fracaleido_test(gpu_tests
  SOURCES context_test.cpp device_selection_test.cpp driver_filter_test.cpp tiles_test.cpp distance_probe_test.cpp frame_renderer_test.cpp
    ao_pass_test.cpp shading_test.cpp sample_pattern_test.cpp pass_binding_test.cpp shadow_test.cpp glow_test.cpp
  LIBS fracaleido_render
  LABEL gpu)
# The frame's memory budget against made-up device limits, and the fault hook's values: no device needed.
fracaleido_test(render_unit_tests SOURCES memory_budget_test.cpp fault_injection_test.cpp uniforms_test.cpp LIBS fracaleido_render)

# Not a test: the developer's tool behind tools/docs-images (shading gallery) and
# tools/bench-passes (GPU time per pass). See the comment at the top of shading_lab.cpp.
add_executable(shading_lab shading_lab.cpp)
target_link_libraries(shading_lab PRIVATE fracaleido_job fracaleido_warnings)
target_compile_definitions(shading_lab PRIVATE FRACALEIDO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
