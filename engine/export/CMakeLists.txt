# Files for other tools: the baked camera (glTF, Nuke .chan, USD) and the surface as a mesh
# (a narrow band of DE samples, surface nets, PLY / OBJ / glTF) or an OpenVDB level set. Format libraries stay inside
# this module's .cpp files.
add_library(fracaleido_export STATIC camera_track.cpp gltf_camera.cpp chan_camera.cpp usd_camera.cpp gltf_file.cpp
  narrow_band.cpp surface_nets.cpp mesh.cpp mesh_files.cpp simplify.cpp volume_file.cpp)
target_link_libraries(fracaleido_export PUBLIC fracaleido_core
  PRIVATE fracaleido_output TinyGLTF::TinyGLTF meshoptimizer::meshoptimizer OpenVDB::openvdb fracaleido_warnings)
