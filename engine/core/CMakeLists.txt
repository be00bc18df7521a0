configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.h @ONLY)
add_library(fracaleido_core STATIC errors.cpp suggest.cpp hash.cpp json_text.cpp aovs.cpp)
target_include_directories(fracaleido_core PUBLIC ${PROJECT_SOURCE_DIR}/engine ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(fracaleido_core PUBLIC glm::glm PRIVATE fracaleido_warnings)
