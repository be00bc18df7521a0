# GoogleTest suites, one folder per engine module, fixtures beside them.
# Tests that need a Vulkan device carry the label "gpu" (they run on lavapipe in CI).
set(FRACALEIDO_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR})

function(fracaleido_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main fracaleido_warnings)
  target_compile_definitions(${name} PRIVATE
    FRACALEIDO_TEST_DATA="${FRACALEIDO_TEST_DATA}"
    FRACALEIDO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FRACALEIDO_BINARY="${PROJECT_BINARY_DIR}/app/fracaleido")
  set(_labels unit)
  if(ARG_LABEL)
    set(_labels ${ARG_LABEL})
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${_labels}" DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(audio)
add_subdirectory(fractal)
add_subdirectory(scene)
add_subdirectory(timeline)
add_subdirectory(shader)
add_subdirectory(color)
add_subdirectory(output)
add_subdirectory(export)
add_subdirectory(preview)
add_subdirectory(gpu)
add_subdirectory(job)
add_subdirectory(cli)
add_subdirectory(farm)
add_subdirectory(bench)
add_subdirectory(reference)
