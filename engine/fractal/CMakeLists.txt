add_library(fracaleido_fractal STATIC
  operator_registry.cpp operators/plane_fold.cpp operators/rotation.cpp operators/box_fold.cpp
  operators/sphere_fold.cpp operator_table.cpp distance_estimator.cpp palette.cpp ambient_occlusion.cpp)
target_link_libraries(fracaleido_fractal PUBLIC fracaleido_core glm::glm PRIVATE fracaleido_warnings)
