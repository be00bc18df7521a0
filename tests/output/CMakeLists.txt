fracaleido_test(output_tests SOURCES atomic_file_test.cpp image_writer_test.cpp
  LIBS fracaleido_output OpenImageIO::OpenImageIO)
