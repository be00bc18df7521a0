# Codegen is pure (no Vulkan, no glslang); the compiler wraps glslang and the SPIR-V cache.
add_library(fracaleido_shader STATIC codegen.cpp compiler.cpp pass_bindings.cpp)
target_link_libraries(fracaleido_shader
  PUBLIC fracaleido_core fracaleido_fractal fracaleido_shader_abi
  PRIVATE fracaleido_shaders_embedded glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          fracaleido_warnings)

# glslang is built without RTTI, so UBSan's vptr check cannot see its classes' type info.
if(FRACALEIDO_SANITIZE OR FRACALEIDO_FUZZ)
  set_source_files_properties(compiler.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
