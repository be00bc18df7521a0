# libFuzzer targets (clang only: configure with CXX=clang++ -DFRACALEIDO_FUZZ=ON).
# tools/test's "fuzz" phase builds them and runs each for a bounded time on a seed corpus.
function(fracaleido_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
endfunction()

fracaleido_fuzzer(timeline_fuzz SOURCES timeline_fuzz.cpp LIBS fracaleido_timeline)
# The frame-spec parser is compiled in directly: the job library would drag in the renderer.
fracaleido_fuzzer(frame_spec_fuzz SOURCES frame_spec_fuzz.cpp ${PROJECT_SOURCE_DIR}/engine/job/frame_spec.cpp
                  LIBS fracaleido_core)
# --set arguments applied to the shipped timelines, which it reads from the source tree.
fracaleido_fuzzer(set_fuzz SOURCES set_fuzz.cpp LIBS fracaleido_timeline)
target_compile_definitions(set_fuzz PRIVATE FRACALEIDO_TIMELINES_DIR="${PROJECT_SOURCE_DIR}/timelines")
# The preview server's door: token, Host, Origin and size rules on any request.
fracaleido_fuzzer(request_guard_fuzz SOURCES request_guard_fuzz.cpp LIBS fracaleido_preview_guard)
# The preview server's request handlers through its socket (a server on lavapipe in the process).
fracaleido_fuzzer(preview_request_fuzz SOURCES preview_request_fuzz.cpp LIBS fracaleido_preview)
