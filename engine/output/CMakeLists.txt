# Image sinks (OpenImageIO) and video (libav), in three parts (media_api.h says why):
#  - fracaleido_output_files: what needs neither library (atomic files, frame patterns, the
#    formats' rules, the display frame, the contact sheet's geometry); the engine and the
#    plug-in both link it.
#  - fracaleido-media: the plug-in, the only binary that links OpenImageIO and libav.
#  - fracaleido_output: the engine's side: the video writer's queue, the calls into the
#    plug-in (media_calls.cpp), the loader (media_library.cpp), a still's writer process
#    (image_writer_process.cpp), and the plug-in itself, whose bytes are embedded
#    (media_blob.cpp), so that the executable needs no file beside it.
# OIIO and libav stay inside the plug-in's .cpp files: the headers speak core types.
add_library(fracaleido_output_files STATIC atomic_file.cpp frame_pattern.cpp display_frame.cpp image_format.cpp
  contact_sheet_layout.cpp)
target_link_libraries(fracaleido_output_files PUBLIC fracaleido_core PRIVATE Threads::Threads fracaleido_warnings)

add_library(fracaleido_output STATIC video_writer.cpp media_library.cpp media_opening.cpp media_calls.cpp
  image_writer_process.cpp writer_messages.cpp)
target_link_libraries(fracaleido_output PUBLIC fracaleido_output_files PRIVATE Threads::Threads ${CMAKE_DL_LIBS}
  fracaleido_warnings)

if(FRACALEIDO_FUZZ)
  # The fuzz targets write no images: no plug-in is built, so none is embedded.
  target_compile_definitions(fracaleido_output PRIVATE FRACALEIDO_NO_EMBEDDED_MEDIA)
  return()
endif()

add_library(fracaleido_media MODULE media_plugin.cpp image_writer.cpp image_reader.cpp contact_sheet.cpp
  video_writer_encoder.cpp)
set(FRACALEIDO_MEDIA_FILE ${PROJECT_BINARY_DIR}/lib/fracaleido/fracaleido-media.so)
set_target_properties(fracaleido_media PROPERTIES
  OUTPUT_NAME fracaleido-media PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/fracaleido
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(fracaleido_media PRIVATE fracaleido_output_files OpenImageIO::OpenImageIO PkgConfig::AV
  fracaleido_warnings)
# Only fracaleido_media_api is exported; the engine archives linked in stay private to it.
target_link_options(fracaleido_media PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)

# The order to open its libraries in, leaves first (tools/cmake/MediaLoadOrder.cmake says why).
set(FRACALEIDO_MEDIA_ORDER ${PROJECT_BINARY_DIR}/lib/fracaleido/fracaleido-media.order)
add_custom_command(TARGET fracaleido_media POST_BUILD
  COMMAND ${CMAKE_COMMAND} -DPLUGIN=${FRACALEIDO_MEDIA_FILE} -DOUTPUT=${FRACALEIDO_MEDIA_ORDER}
    -DOBJDUMP=${CMAKE_OBJDUMP} -P ${PROJECT_SOURCE_DIR}/tools/cmake/MediaLoadOrder.cmake
  BYPRODUCTS ${FRACALEIDO_MEDIA_ORDER}
  COMMENT "Ordering the media plug-in's libraries"
  VERBATIM)

# The plug-in's bytes and that order in the engine: built first, embedded again whenever they change.
target_sources(fracaleido_output PRIVATE media_blob.cpp)
add_dependencies(fracaleido_output fracaleido_media)
set_source_files_properties(media_blob.cpp PROPERTIES
  COMPILE_DEFINITIONS "FRACALEIDO_MEDIA_FILE=\"${FRACALEIDO_MEDIA_FILE}\";FRACALEIDO_MEDIA_ORDER=\"${FRACALEIDO_MEDIA_ORDER}\""
  OBJECT_DEPENDS "${FRACALEIDO_MEDIA_FILE};${FRACALEIDO_MEDIA_ORDER}")
