# Files for other tools: the baked camera (glTF, Nuke .chan, USD). Format libraries stay inside
# this module's .cpp files.
add_library(fracaleido_export STATIC camera_track.cpp gltf_camera.cpp chan_camera.cpp usd_camera.cpp)
target_link_libraries(fracaleido_export PUBLIC fracaleido_core
  PRIVATE fracaleido_output TinyGLTF::TinyGLTF fracaleido_warnings)
