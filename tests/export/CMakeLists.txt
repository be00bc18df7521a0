# The export formats: their conventions read back (no device), the USD text parsed back against
# `eval`, and Blender as the real client (label blender: it runs Blender headless).
fracaleido_test(export_tests SOURCES camera_track_test.cpp mesh_test.cpp
                LIBS fracaleido_export fracaleido_scene fracaleido_fractal TinyGLTF::TinyGLTF)

add_test(NAME export.UsdCameraAgainstEval
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/usd_camera_test.py $<TARGET_FILE:fracaleido>)
set_tests_properties(export.UsdCameraAgainstEval PROPERTIES LABELS unit TIMEOUT 300)
add_test(NAME blender.CameraImport
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/blender_camera_test.py ${PROJECT_SOURCE_DIR} $<TARGET_FILE:fracaleido>)
set_tests_properties(blender.CameraImport PROPERTIES LABELS blender TIMEOUT 600)
add_test(NAME blender.MeshImport
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/blender_mesh_test.py ${PROJECT_SOURCE_DIR} $<TARGET_FILE:fracaleido>)
set_tests_properties(blender.MeshImport PROPERTIES LABELS blender TIMEOUT 600)
