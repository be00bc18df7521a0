# Codegen is pure (no Vulkan, no glslang); the compiler wraps glslang and the SPIR-V cache.
add_library(fracaleido_shader STATIC codegen.cpp compiler.cpp)
target_link_libraries(fracaleido_shader
  PUBLIC fracaleido_core fracaleido_fractal
  PRIVATE fracaleido_shaders_embedded glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          fracaleido_warnings)
