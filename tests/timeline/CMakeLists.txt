fracaleido_test(timeline_tests
  SOURCES parse_test.cpp errors_test.cpp evaluate_test.cpp text_test.cpp
  LIBS fracaleido_timeline yaml-cpp)
