# Image sinks through OpenImageIO, video through libav, the sweep's contact sheet. The formats'
# table (image_format.cpp), atomic files, frame patterns and the display frame need neither
# library; OIIO and libav stay inside this module's .cpp files: the headers speak core types.
add_library(fracaleido_output STATIC atomic_file.cpp frame_pattern.cpp display_frame.cpp image_format.cpp
  image_writer.cpp image_reader.cpp contact_sheet_layout.cpp contact_sheet.cpp video_writer.cpp
  video_writer_encoder.cpp envelope_plot.cpp)
# fracaleido_audio decodes a video's soundtrack.
target_link_libraries(fracaleido_output PUBLIC fracaleido_core
  PRIVATE fracaleido_audio OpenImageIO::OpenImageIO PkgConfig::AV Threads::Threads fracaleido_warnings)
