fracaleido_test(scene_tests SOURCES camera_test.cpp LIBS fracaleido_scene)
