# The passes of a frame (march -> shade), the frame renderer and the distance probe.
# uniforms.h is the one place FrameState becomes the shaders' uniform block.
add_library(fracaleido_render STATIC frame_renderer.cpp uniforms.cpp tiles.cpp distance_probe.cpp)
target_link_libraries(fracaleido_render
  PUBLIC fracaleido_core fracaleido_scene fracaleido_shader fracaleido_gpu
  PRIVATE fracaleido_shader_abi fracaleido_warnings)
