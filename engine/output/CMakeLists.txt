# Image sinks (OpenImageIO) and video (libav). OIIO and libav stay inside the .cpp files: the
# headers speak core types.
add_library(fracaleido_output STATIC atomic_file.cpp image_writer.cpp frame_pattern.cpp
  display_frame.cpp image_reader.cpp video_writer.cpp video_writer_encoder.cpp contact_sheet.cpp)
target_link_libraries(fracaleido_output PUBLIC fracaleido_core
  PRIVATE OpenImageIO::OpenImageIO PkgConfig::AV Threads::Threads fracaleido_warnings)
