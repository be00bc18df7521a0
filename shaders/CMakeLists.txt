# Shader templates are embedded in the binary at build time and compiled to SPIR-V at run
# time (engine/shader), so the one executable runs anywhere. Compiled .spv is never committed.
file(GLOB_RECURSE FRACALEIDO_SHADER_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
  CONFIGURE_DEPENDS *.comp *.glsl *.h)
list(SORT FRACALEIDO_SHADER_FILES)
set(_abs "")
foreach(_rel IN LISTS FRACALEIDO_SHADER_FILES)
  list(APPEND _abs ${CMAKE_CURRENT_SOURCE_DIR}/${_rel})
endforeach()

set(_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(WRITE ${_gen_dir}/embedded_shaders.h.in [=[
#pragma once
// The shader sources of shaders/, embedded at build time. Names are relative to shaders/.
#include <optional>
#include <string_view>
#include <vector>
namespace fracaleido::embedded {
std::optional<std::string_view> shaderFile(std::string_view name);
std::vector<std::string_view> shaderFileNames();
}  // namespace fracaleido::embedded
]=])
configure_file(${_gen_dir}/embedded_shaders.h.in ${_gen_dir}/embedded_shaders.h COPYONLY)

string(REPLACE ";" "\\;" _files_arg "${FRACALEIDO_SHADER_FILES}")
add_custom_command(
  OUTPUT ${_gen_dir}/embedded_shaders.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${_gen_dir}/embedded_shaders.cpp -DROOT=${CMAKE_CURRENT_SOURCE_DIR}
          "-DFILES=${_files_arg}" -P ${PROJECT_SOURCE_DIR}/tools/cmake/EmbedFiles.cmake
  DEPENDS ${_abs} ${PROJECT_SOURCE_DIR}/tools/cmake/EmbedFiles.cmake
  COMMENT "Embedding shader templates")

add_library(fracaleido_shaders_embedded STATIC ${_gen_dir}/embedded_shaders.cpp)
target_include_directories(fracaleido_shaders_embedded PUBLIC ${_gen_dir})

# The C++/GLSL interface header (shaders/shared/frame_abi.h) is included by both sides.
add_library(fracaleido_shader_abi INTERFACE)
target_include_directories(fracaleido_shader_abi INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(fracaleido_shader_abi INTERFACE glm::glm)
