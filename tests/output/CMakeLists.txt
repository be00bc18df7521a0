fracaleido_test(output_tests SOURCES atomic_file_test.cpp image_writer_test.cpp frame_pattern_test.cpp
  LIBS fracaleido_output OpenImageIO::OpenImageIO)
# Video through libav, with ffprobe (package ffmpeg) and libav's decoders as the clients; the
# soundtrack's sync is checked by decoding it back with fracaleido_audio.
fracaleido_test(video_tests SOURCES video_writer_test.cpp video_color_test.cpp video_soundtrack_test.cpp
  LIBS fracaleido_output fracaleido_audio PkgConfig::AV)
# The sweep's contact sheet: grid geometry, thumbnails' colours, labels drawn with the font.
fracaleido_test(contact_sheet_tests SOURCES contact_sheet_test.cpp LIBS fracaleido_output OpenImageIO::OpenImageIO)
