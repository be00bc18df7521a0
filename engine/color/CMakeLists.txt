# Colour management through OpenColorIO. OCIO's headers stay in this module's .cpp files; the
# headers speak core types and strings.
#
# The shipped config (fracaleido.ocio) is compiled into the binary as a string, so the one
# executable colour-manages anywhere (docs/color.md). Editing the .ocio file re-runs CMake.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fracaleido.ocio)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/fracaleido.ocio FRACALEIDO_OCIO_TEXT)
configure_file(builtin_config.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_config.cpp @ONLY)

add_library(fracaleido_color STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_config.cpp
  setting.cpp config_choice.cpp config.cpp working_space.cpp display_view.cpp display_processor.cpp)
target_link_libraries(fracaleido_color PUBLIC fracaleido_core PRIVATE PkgConfig::OCIO Threads::Threads fracaleido_warnings)
