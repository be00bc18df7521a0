fracaleido_test(output_tests SOURCES atomic_file_test.cpp image_writer_test.cpp frame_pattern_test.cpp
  LIBS fracaleido_output OpenImageIO::OpenImageIO)
# Video through libav, with ffprobe (package ffmpeg) and libav's decoders as the clients.
fracaleido_test(video_tests SOURCES video_writer_test.cpp video_color_test.cpp LIBS fracaleido_output PkgConfig::AV)
# The sweep's contact sheet: grid geometry, thumbnails' colours, labels drawn with the font.
fracaleido_test(contact_sheet_tests SOURCES contact_sheet_test.cpp LIBS fracaleido_output OpenImageIO::OpenImageIO)
# The media plug-in's loader (engine/output/media_library.h), from executables that link no
# OpenImageIO or libav of their own: found, opened once, and refused with its reason.
fracaleido_test(media_library_tests SOURCES media_library_test.cpp LIBS fracaleido_output)
fracaleido_test(media_library_missing_tests SOURCES media_library_missing_test.cpp LIBS fracaleido_output)
fracaleido_test(media_opening_tests SOURCES media_opening_test.cpp LIBS fracaleido_output)
# A still's writer process (engine/output/image_writer_process.h), run as the fracaleido
# executable, against writeImage in this process.
fracaleido_test(image_writer_process_tests SOURCES image_writer_process_test.cpp LIBS fracaleido_output)
add_dependencies(image_writer_process_tests fracaleido)
