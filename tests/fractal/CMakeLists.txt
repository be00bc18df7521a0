fracaleido_test(fractal_tests SOURCES operators_test.cpp distance_estimator_test.cpp shading_twins_test.cpp soft_shadow_test.cpp
  LIBS fracaleido_fractal)
