# End-to-end tests of the fracaleido executable: exit codes, messages, files written.
fracaleido_test(cli_tests SOURCES cli_test.cpp render_timelines_test.cpp fuzz_regressions_test.cpp LIBS fracaleido_core OpenImageIO::OpenImageIO
                LABEL gpu)
add_dependencies(cli_tests fracaleido)
