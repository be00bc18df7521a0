fracaleido_test(timeline_tests
  SOURCES parse_test.cpp errors_test.cpp evaluate_test.cpp text_test.cpp
          easing_test.cpp interpolation_test.cpp spherical_test.cpp camera_path_test.cpp
          track_test.cpp track_errors_test.cpp eval_json_test.cpp path_safety_test.cpp shading_keys_test.cpp
          overrides_test.cpp warnings_test.cpp text_edit_test.cpp audio_drive_test.cpp
  LIBS fracaleido_timeline yaml-cpp)
# Sweep files (docs/sweeps.md): the parser's messages and the variants each mode gives.
fracaleido_test(sweep_file_tests SOURCES sweep_file_test.cpp sweep_variants_test.cpp LIBS fracaleido_timeline)
