add_executable(fracaleido main.cpp cli.cpp)
target_link_libraries(fracaleido PRIVATE fracaleido_job fracaleido_core CLI11::CLI11 fracaleido_warnings)
install(TARGETS fracaleido RUNTIME DESTINATION bin)
