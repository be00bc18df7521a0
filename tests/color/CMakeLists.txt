# engine/color without a device; ocioconvert (opencolorio-tools) is the outside client.
fracaleido_test(color_tests SOURCES config_test.cpp display_view_test.cpp display_processor_test.cpp
                ocioconvert_test.cpp
  LIBS fracaleido_color fracaleido_output OpenImageIO::OpenImageIO)

# Timings for the issue note (not a test; see the file's comment): ninja output_bench
add_executable(output_bench EXCLUDE_FROM_ALL output_bench.cpp)
target_link_libraries(output_bench PRIVATE fracaleido_color fracaleido_output fracaleido_warnings)
