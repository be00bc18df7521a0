fracaleido_test(timeline_tests
  SOURCES parse_test.cpp errors_test.cpp evaluate_test.cpp text_test.cpp
          easing_test.cpp interpolation_test.cpp spherical_test.cpp camera_path_test.cpp
          track_test.cpp track_errors_test.cpp eval_json_test.cpp path_safety_test.cpp shading_keys_test.cpp
          overrides_test.cpp
  LIBS fracaleido_timeline yaml-cpp)
