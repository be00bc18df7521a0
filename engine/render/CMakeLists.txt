# The passes of a frame (march -> HBAO -> blur -> shade, per anti-aliasing sample), the frame
# renderer and the distance probe. uniforms.h is the one place FrameState becomes the shaders'
# uniform block.
add_library(fracaleido_render STATIC
  frame_renderer.cpp ao_pass.cpp passes.cpp uniforms.cpp tiles.cpp sample_pattern.cpp pass_clock.cpp readback.cpp background.cpp
  distance_probe.cpp distance_sampler.cpp memory_budget.cpp fault_injection.cpp)
target_link_libraries(fracaleido_render
  PUBLIC fracaleido_core fracaleido_scene fracaleido_shader fracaleido_gpu fracaleido_shader_abi
  PRIVATE fracaleido_warnings)
