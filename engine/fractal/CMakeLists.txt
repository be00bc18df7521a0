# Every operator is one file in operators/ (docs/extending.md), picked up here.
file(GLOB FRACALEIDO_OPERATOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/operators/*.cpp)
add_library(fracaleido_fractal STATIC operator_registry.cpp ${FRACALEIDO_OPERATOR_SOURCES} operator_table.cpp
  distance_estimator.cpp palette.cpp ambient_occlusion.cpp soft_shadow.cpp)
target_link_libraries(fracaleido_fractal PUBLIC fracaleido_core glm::glm PRIVATE fracaleido_warnings)
