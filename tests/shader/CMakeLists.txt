fracaleido_test(shader_tests SOURCES codegen_test.cpp compiler_test.cpp LIBS fracaleido_shader)
