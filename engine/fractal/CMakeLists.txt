add_library(fracaleido_fractal STATIC operators.cpp distance_estimator.cpp palette.cpp ambient_occlusion.cpp)
target_link_libraries(fracaleido_fractal PUBLIC fracaleido_core glm::glm PRIVATE fracaleido_warnings)
