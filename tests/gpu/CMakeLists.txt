# GPU tests: run on lavapipe with the Vulkan validation layer on; every test fails on a
# validation error. Keep images small: lavapipe does ~40M DE evaluations per second.
fracaleido_test(gpu_tests
  SOURCES context_test.cpp device_selection_test.cpp tiles_test.cpp distance_probe_test.cpp frame_renderer_test.cpp
  LIBS fracaleido_render
  LABEL gpu)
