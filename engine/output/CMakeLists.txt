# Image sinks (OpenImageIO). OIIO stays inside the .cpp files: the headers speak core types.
add_library(fracaleido_output STATIC atomic_file.cpp image_writer.cpp)
target_link_libraries(fracaleido_output PUBLIC fracaleido_core PRIVATE OpenImageIO::OpenImageIO fracaleido_warnings)
