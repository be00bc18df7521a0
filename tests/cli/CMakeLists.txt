# End-to-end tests of the fracaleido executable: exit codes, messages, files written.
fracaleido_test(cli_tests SOURCES cli_test.cpp render_timelines_test.cpp fuzz_regressions_test.cpp color_cli_test.cpp
                          render_cli_test.cpp render_farm_flags_test.cpp render_kill_resume_test.cpp disk_full_test.cpp
                          set_cli_test.cpp faults_test.cpp driver_filter_cli_test.cpp export_mesh_cli_test.cpp
                LIBS fracaleido_core fracaleido_gpu fracaleido_timeline OpenImageIO::OpenImageIO
                LABEL gpu)
add_dependencies(cli_tests fracaleido)
# `encode` needs no device: its sequences are written by the tests; ffprobe and libav read the result.
fracaleido_test(encode_cli_tests SOURCES encode_cli_test.cpp
                LIBS fracaleido_core fracaleido_audio OpenImageIO::OpenImageIO PkgConfig::AV)
add_dependencies(encode_cli_tests fracaleido)
# `export camera` needs no device either.
fracaleido_test(export_cli_tests SOURCES export_cli_test.cpp LIBS fracaleido_core)
add_dependencies(export_cli_tests fracaleido)
# The bad-input corpus (bad_inputs/): runs the executable with no Vulkan driver at all.
fracaleido_test(bad_input_corpus_tests SOURCES bad_input_corpus_test.cpp)
add_dependencies(bad_input_corpus_tests fracaleido)
# `fracaleido sweep` end to end (tiny renders on lavapipe).
fracaleido_test(sweep_cli_tests SOURCES sweep_cli_test.cpp LIBS fracaleido_core OpenImageIO::OpenImageIO LABEL gpu)
add_dependencies(sweep_cli_tests fracaleido)
# `fracaleido audio` and `bake-audio` (the baked render on lavapipe).
fracaleido_test(audio_cli_tests SOURCES audio_cli_test.cpp LIBS fracaleido_core fracaleido_audio OpenImageIO::OpenImageIO LABEL gpu)
add_dependencies(audio_cli_tests fracaleido)
# app/allocator.cpp's jemalloc settings, linked here as the executable links them.
if(FRACALEIDO_JEMALLOC)
  fracaleido_test(allocator_tests SOURCES allocator_test.cpp ${PROJECT_SOURCE_DIR}/app/allocator.cpp
                  LIBS PkgConfig::JEMALLOC)
endif()
