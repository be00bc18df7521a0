# Image sinks (OpenImageIO) and video (libav), in three parts (media_api.h says why):
#  - fracaleido_output_files: what needs neither library (atomic files, frame patterns, the
#    formats' rules, the display frame, the contact sheet's geometry); the engine and the
#    plug-in both link it.
#  - fracaleido-media: the plug-in, the only binary that links OpenImageIO and libav. The
#    engine opens it with dlopen (media_library.h) from <bin>/../lib/fracaleido/.
#  - fracaleido_output: the engine's side: the video writer's queue, the loader, and the calls
#    into the plug-in (media_calls.cpp).
# OIIO and libav stay inside the plug-in's .cpp files: the headers speak core types.
add_library(fracaleido_output_files STATIC atomic_file.cpp frame_pattern.cpp display_frame.cpp image_format.cpp
  contact_sheet_layout.cpp)
target_link_libraries(fracaleido_output_files PUBLIC fracaleido_core PRIVATE fracaleido_warnings)

add_library(fracaleido_output STATIC video_writer.cpp media_library.cpp media_calls.cpp)
target_link_libraries(fracaleido_output PUBLIC fracaleido_output_files PRIVATE Threads::Threads ${CMAKE_DL_LIBS}
  fracaleido_warnings)

if(NOT FRACALEIDO_FUZZ)
  add_library(fracaleido_media MODULE media_plugin.cpp image_writer.cpp image_reader.cpp contact_sheet.cpp
    video_writer_encoder.cpp)
  set_target_properties(fracaleido_media PROPERTIES
    OUTPUT_NAME fracaleido-media PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/fracaleido
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_link_libraries(fracaleido_media PRIVATE fracaleido_output_files OpenImageIO::OpenImageIO PkgConfig::AV
    fracaleido_warnings)
  # Only fracaleido_media_api is exported; the engine archives linked in stay private to it.
  target_link_options(fracaleido_media PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
  # Whatever links the engine's side finds the plug-in built, and the test executables (which
  # are not in bin/) find it by its build path.
  add_dependencies(fracaleido_output fracaleido_media)
  target_compile_definitions(fracaleido_output PRIVATE FRACALEIDO_MEDIA_BUILD_PATH="$<TARGET_FILE:fracaleido_media>")
  install(TARGETS fracaleido_media LIBRARY DESTINATION lib/fracaleido)
endif()
